"""Poured-pack cost against N (issue 3).

Builds loose packs of N spheres and N Perlin grains (amplitude 0.2) with the 'balanced'
preset and prints wall time, simulated time, steps per second, the share of wall time spent
inside mj_step, and the growth exponent of wall time with N (least squares in log-log).

    python benchmarks/pour.py --sizes 250 500 1000 2000 5000 --shapes sphere perlin --repeats 1
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from particula_mj import spec as S
from particula_mj.sim.protocol import build_pack


def pour_spec(n: int, shape: str, seed: int) -> S.PackSpec:
    if shape == "sphere":
        grain = S.GrainShape(kind="sphere")
    else:
        grain = S.GrainShape(kind="perlin", amplitude=0.2, unique_shapes=32)
    group = S.GrainGroup(shape=grain, size=S.SizeDistribution(kind="constant", diameter=0.01), friction=0.5)
    return S.PackSpec(grain_count=n, seed=seed, layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.0)))


def measure(n: int, shape: str, repeats: int) -> dict:
    walls, rows = [], []
    for r in range(repeats):
        t = time.perf_counter()
        pack = build_pack(pour_spec(n, shape, seed=r))
        wall = time.perf_counter() - t
        prov = pack.provenance
        walls.append(wall)
        rows.append({"wall_s": wall, "sim_s": prov["simulated_time"], "steps": prov["steps"],
                     "mj_step_s": prov["wall_time"]["mj_step"], "timestep": prov["solver"]["timestep"],
                     "max_pen_over_d": prov["max_penetration"] / 0.01})
    med = rows[int(np.argsort(walls)[len(walls) // 2])]
    med.update({"n": n, "shape": shape, "repeats": repeats, "wall_all": walls,
                "steps_per_s": med["steps"] / med["wall_s"], "python_share": 1 - med["mj_step_s"] / med["wall_s"]})
    return med


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[250, 500, 1000, 2000, 5000])
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--json", help="write the rows to this file")
    args = ap.parse_args()
    rows = []
    print(f"{'shape':7} {'N':>5} {'wall s':>8} {'sim s':>6} {'steps':>6} {'steps/s':>8} {'mj_step':>8} {'python':>7} {'pen/d':>7}")
    for shape in args.shapes:
        for n in args.sizes:
            row = measure(n, shape, args.repeats)
            rows.append(row)
            print(f"{shape:7} {n:5d} {row['wall_s']:8.1f} {row['sim_s']:6.2f} {row['steps']:6d} {row['steps_per_s']:8.1f} "
                  f"{row['mj_step_s'] / row['wall_s']:8.1%} {row['python_share']:7.1%} {row['max_pen_over_d']:7.4f}", flush=True)
            if args.json:
                with open(args.json, "w") as f:
                    json.dump(rows, f, indent=1)
    for shape in args.shapes:
        sel = [r for r in rows if r["shape"] == shape]
        if len(sel) >= 2:
            k = np.polyfit(np.log([r["n"] for r in sel]), np.log([r["wall_s"] for r in sel]), 1)[0]
            print(f"growth exponent of wall time with N, {shape}: {k:.2f}")


if __name__ == "__main__":
    main()
