"""Handlers of the pack-level CLI subcommands: run, convert, analyze, export.

:mod:`particula_mj.cli` owns the parser and the error handling (one line on stderr, exit 2
for bad input); each handler here takes the parsed arguments and returns an exit code.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from . import argtypes
from .io.paraview import VTK_FORMATS
from .io.paths import check_output_file, check_output_folder
from .spec import PackSpec, SpecError

PARTICULA_SUFFIXES = (".txt",)


def load_any_spec(path: str | None) -> tuple[PackSpec, list[str]]:
    """A spec from a TOML file, a Particula Parameters.txt, or the built-in default.

    Returns:
        (spec, notes): notes are the Particula conversion notes (empty for TOML).
    """
    from . import default_spec
    from .spec import load

    if path is None:
        return default_spec(), []
    p = Path(path)
    if p.is_dir():
        raise SpecError("SPEC", path, "is a folder, not a spec file (give a .toml spec or a Particula Parameters .txt file)")
    if not p.is_file():
        raise SpecError("SPEC", path, "file not found (give a .toml spec or a Particula Parameters .txt file)")
    if p.suffix.lower() in PARTICULA_SUFFIXES:
        from .io.particula.parameters import read_parameters

        spec, notes = read_parameters(p, with_notes=True)
        return spec, notes
    return load(p), []


def apply_overrides(spec: PackSpec, seed: int | None, sets: list[str]) -> PackSpec:
    """Apply ``--seed`` and ``--set key=value`` edits."""
    for item in sets or []:
        if "=" not in item:
            raise SpecError("--set", item, "must be key=value, e.g. grain_count=500 or layers.0.groups.0.friction=0.3")
        key, value = item.split("=", 1)
        spec = spec.with_value(key.strip(), value.strip())
    if seed is not None:
        spec = spec.with_value("seed", str(seed))
    return spec


def _num(value, fmt: str, missing: str = "n/a") -> str:
    """``value`` formatted, or ``missing`` where the analysis had none (None or NaN)."""
    return missing if value is None or value != value else format(value, fmt)


def _describe(pack) -> str:
    """The summary ``run`` prints: sizes, porosity, coordination, penetration, time (units given)."""
    from .analysis import analyze

    a = analyze(pack, voxels_per_diameter=8, n_offsets=2)
    por = a.get("porosity", {})
    coord = a.get("coordination", {})
    w = pack.provenance.get("wall_time", {})
    total = w.get("total") or 0.0
    pen = pack.provenance.get("max_penetration")
    step_share = _num(w.get("mj_step", 0) / total if total > 0 else None, ".0%")
    n_coord = coord.get("n_grains") or 0
    coord_text = (f"mean {_num(coord.get('mean'), '.2f')} over {n_coord} interior grains" if n_coord else
                  "n/a (no grain is far enough from the walls and the top; a larger pack has an interior)")
    lines = [
        f"grains            {pack.n} in {len(pack.spec.layers)} layer(s), container {pack.container.kind} "
        f"{' x '.join(f'{s * 100:.2f}' for s in pack.container.size)} cm",
        f"porosity          bulk {_fmt(por, 'bulk')}, interior {_fmt(por, 'interior')}",
        f"coordination      {coord_text}",
        f"max penetration   {_num(None if pen is None else pen / pack.scale.min(), '.2%')} of the smallest diameter",
        f"simulated         {_num(pack.provenance.get('simulated_time'), '.2f')} s in "
        f"{pack.provenance.get('steps', 0)} steps",
        f"wall time         {total:.1f} s ({step_share} inside mj_step)",
    ]
    return "\n".join(lines)


def _fmt(por: dict, key: str) -> str:
    entry = por.get(key)
    if not entry:
        reason = por.get(f"{key}_error")
        return "n/a" + (f" ({reason})" if reason else "")
    v = entry.get("mesh") or entry.get("voxel")
    band = f", wall band {por['wall_band']:.2g} d" if key == "interior" and "wall_band" in por else ""
    unc = v.get("uncertainty")
    return f"{_num(v.get('porosity'), '.4f')}" + (f" +- {unc:.4f}" if unc is not None and unc == unc else "") + \
        f" ({v['method']}{band})"


HDF5_SUFFIXES = (".h5", ".hdf5")


def spec_and_output(args: argparse.Namespace) -> tuple[PackSpec, list[str], Path]:
    """The spec named by ``args.spec`` with ``--seed``/``--set`` applied, its conversion notes,
    and the checked HDF5 path ``args.out``."""
    spec, notes = load_any_spec(args.spec)
    spec = apply_overrides(spec, args.seed, args.set)
    return spec, notes, check_output_file("--out", args.out, HDF5_SUFFIXES)


def cmd_run(args: argparse.Namespace) -> int:
    """Build a pack from a spec (TOML, Particula file, or the default) and write HDF5."""
    from .sim.protocol import build_pack

    if args.example:
        from .examples import example_path

        if args.spec:
            raise SpecError("--example", args.example, f"give a SPEC file ({args.spec!r}) or --example, not both")
        args.spec = str(example_path(args.example))
    spec, notes, out = spec_and_output(args)
    if args.results_dat:
        check_output_file("--results-dat", args.results_dat)
    if not args.quiet:
        for note in notes:
            print(f"note: {note}", file=sys.stderr)
    t = time.perf_counter()
    pack = build_pack(spec, progress=_progress_mode(args))
    pack.save(out)
    if args.results_dat:
        from .io.particula.results import write_results_dat

        write_results_dat(pack, args.results_dat)
    if not args.quiet:
        print(f"wrote {out} ({pack.n} grains, {time.perf_counter() - t:.1f} s)")
        print(_describe(pack))
    return 0


def cmd_convert(args: argparse.Namespace) -> int:
    """Particula Parameters.txt -> TOML spec."""
    from .io.particula.parameters import convert

    if not Path(args.parameters).is_file():
        raise SpecError("PARAMETERS", args.parameters, "file not found")
    check_output_file("TOML", args.toml, (".toml",))
    notes = convert(args.parameters, args.toml)
    if not args.quiet:
        for note in notes:
            print(f"note: {note}", file=sys.stderr)
        print(f"wrote {args.toml}")
    return 0


def cmd_analyze(args: argparse.Namespace) -> int:
    """Porosity, coordination, forces, fabric and shape statistics of a pack file."""
    from .analysis import analyze_file
    from .io.hdf5 import store_analysis

    results = analyze_file(args.pack, wall_band=args.wall_band, voxels_per_diameter=args.voxels_per_diameter)
    if args.store:
        store_analysis(args.pack, results)
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        _print_tree(results)
    return 0


def _short(value) -> str:
    """Numbers to 6 significant digits, lists (nested too) item by item."""
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "[" + ", ".join(_short(v) for v in value) + "]"
    return str(value)


def _print_tree(d, indent: int = 0, path: str = "") -> None:
    """Print an analysis result as an indented tree, each number with its unit."""
    from .analysis.tables import unit

    def show(value, u: str) -> str:
        if value is None:
            return "n/a"
        value = _short(value)
        return f"{value} {u}" if u and u != "-" else str(value)

    items = enumerate(d) if isinstance(d, list) else d.items()
    for k, v in items:
        key = f"{path}.{k}" if path else str(k)
        if isinstance(v, (dict, list)) and (isinstance(v, dict) or (v and isinstance(v[0], dict))):
            print(" " * indent + f"{k}:")
            _print_tree(v, indent + 2, key if not isinstance(d, list) else path)
        elif isinstance(v, list) and len(v) > 8:
            u = unit(key)
            print(" " * indent + f"{k}: [{len(v)} values{', ' + u if u and u != '-' else ''}]")
        else:
            print(" " * indent + f"{k}: {show(v, unit(key))}")


def _check_export_path(args: argparse.Namespace) -> Path:
    """``export --out`` checked before the pack is read."""
    from .io.meshes import MESH_FORMATS
    from .io.voxels import FORMATS as VOXEL_FORMATS

    out = Path(args.out)
    if args.what == "mesh" and args.per_grain and (out.is_dir() or not out.suffix):
        return check_output_folder("--out", out)
    if args.what == "mesh" and args.per_grain and out.suffix.lower().lstrip(".") in VTK_FORMATS:
        raise SpecError("--out", args.out, "--per-grain writes .stl/.ply/.obj files; a .vtu/.vtk file holds every "
                        "grain with its id as cell data")
    if args.what == "mesh":
        return check_output_file("--out", out, tuple(f".{f}" for f in (*MESH_FORMATS, *VTK_FORMATS)),
                                 create_parents=True)
    if args.what == "voxels":
        return check_output_file("--out", out, tuple(VOXEL_FORMATS), create_parents=True)
    return check_output_file("--out", out)


def cmd_export(args: argparse.Namespace) -> int:
    """Meshes, voxel images or Particula Results.dat from a pack file."""
    from .pack import Pack

    out = _check_export_path(args)
    pack = Pack.load(args.pack)
    suffix = out.suffix.lower()
    if args.what == "mesh" and suffix.lstrip(".") in VTK_FORMATS:
        from .io.paraview import export_vtk

        written = export_vtk(pack, out)
    elif args.what == "mesh":
        from .io.meshes import export_meshes

        written = export_meshes(pack, out, per_grain=args.per_grain, geometry=args.geometry)
    elif args.what == "voxels":
        from .io.voxels import export_voxels

        written = export_voxels(pack, out, voxels_per_diameter=args.voxels_per_diameter, voxel_size=args.voxel_size,
                                labels=args.labels, region=args.region)
    elif args.what == "results-dat":
        from .io.particula.results import write_results_dat

        written = write_results_dat(pack, out)
    else:  # pragma: no cover - argparse restricts choices
        raise SpecError("WHAT", args.what, "must be mesh, voxels or results-dat")
    if not args.quiet:
        names = [str(w) for w in (written if isinstance(written, list) else [written])]
        print(f"wrote {', '.join(names) if len(names) <= 2 else f'{len(names)} files'} ({suffix or 'folder'})")
    return 0


def cmd_examples(args: argparse.Namespace) -> int:
    """List Particula's example parameter files, or copy them into a folder."""
    from .examples import EXAMPLES, copy_examples, example_note, examples_dir

    if args.copy:
        check_output_folder("--copy", args.copy)
        written = copy_examples(args.copy)
        print(f"copied {len(written)} files (parameters, PDFs/, ORIGIN.md) into {args.copy}")
        return 0
    width = max(map(len, EXAMPLES))
    for name, file in EXAMPLES.items():
        print(f"{name:<{width}}  {file:<31}  {example_note(name)}")
    print(f"\nfiles in {examples_dir()} (Particula, Al Ibrahim et al. 2019; see ORIGIN.md there)")
    print("build one: particula-mj run --example NAME; copy them: particula-mj examples --copy DIR")
    return 0


def add_examples_parser(sub) -> None:
    p = sub.add_parser("examples", help="list Particula's example parameter files, or copy them (--copy DIR)",
                       description="Particula's six example parameter files and their size-PDF tables ship "
                                   "with the package. Without options: list them. Build one with "
                                   "'particula-mj run --example NAME'.")
    p.add_argument("--copy", metavar="DIR", help="copy the parameter files, PDFs/ and ORIGIN.md into DIR "
                   "(created if missing)")
    p.set_defaults(handler=cmd_examples)


def _progress_mode(args: argparse.Namespace) -> bool | str:
    """False with --quiet, 'always' with --progress, else True (a bar when stderr is a terminal)."""
    return False if args.quiet else "always" if args.progress else True


def _spec_arguments(p, what: str) -> None:
    """SPEC's companions shared by run and sweep: --seed, --set, --out, --quiet."""
    p.add_argument("--seed", type=argtypes.seed, help="override the spec's seed, an integer in [0, 2**63 - 1] "
                   "(default: the spec's own seed)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override one spec field, dotted path = TOML value, e.g. grain_count=500 or "
                        "layers.0.groups.0.friction=0.3 (repeatable; SI units: m, kg, s, Pa)")
    p.add_argument("--quiet", action="store_true", help=f"print nothing but errors (no progress, no {what})")
    p.add_argument("--progress", action="store_true", help="draw the progress bar on stderr even when it is not a "
                   "terminal (default: only on a terminal)")


def add_run_parser(sub) -> None:
    from .examples import EXAMPLES

    p = sub.add_parser("run", help="build a pack (TOML spec, Particula Parameters.txt, or the built-in default)",
                       description="Build a pack and write it to HDF5: grains are poured bed by bed, settled, "
                                   "optionally shaken and pressed. Prints a summary with porosity and "
                                   "coordination. Output paths are checked before the simulation starts.")
    p.add_argument("spec", nargs="?", help="a TOML spec or a Particula Parameters .txt file (default: the "
                   "package's own 300-grain Perlin pack, assets/default.toml)")
    p.add_argument("--example", choices=list(EXAMPLES), metavar="NAME", help="build one of Particula's example "
                   f"parameter files shipped with the package instead of SPEC: {', '.join(EXAMPLES)} "
                   "(see 'particula-mj examples')")
    p.add_argument("--out", default="pack.h5", help="HDF5 pack file to write, .h5 or .hdf5 (default pack.h5)")
    p.add_argument("--results-dat", metavar="PATH", help="also write Particula's Results.dat here "
                   "(positions in metres; default: not written)")
    _spec_arguments(p, "summary")
    p.set_defaults(handler=cmd_run)


def add_convert_parser(sub) -> None:
    p = sub.add_parser("convert", help="write the TOML spec equivalent to a Particula Parameters.txt",
                       description="Translate a Particula parameter file into a TOML spec (one Particula length "
                                   "unit = 1 cm, times scaled by its square root; see docs/particula.md). "
                                   "What does not transfer is printed as notes and written as comments.")
    p.add_argument("parameters", metavar="PARAMETERS", help="Particula Parameters .txt file (its PDF folder "
                   "next to it)")
    p.add_argument("toml", metavar="TOML", help="the .toml spec file to write (its folder must exist)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors (no notes)")
    p.set_defaults(handler=cmd_convert)


def add_analyze_parser(sub) -> None:
    from .analysis import DEFAULT_VOXELS_PER_DIAMETER, DEFAULT_WALL_BAND, MIN_WALL_BAND

    p = sub.add_parser("analyze", help="porosity, coordination, forces, fabric, shape statistics of a pack",
                       description="Analyse a pack file: porosity (bulk and interior, by exact mesh volumes "
                                   "and by voxels), coordination, contact forces, fabric and shape statistics.")
    p.add_argument("pack", metavar="PACK", help="pack file written by 'particula-mj run' (.h5)")
    p.add_argument("--json", action="store_true", help="print JSON (SI units: m, m^3, N; lengths also in mean "
                   "diameters where a key ends in _d) instead of text with units")
    p.add_argument("--wall-band", type=argtypes.nonnegative_float, default=None,
                   help="band left out of the interior region next to walls, floor and top surface, in mean "
                        f"grain diameters, >= 0 (default: adapted to the pack, {MIN_WALL_BAND:g}-"
                        f"{DEFAULT_WALL_BAND:g}; the band used is reported)")
    p.add_argument("--voxels-per-diameter", type=argtypes.positive_float, default=DEFAULT_VOXELS_PER_DIAMETER,
                   help="voxel resolution of the voxel porosity estimate, voxels per mean grain diameter, > 0 "
                        f"(default {DEFAULT_VOXELS_PER_DIAMETER:g})")
    p.add_argument("--store", action="store_true", help="also store the results in the pack file")
    p.set_defaults(handler=cmd_analyze)


def add_export_parser(sub) -> None:
    p = sub.add_parser("export", help="meshes, voxel images or Particula Results.dat from a pack",
                       description="Write a pack's grains as meshes (one file, or one per grain), as a voxel "
                                   "image (True = pore), or as Particula's Results.dat (metres).")
    p.add_argument("pack", metavar="PACK", help="pack file (.h5)")
    p.add_argument("what", choices=["mesh", "voxels", "results-dat"], help="what to write")
    p.add_argument("--out", required=True, help="output file: mesh .stl/.ply/.obj, or .vtu/.vtk for ParaView (per-grain "
                   "cell data: grain_id, layer, group, diameter [m], equivalent_diameter [m], sphericity, "
                   "coordination; the container in <name>_container.vtu); voxels .npy/.h5/.hdf5/.tif/.tiff; "
                   "results-dat any name; with --per-grain a folder or a name pattern")
    p.add_argument("--per-grain", action="store_true", help="meshes: one file per grain (grain_00000.stl, ...)")
    p.add_argument("--geometry", choices=["collided", "surface", "collision"], default="collided",
                   help="meshes: 'collided' (default) the solids MuJoCo simulated; 'surface' the "
                        "full-resolution surface meshes (they reach beyond the simulated solids); "
                        "'collision' the stored convex parts")
    p.add_argument("--voxels-per-diameter", type=argtypes.positive_float, default=10.0,
                   help="voxels: resolution, voxels per mean grain diameter, > 0 (default 10)")
    p.add_argument("--voxel-size", type=argtypes.positive_float, help="voxels: voxel edge in metres, > 0 "
                   "(overrides --voxels-per-diameter)")
    p.add_argument("--labels", action="store_true",
                   help="voxels: also write the label image (grain id per voxel), as <stem>.labels.<suffix>")
    p.add_argument("--region", choices=["pack", "container", "interior", "grains"], default="pack",
                   help="voxels: what the image covers: the pack, floor to top surface (default); the whole "
                        "container; the interior region of the porosity analysis; up to the highest grain")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(handler=cmd_export)


def sweep_arguments(items: list[str]) -> tuple[str | None, str, list[str]]:
    """``[SPEC] FIELD VALUE...`` -> (spec path or None, field, values).

    The first item is the spec file when it names a file or ends in a spec suffix.
    """
    first = items[0] if items else ""
    has_spec = Path(first).exists() or Path(first).suffix.lower() in (".toml", *PARTICULA_SUFFIXES)
    spec, rest = (first, items[1:]) if has_spec else (None, items)
    if len(rest) < 2:
        example = " ".join(["particula-mj sweep", *([first] if has_spec else []), *(rest or ["FIELD"]), "VALUE",
                            "..."])
        raise SpecError("sweep", " ".join(items), f"needs a spec field and at least one value: '{example}'")
    return spec, rest[0], rest[1:]


def cmd_sweep(args: argparse.Namespace) -> int:
    """Vary one spec field over values with several realizations each; table + HDF5."""
    from .sim.batch import sweep

    args.spec, parameter, values = sweep_arguments(args.items)
    spec, _, out = spec_and_output(args)
    if args.packs:
        check_output_folder("--packs", args.packs)
    table = sweep(spec, parameter, values, realizations=args.realizations, backend=args.backend,
                  workers=args.workers, scheduler=args.scheduler, out_dir=args.packs, wall_band=args.wall_band,
                  progress=_progress_mode(args))
    table.save(out)
    if not args.quiet:
        print(table.format())
        print(f"wrote {out}")
    return 0


def add_sweep_parser(sub) -> None:
    p = sub.add_parser("sweep", help="vary one spec field with several realizations each (mean, std, 95%% CI)",
                       description="Build REALIZATIONS packs for each value of one spec field and print the "
                                   "mean, standard deviation and 95%% confidence interval of bulk and interior "
                                   "porosity and coordination; write them to HDF5.")
    p.add_argument("items", nargs="+", metavar="[SPEC] FIELD VALUE",
                   help="optional spec file (.toml or Particula .txt; default: the built-in pack), then the "
                        "dotted spec field (e.g. layers.0.groups.0.shape.amplitude), then one or more values "
                        "(TOML syntax, SI units)")
    p.add_argument("--realizations", type=argtypes.positive_int, default=3,
                   help="packs per value, >= 1; the same seeds for every value (default 3)")
    p.add_argument("--backend", choices=["cpu", "dask", "mjx"], default="cpu",
                   help="cpu: a process pool; dask: a dask.distributed cluster; mjx: GPU batches (default cpu)")
    p.add_argument("--workers", type=argtypes.positive_int, help="processes / dask workers, >= 1 "
                   "(default: the CPU count)")
    p.add_argument("--scheduler", help="dask scheduler address (default: a LocalCluster on this machine)")
    p.add_argument("--packs", metavar="DIR", help="also write every pack into this folder (created if missing; "
                   "default: packs are not kept)")
    p.add_argument("--wall-band", type=argtypes.nonnegative_float, default=None,
                   help="band left out of the interior region, in mean grain diameters, >= 0 (default: "
                        "adapted to each pack, 1-4)")
    p.add_argument("--out", default="sweep.h5", help="HDF5 table to write, .h5 or .hdf5 (default sweep.h5)")
    _spec_arguments(p, "table")
    p.set_defaults(handler=cmd_sweep)
