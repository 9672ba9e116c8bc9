"""The GPU batch's protocol run by MuJoCo's C library: the study's worlds with float64 numerics.

Plans the worlds of one study batch as ``dense_study.py --study --own-libraries`` does (the
given amplitudes' realizations, each with its own seed's grains, one shared timestep) and
runs the selected worlds, each alone, through the batch's protocol
(``sim.mjx.protocol.run_protocol``: ballistic column, shaking, rest rule) stepped by
``sim.mjx.cpu_stepper.CpuProtocolStepper`` (float64 ``mj_step``, the batch's model, sleeping
off). Each world's pack is finished and summarised as the study's. Against the GPU rows of
the same seeds (the same protocol, float32 MuJoCo Warp) and the CPU twins (backend 'cpu''s
own protocol, float64) this tells whether an offset between them is the protocol's or the
arithmetic's. JSON lines (``compare_backends.py --cpu`` reads them); resumable by seed.

    python benchmarks/gpu/batch_protocol_on_cpu.py --kind lognormal --amplitudes 0 1.0 --grains 2500 \\
        --realizations 8 --worlds 8 9 --jobs 2 --out benchmarks/gpu/results/batch_on_cpu_lognormal_2500.jsonl
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from cpu_twin import at_least_one, batch_arguments, batch_world_specs  # noqa: E402
from dense_study import summarize_pack  # noqa: E402


def run_world(spec, amplitude: float, world: int, max_time: float) -> dict:
    """One world through the batch's protocol on the CPU stepper; its row."""
    from particula_mj.sim.mjx.protocol import PHASE_NAMES, finish_protocol_packs, new_stepper, plan_protocol_batch
    from particula_mj.sim.mjx.protocol import run_protocol

    t0, c0 = time.perf_counter(), time.process_time()
    plan = plan_protocol_batch([spec], "warp")
    res = run_protocol(new_stepper(plan, "cpu"), plan, max_time=max_time)
    pack = finish_protocol_packs(plan, res, {"stepper": "cpu (float64 mj_step)"}, strict=False)[0]
    row = {"world": world, "seed": int(spec.seed), "amplitude": amplitude, "timestep": plan.opts.timestep,
           "iterations": plan.opts.iterations,
           "phase": PHASE_NAMES[res.phase[0]], "sim_time": res.sim_time, "steps": res.steps,
           "stop": res.worlds[0].get("stop"), "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0,
           "events": res.worlds[0]["events"], "speed_trace": res.worlds[0]["speed_trace"]}
    if pack is None:
        return dict(row, status="failed", failure=res.worlds[0].get("failure"))
    return dict(row, status="ok", **summarize_pack(pack))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    batch_arguments(ap)
    ap.add_argument("--worlds", type=int, nargs="+", required=True, help="world indices of the batch")
    ap.add_argument("--max-time", type=float, default=10.0, help="simulated s cap, as the study's --max-time")
    ap.add_argument("--jobs", type=at_least_one, default=1)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if not (args.max_time > 0 and math.isfinite(args.max_time)):
        ap.error(f"--max-time {args.max_time}: must be a finite number of seconds > 0")
    B = len(args.amplitudes) * args.realizations
    bad = [w for w in args.worlds if not 0 <= w < B]
    if bad:
        ap.error(f"--worlds {bad}: must be in 0..{B - 1}")
    specs = batch_world_specs(args)
    done = set()
    if args.out.is_file():
        done = {json.loads(line)["seed"] for line in open(args.out) if line.strip()}
    todo = [w for w in args.worlds if int(specs[w].seed) not in done]
    print(f"timestep {specs[0].solver.timestep}; worlds {todo} to run ({len(args.worlds) - len(todo)} in {args.out})")
    with ProcessPoolExecutor(args.jobs) as pool:
        jobs = [pool.submit(run_world, specs[w], args.amplitudes[w // args.realizations], w, args.max_time)
                for w in todo]
        for j in jobs:
            row = j.result()
            with open(args.out, "a") as f:
                f.write(json.dumps(row) + "\n")
            print(f"world {row['world']} seed {row['seed']} amplitude {row['amplitude']:g}: {row['status']} "
                  f"{row.get('porosity_interior', float('nan')):.5f}, {row['sim_time']:.2f} s simulated, "
                  f"{row['cpu_s']:.0f} CPU s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
