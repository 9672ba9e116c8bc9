"""Grains that touch nothing in a settled pack: does a better-converged solver keep them?

Re-opens a saved pack (``Pack.to_mujoco``: its stored model and final state), damps every
grain's motion as the protocol's quench does (joint damping mass / ``quench_tau``, the pack's
own setting), and steps it ``--time`` simulated s once per solver variant, each from the same
state. First it describes the stored state's grains without a contact: their sizes, what
is nearest to each (the floor ``wall0``, a side wall, the lid, a grain) and how far. At every
0.01 s of each run it counts the grains with no contact (``mj_forward``'s contacts, as
``check_pack`` counts them) and records the deepest contact over the smallest diameter. The
variants: the pack's own solver (CG, its iteration count) and CG with ``--iterations``
(Newton on 2500 grains overflows the stored model's arena). JSON lines to ``--out``.

    python benchmarks/rattlers.py PACK.h5 --time 0.3 --out benchmarks/issue16/rattlers.jsonl
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

from particula_mj.pack import Pack
from particula_mj.sim.cpu import body_gaps

sys.path.insert(0, str(Path(__file__).resolve().parent / "gpu"))

from cpu_twin import at_least_one  # noqa: E402

SAMPLE_SECONDS = 0.01


def grain_geoms(m: mujoco.MjModel, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(bodies (n,), geom -> grain index (ngeom,), -1 for non-grains) of grains named grain<i>."""
    bodies = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{i}") for i in range(n)])
    owner = -np.ones(m.nbody, int)
    owner[bodies[bodies >= 0]] = np.flatnonzero(bodies >= 0)
    return bodies, owner[m.geom_bodyid]


def touched_and_deepest(m, d, grain_of_geom, n) -> tuple[np.ndarray, float]:
    """(n,) whether each grain is in a contact, and the deepest contact, m, after ``mj_forward``."""
    mujoco.mj_forward(m, d)
    touched = np.zeros(n, bool)
    deepest = 0.0
    for k in range(d.ncon):
        c = d.contact[k]
        for g in c.geom:
            i = grain_of_geom[g]
            if i >= 0:
                touched[i] = True
        deepest = max(deepest, -c.dist)
    return touched, deepest


def sample(m, d, grain_of_geom, moving, d_min) -> tuple[int, float]:
    """(grains touching nothing, deepest contact / d_min) at this state."""
    touched, deepest = touched_and_deepest(m, d, grain_of_geom, len(moving))
    return int((moving & ~touched).sum()), deepest / d_min


def describe_start(pack: Pack) -> dict:
    """The stored state's grains without a contact: sizes, nearest geoms and gaps."""
    m, d = pack.to_mujoco()
    bodies, grain_of_geom = grain_geoms(m, pack.n)
    moving = np.asarray(pack.active, bool) & ~np.asarray(pack.cemented, bool)
    touched, _ = touched_and_deepest(m, d, grain_of_geom, pack.n)
    alone = np.flatnonzero(moving & ~touched)
    gap, nearest = body_gaps(m, d, bodies[alone], cap=0.05 * float(pack.scale.max()))
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, int(h)) or "" if h >= 0 else "none" for h in nearest]
    kind = ["grain" if grain_of_geom[h] >= 0 else "floor" if n == "wall0" else n.rstrip("0123456789")
            for h, n in zip(nearest, names)]
    d_rel = pack.scale[alone] / np.median(pack.scale)
    q = lambda x: [float(y) for y in np.quantile(x, [0.0, 0.1, 0.5, 0.9, 1.0])] if len(x) else []  # noqa: E731
    return {"part": "start", "without_contact": int(len(alone)),
            "nearest": {k: kind.count(k) for k in sorted(set(kind))},
            "gap_um_q0_10_50_90_100": q(gap * 1e6), "gap_over_d_q0_10_50_90_100": q(gap / pack.scale[alone]),
            "diameter_over_median_q0_10_50_90_100": q(d_rel),
            "in_smallest_fifth": int((pack.scale[alone] <= np.quantile(pack.scale, 0.2)).sum())}


def run_variant(pack: Pack, solver: str, iterations: int, seconds: float) -> dict:
    m, d = pack.to_mujoco()
    m.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    m.opt.solver = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON, "PGS": mujoco.mjtSolver.mjSOL_PGS}[solver]
    m.opt.iterations = iterations
    tau = pack.provenance["solver"]["quench_tau"]
    bodies, grain_of_geom = grain_geoms(m, pack.n)
    moving = np.asarray(pack.active, bool) & ~np.asarray(pack.cemented, bool)
    for b in bodies[moving]:
        dof = m.body_dofadr[b]
        m.dof_damping[dof:dof + 3] = m.body_mass[b] / tau
        m.dof_damping[dof + 3:dof + 6] = m.body_inertia[b] / tau
    d_min = float(np.min(pack.scale))
    per_sample = max(1, int(round(SAMPLE_SECONDS / m.opt.timestep)))
    counts, depths = [], []
    c0 = time.process_time()
    n0, p0 = sample(m, d, grain_of_geom, moving, d_min)
    for _ in range(int(round(seconds / SAMPLE_SECONDS))):
        mujoco.mj_step(m, d, nstep=per_sample)
        n, p = sample(m, d, grain_of_geom, moving, d_min)
        counts.append(n)
        depths.append(p)
    return {"part": "replay", "solver": solver, "iterations": iterations, "seconds": seconds, "timestep": m.opt.timestep,
            "quench_tau": tau, "touching_nothing_start": n0, "deepest_start": p0,
            "touching_nothing_median": float(np.median(counts)), "touching_nothing_max": int(max(counts)),
            "touching_nothing_last": counts[-1], "deepest_median": float(np.median(depths)),
            "deepest_last": depths[-1], "cpu_s": time.process_time() - c0}


def run_time(text: str) -> float:
    """argparse type: simulated s, at least one sample interval (otherwise a one-line usage
    error, exit 2)."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (value >= SAMPLE_SECONDS and np.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a number of seconds >= {SAMPLE_SECONDS}")
    return value


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pack", type=Path)
    ap.add_argument("--time", type=run_time, default=0.3, help="simulated s per variant (>= 0.01)")
    ap.add_argument("--iterations", type=at_least_one, default=200, help="CG iterations of the second variant")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    try:
        pack = Pack.load(args.pack)
    except (OSError, ValueError, KeyError) as e:
        ap.exit(2, f"rattlers: pack = '{args.pack}': cannot be read as a pack ({e})\n")
    own = pack.provenance["solver"]
    rows = [describe_start(pack)]
    rows += [run_variant(pack, solver, iterations, args.time)
             for solver, iterations in ((own["solver"], own["iterations"]), ("CG", args.iterations))]
    for part in rows:
        row = {"pack": args.pack.name, "seed": pack.spec.seed, "n": pack.n, **part}
        print(json.dumps(row), flush=True)
        with open(args.out, "a") as f:
            f.write(json.dumps(row) + "\n")


if __name__ == "__main__":
    main()
