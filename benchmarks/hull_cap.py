"""The hull vertex cap as an accuracy knob (issue 14): interior porosity and cost against the cap.

Each grain collides as a convex hull of at most ``max_hull_vertices`` vertices, chosen from
its surface by volume-maximising insertion and rescaled so that the hull has the target
volume (see ``particula_mj/grains/hull.py`` and ``sizing.py``). A larger cap follows the
surface more closely and costs more in collision detection. This script pours the same loose
pack of Perlin grains (the paper's noise settings: frequency 3, octaves 3, lacunarity 0.5,
persistence 0.5) for every cap in ``--caps`` and amplitude in ``--amplitudes``, ``--seeds``
realizations each, with solver preset 'balanced', and reports per (cap, amplitude):

* interior porosity (exact clipping of the collided solids; the automatic wall band of
  ``particula_mj.analysis.porosity.auto_wall_band``), the mean over seeds and its 95 %
  confidence half-width (Student t);
* cost: median CPU seconds of the process per pack (``time.process_time``; MuJoCo steps on
  one thread) and median wall seconds, and the median time per MuJoCo step;
* the collided solid's mean sphericity (surface sphericity next to it).

Every finished run is appended to a JSONL file (``--jsonl``) keyed by (cap, amplitude, seed)
and skipped when the script runs again, so the table can be built over several sessions::

    nice python benchmarks/hull_cap.py                 # runs what is missing, then prints the table
    python benchmarks/hull_cap.py --table              # only the table, from the JSONL file
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
PAPER_NOISE = dict(frequency=3.0, octaves=3, lacunarity=0.5, persistence=0.5)
DIAMETER = 0.01
"""Grain diameter, m (monodisperse, volume sizing)."""


def spec_for(cap: int, amplitude: float, seed: int, n: int):
    """The loose-pour spec of one run."""
    from particula_mj import spec as S

    shape = S.GrainShape(kind="perlin", amplitude=amplitude, max_hull_vertices=cap, unique_shapes=32, **PAPER_NOISE)
    group = S.GrainGroup(shape=shape, size=S.SizeDistribution(kind="constant", diameter=DIAMETER),
                         friction=0.5, restitution=0.1)
    return S.PackSpec(name=f"hull{cap}-amp{amplitude}", grain_count=n, seed=seed, protocol="loose",
                      layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.5)),
                      solver=S.SolverSettings(preset="balanced", max_layer_time=20.0))


def run_one(cap: int, amplitude: float, seed: int, n: int) -> dict:
    """Build one pack and measure it."""
    from particula_mj import build_pack
    from particula_mj.analysis.porosity import auto_wall_band, interior_region, mesh_porosity, top_surface
    from particula_mj.grains.metrics import grain_metrics

    spec = spec_for(cap, amplitude, seed, n)
    c0, w0 = time.process_time(), time.perf_counter()
    pack = build_pack(spec)
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    top = top_surface(pack)
    band = auto_wall_band(pack, top)
    phi = mesh_porosity(pack, interior_region(pack, None, top)).porosity
    ms = [grain_metrics(s) for s in pack.shapes]
    steps = int(pack.provenance["steps"])
    return {"cap": cap, "amplitude": amplitude, "seed": seed, "n": n, "interior_porosity": phi, "wall_band": band,
            "cpu_s": cpu, "wall_s": wall, "steps": steps, "simulated_s": pack.provenance["simulated_time"],
            "mj_step_s": pack.provenance["wall_time"]["mj_step"], "ms_per_step": 1e3 * pack.provenance["wall_time"]["mj_step"] / max(steps, 1),
            "max_penetration_d": pack.provenance["max_penetration"] / DIAMETER,
            "sphericity": float(np.mean([m.sphericity for m in ms])),
            "surface_sphericity": float(np.mean([m.surface_sphericity for m in ms]))}


def _t95(k: int) -> float:
    from scipy.stats import t

    return float(t.ppf(0.975, k - 1))


def table(rows: list[dict]) -> str:
    keys = sorted({(r["amplitude"], r["cap"]) for r in rows if "error" not in r})
    lines = ["| amplitude | cap | seeds | interior porosity (95 % CI) | wall band / d | CPU s per pack (median) | "
             "wall s (median) | ms per step (median) | max penetration / d (median) | sphericity collided (surface) |",
             "|---:|---:|---:|---|---:|---:|---:|---:|---:|---|"]
    for amp, cap in keys:
        rs = [r for r in rows if r["amplitude"] == amp and r["cap"] == cap and "error" not in r]
        phi = np.array([r["interior_porosity"] for r in rs])
        half = _t95(len(phi)) * phi.std(ddof=1) / math.sqrt(len(phi)) if len(phi) > 1 else float("nan")
        med = lambda k: float(np.median([r[k] for r in rs]))  # noqa: E731
        lines.append(f"| {amp:g} | {cap} | {len(rs)} | {phi.mean():.4f} +- {half:.4f} | {med('wall_band'):.2f} | "
                     f"{med('cpu_s'):.1f} | {med('wall_s'):.1f} | {med('ms_per_step'):.2f} | "
                     f"{med('max_penetration_d'):.4f} | {med('sphericity'):.3f} ({med('surface_sphericity'):.3f}) |")
    failed = [r for r in rows if "error" in r]
    for r in failed:
        lines.append(f"failed: cap {r['cap']} amplitude {r['amplitude']} seed {r['seed']}: {r['error']}")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--caps", type=int, nargs="+", default=[16, 32, 64, 128])
    ap.add_argument("--amplitudes", type=float, nargs="+", default=[0.0, 0.2, 0.5, 1.0])
    ap.add_argument("--seeds", type=int, default=5, help="realizations per cell (seeds 0 .. k-1)")
    ap.add_argument("--n", type=int, default=250, help="grains per pack")
    ap.add_argument("--jsonl", type=Path, default=HERE / "hull_cap.jsonl")
    ap.add_argument("--table", action="store_true", help="only print the table from --jsonl")
    args = ap.parse_args()
    rows = [json.loads(line) for line in args.jsonl.read_text().splitlines() if line.strip()] if args.jsonl.exists() else []
    done = {(r["cap"], r["amplitude"], r["seed"], r["n"]) for r in rows}
    if not args.table:
        # seeds outermost: an interrupted run still has every cell with a few seeds
        for seed in range(args.seeds):
            for amp in args.amplitudes:
                for cap in args.caps:
                    if (cap, amp, seed, args.n) in done:
                        continue
                    try:
                        row = run_one(cap, amp, seed, args.n)
                    except Exception as exc:  # a run that fails is a result too (recorded, not retried)
                        row = {"cap": cap, "amplitude": amp, "seed": seed, "n": args.n, "error": str(exc)[:300]}
                    with args.jsonl.open("a") as f:
                        f.write(json.dumps(row) + "\n")
                    rows.append(row)
                    print(json.dumps(row), flush=True)
    print(table([r for r in rows if r["n"] == args.n]))


if __name__ == "__main__":
    main()
