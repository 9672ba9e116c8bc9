"""MuJoCo's thread pool (``solver.threads``) against one thread, on the same state (issue 16).

N grains (1 cm spheres, or with ``--shape perlin`` the Perlin grains of ``pour.py``, amplitude
0.2; friction 0.5, the 'balanced' preset, an auto-sized 1:1:1 box) are released
at once on a lattice (spacing 1.5 d, each grain shifted sideways by up to 0.15 d) above the
floor, sleeping off, and stepped until they form a pile; from that snapshot
the same ``--steps`` steps are timed with 1 thread and with ``--threads`` threads, alternately,
``--repeats`` times (each from a copy of the snapshot). Reports wall and CPU ms per step
(medians), the speed-up (wall, 1 thread / n threads), whether the states after the steps are
bit-identical, the shares of a one-thread step spent in collision and in the constraint solver
(MuJoCo's own timers, over the same steps once more), and the load average (the machine is
shared: run it quiet if you can).

    python benchmarks/threads.py --sizes 1000 2000 --threads 2 --warmup 0.5 --steps 50 --repeats 3
    python benchmarks/threads.py --sizes 1000 --shape perlin --warmup 1.0 --steps 200 --repeats 5
"""

from __future__ import annotations

import argparse
import os
import time

import mujoco
import numpy as np

from particula_mj import spec as S
from particula_mj.container import lattice_half_extent
from particula_mj.plan.population import plan_population
from particula_mj.sim.assemble import new_pack_scene
from particula_mj.sim.cpu import Simulation


SHAPES = {"sphere": S.GrainShape(kind="sphere"),
          "perlin": S.GrainShape(kind="perlin", amplitude=0.2, unique_shapes=32)}
"""The grains of ``pour.py``'s two scenes."""


def pile(n: int, warmup: float, shape: str = "sphere") -> Simulation:
    """A simulation of n grains released on a lattice and stepped ``warmup`` s."""
    group = S.GrainGroup(shape=SHAPES[shape], size=S.SizeDistribution(kind="constant", diameter=0.01))
    spec = S.PackSpec(grain_count=n, seed=0, container=S.Container(size=(1.0, 1.0, 1.0)),
                      layers=(S.Layer(groups=(group,)),), solver=S.SolverSettings(threads=1))
    pop = plan_population(spec)
    opts, layout, mjs, _ = new_pack_scene(spec, pop)
    sim = Simulation(pop, opts, mjs, layout)
    idx = np.arange(n)
    sim.add_layer(idx)
    sim.model.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)  # an awake pile, as while pouring
    d = float(pop.diameter.max()) * 1.5
    hx, hy = lattice_half_extent(pop.container, d / 2)
    nx, ny = max(1, int(2 * hx / d)), max(1, int(2 * hy / d))
    k = np.arange(n)
    pos = np.column_stack([-hx + d / 2 + d * (k % nx), -hy + d / 2 + d * ((k // nx) % ny), d / 2 + d * (k // (nx * ny))])
    # sideways jitter of up to 0.1 of the spacing (0.15 diameters; seeded): unperturbed, the
    # lattice falls as straight columns, one contact a grain and one island a column, not a pile
    pos[:, :2] += np.random.default_rng(0).uniform(-0.1, 0.1, size=(n, 2)) * d
    quat = np.tile([1.0, 0, 0, 0], (n, 1))
    sim.release(idx, pos, quat, np.zeros((n, 3)))
    sim.step(max(1, int(round(warmup / opts.timestep))))
    return sim


def time_steps(m: mujoco.MjModel, snapshot: mujoco.MjData, threads: int, steps: int) -> tuple[float, float, np.ndarray]:
    d = mujoco.MjData(m)
    mujoco.mj_copyData(d, m, snapshot)
    if threads > 1:
        mujoco.mju_threadpool(d, threads)
    w, c = time.perf_counter(), time.process_time()
    mujoco.mj_step(m, d, nstep=steps)
    return (time.perf_counter() - w) / steps * 1e3, (time.process_time() - c) / steps * 1e3, d.qpos.copy()


def step_shares(m: mujoco.MjModel, snapshot: mujoco.MjData, steps: int) -> tuple[float, float]:
    """Shares of ``steps`` one-thread steps from ``snapshot`` spent in collision and in the
    constraint solver (MuJoCo's timers, read with ``time.perf_counter``)."""
    d = mujoco.MjData(m)
    mujoco.mj_copyData(d, m, snapshot)
    mujoco.set_mjcb_time(time.perf_counter)
    try:
        mujoco.mj_step(m, d, nstep=steps)
    finally:
        mujoco.set_mjcb_time(None)
    total = d.timer[mujoco.mjtTimer.mjTIMER_STEP].duration
    return (d.timer[mujoco.mjtTimer.mjTIMER_POS_COLLISION].duration / total,
            d.timer[mujoco.mjtTimer.mjTIMER_CONSTRAINT].duration / total)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--warmup", type=float, default=0.5, help="simulated s before the snapshot")
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--shape", choices=sorted(SHAPES), default="sphere")
    args = ap.parse_args()
    print(f"{'N':>5} {'awake':>5} {'ncon':>6} {'islands':>7} | 1 thread: wall, CPU ms/step | {args.threads} threads: wall, CPU ms/step"
          f" | speed-up (wall) | identical | collision, solver share (1 thread) | load")
    for n in args.sizes:
        sim = pile(n, args.warmup, args.shape)
        m, snap = sim.model, sim.data
        res = {1: [], args.threads: []}
        states = {}
        for _ in range(args.repeats):
            for k in (1, args.threads):
                w, c, q = time_steps(m, snap, k, args.steps)
                res[k].append((w, c))
                states[k] = q
        w1, c1 = np.median(res[1], axis=0)
        wn, cn = np.median(res[args.threads], axis=0)
        same = bool(np.array_equal(states[1], states[args.threads]))
        collision, solver = step_shares(m, snap, args.steps)
        print(f"{n:5d} {int(snap.ntree_awake):5d} {int(snap.ncon):6d} {int(snap.nisland):7d} | {w1:8.2f} {c1:8.2f} | {wn:8.2f} {cn:8.2f} | "
              f"{w1 / wn:5.2f}x | {same} | {collision:.2f}, {solver:.2f} | {os.getloadavg()[0]:.1f}", flush=True)


if __name__ == "__main__":
    main()
