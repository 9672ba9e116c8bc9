"""Simulating only what a scene needs (issue 6): the time each saving buys per step.

One settled pack is built once (a loose pour of ``--n`` 1 cm spheres, friction 0.5, preset
'balanced'); then its settled state is loaded into modified copies of the scene, each built
with :mod:`particula_mj.scene.builder` from the same population, and ``mj_step`` is timed on
each copy from the same state:

* frictionless grains: contacts with condim 1 against condim 3 (friction set to 0 in both);
* no shaking: the container as static world geoms against a container body on three slide
  joints with idle position servos (the shaker's, holding still);
* no lid: no lid body against a parked lid (a body on a slide joint with its actuator);
* cementing: the bottom half of the pack (by height) as static geoms against all grains live;
* sleeping on against off (the settled pack falls asleep).

Each copy first runs ``--warmup`` steps (sleeping trees need a few steps below the sleep
tolerance to fall asleep; the solver's warm start fills), its state is snapshotted with
``mj_copyData``, and then ``--steps`` steps are timed ``--repeats`` times from that snapshot
(the two copies of a pair alternately). Reported: median CPU ms per step (``process_time``:
MuJoCo steps on one thread, and CPU time is far less inflated than wall time by other jobs on
a shared machine; the median wall time is in the JSON), and the ratio to its baseline from
the same run. Sleeping is
off in every pair except the sleeping pair (and the container pair is measured both ways),
so each pair isolates one saving. ::

    python benchmarks/scene_cost.py --n 2000        # builds the pack (cached in --cache)
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import mujoco
import numpy as np

from particula_mj import spec as S
from particula_mj.pack import Pack
from particula_mj.scene import builder
from particula_mj.sim import compaction
from particula_mj.plan.population import plan_population
from particula_mj.plan.presets import resolve_solver

SLEEP = int(mujoco.mjtEnableBit.mjENBL_SLEEP)


def pack_spec(n: int) -> S.PackSpec:
    group = S.GrainGroup(friction=0.5)
    return S.PackSpec(name=f"scene_cost_{n}", grain_count=n, seed=0, container=S.Container(size=(1.0, 1.0, 1.0)),
                      layers=(S.Layer(groups=(group,), rest_time=0.2),))


def settled_pack(n: int, cache: Path) -> tuple[Pack, float]:
    """The settled pack (built, or read from ``cache``) and its build time, s."""
    if cache.is_file():
        p = Pack.load(cache)
        if p.n == n:
            return p, float(p.provenance.get("wall_time", {}).get("total", float("nan")))
    from particula_mj.sim.protocol import build_pack

    t = time.perf_counter()
    p = build_pack(pack_spec(n))
    wall = time.perf_counter() - t
    p.save(cache)
    return p, wall


def variant_model(pack: Pack, *, frictionless: bool = False, condim: int | None = None, shaker: bool = False,
                  lid: bool = False, cement_bottom: bool = False, sleep: bool = False) -> mujoco.MjModel:
    """The pack's scene rebuilt with the given options, grains at their settled poses."""
    spec = pack.spec
    pop = plan_population(spec)
    opts = resolve_solver(spec.solver, float(pop.diameter.min()), spec.gravity)
    layout = builder.scene_layout(pop, opts.drop_height, lid)
    shaking = S.Shaking() if shaker else None
    mjs = builder.new_scene(pop, opts, spec.gravity, shaking, S.Lid(enabled=True) if lid else None, layout)
    if shaker:
        compaction.Shaker.attach(mjs, shaking, pop, opts, spec.seed)
    idx = np.arange(pop.n)
    builder.add_grains(mjs, pop, idx, opts, layout)
    builder.set_released_in_spec(mjs, idx)
    for i in idx:
        body = mjs.body(f"grain{i}")
        body.pos = pack.position[i].tolist()
        body.quat = pack.quaternion[i].tolist()
    if frictionless:
        for g in mjs.geoms:
            g.friction = [0.0, 0.0, 0.0]
            g.condim = condim
    if cement_bottom:
        low = idx[pack.position[:, 2] <= np.median(pack.position[:, 2])]
        q = np.hstack([pack.position[low], pack.quaternion[low]])
        builder.cement_grains(mjs, low, q)
    if sleep:
        mjs.option.enableflags |= SLEEP
    else:
        mjs.option.enableflags &= ~SLEEP
    return mjs.compile()


MAX_SLEEP_WARMUP = 1000
"""With sleeping on, warm-up steps continue (in chunks of 20) until every tree is asleep, at
most this many: a reloaded settled pack needs a few hundred steps below the sleep tolerance."""


def warmed_up(m: mujoco.MjModel, warmup: int) -> tuple[mujoco.MjData, int]:
    """A snapshot of the state after ``warmup`` steps from the settled poses (with sleeping
    on: until every tree sleeps, see MAX_SLEEP_WARMUP), and the steps it took."""
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    mujoco.mj_step(m, d, nstep=warmup)
    done = warmup
    while m.opt.enableflags & SLEEP and d.ntree_awake > 0 and done < MAX_SLEEP_WARMUP:
        mujoco.mj_step(m, d, nstep=20)
        done += 20
    return d, done


def time_pair(models: list[mujoco.MjModel], warmup: int, steps: int, repeats: int) -> list[dict]:
    """Median wall time per mj_step of each model, each from its own warmed-up snapshot; the
    models' repeats are interleaved (a, b, a, b, ...) so that a slow spell of a shared machine
    hits both alike."""
    snaps, warm = [], []
    for m in models:
        d, steps_done = warmed_up(m, warmup)
        snaps.append(d)
        warm.append(steps_done)
    work = [mujoco.MjData(m) for m in models]
    times: list[list[float]] = [[] for _ in models]
    walls: list[list[float]] = [[] for _ in models]
    for _ in range(repeats):
        for k, (m, snap, d) in enumerate(zip(models, snaps, work)):
            mujoco.mj_copyData(d, m, snap)
            t, c = time.perf_counter(), time.process_time()
            mujoco.mj_step(m, d, nstep=steps)
            times[k].append((time.process_time() - c) / steps)
            walls[k].append((time.perf_counter() - t) / steps)
    return [{"ms_per_step": 1e3 * float(np.median(ts)), "all_ms": [1e3 * x for x in ts],
             "wall_ms_per_step": 1e3 * float(np.median(ws)), "ncon": int(d.ncon),
             "nefc": int(d.nefc), "nv": int(m.nv), "nu": int(m.nu), "nbody": int(m.nbody),
             "awake_trees": int(d.ntree_awake), "ntree": int(m.ntree), "warmup_steps": w}
            for m, d, ts, ws, w in zip(models, work, times, walls, warm)]


PAIRS = [
    ("frictionless grains", "condim 3", dict(frictionless=True, condim=3), "condim 1", dict(frictionless=True, condim=1)),
    ("no shaking (sleep off)", "container body + idle servos", dict(shaker=True), "static container", dict()),
    ("no shaking (sleep on)", "container body + idle servos", dict(shaker=True, sleep=True), "static container",
     dict(sleep=True)),
    ("no lid", "parked lid", dict(lid=True), "no lid", dict()),
    ("cemented bottom half", "all grains live", dict(), "bottom half cemented", dict(cement_bottom=True)),
    ("sleeping", "sleep off", dict(), "sleep on", dict(sleep=True)),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--warmup", type=int, default=60, help="steps before the snapshot")
    ap.add_argument("--steps", type=int, default=40, help="timed steps per repeat")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cache", default="/tmp/particula_mj_scene_cost_{n}.h5")
    ap.add_argument("--json", default=str(Path(__file__).with_name("scene_cost.json")))
    args = ap.parse_args()
    pack, build_s = settled_pack(args.n, Path(args.cache.format(n=args.n)))
    print(f"settled pack: {pack.n} spheres, built in {build_s:.0f} s; timestep "
          f"{pack.provenance['solver']['timestep'] * 1e3:.2f} ms; {args.steps} steps x {args.repeats} repeats after "
          f"{args.warmup} warm-up steps\n")
    head = (f"{'saving':24} {'without (baseline)':30} {'ms/step':>8} {'with':24} {'ms/step':>8} {'ratio':>6}"
            f"  {'ncon':>11} {'nefc':>13} awake")
    print(head)
    print("-" * len(head))
    rows = []
    for saving, base_name, base_kw, opt_name, opt_kw in PAIRS:
        a, b = time_pair([variant_model(pack, **base_kw), variant_model(pack, **opt_kw)], args.warmup, args.steps,
                         args.repeats)
        ratio = b["ms_per_step"] / a["ms_per_step"]
        rows.append({"saving": saving, "baseline": base_name, "with": opt_name, "baseline_stats": a, "with_stats": b,
                     "ratio": ratio})
        print(f"{saving:24} {base_name:30} {a['ms_per_step']:8.2f} {opt_name:24} {b['ms_per_step']:8.2f} {ratio:6.2f}"
              f"  {a['ncon']:5d}/{b['ncon']:5d} {a['nefc']:6d}/{b['nefc']:6d} {a['awake_trees']}/{b['awake_trees']}",
              flush=True)
    out = {"n": pack.n, "build_s": build_s, "steps": args.steps, "repeats": args.repeats, "warmup": args.warmup,
           "timestep": pack.provenance["solver"]["timestep"], "rows": rows}
    Path(args.json).write_text(json.dumps(out, indent=1))
    print(f"\nwrote {args.json}")


if __name__ == "__main__":
    main()
