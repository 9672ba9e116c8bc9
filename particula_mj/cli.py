"""The ``particula-mj`` console script.

Subcommands register themselves in :func:`build_parser`; each has an ``_add_<name>_parser``
function that defines its flags and a ``_cmd_<name>(args) -> int`` handler that does the
work. Bad input anywhere (``ValueError``, including :class:`~particula_mj.errors.SpecError`,
and ``FileNotFoundError``) becomes one line ``particula-mj: error: <message>`` on stderr and
exit code 2, never a traceback; argparse's own usage errors are cut to the same one line. A
run that failed (:class:`~particula_mj.errors.RunFailed`: diverged, not settled, container
full, a Warp budget overflow; any ``RuntimeError``) is one line ``particula-mj: failed: ...``
and exit code 1.

Adding a subcommand::

    def _add_run_parser(sub):
        p = sub.add_parser("run", help="...")
        p.add_argument(...)
        p.set_defaults(handler=_cmd_run)

and append ``_add_run_parser`` to ``_SUBCOMMANDS``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tomllib
from dataclasses import fields
from pathlib import Path
from typing import Any, Callable, Sequence

from . import argtypes

PROG = "particula-mj"


class _UsageError(Exception):
    """An argparse usage error, carried to :func:`main` as one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse API: called on any usage error
        raise _UsageError(message)


def _error_line(message: str) -> str:
    first = " ".join(str(message).split())
    return f"{PROG}: error: {first}"


# -- grain ---------------------------------------------------------------------------------

_MESH_FORMATS = (".stl", ".ply", ".obj")


def _add_grain_parser(sub) -> None:
    from particula_mj.spec import SHAPE_KINDS, SIZING_MODES, GrainShape

    p = sub.add_parser(
        "grain", help="make one grain or a set, print shape metrics, write meshes",
        description="Make grains from flags or a TOML table of GrainShape fields, print their "
                    "metrics (table or --json), and optionally write their meshes.")
    p.add_argument("--toml", metavar="FILE", help="TOML file of GrainShape fields (top level or a [shape] "
                   "table; may also set diameter, seed, count); flags override it")
    d = GrainShape()
    p.add_argument("--shape", choices=SHAPE_KINDS, help=f"grain kind (default {d.kind}; 'mesh' with --mesh)")
    p.add_argument("--diameter", type=argtypes.positive_float, help="target diameter in metres, > 0 (default 0.01)")
    p.add_argument("--sizing", choices=SIZING_MODES, help="what the diameter means: volume (equal-volume sphere), "
                   "inside_sphere (grain inscribed in it), contains_sphere (it inscribed in the grain) "
                   f"(default {d.sizing})")
    p.add_argument("--amplitude", type=float, help="Perlin displacement amplitude, relative to the radius, >= 0 "
                   f"(perlin, deformed_cube; default {d.amplitude:g})")
    p.add_argument("--frequency", type=float, help=f"Perlin base frequency, cycles per radius, > 0 (default {d.frequency:g})")
    p.add_argument("--octaves", type=int, help=f"fBm octaves, 1 to 12 (default {d.octaves})")
    p.add_argument("--lacunarity", type=float, help=f"frequency multiplier per octave, > 0 (default {d.lacunarity:g})")
    p.add_argument("--persistence", type=float, help=f"amplitude multiplier per octave, > 0 (default {d.persistence:g})")
    p.add_argument("--subdivisions", type=int, help=f"icosphere subdivision level, 0 to 6 (default {d.subdivisions})")
    p.add_argument("--aspect-ratio", type=float, dest="aspect_ratio", help="ellipsoid c/a with a = b, > 0 "
                   f"(0.2 disk ... 5 needle; default {d.aspect_ratio:g})")
    p.add_argument("--semi-axes", type=float, nargs=3, dest="semi_axes", metavar=("A", "B", "C"),
                   help="ellipsoid semi-axis ratios, each > 0, scaled by --sizing (default: from --aspect-ratio)")
    p.add_argument("--box-ratios", type=float, nargs=3, dest="box_ratios", metavar=("X", "Y", "Z"),
                   help=f"box side ratios, each > 0 (default {' '.join(f'{r:g}' for r in d.box_ratios)})")
    p.add_argument("--height-ratio", type=float, dest="height_ratio",
                   help=f"cylinder height / diameter, > 0 (default {d.height_ratio:g})")
    p.add_argument("--max-hull-vertices", type=int, dest="max_hull_vertices",
                   help=f"cap on each convex collision part's vertices, 4 to 1024 (default {d.max_hull_vertices})")
    p.add_argument("--mesh", dest="mesh_path", metavar="FILE", help="STL/OBJ/PLY file (implies --shape mesh)")
    p.add_argument("--seed", type=argtypes.seed, help="random seed, an integer in [0, 2**63 - 1] (default 0); "
                   "with --count grain i uses seed + i")
    p.add_argument("--count", type=argtypes.positive_int, help="number of grains, >= 1 (default 1)")
    p.add_argument("--json", action="store_true", help="print metrics as JSON (SI units: m, m^2, m^3, 1/m)")
    p.add_argument("--out", metavar="FILE", help="write the mesh (.stl, .ply or .obj); with --count > 1 "
                   "a stem: FILE_000.stl, FILE_001.stl, ...")
    p.add_argument("--geometry", choices=["collided", "surface"], default="collided",
                   help="--out writes the solid MuJoCo collides (default) or the full-resolution surface")
    p.set_defaults(handler=_cmd_grain)


_SHAPE_FLAGS = ("kind", "amplitude", "frequency", "octaves", "lacunarity", "persistence", "subdivisions",
                "aspect_ratio", "semi_axes", "box_ratios", "height_ratio", "max_hull_vertices", "mesh_path",
                "sizing")
_RUN_KEYS = ("diameter", "seed", "count")


def _read_grain_toml(path: str) -> tuple[dict, dict]:
    """Read a TOML table of GrainShape fields -> (shape fields, run settings)."""
    from particula_mj.spec import GrainShape, SpecError

    file = Path(path)
    if not file.is_file():
        raise FileNotFoundError(f"--toml = '{path}': file not found")
    try:
        data = tomllib.loads(file.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise SpecError("--toml", path, f"is not valid TOML ({exc})") from None
    run = {k: data.pop(k) for k in _RUN_KEYS if k in data}
    table = data.pop("shape", None)
    if table is not None:
        if not isinstance(table, dict):
            raise SpecError("shape", table, "must be a table of GrainShape fields")
        if data:
            raise SpecError(sorted(data)[0], data[sorted(data)[0]], "unexpected next to a [shape] table")
        data = table
    known = {f.name for f in fields(GrainShape)}
    shape = {}
    for key, value in data.items():
        if key not in known:
            raise SpecError(key, value, f"unknown GrainShape field; allowed: {', '.join(sorted(known))}")
        shape[key] = tuple(value) if isinstance(value, list) else value
    if shape.get("mesh_path") and not Path(shape["mesh_path"]).is_absolute():
        shape["mesh_path"] = str((file.parent / shape["mesh_path"]).resolve())
    return shape, run


def _grain_inputs(args) -> tuple[Any, float, int, int]:
    """GrainShape, diameter, seed and count from the TOML file and the flags."""
    from particula_mj.spec import SEED_MAX, GrainShape, SpecError

    shape, run = _read_grain_toml(args.toml) if args.toml else ({}, {})
    flags = {"kind" if k == "shape" else k: v for k, v in vars(args).items() if v is not None}
    for key in _SHAPE_FLAGS:
        if key in flags:
            shape[key] = tuple(flags[key]) if isinstance(flags[key], list) else flags[key]
    if args.mesh_path and args.shape is None:
        shape["kind"] = "mesh"
    if "mesh_path" in shape and "kind" not in shape:
        shape["kind"] = "mesh"
    for key in _RUN_KEYS:
        if key in flags:
            run[key] = flags[key]
    count = run.get("count", 1)
    if not (isinstance(count, int) and not isinstance(count, bool) and count >= 1):
        raise SpecError("--count", count, "must be an integer >= 1")
    seed = run.get("seed", 0)
    if not (isinstance(seed, int) and not isinstance(seed, bool) and 0 <= seed <= SEED_MAX - count):
        raise SpecError("--seed", seed, f"must be an integer in [0, 2**63 - 1 - count = {SEED_MAX - count}]")
    diameter = run.get("diameter", 0.01)
    if not (isinstance(diameter, (int, float)) and not isinstance(diameter, bool)
            and math.isfinite(diameter) and diameter > 0):
        raise SpecError("--diameter", diameter, "must be a finite number > 0 (metres)")
    return GrainShape(**shape), float(diameter), seed, count


def _out_paths(out: str | None, count: int) -> list[Path | None]:
    from particula_mj.io.paths import check_output_file

    if out is None:
        return [None] * count
    path = check_output_file("--out", out, _MESH_FORMATS, create_parents=True)
    if count == 1:
        return [path]
    return [path.with_name(f"{path.stem}_{i:03d}{path.suffix}") for i in range(count)]


def _write_mesh(grain, path: Path, geometry: str) -> None:
    import trimesh

    from particula_mj.grains.solid import collided_pieces

    pieces = collided_pieces(grain) if geometry == "collided" else [(grain.vertices, grain.faces)]
    path.parent.mkdir(parents=True, exist_ok=True)
    from .io._atomic import atomic_path

    mesh = trimesh.util.concatenate([trimesh.Trimesh(v, f, process=False) for v, f in pieces])
    with atomic_path(path) as tmp:
        mesh.export(str(tmp), file_type=path.suffix.lstrip(".").lower())


def _grain_record(grain, metrics, seed: int, path: Path | None) -> dict:
    rec = {"kind": grain.kind, "seed": seed, "diameter": grain.params.get("diameter"),
           "sizing": grain.params.get("sizing")}
    rec.update(metrics.to_dict())
    rec["n_parts"] = len(grain.parts)
    if grain.primitive is not None:
        rec["primitive"] = {"type": grain.primitive[0], "size": list(grain.primitive[1])}
    if path is not None:
        rec["mesh_file"] = str(path)
    return rec


def _format_table(records: list[dict]) -> str:
    cols = [("seed", "seed", "{:d}"), ("volume", "volume [m3]", "{:.4e}"), ("area", "area [m2]", "{:.4e}"),
            ("sphericity", "sphericity", "{:.4f}"), ("surface_sphericity", "surface sph.", "{:.4f}"),
            ("mean_curvature", "mean H [1/m]", "{:.4g}"),
            ("mean_curvature_normalized", "H*d/2", "{:.4f}"), ("equivalent_diameter", "d_eq [m]", "{:.4e}"),
            ("n_parts", "parts", "{:d}"), ("max_part_vertices", "hull verts", "{:d}")]
    rows = [[fmt.format(r[key]) for key, _, fmt in cols] for r in records]
    heads = [h for _, h, _ in cols]
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(heads)]
    lines = [f"{records[0]['kind']} grains, target diameter {records[0]['diameter']:g} m "
             f"({records[0]['sizing']} sizing)",
             "volume, area, sphericity, d_eq: the solid MuJoCo collides; surface sph., H: the full-resolution surface"]
    lines.append("  ".join(h.rjust(w) for h, w in zip(heads, widths)))
    lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths)) for row in rows]
    if len(records) == 1:
        r = records[0]
        axes = ", ".join(f"{a:.4e}" for a in r["principal_axes"])
        lines.append(f"principal axes [m]: {axes} (equal-inertia ellipsoid)")
        lines.append(f"convexity: {r['convexity']:.4f}; mesh: {r['n_vertices']} vertices, {r['n_faces']} faces")
    else:
        for key, name in (("sphericity", "sphericity"), ("surface_sphericity", "surface sphericity")):
            sph = [r[key] for r in records]
            mean = sum(sph) / len(sph)
            std = math.sqrt(sum((s - mean) ** 2 for s in sph) / len(sph))
            lines.append(f"{name}: mean {mean:.4f}, std {std:.4f} over {len(records)} grains")
    for r in records:
        if "mesh_file" in r:
            lines.append(f"wrote {r['mesh_file']}")
    return "\n".join(lines)


def _cmd_grain(args) -> int:
    from particula_mj.grains import grain_metrics, make_grain

    shape, diameter, seed, count = _grain_inputs(args)
    paths = _out_paths(args.out, count)
    records = []
    for i in range(count):
        grain = make_grain(shape, diameter, seed + i)
        if paths[i] is not None:
            _write_mesh(grain, paths[i], args.geometry)
        records.append(_grain_record(grain, grain_metrics(grain), seed + i, paths[i]))
    if args.json:
        payload = records[0] if count == 1 else {"count": count, "grains": records}
        print(json.dumps(payload, indent=2))
    else:
        print(_format_table(records))
    return 0


# -- framework -----------------------------------------------------------------------------

def _lazy_parser(name: str, module: str) -> Callable:
    """``_add_<name>_parser``: imports ``module`` (relative to this package) only when the
    parser is built, then calls its ``add_<name>_parser``."""

    def add(sub) -> None:
        from importlib import import_module

        getattr(import_module(module, __package__), f"add_{name}_parser")(sub)

    add.__name__ = f"_add_{name}_parser"
    return add


(_add_run_parser, _add_convert_parser, _add_analyze_parser, _add_export_parser, _add_sweep_parser,
 _add_examples_parser) = (_lazy_parser(name, ".commands")
                          for name in ("run", "convert", "analyze", "export", "sweep", "examples"))
_add_render_parser = _lazy_parser("render", ".render.cli")

_SUBCOMMANDS: list[Callable] = [_add_run_parser, _add_convert_parser, _add_analyze_parser, _add_export_parser,
                                _add_sweep_parser, _add_grain_parser, _add_render_parser, _add_examples_parser]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every registered subcommand."""
    parser = _Parser(prog=PROG, description="Digital grain packs with MuJoCo: make grains, "
                     "build and analyse packs.")
    try:
        from importlib.metadata import version

        ver = version("particula-mj")
    except Exception:  # not installed (source checkout)
        ver = "unknown"
    parser.add_argument("--version", action="version", version=f"{PROG} {ver}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for add in _SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the console script; returns the exit code (0 ok, 1 failed run, 2 bad input)."""
    # MuJoCo Warp allocates CUDA memory of its own beside XLA's: JAX must not take 75 % of the
    # GPU at its start (sweep --backend mjx; see docs/mjx.md). Only this entry point sets it.
    os.environ.setdefault("XLA_PYTHON_CLIENT_PREALLOCATE", "false")
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except _UsageError as exc:
        print(_error_line(str(exc)), file=sys.stderr)
        return 2
    except SystemExit as exc:  # --help / --version
        return int(exc.code or 0)
    if getattr(args, "handler", None) is None:
        commands = ", ".join(a.__name__[len("_add_"):-len("_parser")] for a in _SUBCOMMANDS)
        print(_error_line(f"a command is required: {commands} (see {PROG} --help)"), file=sys.stderr)
        return 2
    from .errors import RunFailed, SpecError

    try:
        return int(args.handler(args) or 0)
    except (SpecError, ValueError, FileNotFoundError) as exc:  # bad input
        print(_error_line(str(exc) or type(exc).__name__), file=sys.stderr)
        return 2
    except OSError as exc:  # the disk refused a write the pre-flight checks could not foresee (full, removed)
        if isinstance(exc, BrokenPipeError):  # output piped into e.g. 'head', which stopped reading
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
            return 0
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"{PROG}: failed: {where}{exc.strerror or ' '.join(str(exc).split())}", file=sys.stderr)
        return 1
    except (RunFailed, RuntimeError) as exc:  # a run that failed (diverged, did not settle, grain escaped)
        print(f"{PROG}: failed: {' '.join(str(exc).split())}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted (no output file was written)", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
