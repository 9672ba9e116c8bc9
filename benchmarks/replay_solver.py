"""The re-open replay with another CG cap or tolerance: is the pile's creep the solver's? (issue 16)

Builds the loose pour of ``pour.py`` (N spheres or Perlin grains, 'balanced', one MuJoCo
thread) as the package does, except that the re-open replay (:func:`settle_for_reopening`)
runs with ``--iterations`` / ``--tolerance`` (the pour keeps the preset's), and records the CG
iterations MuJoCo used at the last step of every tick of the replay. Prints one JSON line: CPU
and wall s, steps, the replay's wall s, rounds, simulated s and verdict, and the iterations
(median, share of ticks at the cap, the first 20).

    python benchmarks/replay_solver.py --n 2000 --seed 3 --iterations 200
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from particula_mj.sim import protocol
from particula_mj.sim.cpu import Simulation
from pour import pour_spec, replay_verdict


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--shape", default="sphere", choices=["sphere", "perlin"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--iterations", type=int, default=50, help="CG cap in the replay (the preset's: 50)")
    ap.add_argument("--tolerance", type=float, default=1e-8, help="CG tolerance in the replay (the preset's: 1e-8)")
    ap.add_argument("--json", help="append the row (JSON lines) to this file")
    args = ap.parse_args()
    niter: list[int] = []
    seen: dict = {}
    replay, step = protocol.settle_for_reopening, Simulation.step

    def counted_step(sim: Simulation, nstep: int) -> None:
        step(sim, nstep)
        if seen.get("replaying"):
            niter.append(int(sim.data.solver_niter[0]))

    def replay_with(sim: Simulation, rounds: int) -> dict:
        opt = sim.model.opt
        kept = opt.iterations, opt.tolerance
        opt.iterations, opt.tolerance = args.iterations, args.tolerance
        seen["replaying"], t = True, time.perf_counter()
        try:
            return replay(sim, rounds)
        finally:
            seen["replaying"], seen["wall"] = False, time.perf_counter() - t
            opt.iterations, opt.tolerance = kept

    protocol.settle_for_reopening, Simulation.step = replay_with, counted_step
    try:
        t, c = time.perf_counter(), time.process_time()
        pack = protocol.build_pack(pour_spec(args.n, args.shape, args.seed, threads=1))
        wall, cpu = time.perf_counter() - t, time.process_time() - c
    finally:
        protocol.settle_for_reopening, Simulation.step = replay, step
    it = np.array(niter)
    row = {"n": args.n, "shape": args.shape, "seed": args.seed, "iterations": args.iterations,
           "tolerance": args.tolerance, "wall_s": wall, "cpu_s": cpu, "steps": pack.provenance["steps"],
           "replay_wall_s": seen["wall"], "replay": replay_verdict(pack.provenance),
           "niter_median": float(np.median(it)), "niter_at_cap_share": float((it >= args.iterations).mean()),
           "niter_first20": it[:20].tolist()}
    print(json.dumps(row))
    if args.json:
        with open(args.json, "a") as f:
            f.write(json.dumps(row) + "\n")


if __name__ == "__main__":
    main()
