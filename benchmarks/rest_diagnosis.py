"""Which grains keep a rest phase from ending (issue 16): a record of every settle tick.

Builds realization ``K`` of a validation case (``benchmarks/validation.py``, size ``small``)
on backend 'cpu' and, at every tick of every rest phase (``sim.settle``), records the grain
with the fastest mean speed (net displacement / the rest rule's interval; with
``--tick-rule``, over one tick as before the ninth session, also once damped) and the grain
that is fastest now: id, diameter, position, contact count, deepest contact, and how many
grains' mean speeds exceed the settle speed. Writes one JSON file: per phase its settle speed,
whether it rested, and its last ``--keep`` ticks.

    python benchmarks/rest_diagnosis.py perlin_lognormal_0 2 --tick-rule \
        --out benchmarks/issue16/rest_diagnosis_perlin_lognormal_0_k2.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import validation  # noqa: E402
from particula_mj.sim import settle  # noqa: E402
from particula_mj.sim.rest import MeanSpeedWindow  # noqa: E402


def grain_contacts(sim, grain: int) -> tuple[int, float]:
    """Contacts of one grain now and its deepest penetration, m."""
    d, m = sim.data, sim.model
    c = d.contact
    bodies = np.array([m.geom_bodyid[c.geom1[:d.ncon]], m.geom_bodyid[c.geom2[:d.ncon]]])
    mine = (bodies == sim.body[grain]).any(0)
    depth = -c.dist[:d.ncon][mine]
    return int(mine.sum()), float(depth.max()) if len(depth) else 0.0


def recording_loop(phases: list, keep: int):
    """A settle loop that records each tick (wraps ``settle._settle_loop``)."""
    inner = settle._settle_loop

    def loop(sim, min_time, max_time, label, progress, on_tick, after_tick, still, quench_after):
        ticks = []
        window = MeanSpeedWindow(settle.tick_steps(sim.opts) * sim.opts.timestep)   # this record's own

        def record(s):
            if after_tick is not None:
                after_tick(s)
            live = s.live()
            pos = s.qpos(live)[:, :3]
            if s.damping_tau is not None:                # damped: the loop's interval (0 with --tick-rule)
                window.window = settle.QUENCHED_WINDOW_SECONDS
            window.update(live, pos, s.data.time)
            past = window.reference                    # the check it compared with
            if past is None or len(past[0]) != len(live) or np.any(past[0] != live):
                return
            mean = np.linalg.norm(pos - past[1], axis=1) / (s.data.time - past[2])
            speed = s.speeds(live)
            i, j = int(np.argmax(mean)), int(np.argmax(speed))
            ncon, depth = grain_contacts(s, int(live[i]))
            ticks.append(dict(
                t=s.data.time, damped=s.damping_tau is not None, mean_speed=float(mean[i]), mean_grain=int(live[i]),
                mean_grain_d=float(s.pop.diameter[live[i]]), mean_grain_pos=[float(x) for x in pos[i]],
                mean_grain_contacts=ncon, mean_grain_depth=depth, fastest=float(speed[j]),
                fastest_grain=int(live[j]), fastest_grain_d=float(s.pop.diameter[live[j]]),
                grains_above=int((mean > s.opts.settle_speed).sum())))

        out = inner(sim, min_time, max_time, label, progress, on_tick, record, still, quench_after)
        phases.append(dict(label=label, at_rest=out.at_rest, time=out.time, settle_speed=sim.opts.settle_speed,
                           quenched_after=out.quenched_after, d_min=float(sim.pop.diameter.min()),
                           d_mean=float(sim.pop.diameter.mean()), ticks=ticks[-keep:]))
        return out

    return loop


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", choices=sorted(validation.CASES))
    ap.add_argument("k", type=int, help="realization")
    ap.add_argument("--tick-rule", action="store_true", help="mean speed over one tick also once damped")
    ap.add_argument("--keep", type=int, default=400, help="ticks kept per phase (the last ones)")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    for name, low in (("k", 0), ("keep", 1)):
        if getattr(args, name) < low:
            ap.exit(2, f"{name} = {getattr(args, name)}: must be >= {low}\n")
    if args.tick_rule:
        settle.QUENCHED_WINDOW_SECONDS = 0.0          # the window never grows past one tick
    phases: list = []
    settle._settle_loop = recording_loop(phases, args.keep)
    row = validation.run_job(args.case, "small", args.k)
    tmp = args.out.with_suffix(".part")
    tmp.write_text(json.dumps(dict(row=row, tick_rule=args.tick_rule, phases=phases)))
    tmp.replace(args.out)
    print(validation._brief(row))
    for p in phases:
        t = p["ticks"]
        grains = sorted({x["mean_grain"] for x in t})
        print(f"{p['label']}: {'at rest' if p['at_rest'] else 'NOT at rest'} after {p['time']:.2f} s, settle speed "
              f"{p['settle_speed']:.3g} m/s; last {len(t)} ticks: fastest-mean grains {grains[:8]}")


if __name__ == "__main__":
    main()
