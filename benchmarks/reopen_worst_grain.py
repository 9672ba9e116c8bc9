"""What the grain that fails a pour's re-open replay rests on: at the last replay round's
start, its contacts (partner, distance, normal) and, over the first tick from rest (every
grain awake, velocities zero), how far it and its partners move, and how many grains fall.

Rebuilds ``pour.py``'s pour (same spec, same seed, so the same pack) and inspects a copy of
its state when the replay's last round wakes every grain (``provenance['reopen']`` names
the grain: ``worst_grain``).

    python benchmarks/reopen_worst_grain.py --n 5000 --seed 0 --grain 2059
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import mujoco
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from pour import pour_spec  # noqa: E402

from particula_mj.sim import settled_model  # noqa: E402
from particula_mj.sim.protocol import build_pack  # noqa: E402
from particula_mj.sim.settle import TICK_SECONDS  # noqa: E402


def inspect(m: mujoco.MjModel, d: mujoco.MjData, grain: int, diameter: float, steps: int) -> None:
    """Print the grain's contacts and the first tick's vertical moves (on a copy of ``d``)."""
    name = lambda b: mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(b)) or "world"  # noqa: E731
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{grain}")
    copy = mujoco.MjData(m)
    copy.qpos[:], copy.qvel[:] = d.qpos, 0.0
    settled_model._wake_all(m, copy)
    partners = []
    for k in range(copy.ncon):
        c = copy.contact[k]
        b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
        if body in (b1, b2):
            sign = -1.0 if b1 == body else 1.0       # the normal points from geom1 to geom2
            partners.append((b2 if b1 == body else b1, c.dist, sign * c.frame[:3]))
    z0 = copy.xpos[:, 2].copy()
    mujoco.mj_step(m, copy, nstep=steps)
    dz = (copy.xpos[:, 2] - z0) / diameter
    print(f"grain {grain}: height {z0[body]:.4f} m, {len(partners)} contacts; first tick ({steps} steps): "
          f"dz {dz[body]:+.4f} d")
    for p, dist, normal in partners:
        print(f"  {name(p):>10}: distance {dist:+.2e} m, normal onto the grain {np.round(normal, 3)}, "
              f"partner dz {dz[p]:+.4f} d")
    print(f"grains that sink more than 0.04 d in that tick: {int((dz[1:] < -0.04).sum())} of {m.nbody - 1}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--grain", type=int, required=True, help="the grain to inspect (provenance['reopen']['worst_grain'])")
    args = ap.parse_args()
    wake, rounds = settled_model._wake_all, []
    spec = pour_spec(args.n, "sphere", seed=args.seed, threads=1)

    def recording(m, d):
        wake(m, d)
        rounds.append(1)
        if len(rounds) == settled_model.REOPEN_ROUNDS:      # the last round's start
            steps = max(1, int(round(TICK_SECONDS / m.opt.timestep)))   # the replay's tick (settle.tick_steps)
            inspect(m, d, args.grain, spec.layers[0].groups[0].size.diameter, steps)

    settled_model._wake_all = recording
    try:
        pack = build_pack(spec)
    finally:
        settled_model._wake_all = wake
    print("provenance['reopen']:", pack.provenance["reopen"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
