"""The GPU study's final poses as packs on this machine, and those poses stepped on by MuJoCo.

A study batch saves its worlds' final poses (``qpos/<kind>_<amplitudes>.npz``, (B, nq) float32,
unit after unit, each unit's realizations in order; ``study_detached.sh poll`` copies them to
$OUT/qpos/). This script re-plans the batch's worlds on the CPU (the same specs and seeds:
the same scene, grains and container; ``--own-libraries`` as the study was run), rebuilds
each selected world's pack from its poses as the batch's finish does (a float64 ``mj_forward``
for the contacts) and summarises it as the study does (interior porosity in the 2-diameter
band, coordination, contact depths). With ``--step T`` it then steps that pack on for T
simulated seconds with backend 'cpu''s MuJoCo model of the scene (float64; the scene's
solver, CG iterations and timestep; every grain awake at zero velocity; MuJoCo's sleeping
off; no damping) and summarises it again, with how far the grains moved: whether the GPU's
packs stay as they are under the CPU's physics, or settle denser.

    python benchmarks/gpu/gpu_poses_on_cpu.py --kind lognormal --amplitudes 0 1.0 --grains 2500 \\
        --realizations 8 --own-libraries --qpos benchmarks/gpu/results/.../qpos/lognormal_0_1.npz \\
        --worlds 8 9 --step 0.5 --out rows.jsonl

One JSON line a world and stage ('gpu': the poses as saved; 'cpu_step': after stepping).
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

from cpu_twin import batch_arguments, batch_world_specs  # noqa: E402
from dense_study import summarize_pack  # noqa: E402


def world_plans(args, worlds: list[int]) -> dict:
    """{world: (plan, index in plan, spec)} for the given worlds of the batch, planning only
    what they need: with ``--own-libraries`` each world alone (at the whole batch's shared
    timestep), else each unit that holds one of them."""
    from particula_mj.sim.mjx.protocol import plan_protocol_batch
    from particula_mj.sim.mjx.units import plan_own_worlds

    specs = batch_world_specs(args)
    if args.own_libraries:
        plans = plan_own_worlds([specs[w] for w in worlds], args.impl)
        return {w: (p, 0, p.specs[0]) for w, p in zip(worlds, plans)}
    R = args.realizations
    units = {w // R: plan_protocol_batch(specs[w // R * R:(w // R + 1) * R], args.impl) for w in worlds}
    return {w: (units[w // R], w % R, specs[w]) for w in worlds}


def pack_at(plan, index: int, qpos: np.ndarray):
    """The pack of world ``index`` of ``plan`` at poses ``qpos`` (nq,), as the batch's finish
    builds it (contacts by a float64 mj_forward; no lid in the study's dense protocol)."""
    from particula_mj.sim.mjx.protocol import DONE, ProtocolResult, finish_protocol_packs

    B = plan.nworld
    phase = np.full(B, -1)
    phase[index] = DONE
    allq = np.tile(np.asarray(qpos, float), (B, 1))
    result = ProtocolResult(allq, phase, 0, 0.0, [{} for _ in range(B)], {})
    return finish_protocol_packs(plan, result, {"rebuilt_from": "gpu poses"}, strict=False)[index]


def step_on(plan, qpos: np.ndarray, seconds: float) -> tuple[np.ndarray, float, float]:
    """Step the scene's CPU model from ``qpos`` (zero velocity, every grain awake, sleeping
    off) for ``seconds``; returns (final qpos, worst and median grain displacement / own d)."""
    import mujoco

    sim = plan.sim
    sim.reset_state(qpos)
    m = sim.model
    saved = m.opt.enableflags
    m.opt.enableflags = saved & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    try:
        live = np.arange(plan.pop.n)
        p0 = sim.qpos(live)[:, :3].copy()
        nstep = max(1, int(round(seconds / m.opt.timestep)))
        sim.step(nstep)
        moved = np.linalg.norm(sim.qpos(live)[:, :3] - p0, axis=1) / plan.pop.diameter
        return sim.data.qpos.copy(), float(moved.max()), float(np.median(moved))
    finally:
        m.opt.enableflags = saved


def row(stage: str, w: int, spec, pack, extra: dict) -> dict:
    out = {"stage": stage, "world": w, "seed": int(spec.seed), **extra}
    if pack is None:
        return dict(out, status="check failed")
    return dict(out, status="ok", **summarize_pack(pack))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    batch_arguments(ap)
    ap.add_argument("--own-libraries", action="store_true")
    ap.add_argument("--impl", default="warp", choices=("jax", "warp"))
    ap.add_argument("--qpos", type=Path, required=True, help="the batch's qpos npz")
    ap.add_argument("--worlds", type=int, nargs="+", default=None, help="world indices (default: all)")
    ap.add_argument("--step", type=float, default=0.0, help="simulated s to step each pack on the CPU (0: none)")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if not args.qpos.is_file():
        ap.error(f"--qpos {args.qpos}: no such file")
    if not (args.step >= 0 and math.isfinite(args.step)):
        ap.error(f"--step {args.step}: must be a finite number >= 0")
    qpos = np.load(args.qpos)["qpos"]
    B = len(args.amplitudes) * args.realizations
    if qpos.shape[0] != B:
        ap.error(f"--qpos {args.qpos}: {qpos.shape[0]} worlds, but {len(args.amplitudes)} amplitudes x "
                 f"{args.realizations} realizations make {B}")
    worlds = list(range(B)) if args.worlds is None else args.worlds
    bad = [w for w in worlds if not 0 <= w < B]
    if bad:
        ap.error(f"--worlds {bad}: must be in 0..{B - 1}")

    t0 = time.perf_counter()
    entries = world_plans(args, worlds)
    print(f"{len(entries)} worlds planned in {time.perf_counter() - t0:.1f} s")
    nq = entries[worlds[0]][0].mjx_model.nq
    if nq != qpos.shape[1]:
        ap.error(f"--qpos {args.qpos}: nq {qpos.shape[1]}, the planned scene has {nq}")
    with open(args.out, "a") as f:
        for w in worlds:
            plan, j, spec = entries[w]
            amp = args.amplitudes[w // args.realizations]
            r = row("gpu", w, spec, pack_at(plan, j, qpos[w]), {"amplitude": amp})
            f.write(json.dumps(r) + "\n")
            f.flush()
            print(f"world {w} seed {spec.seed} amplitude {amp:g}: as on the GPU {r.get('porosity_interior', math.nan):.5f}",
                  end="", flush=True)
            if args.step > 0:
                t1, c1 = time.perf_counter(), time.process_time()
                q, worst, median = step_on(plan, qpos[w], args.step)
                extra = {"amplitude": amp, "step_s": args.step, "max_moved_d": worst, "median_moved_d": median,
                         "wall_s": time.perf_counter() - t1, "cpu_s": time.process_time() - c1}
                r = row("cpu_step", w, spec, pack_at(plan, j, q), extra)
                f.write(json.dumps(r) + "\n")
                f.flush()
                print(f"; after {args.step:g} s on the CPU {r.get('porosity_interior', math.nan):.5f} (worst grain "
                      f"moved {worst:.3f} d, median {median:.4f} d; {extra['cpu_s']:.0f} CPU s)", end="")
            print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
