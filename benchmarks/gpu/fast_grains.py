"""Which grains keep a study world from resting, and whether the solver's iteration cap is why.

Runs one world of a study batch through the batch's protocol on MuJoCo's C library
(``new_stepper(plan, "cpu")``, float64, as ``batch_protocol_on_cpu.py``) up to ``--until``
simulated s. From ``--since`` on, at every chunk end, it records the three fastest grains
(speed, angular speed, bounding radius over the median grain's, contacts, whether one is
with the container) and the CG iterations of the chunk's last step against the cap. Then,
from the state at ``--until``, it steps the world's scene on for ``--seconds`` once per
iteration cap of ``--caps`` (plain ``mj_step``: every grain free, no fall-speed cap or
damping) and prints, per chunk, the fastest and the 10th fastest grain, the fastest grain's
mean speed over the rest rule's damped window (``settle.QUENCHED_WINDOW_SECONDS``), the
iterations used and the CPU s a step: what the rest rule would see with each cap.

    python benchmarks/gpu/fast_grains.py --kind lognormal --amplitudes 0 1.0 --grains 2500 \\
        --realizations 8 --world 10 --since 3 --until 4 --caps 50 200 --seconds 0.3 \\
        --out benchmarks/gpu/results/fast_grains_lognormal_2500_w10.json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from cpu_twin import at_least_one, batch_arguments, batch_world_specs  # noqa: E402

TOP = 3
"""Fastest grains recorded at each chunk end."""


def grain_speeds(data, layout) -> tuple[np.ndarray, np.ndarray]:
    """(n,) linear speeds (m/s) and (n,) angular speeds (rad/s) of the grains."""
    v = data.qvel[layout.dofadr[:, None] + np.arange(6)]
    return np.linalg.norm(v[:, :3], axis=1), np.linalg.norm(v[:, 3:], axis=1)


def fastest_grains(model, data, layout, k: int = TOP) -> list[dict]:
    """The k fastest grains now: id, speed m/s, angular speed rad/s, bounding radius over the
    median grain's, number of contacts, whether one is with a body that is no grain."""
    v, w = grain_speeds(data, layout)
    bodies = model.geom_bodyid[data.contact.geom[:data.ncon]]          # (ncon, 2) the contacts' bodies
    is_grain = np.isin(bodies, layout.body)
    median_r = float(np.median(layout.rbound))
    out = []
    for g in np.argsort(v)[::-1][:k]:
        mine = bodies == layout.body[g]                                 # (ncon, 2)
        touching = mine.any(axis=1)
        other_is_grain = np.where(mine[:, 0], is_grain[:, 1], is_grain[:, 0])[touching]
        out.append({"id": int(g), "speed": float(v[g]), "angular_speed": float(w[g]),
                    "r_over_median": float(layout.rbound[g] / median_r), "contacts": int(touching.sum()),
                    "touches_container": bool((~other_is_grain).any())})
    return out


def step_with_cap(model, state: dict, cap: int, seconds: float, chunk_steps: int, layout) -> list[dict]:
    """Step a copy of ``state`` (one world's qpos, qvel, act, qacc_warmstart) with CG's
    iteration cap ``cap``; per chunk: time, fastest and 10th fastest grain (m/s), the fastest
    mean speed over the damped rest window (m/s), median iterations, CPU s a step."""
    import mujoco

    from particula_mj.sim.rest import MeanSpeedWindow
    from particula_mj.sim.settle import QUENCHED_WINDOW_SECONDS

    old = model.opt.iterations
    model.opt.iterations = cap
    try:
        d = mujoco.MjData(model)
        for key, value in state.items():
            getattr(d, key)[:] = value
        window = MeanSpeedWindow(QUENCHED_WINDOW_SECONDS)
        ids = np.arange(layout.n)
        window.update(ids, d.qpos[layout.qposadr[:, None] + np.arange(3)], 0.0)
        rows, t = [], 0.0
        for _ in range(max(1, int(round(seconds / (chunk_steps * model.opt.timestep))))):
            niter = []
            c0 = time.process_time()
            for _ in range(chunk_steps):
                mujoco.mj_step(model, d)
                niter.append(int(d.solver_niter[0]))
            t += chunk_steps * model.opt.timestep
            v, _ = grain_speeds(d, layout)
            mean = window.update(ids, d.qpos[layout.qposadr[:, None] + np.arange(3)], t)
            rows.append({"time": t, "fastest": float(v.max()), "tenth": float(np.sort(v)[-10]),
                         "window_mean": float(mean), "iterations": float(np.median(niter)),
                         "cpu_s_per_step": (time.process_time() - c0) / chunk_steps})
        return rows
    finally:
        model.opt.iterations = old


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    batch_arguments(ap)
    ap.add_argument("--world", type=int, required=True, help="world index of the batch")
    ap.add_argument("--since", type=float, required=True, help="simulated s from which the fastest grains are recorded")
    ap.add_argument("--until", type=float, required=True, help="simulated s at which the protocol stops")
    ap.add_argument("--caps", type=at_least_one, nargs="+", default=[50, 200], help="CG iteration caps to step on with")
    ap.add_argument("--seconds", type=float, default=0.3, help="simulated s stepped on with each cap")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    specs = batch_world_specs(args)
    if not 0 <= args.world < len(specs):
        ap.error(f"--world {args.world}: must be in 0..{len(specs) - 1}")
    if not (0 <= args.since < args.until and math.isfinite(args.until)):
        ap.error(f"--since {args.since}, --until {args.until}: need 0 <= since < until, finite")
    if not (args.seconds > 0 and math.isfinite(args.seconds)):
        ap.error(f"--seconds {args.seconds}: must be a finite number of seconds > 0")

    from particula_mj.sim.mjx.protocol import PHASE_NAMES, new_stepper, plan_protocol_batch, run_protocol

    spec = specs[args.world]
    plan = plan_protocol_batch([spec], "warp")
    stepper = new_stepper(plan, "cpu")
    model, layout, dt = stepper.model, stepper.layout, float(stepper.model.opt.timestep)
    chunks = []

    def on_chunk(step, stats, phase):
        if step * dt >= args.since:
            d = stepper.data[0]
            chunks.append({"time": step * dt, "phase": PHASE_NAMES[phase[0]], "iterations": int(d.solver_niter[0]),
                           "contacts": int(d.ncon), "grains": fastest_grains(model, d, layout)})

    c0 = time.process_time()
    res = run_protocol(stepper, plan, max_time=args.until, on_chunk=on_chunk)
    protocol_cpu = time.process_time() - c0
    state = {k: v[0] for k, v in stepper.snapshot().items()}
    caps = {str(cap): step_with_cap(model, state, cap, args.seconds, stepper.chunk_steps, layout) for cap in args.caps}
    top = [c["grains"][0] for c in chunks]
    summary = {"chunks": len(chunks), "at_cap": float(np.mean([c["iterations"] >= model.opt.iterations for c in chunks])),
               "fastest_speed_median": float(np.median([g["speed"] for g in top])),
               "fastest_r_over_median_median": float(np.median([g["r_over_median"] for g in top])),
               "fastest_r_over_median_max": float(max(g["r_over_median"] for g in top)),
               "fastest_touches_container": float(np.mean([g["touches_container"] for g in top])),
               "fastest_angular_speed_median": float(np.median([g["angular_speed"] for g in top])),
               "distinct_fastest": len({g["id"] for g in top})}
    record = {"world": args.world, "seed": int(spec.seed), "amplitude": args.amplitudes[args.world // args.realizations],
              "timestep": dt, "cap": int(model.opt.iterations), "settle_speed": plan.opts.settle_speed,
              "phase_at_until": PHASE_NAMES[res.phase[0]], "protocol_cpu_s": protocol_cpu,
              "summary": summary, "chunks": chunks, "caps": caps}
    tmp = args.out.with_suffix(args.out.suffix + ".part")
    tmp.write_text(json.dumps(record, indent=1))
    tmp.replace(args.out)
    print(f"world {args.world} seed {spec.seed}: {args.since:g}-{args.until:g} s, {len(chunks)} chunks, CG at its cap "
          f"({model.opt.iterations}) at {summary['at_cap']:.0%} of chunk ends; fastest grain {summary['fastest_speed_median']:.3f} m/s "
          f"(median; settle speed {plan.opts.settle_speed:.4f}), r / median r {summary['fastest_r_over_median_median']:.2f} "
          f"(max {summary['fastest_r_over_median_max']:.2f}), touching the container {summary['fastest_touches_container']:.0%}, "
          f"{summary['fastest_angular_speed_median']:.0f} rad/s, {summary['distinct_fastest']} distinct grains")
    print("| cap | fastest m/s (median) | 10th fastest (median) | window mean, last chunk | iterations (median) | CPU s a step |")
    print("|---:|---:|---:|---:|---:|---:|")
    for cap, rows in caps.items():
        print(f"| {cap} | {np.median([r['fastest'] for r in rows]):.4f} | {np.median([r['tenth'] for r in rows]):.4f} | "
              f"{rows[-1]['window_mean']:.5f} | {np.median([r['iterations'] for r in rows]):.0f} | "
              f"{np.median([r['cpu_s_per_step'] for r in rows]):.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
