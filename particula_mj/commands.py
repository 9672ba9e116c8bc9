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


def _describe(pack) -> str:
    from .analysis import analyze

    a = analyze(pack, voxels_per_diameter=8, n_offsets=2)
    por = a.get("porosity", {})
    coord = a.get("coordination", {})
    w = pack.provenance.get("wall_time", {})
    lines = [
        f"grains            {pack.n} in {len(pack.spec.layers)} layer(s), container {pack.container.kind} "
        f"{' x '.join(f'{s * 100:.2f}' for s in pack.container.size)} cm",
        f"porosity          bulk {_fmt(por, 'bulk')}, interior {_fmt(por, 'interior')}",
        f"coordination      mean {coord.get('mean', float('nan')):.2f} over {coord.get('n_grains', 0)} interior grains",
        f"max penetration   {pack.provenance.get('max_penetration', 0) / pack.scale.min():.2%} of the smallest diameter",
        f"simulated         {pack.provenance.get('simulated_time', 0):.2f} s in {pack.provenance.get('steps', 0)} steps",
        f"wall time         {w.get('total', 0):.1f} s ({w.get('mj_step', 0) / max(w.get('total', 1e-9), 1e-9):.0%} inside mj_step)",
    ]
    return "\n".join(lines)


def _fmt(por: dict, key: str) -> str:
    entry = por.get(key)
    if not entry:
        reason = por.get(f"{key}_error")
        return "n/a" + (f" ({reason})" if reason else "")
    v = entry.get("mesh") or entry.get("voxel")
    return f"{v['porosity']:.4f} +- {v['uncertainty']:.4f} ({v['method']})"


def spec_and_output(args: argparse.Namespace) -> tuple[PackSpec, list[str], Path]:
    """The spec named by ``args.spec`` with ``--seed``/``--set`` applied, its conversion notes,
    and the checked HDF5 path ``args.out``."""
    spec, notes = load_any_spec(args.spec)
    spec = apply_overrides(spec, args.seed, args.set)
    out = Path(args.out)
    if out.suffix.lower() not in (".h5", ".hdf5"):
        raise SpecError("--out", args.out, "must end in .h5 or .hdf5")
    if not out.parent.exists():
        raise SpecError("--out", args.out, f"folder {str(out.parent)!r} does not exist")
    return spec, notes, out


def cmd_run(args: argparse.Namespace) -> int:
    """Build a pack from a spec (TOML, Particula file, or the default) and write HDF5."""
    from .sim.protocol import build_pack

    spec, notes, out = spec_and_output(args)
    quiet = args.quiet or not sys.stderr.isatty()
    if not args.quiet:
        for note in notes:
            print(f"note: {note}", file=sys.stderr)
    t = time.perf_counter()
    pack = build_pack(spec, progress=not quiet)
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


def _print_tree(d, indent: int = 0) -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            print(" " * indent + f"{k}:")
            _print_tree(v, indent + 2)
        elif isinstance(v, list) and len(v) > 8:
            print(" " * indent + f"{k}: [{len(v)} values]")
        else:
            print(" " * indent + f"{k}: {v}")


def cmd_export(args: argparse.Namespace) -> int:
    """Meshes, voxel images or Particula Results.dat from a pack file."""
    from .pack import Pack

    pack = Pack.load(args.pack)
    out = Path(args.out)
    suffix = out.suffix.lower()
    if args.what == "mesh":
        from .io.meshes import export_meshes

        written = export_meshes(pack, out, per_grain=args.per_grain)
    elif args.what == "voxels":
        from .io.voxels import export_voxels

        written = export_voxels(pack, out, voxels_per_diameter=args.voxels_per_diameter, voxel_size=args.voxel_size,
                                labels=args.labels)
    elif args.what == "results-dat":
        from .io.particula.results import write_results_dat

        written = write_results_dat(pack, out)
    else:  # pragma: no cover - argparse restricts choices
        raise SpecError("WHAT", args.what, "must be mesh, voxels or results-dat")
    if not args.quiet:
        print(f"wrote {written if not isinstance(written, list) else f'{len(written)} files'} ({suffix or 'folder'})")
    return 0


def add_run_parser(sub) -> None:
    p = sub.add_parser("run", help="build a pack (TOML spec, Particula Parameters.txt, or the built-in default)")
    p.add_argument("spec", nargs="?", help="spec file; omitted: the built-in default pack")
    p.add_argument("--out", default="pack.h5", help="HDF5 output (default pack.h5)")
    p.add_argument("--seed", type=int, help="override the spec's seed")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a spec field (repeatable)")
    p.add_argument("--results-dat", metavar="PATH", help="also write Particula's Results.dat")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.set_defaults(handler=cmd_run)


def add_convert_parser(sub) -> None:
    p = sub.add_parser("convert", help="write the TOML spec equivalent to a Particula Parameters.txt")
    p.add_argument("parameters")
    p.add_argument("toml")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(handler=cmd_convert)


def add_analyze_parser(sub) -> None:
    p = sub.add_parser("analyze", help="porosity, coordination, forces, fabric, shape statistics of a pack")
    p.add_argument("pack")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--wall-band", type=float, default=4.0, help="interior region's wall band, mean diameters")
    p.add_argument("--voxels-per-diameter", type=float, default=20.0)
    p.add_argument("--store", action="store_true", help="store the results in the pack file")
    p.set_defaults(handler=cmd_analyze)


def add_export_parser(sub) -> None:
    p = sub.add_parser("export", help="meshes, voxel images or Particula Results.dat from a pack")
    p.add_argument("pack")
    p.add_argument("what", choices=["mesh", "voxels", "results-dat"])
    p.add_argument("--out", required=True, help="output file (.stl/.ply/.obj, .npy/.h5/.tif, .dat) or folder")
    p.add_argument("--per-grain", action="store_true", help="meshes: one file per grain into the folder --out")
    p.add_argument("--voxels-per-diameter", type=float, default=10.0)
    p.add_argument("--voxel-size", type=float, help="voxel edge, m (overrides --voxels-per-diameter)")
    p.add_argument("--labels", action="store_true", help="voxels: write the label image (grain id per voxel)")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(handler=cmd_export)


def cmd_sweep(args: argparse.Namespace) -> int:
    """Vary one spec field over values with several realizations each; table + HDF5."""
    from .sim.batch import sweep

    spec_path = Path(args.spec) if args.spec is not None else None
    if spec_path and spec_path.suffix.lower() not in (".toml", *PARTICULA_SUFFIXES) and not spec_path.exists():
        # no spec file given: argparse filled 'spec' with the field and 'parameter' with a value
        args.spec, args.parameter, args.values = None, args.spec, [args.parameter, *args.values]
    spec, _, out = spec_and_output(args)
    table = sweep(spec, args.parameter, args.values, realizations=args.realizations, backend=args.backend,
                  workers=args.workers, scheduler=args.scheduler, out_dir=args.packs, wall_band=args.wall_band)
    table.save(out)
    if not args.quiet:
        print(table.format())
        print(f"wrote {out}")
    return 0


def add_sweep_parser(sub) -> None:
    p = sub.add_parser("sweep", help="vary one spec field with several realizations each (mean, std, 95%% CI)")
    p.add_argument("spec", nargs="?", help="spec file; omitted: the built-in default pack")
    p.add_argument("parameter", help="dotted spec field, e.g. layers.0.groups.0.shape.amplitude")
    p.add_argument("values", nargs="+", help="values (TOML syntax)")
    p.add_argument("--realizations", type=int, default=3)
    p.add_argument("--backend", choices=["cpu", "dask", "mjx"], default="cpu")
    p.add_argument("--workers", type=int, help="processes / dask workers (default: CPU count)")
    p.add_argument("--scheduler", help="dask scheduler address (default: a LocalCluster)")
    p.add_argument("--packs", metavar="DIR", help="also write every pack to this folder")
    p.add_argument("--wall-band", type=float, default=4.0, help="interior band, mean diameters")
    p.add_argument("--out", default="sweep.h5")
    p.add_argument("--seed", type=int)
    p.add_argument("--set", action="append", metavar="KEY=VALUE")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(handler=cmd_sweep)
