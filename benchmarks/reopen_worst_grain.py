"""What the grain that fails a pour's re-open replay rests on: at the last replay round's
start, its contacts (partner, distance, normal) and, over the first tick from rest (every
grain awake, velocities zero), how far it and its partners move, and how many grains fall.

Rebuilds ``pour.py``'s pour (same spec, same seed, so the same pack) and inspects a copy of
its state when the replay's last round wakes every grain (``provenance['reopen']`` names
the grain: ``worst_grain``). ``--trace`` also follows the grain through every replay tick:
its height, vertical speed, whether its tree is awake and its contacts (partner, distance),
printed where the round, the awake flag or the partners change. ``--replay-sleep-fraction F``
runs the replay with MuJoCo's sleep tolerance scaled by F (the pour keeps the preset's) and
prints the replay's wall time, to weigh a stricter sleep against its cost.

    python benchmarks/reopen_worst_grain.py --n 5000 --seed 0 --grain 2059 [--trace] [--replay-sleep-fraction 0.1]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from pour import pour_spec  # noqa: E402

from particula_mj.sim import protocol, settled_model  # noqa: E402
from particula_mj.sim.cpu import Simulation  # noqa: E402
from particula_mj.sim.settle import TICK_SECONDS  # noqa: E402


def body_name(m: mujoco.MjModel, body: int) -> str:
    """A body's name; the world body (the container's static walls and floor) is 'world'."""
    return mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(body)) or "world"


def inspect(m: mujoco.MjModel, d: mujoco.MjData, grain: int, diameter: float, steps: int) -> None:
    """Print the grain's contacts and the first tick's vertical moves (on a copy of ``d``)."""
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{grain}")
    copy = mujoco.MjData(m)
    copy.qpos[:], copy.qvel[:] = d.qpos, 0.0
    settled_model._wake_all(m, copy)
    partners = partners_of(m, copy, body)
    z0 = copy.xpos[:, 2].copy()
    mujoco.mj_step(m, copy, nstep=steps)
    dz = (copy.xpos[:, 2] - z0) / diameter
    print(f"grain {grain}: height {z0[body]:.4f} m, {len(partners)} contacts; first tick ({steps} steps): "
          f"dz {dz[body]:+.4f} d")
    for p, dist, normal in partners:
        print(f"  {body_name(m, p):>10}: distance {dist:+.2e} m, normal onto the grain {np.round(normal, 3)}, "
              f"partner dz {dz[p]:+.4f} d")
    print(f"grains that sink more than 0.04 d in that tick: {int((dz[1:] < -0.04).sum())} of {m.nbody - 1}")


def partners_of(m: mujoco.MjModel, d: mujoco.MjData, body: int) -> list[tuple[int, float, np.ndarray]]:
    """The body's contacts at the current state: (partner body, distance m, unit normal onto
    the body); the container's walls and floor are body 0."""
    out = []
    for k in range(d.ncon):
        c = d.contact[k]
        b1, b2 = int(m.geom_bodyid[c.geom1]), int(m.geom_bodyid[c.geom2])
        if body in (b1, b2):
            sign = -1.0 if b1 == body else 1.0       # the normal points from geom1 to geom2
            out.append((b2 if b1 == body else b1, float(c.dist), sign * c.frame[:3]))
    return out


def traced_steps(grain: int, rounds: list, records: list):
    """A ``Simulation.step`` that appends the grain's state after every step call made while
    a replay round runs: (round, time s, height m, vertical speed m/s, awake, [(partner's
    body name, distance m)])."""
    step = Simulation.step

    def traced(sim: Simulation, nstep: int) -> None:
        step(sim, nstep)
        m, d = sim.model, sim.data
        body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{grain}")
        if rounds and body >= 0 and len(rounds) <= settled_model.REOPEN_ROUNDS:
            dof = m.body_dofadr[body]
            records.append((len(rounds), d.time, float(d.xpos[body, 2]), float(d.qvel[dof + 2]),
                            bool(d.tree_awake[m.body_treeid[body]]),
                            [(body_name(m, p), dist) for p, dist, _ in partners_of(m, d, body)]))
    return traced


def print_trace(records: list) -> None:
    """The records where the round, the awake flag or the partners change, and the last."""
    before = None
    for k, (rnd, t, z, vz, awake, partners) in enumerate(records):
        key = (rnd, awake, [p for p, _ in partners])
        if key != before or k == len(records) - 1:
            contacts = ", ".join(f"{p} {dist:+.1e} m" for p, dist in partners)
            print(f"  round {rnd} t {t:.4f} s: z {z:.5f} m, vz {vz:+.4f} m/s, {'awake' if awake else 'asleep'}; "
                  f"contacts: {contacts or 'none'}")
        before = key


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--grain", type=int, required=True, help="the grain to inspect (provenance['reopen']['worst_grain'])")
    ap.add_argument("--trace", action="store_true", help="follow the grain through every replay tick")
    ap.add_argument("--replay-sleep-fraction", type=float, default=1.0,
                    help="scale MuJoCo's sleep tolerance by this during the replay (default 1: as the package does)")
    args = ap.parse_args()
    if args.n < 1:
        ap.error(f"--n {args.n}: must be at least 1")
    if not 0 <= args.grain < args.n:
        ap.error(f"--grain {args.grain}: must be a grain of the pack, 0 to {args.n - 1}")
    if not args.replay_sleep_fraction > 0:
        ap.error(f"--replay-sleep-fraction {args.replay_sleep_fraction}: must be > 0")
    records: list = []
    wake, rounds = settled_model._wake_all, []
    spec = pour_spec(args.n, "sphere", seed=args.seed, threads=1)

    def recording(m, d):
        wake(m, d)
        rounds.append(1)
        if len(rounds) == settled_model.REOPEN_ROUNDS:      # the last round's start
            steps = max(1, int(round(TICK_SECONDS / m.opt.timestep)))   # the replay's tick (settle.tick_steps)
            inspect(m, d, args.grain, spec.layers[0].groups[0].size.diameter, steps)

    replay, replay_wall = protocol.settle_for_reopening, []

    def scaled_replay(sim: Simulation, rounds: int) -> dict:
        saved = sim.model.opt.sleep_tolerance
        sim.model.opt.sleep_tolerance = saved * args.replay_sleep_fraction
        t0 = time.perf_counter()
        try:
            return replay(sim, rounds)
        finally:
            replay_wall.append(time.perf_counter() - t0)
            sim.model.opt.sleep_tolerance = saved

    settled_model._wake_all = recording
    protocol.settle_for_reopening = scaled_replay
    step = Simulation.step
    if args.trace:
        Simulation.step = traced_steps(args.grain, rounds, records)
    try:
        pack = protocol.build_pack(spec)
    finally:
        settled_model._wake_all = wake
        protocol.settle_for_reopening = replay
        Simulation.step = step
    print(f"replay: sleep tolerance x {args.replay_sleep_fraction:g}, {replay_wall[0]:.1f} s wall")
    if args.trace:
        tolerance = pack.provenance["solver"]["sleep_tolerance"] * args.replay_sleep_fraction
        print(f"grain {args.grain} through the replay (sleep tolerance {tolerance:.2e} m/s):")
        print_trace(records)
    print("provenance['reopen']:", pack.provenance["reopen"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
