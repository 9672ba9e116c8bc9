"""Poured-pack cost against N (issues 3 and 16).

Builds loose packs of N spheres and N Perlin grains (amplitude 0.2) with the 'balanced'
preset and prints wall and CPU time, simulated time, steps per second, the share of wall time
spent inside mj_step, the grains frozen by burial freezing, and the growth exponent of wall
(and CPU) time with N (least squares in log-log). ``--freeze-depth 0`` switches burial
freezing off (the default is the spec's), ``--threads`` sets MuJoCo's thread pool,
``--impratio`` the friction's impedance ratio.

    python benchmarks/pour.py --sizes 250 500 1000 2000 5000 --shapes sphere perlin --repeats 1
    python benchmarks/pour.py --sizes 1000 --freeze-depth 0 4 --repeats 3   # freezing off / on
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

from particula_mj import spec as S
from particula_mj.sim.protocol import build_pack


def pour_spec(n: int, shape: str, seed: int, freeze_depth: float | None = None, threads: int | None = None,
              rate: float | None = None, friction: float = 0.5, protocol: str = "loose",
              quench_after: float | None = None, impratio: float | None = None) -> S.PackSpec:
    if shape == "sphere":
        grain = S.GrainShape(kind="sphere")
    else:
        grain = S.GrainShape(kind="perlin", amplitude=0.2, unique_shapes=32)
    group = S.GrainGroup(shape=grain, size=S.SizeDistribution(kind="constant", diameter=0.01), friction=friction)
    solver = S.SolverSettings(threads=threads, deposition_rate=rate, impratio=impratio)
    if freeze_depth is not None:
        solver = S.replace(solver, freeze_depth=freeze_depth)
    if quench_after is not None:
        solver = S.replace(solver, quench_after=quench_after)
    return S.PackSpec(grain_count=n, seed=seed, protocol=protocol, layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.0), friction=friction), solver=solver)


def layer_total(prov: dict, key: str) -> int:
    """A per-layer count of a pack's provenance (``'frozen'``, ``'freeze_events'``) summed over its layers."""
    return sum(lay.get(key, 0) for lay in prov["layers"])


def replay_verdict(prov: dict) -> dict:
    """The re-open replay's rounds, simulated s, verdict and worst displacement (fractions of d)."""
    return {k: prov["reopen"][k] for k in ("rounds", "time", "at_rest", "max_displacement_d")}


def measure(n: int, shape: str, repeats: int, freeze_depth: float | None = None, threads: int | None = None,
            seed0: int = 0, impratio: float | None = None) -> dict:
    walls, rows = [], []
    for r in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        pack = build_pack(pour_spec(n, shape, seed=seed0 + r, freeze_depth=freeze_depth, threads=threads,
                                    impratio=impratio))
        wall, cpu = time.perf_counter() - t, time.process_time() - c
        prov = pack.provenance
        walls.append(wall)
        rows.append({"wall_s": wall, "cpu_s": cpu, "sim_s": prov["simulated_time"], "steps": prov["steps"],
                     "mj_step_s": prov["wall_time"]["mj_step"], "timestep": prov["solver"]["timestep"],
                     "max_pen_over_d": prov["max_penetration"] / 0.01, "seed": seed0 + r,
                     "frozen": layer_total(prov, "frozen"),
                     "threads": prov["solver"]["threads"], "freeze_depth": prov["solver"]["freeze_depth"],
                     "impratio": prov["solver"]["impratio"],
                     "phase_wall_s": prov["wall_time"], "reopen": prov["reopen"]})
    med = rows[int(np.argsort(walls)[len(walls) // 2])]
    med.update({"n": n, "shape": shape, "repeats": repeats, "wall_all": walls, "cpu_all": [r["cpu_s"] for r in rows],
                "steps_per_s": med["steps"] / med["wall_s"], "python_share": 1 - med["mj_step_s"] / med["wall_s"],
                "load": os.getloadavg()[0]})
    return med


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[250, 500, 1000, 2000, 5000])
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0, help="first seed (repeats use seed, seed + 1, ...)")
    ap.add_argument("--freeze-depth", type=float, nargs="+", default=[None],
                    help="burial freezing depths to compare, mean diameters (0: off; default: the spec's)")
    ap.add_argument("--threads", type=int, default=None, help="MuJoCo threads (default: the cores available)")
    ap.add_argument("--impratio", type=float, default=None, help="solver.impratio (default: the preset's)")
    ap.add_argument("--json", help="write the rows to this file")
    args = ap.parse_args()
    rows = []
    print(f"{'shape':7} {'N':>5} {'freeze':>6} {'wall s':>8} {'CPU s':>7} {'sim s':>6} {'steps':>6} {'steps/s':>8} "
          f"{'mj_step':>8} {'python':>7} {'frozen':>6} {'pen/d':>7} {'load':>5}")
    for shape in args.shapes:
        for depth in args.freeze_depth:
            for n in args.sizes:
                row = measure(n, shape, args.repeats, depth, args.threads, args.seed, args.impratio)
                rows.append(row)
                print(f"{shape:7} {n:5d} {row['freeze_depth']:6.1f} {row['wall_s']:8.1f} {row['cpu_s']:7.1f} "
                      f"{row['sim_s']:6.2f} {row['steps']:6d} {row['steps_per_s']:8.1f} "
                      f"{row['mj_step_s'] / row['wall_s']:8.1%} {row['python_share']:7.1%} {row['frozen']:6d} "
                      f"{row['max_pen_over_d']:7.4f} {row['load']:5.1f}", flush=True)
                if args.json:
                    with open(args.json, "w") as f:
                        json.dump(rows, f, indent=1)
    for shape in args.shapes:
        for depth in args.freeze_depth:
            sel = [r for r in rows if r["shape"] == shape and r["freeze_depth"] == (rows[0]["freeze_depth"] if depth is None else depth)]
            if len(sel) >= 2:
                n = np.log([r["n"] for r in sel])
                kw = np.polyfit(n, np.log([r["wall_s"] for r in sel]), 1)[0]
                kc = np.polyfit(n, np.log([r["cpu_s"] for r in sel]), 1)[0]
                print(f"growth exponent with N, {shape}, freeze depth {sel[0]['freeze_depth']}: wall {kw:.2f}, CPU {kc:.2f}")


if __name__ == "__main__":
    main()
