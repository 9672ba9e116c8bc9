"""Particula's example parameter files at their own deposition rates (issue 16).

Reads a Particula ``Parameters_*.txt`` (``particula_compat``), optionally changes the grain
count, every group's friction and Perlin amplitude, and builds it with burial freezing at the
given depths (0: off), printing CPU and wall seconds, simulated seconds, steps, grains frozen,
freeze events and interior porosity, one row per run (median of the seeds at the end).

    python benchmarks/examples.py FILE --grains 1000 --freeze-depth 0 4 --seeds 0 1 2
    python benchmarks/examples.py Parameters_05_Shake.txt --grains 400 --friction 0 --amplitude 0
"""

from __future__ import annotations

import argparse
import json
import os
import time
from dataclasses import replace

import numpy as np

from particula_mj.io.particula import read_parameters
from particula_mj.sim.monitor import pack_interior
from particula_mj.sim.protocol import build_pack
from pour import layer_total


def example_spec(path: str, grains: int | None, seed: int, freeze_depth: float | None, friction: float | None,
                 amplitude: float | None, threads: int | None, quench_after: float | None = None,
                 impratio: float | None = None):
    spec = read_parameters(path, seed=seed)
    if grains:
        spec = replace(spec, grain_count=grains)

    def group(g):
        if friction is not None:
            g = replace(g, friction=friction)
        if amplitude is not None and g.shape.kind == "perlin":
            g = replace(g, shape=replace(g.shape, amplitude=amplitude))
        return g

    layers = tuple(replace(lay, groups=tuple(group(g) for g in lay.groups)) for lay in spec.layers)
    container = replace(spec.container, friction=friction) if friction is not None else spec.container
    solver = replace(spec.solver, threads=threads)
    if freeze_depth is not None:
        solver = replace(solver, freeze_depth=freeze_depth)
    if quench_after is not None:
        solver = replace(solver, quench_after=quench_after)
    if impratio is not None:
        solver = replace(solver, impratio=impratio)
    return replace(spec, layers=layers, container=container, solver=solver)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", help="a Particula Parameters_*.txt")
    ap.add_argument("--grains", type=int, default=None, help="grain count (default: the file's)")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0])
    ap.add_argument("--freeze-depth", type=float, nargs="+", default=[None],
                    help="burial freezing depths, mean diameters (0: off; default: the spec's)")
    ap.add_argument("--friction", type=float, default=None, help="every group's and the container's friction")
    ap.add_argument("--amplitude", type=float, default=None, help="every Perlin group's amplitude")
    ap.add_argument("--quench-after", type=float, default=None, help="solver.quench_after, s (inf: never)")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--impratio", type=float, default=None, help="solver.impratio (default: the preset's)")
    ap.add_argument("--json", help="append the rows (JSON lines) to this file")
    args = ap.parse_args()
    name = os.path.basename(args.file)
    print(f"{'example':28} {'N':>5} {'freeze':>6} {'seed':>4} {'CPU s':>7} {'wall s':>7} {'sim s':>6} {'steps':>6} "
          f"{'frozen':>6} {'events':>6} {'porosity':>8} {'load':>5}  outcome")
    rows = []
    for depth in args.freeze_depth:
        for seed in args.seeds:
            spec = example_spec(args.file, args.grains, seed, depth, args.friction, args.amplitude, args.threads,
                                args.quench_after, args.impratio)
            t, c = time.perf_counter(), time.process_time()
            row = {"example": name, "n": spec.grain_count, "freeze_depth": spec.solver.freeze_depth, "seed": seed,
                   "friction": args.friction, "amplitude": args.amplitude, "impratio": spec.solver.impratio}
            try:
                pack = build_pack(spec)
                prov = pack.provenance
                row.update(sim_s=prov["simulated_time"], steps=prov["steps"],
                           frozen=layer_total(prov, "frozen"), events=layer_total(prov, "freeze_events"),
                           porosity=pack_interior(pack).porosity, outcome="at rest")
            except Exception as e:  # a run that fails is a row too
                row.update(sim_s=float("nan"), steps=0, frozen=0, events=0, porosity=float("nan"),
                           outcome=f"{type(e).__name__}: {e}")
            row.update(cpu_s=time.process_time() - c, wall_s=time.perf_counter() - t, load=os.getloadavg()[0])
            rows.append(row)
            print(f"{name[:28]:28} {row['n']:5d} {row['freeze_depth']:6.1f} {seed:4d} {row['cpu_s']:7.1f} "
                  f"{row['wall_s']:7.1f} {row['sim_s']:6.2f} {row['steps']:6d} {row['frozen']:6d} {row['events']:6d} "
                  f"{row['porosity']:8.4f} {row['load']:5.1f}  {row['outcome'][:120]}", flush=True)
            if args.json:
                with open(args.json, "a") as f:
                    f.write(json.dumps(row) + "\n")
    for depth in {r["freeze_depth"] for r in rows}:
        sel = [r for r in rows if r["freeze_depth"] == depth]
        print(f"freeze depth {depth}: median CPU {np.median([r['cpu_s'] for r in sel]):.1f} s, "
              f"wall {np.median([r['wall_s'] for r in sel]):.1f} s over {len(sel)} seed(s)")


if __name__ == "__main__":
    main()
