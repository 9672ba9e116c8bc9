"""What the re-open replay repairs after burial freezing: grain displacement by height (issue 16).

Builds the loose pour of ``pour.py`` (N spheres or Perlin grains, 'balanced', one MuJoCo
thread) and records every grain's centroid when the pour's frozen grains are thawed
(:meth:`Simulation.thaw`) and when the re-open replay (:func:`settle_for_reopening`) has
ended, with the grains that were frozen. Both are recorded by wrapping those two functions
for the run; nothing else changes. The pack's state after the replay is where its last round
started, so the displacement is what the replay's earlier (repair) round moved.

Prints, per band of centroid height (mean diameters above the floor) and for the frozen and
never-frozen grains: the grains, the median and 5th percentile of the vertical displacement
and the 95th percentile of the horizontal one, all over the grain's diameter; and the replay's
phase times. A bed compressed under the load it took on while frozen sinks more the higher it
lies (the displacement adds up over the contacts below); grains that slide give a tail.

    python benchmarks/thaw_settling.py --n 2000 --shape sphere --seed 3 --json thaw_settling.jsonl
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from particula_mj.sim import burial, protocol
from particula_mj.sim.cpu import FROZEN, Simulation
from pour import layer_total, pour_spec


def record_run(n: int, shape: str, seed: int, freeze_depth: float | None) -> dict:
    """Build the pack with the thaw and the replay recorded; returns (k,) arrays and times."""
    seen: dict = {}
    thaw, replay = Simulation.thaw, protocol.settle_for_reopening

    def recorded_thaw(sim: Simulation) -> None:
        seen.setdefault("frozen", np.flatnonzero(sim.status == FROZEN))
        thaw(sim)

    def recorded_replay(sim: Simulation, rounds: int) -> dict:
        live = sim.live()
        seen["ids"], seen["before"] = live, sim.qpos(live)[:, :3].copy()
        out = replay(sim, rounds)
        seen["after"] = sim.qpos(live)[:, :3].copy()
        return out

    Simulation.thaw, protocol.settle_for_reopening = recorded_thaw, recorded_replay
    try:
        t, c = time.perf_counter(), time.process_time()
        pack = protocol.build_pack(pour_spec(n, shape, seed, freeze_depth=freeze_depth, threads=1))
        wall, cpu = time.perf_counter() - t, time.process_time() - c
    finally:
        Simulation.thaw, protocol.settle_for_reopening = thaw, replay
    d, prov = pack.scale[seen["ids"]], pack.provenance
    return {"ids": seen["ids"], "frozen": np.isin(seen["ids"], seen.get("frozen", [])),
            "z_d": seen["before"][:, 2] / d, "shift_d": (seen["after"] - seen["before"]) / d[:, None],
            "wall_s": wall, "cpu_s": cpu, "steps": prov["steps"], "simulated_s": prov["simulated_time"],
            "freeze_events": layer_total(prov, "freeze_events"), "phase_wall_s": prov["wall_time"],
            "reopen": prov["reopen"]}


def bands(run: dict, width: float) -> list[dict]:
    """Rows per height band and frozen / never frozen (see the module docstring)."""
    rows = []
    top = float(run["z_d"].max())
    for lo in np.arange(0.0, top + width, width):
        inside = (run["z_d"] >= lo) & (run["z_d"] < lo + width)
        for label, which in (("frozen", run["frozen"]), ("live", ~run["frozen"])):
            sel = inside & which
            if sel.sum() == 0:
                continue
            dz, dxy = run["shift_d"][sel, 2], np.linalg.norm(run["shift_d"][sel, :2], axis=1)
            rows.append({"z_lo_d": float(lo), "z_hi_d": float(lo + width), "grains": label, "count": int(sel.sum()),
                         "dz_median_d": float(np.median(dz)), "dz_p05_d": float(np.percentile(dz, 5)),
                         "dxy_p95_d": float(np.percentile(dxy, 95))})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--shape", default="sphere", choices=["sphere", "perlin"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--freeze-depth", type=float, default=None, help="default: the spec's (4 d); 0 = off")
    ap.add_argument("--speed-share", type=float, default=None,
                    help="freeze only grains slower than this share of the settle speed (burial.SPEED_SHARE)")
    ap.add_argument("--band", type=float, default=1.0, help="height band, mean diameters")
    ap.add_argument("--json", help="append a row (JSON lines) to this file")
    args = ap.parse_args()
    if args.speed_share is not None:
        burial.SPEED_SHARE = args.speed_share
    run = record_run(args.n, args.shape, args.seed, args.freeze_depth)
    rows = bands(run, args.band)
    ro = run["reopen"]
    print(f"{args.shape} N={args.n} seed={args.seed} freeze_depth={args.freeze_depth} "
          f"speed_share={burial.SPEED_SHARE}: {run['frozen'].sum()} "
          f"frozen at the thaw ({run['freeze_events']} freezes); wall {run['wall_s']:.1f} s, "
          f"CPU {run['cpu_s']:.1f} s, {run['steps']} steps, {run['simulated_s']:.3f} s simulated; wall by phase: "
          + ", ".join(f"{k} {v:.1f}" for k, v in run["phase_wall_s"].items())
          + f"; replay {ro['rounds']} rounds, {ro['time']:.3f} s simulated, at rest {ro['at_rest']}")
    print(f"{'z/d':>9} {'grains':>6} {'count':>5} {'dz med/d':>9} {'dz p05/d':>9} {'dxy p95/d':>9}")
    for r in rows:
        print(f"{r['z_lo_d']:4.0f}-{r['z_hi_d']:<4.0f} {r['grains']:>6} {r['count']:5d} {r['dz_median_d']:9.4f} "
              f"{r['dz_p05_d']:9.4f} {r['dxy_p95_d']:9.4f}")
    if args.json:
        with open(args.json, "a") as f:
            f.write(json.dumps({"n": args.n, "shape": args.shape, "seed": args.seed, "freeze_depth": args.freeze_depth,
                                "speed_share": burial.SPEED_SHARE, "frozen": int(run["frozen"].sum()), "wall_s": run["wall_s"],
                                **{k: run[k] for k in ("cpu_s", "steps", "simulated_s", "freeze_events")},
                                "phase_wall_s": run["phase_wall_s"], "reopen": ro, "bands": rows}) + "\n")


if __name__ == "__main__":
    main()
