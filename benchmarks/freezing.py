"""Does burial freezing change the pack? Interior porosity and coordination with freezing on
and off, over seeds (issue 16).

Loose pours of N grains (the scenes of ``pour.py``: 1 cm spheres, or Perlin grains of
amplitude 0.2; friction 0.5) with ``solver.freeze_depth`` = ``--depth`` and = 0 (off), seeds
0 .. k-1. Per setting: the mean interior porosity (exact mesh clipping, ``--wall-band`` mean
diameters from walls, floor and top surface) and mean coordination (MuJoCo contacts of grains
at least 1 d from walls and top), each with its 95 % confidence interval over the seeds
(Student t), the difference on - off with its 95 % interval (Welch) and seed by seed (paired,
Student t), and the median CPU s.
Rows are appended to ``--json`` (JSON lines) as they finish, so a run can be resumed.

    python benchmarks/freezing.py --n 1000 --shapes sphere perlin --seeds 5 --json freezing.jsonl
"""

from __future__ import annotations

import argparse
import json
import math
import os
from pathlib import Path

import numpy as np
from scipy.stats import t as student, ttest_ind

from accuracy_cost import measure
from pour import pour_spec


def ci(x: np.ndarray) -> float:
    """95 % confidence half-width of the mean of x (Student t)."""
    return float(student.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x))) if len(x) > 1 else math.nan


def paired_differences(on: list[dict], off: list[dict], field: str) -> np.ndarray:
    """(k,) on - off of ``field`` for the seeds measured both ways."""
    by_seed = {r["seed"]: r[field] for r in off}
    return np.array([r[field] - by_seed[r["seed"]] for r in on if r["seed"] in by_seed])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--depth", type=float, default=4.0, help="freezing depth, mean diameters")
    ap.add_argument("--wall-band", type=float, default=2.0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json", default="freezing.jsonl")
    args = ap.parse_args()
    path = Path(args.json)
    done = {(r["shape"], r["n"], r["depth"], r["seed"]) for r in map(json.loads, path.read_text().splitlines())} \
        if path.is_file() else set()
    for seed in range(args.seeds):
        for shape in args.shapes:
            for depth in (args.depth, 0.0):
                if (shape, args.n, depth, seed) in done:
                    continue
                row = measure(pour_spec(args.n, shape, seed, freeze_depth=depth, threads=args.threads), args.wall_band)
                row.update(shape=shape, n=args.n, depth=depth, seed=seed, load=os.getloadavg()[0])
                row.pop("solver", None)
                with open(path, "a") as f:
                    f.write(json.dumps(row, default=float) + "\n")
                print(f"{shape:6} N {args.n} depth {depth} seed {seed}: " + (
                    f"phi {row['porosity_interior']:.4f} Z {row['coordination']:.3f} CPU {row['cpu_s']:.1f} s"
                    if row["ok"] else row["error"]), flush=True)
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    print(f"\n{'shape':6} {'N':>5} {'freeze':>6} {'seeds':>5} {'porosity (95% CI)':>20} {'coordination':>16} {'CPU s':>6}")
    for shape in args.shapes:
        sel = {d: [r for r in rows if r["shape"] == shape and r["n"] == args.n and r["depth"] == d and r["ok"]]
               for d in (args.depth, 0.0)}
        for d, rs in sel.items():
            if not rs:
                continue
            phi = np.array([r["porosity_interior"] for r in rs])
            z = np.array([r["coordination"] for r in rs])
            print(f"{shape:6} {args.n:5d} {d:6.1f} {len(rs):5d} {phi.mean():.4f} +- {ci(phi):.4f} "
                  f"{z.mean():8.3f} +- {ci(z):.3f} {np.median([r['cpu_s'] for r in rs]):6.1f}")
        if all(len(rs) >= 2 for rs in sel.values()):
            for field, label in (("porosity_interior", "porosity"), ("coordination", "coordination")):
                a = np.array([r[field] for r in sel[args.depth]])
                b = np.array([r[field] for r in sel[0.0]])
                c = ttest_ind(a, b, equal_var=False).confidence_interval(0.95)
                print(f"  {label} on - off: {a.mean() - b.mean():+.4f}, 95 % CI [{c.low:+.4f}, {c.high:+.4f}]"
                      f" ({'contains 0' if c.low <= 0 <= c.high else 'excludes 0'})")
                paired = paired_differences(sel[args.depth], sel[0.0], field)
                if len(paired) >= 2:
                    print(f"    seed by seed ({len(paired)} seeds): {paired.mean():+.4f} +- {ci(paired):.4f} (95 %)")
            on = np.median([r["cpu_s"] for r in sel[args.depth]])
            off = np.median([r["cpu_s"] for r in sel[0.0]])
            print(f"  CPU on / off: {on / off:.2f}")


if __name__ == "__main__":
    main()
