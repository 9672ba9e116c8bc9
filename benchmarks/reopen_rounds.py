"""What each round of the re-open replay does, tick by tick, and what its rounds cost.

Builds packs (``pour.py``'s loose pours of spheres or Perlin grains, or the GPU study's
frictionless dense pack, ``dense_study.paper_spec``) with the replay of
:mod:`particula_mj.sim.settled_model` replaced by an instrumented one that runs every round
to its end (the last round: ``REOPEN_TIME``, or until every grain sleeps, no early stop on
failure unless ``--stop-last-round``; a round before it as the package runs it: once it has
failed and run ``SLEEPING_REPAIR_TIME``, a repair with sleeping off until the settle rule says
at rest, then sleeping on until every grain sleeps, or with ``--sleep-on-repair`` as it was
run until the twentieth session, sleeping on throughout; ``--damp-repair`` damps a failed first round from its first failing
tick, to see whether a damped repair ends sooner; ``--refreeze-after S`` thaws a loose pour's frozen bed, steps it S s, freezes again
the grains buried and at rest, settles the rest and thaws, before the replay) and records
after every tick the worst grain's displacement from the round's start (in diameters), the
fastest grain's speed (m/s) and the awake grains. Per round it prints the
first tick at which some grain is beyond ``REOPEN_TOLERANCE``, where the round ended and
its wall time; per seed, the verdict the package's replay reaches (passes in round 1,
passes in round 2, fails). The pack goes on from the state the package's replay would
leave. JSON lines in ``--out``.

    python benchmarks/reopen_rounds.py --scene pour-sphere --n 300 --seeds 0 1 2 3 4 5 --out /tmp/r.jsonl
    python benchmarks/reopen_rounds.py --scene paper --n 500 --amplitude 0.3 --seeds 4221558276 179940959 --out /tmp/p.jsonl
    python benchmarks/reopen_rounds.py --scene pour-sphere --n 5000 --seeds 0 2 --damp-repair --stop-last-round --out /tmp/d.jsonl
    python benchmarks/reopen_rounds.py --scene shake-example --n 400 --seeds 0 1 --out /tmp/s.jsonl
    python benchmarks/reopen_rounds.py --scene pour-sphere --n 5000 --seeds 0 --stop-last-round --sleep-on-repair --out /tmp/o.jsonl
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent / "gpu"))

from pour import pour_spec  # noqa: E402

from particula_mj import spec as S  # noqa: E402
from particula_mj.sim import protocol, settled_model  # noqa: E402
from particula_mj.sim.burial import buried_at_rest  # noqa: E402
from particula_mj.sim.cpu import FROZEN, Simulation  # noqa: E402
from particula_mj.sim.settle import RestTest, set_sleep, settle, tick_steps  # noqa: E402


def scene_spec(scene: str, n: int, seed: int, amplitude: float, kind: str, friction: float = 0.5,
               protocol: str = "loose") -> S.PackSpec:
    """The pack to build: a pour of ``pour.py`` (its protocol and friction as given), the
    study's dense frictionless pack, or Particula's *Shake* example made frictionless with
    amplitude-0 grains (the issue's case; ``n`` grains)."""
    if scene == "shake-example":    # Particula's Parameters_05_Shake.txt, frictionless, amplitude 0
        from examples import example_spec

        from particula_mj.examples import examples_dir

        return example_spec(str(examples_dir() / "Parameters_05_Shake.txt"), n, seed, None, 0.0, 0.0, 1)
    if scene == "paper":
        from dense_study import paper_spec

        spec = paper_spec(kind, amplitude, n, preset="balanced")
        return S.replace(spec, seed=seed, solver=S.replace(spec.solver, threads=1))
    return pour_spec(n, scene.removeprefix("pour-"), seed=seed, threads=1, friction=friction, protocol=protocol)


def run_round(sim, k: int, stop_on_failure: bool, damp_on_failure: bool, frozen: set,
              repair: bool = False) -> tuple[dict, tuple]:
    """Round ``k + 1`` of the replay over the live grains, from rest, every grain awake, until
    ``REOPEN_TIME`` or every grain sleeps (or its first failing tick, ``stop_on_failure``;
    damped from that tick on, ``damp_on_failure``); with ``repair`` (a round before the last,
    as the package runs it) a round that has failed and is still going after
    ``SLEEPING_REPAIR_TIME`` goes on with sleeping off until the settle rule says at rest
    (``SETTLE_CHECKS`` ticks in a row below the settle speed; under a lid, the rest of the
    second), then with sleeping on until every grain sleeps. Returns its record (with the 10 grains that
    moved most: index, displacement in d, height m, whether the pour had frozen it) and the
    state it started from (qpos, act, ctrl)."""
    m, d = sim.model, sim.data
    live = sim.live()
    diameter = sim.pop.diameter[live]
    trees = m.body_treeid[sim.body[live]]
    start = (d.qpos.copy(), d.act.copy(), d.ctrl.copy())
    d.qvel[:] = 0.0
    d.qacc_warmstart[:] = 0.0
    settled_model._wake_all(m, d)
    p0 = sim.qpos(live)[:, :3].copy()
    t0, w0 = d.time, time.perf_counter()
    ticks = []
    rest = RestTest(tick_steps(sim.opts) * sim.opts.timestep)
    until_rest = not settled_model.has_lid(m)
    phase, judged_failed = settled_model.JUDGE, False
    while d.time - t0 < settled_model.REOPEN_TIME - 0.5 * m.opt.timestep:
        sim.step(tick_steps(sim.opts))
        disp = np.linalg.norm(sim.qpos(live)[:, :3] - p0, axis=1) / diameter
        speed = np.linalg.norm(sim.qvel(live)[:, :3], axis=1)
        ticks.append((float(d.time - t0), float(disp.max()), float(speed.max()), int(d.tree_awake[trees].sum())))
        failed = disp.max() > settled_model.REOPEN_TOLERANCE
        if damp_on_failure and sim.damping_tau is None and failed:
            sim.set_damping(sim.opts.quench_tau)
        if phase == settled_model.REPAIR:
            if until_rest and rest.update(sim)[0]:
                phase = settled_model.DOZE
                set_sleep(sim, True)
            continue
        if (stop_on_failure and failed) or not d.tree_awake[trees].any():
            break
        judged_failed = judged_failed or failed
        if (repair and judged_failed and phase == settled_model.JUDGE
                and d.time - t0 >= settled_model.SLEEPING_REPAIR_TIME - 0.5 * m.opt.timestep):
            phase = settled_model.REPAIR
            set_sleep(sim, False)
    sim.set_damping(None)
    set_sleep(sim, True)
    over = [t for t, disp, _, _ in ticks if disp > settled_model.REOPEN_TOLERANCE]
    top = np.argsort(disp)[::-1][:10]
    movers = [(int(live[i]), float(disp[i]), float(p0[i, 2]), int(live[i]) in frozen) for i in top]
    record = {"round": k + 1, "grains": len(live), "wall_s": time.perf_counter() - w0, "time": ticks[-1][0],
              "end_disp_d": ticks[-1][1], "max_disp_d": max(t[1] for t in ticks),
              "first_over": over[0] if over else None, "all_asleep": ticks[-1][3] == 0,
              "passes": ticks[-1][1] <= settled_model.REOPEN_TOLERANCE, "movers": movers, "ticks": ticks}
    return record, start


def instrumented_replay(rounds: int, log: list, damp_repair: bool = False, stop_last: bool = False,
                        frozen: set | None = None, thaw=None, sleep_on_repair: bool = False):
    """A stand-in for ``settle_for_reopening`` that runs ``rounds`` full rounds, appending to
    ``log`` one dict a round, then leaves the state the package's replay would (the start of
    the first passing round, else of the last round) and returns the package's verdict. With
    ``damp_repair``, a round that is not the last is damped (the quench's time constant) from
    its first tick with a grain beyond the tolerance to its end: its verdict is known, and
    the rest of it is a repair whose end only needs to be at rest. With ``stop_last``, the last
    round stops at its first failing tick, as the package's does. With ``thaw`` (the real
    ``Simulation.thaw``, which the protocol's own call then skips), the grains the pour froze
    stay frozen in the first round and are thawed for the others, whose verdict alone counts:
    a repair of the surface grains only, judged on the whole pack."""

    def replay(sim, _rounds_the_package_would_run: int) -> dict:
        starts, t_start = [], sim.data.time
        for k in range(rounds):
            if k == 1 and thaw is not None:
                thaw(sim)
            record, start = run_round(sim, k, stop_last and k == rounds - 1, damp_repair and k < rounds - 1,
                                      frozen or set(), k < rounds - 1 and not sleep_on_repair)
            log.append(record)
            starts.append(start)
        judged = log[1:] if thaw is not None else log
        verdict = next((r for r in judged if r["passes"]), None)
        d = sim.data
        chosen = starts[verdict["round"] - 1] if verdict else starts[-1]
        d.qpos[:], d.act[:], d.ctrl[:] = chosen
        d.qvel[:] = 0.0
        settled_model._wake_all(sim.model, d)
        return {"rounds": verdict["round"] if verdict else rounds, "at_rest": verdict is not None,
                "max_displacement_d": (verdict or log[-1])["end_disp_d"], "time": float(d.time - t_start)}

    return replay


def thaw_load_refreeze(sim, thaw, load_time: float) -> dict:
    """Thaw the pour's frozen bed, let it take the full pile's load for ``load_time`` s (every
    grain live, sleeping off), freeze again the grains buried and at rest by the pour's rule
    (one check), settle the live ones (sleeping off, the settle rule, at most 1 s), thaw."""
    w0, t0 = time.perf_counter(), sim.data.time
    thaw(sim)
    set_sleep(sim, False)
    sim.step(max(1, int(round(load_time / sim.opts.timestep))))
    again = buried_at_rest(sim, sim.opts.freeze_depth)
    if len(again):
        sim.freeze(again)
    w1, t1 = time.perf_counter(), sim.data.time
    out = settle(sim, 0.0, 1.0, "refreeze", on_tick=lambda s: set_sleep(s, False))
    w2 = time.perf_counter()
    thaw(sim)
    set_sleep(sim, True)
    return {"refrozen": len(again), "load_wall_s": w1 - w0, "settle_wall_s": w2 - w1, "settle_time": out.time,
            "settled": out.at_rest, "wall_s": time.perf_counter() - w0, "time": sim.data.time - t0,
            "load_time": t1 - t0}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", choices=("pour-sphere", "pour-perlin", "paper", "shake-example"), default="pour-sphere")
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--amplitude", type=float, default=0.3, help="paper scene: Perlin amplitude")
    ap.add_argument("--kind", choices=("monodisperse", "lognormal"), default="monodisperse")
    ap.add_argument("--friction", type=float, default=0.5, help="pour scenes: grains' and walls' friction")
    ap.add_argument("--protocol", choices=("loose", "dense", "compacted"), default="loose",
                    help="pour scenes (compacted: the default lid, 1000 Pa)")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--damp-repair", action="store_true",
                    help="damp a round that is not the last from its first failing tick on")
    ap.add_argument("--repair-before-thaw", action="store_true",
                    help="loose pours: keep the grains the pour froze frozen in the first round, thaw them for the "
                         "rest (needs --rounds >= 2)")
    ap.add_argument("--sleep-on-repair", action="store_true",
                    help="run the rounds before the last as the package did until the twentieth session: sleeping "
                         "on, ending once every grain sleeps (default: sleeping off, ending by the settle rule)")
    ap.add_argument("--refreeze-after", type=float, default=None,
                    help="loose pours: at the thaw, step this many s with every grain live, refreeze the buried grains "
                         "at rest, settle the rest, then thaw")
    ap.add_argument("--stop-last-round", action="store_true",
                    help="stop the last round at its first failing tick, as the package does (default: run it out)")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if args.n < 1:
        ap.error(f"--n {args.n}: must be at least 1")
    if args.rounds < (2 if args.repair_before_thaw else 1):
        ap.error(f"--rounds {args.rounds}: must be at least {2 if args.repair_before_thaw else 1}"
                 f"{' with --repair-before-thaw' if args.repair_before_thaw else ''}")
    if args.refreeze_after is not None and args.refreeze_after <= 0:
        ap.error(f"--refreeze-after {args.refreeze_after}: must be > 0 s")
    if args.refreeze_after is not None and args.repair_before_thaw:
        ap.error("--refreeze-after and --repair-before-thaw: choose one")
    real = protocol.settle_for_reopening
    for seed in args.seeds:
        log: list = []
        frozen: set = set()
        real_thaw = Simulation.thaw

        refreeze: dict = {}

        def recording_thaw(sim) -> None:
            """The protocol's thaw: note the frozen grains; thaw unless the replay will (with
            ``--refreeze-after``: thaw, load, refreeze, settle, thaw)."""
            frozen.update(np.flatnonzero(sim.status == FROZEN).tolist())
            if args.refreeze_after is not None and frozen:
                refreeze.update(thaw_load_refreeze(sim, real_thaw, args.refreeze_after))
            elif not args.repair_before_thaw:
                real_thaw(sim)

        protocol.settle_for_reopening = instrumented_replay(
            args.rounds, log, args.damp_repair, args.stop_last_round, frozen,
            real_thaw if args.repair_before_thaw else None, args.sleep_on_repair)
        Simulation.thaw = recording_thaw
        t = time.perf_counter()
        try:
            pack = protocol.build_pack(scene_spec(args.scene, args.n, seed, args.amplitude, args.kind,
                                                  args.friction, args.protocol))
        finally:
            protocol.settle_for_reopening = real
            Simulation.thaw = real_thaw
        wall = pack.provenance["wall_time"]
        row = {"scene": args.scene, "n": args.n, "seed": seed, "amplitude": args.amplitude, "kind": args.kind,
               "friction": args.friction, "protocol": args.protocol, "damp_repair": args.damp_repair,
               "stop_last_round": args.stop_last_round, "sleep_on_repair": args.sleep_on_repair,
               "refreeze_after": args.refreeze_after, "refreeze": refreeze,
               "repair_before_thaw": args.repair_before_thaw, "frozen": len(frozen),
               "wall_s": time.perf_counter() - t, "reopen_wall_s": wall["reopen"], "phase_wall_s": wall,
               "verdict": pack.provenance["reopen"], "rounds": log}
        with open(args.out, "a") as f:
            f.write(json.dumps(row) + "\n")
        for r in log:
            print(f"seed {seed} round {r['round']}: ran {r['time']:.3f} s ({r['wall_s']:.1f} s wall), "
                  f"end {r['end_disp_d']:.4f} d, max {r['max_disp_d']:.4f} d, first over the tolerance at "
                  f"{r['first_over']}, all asleep {r['all_asleep']}", flush=True)
        v = row["verdict"]
        if refreeze:
            print(f"seed {seed} refreeze: {refreeze}", flush=True)
        print(f"seed {seed}: {'passes in round %d' % v['rounds'] if v['at_rest'] else 'fails'}; "
              f"replay {wall['reopen']:.1f} s of {wall['total']:.1f} s wall", flush=True)


if __name__ == "__main__":
    main()
