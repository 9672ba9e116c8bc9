"""What the CPU pack's re-open replay does to a pack: the pack before and after it.

Backend 'cpu' ends every pack with :func:`particula_mj.sim.settled_model.settle_for_reopening`
(rounds of up to 1 s simulated from rest, every grain awake, no quench: one round for these
frictionless shaken packs since ``settled_model.reopen_rounds``, two before); backend 'mjx'
does not. This builds realizations of the GPU study's spec (``benchmarks/gpu/dense_study.py``'s
``paper_spec``, the study's seeds) on backend 'cpu' and summarises each pack twice, as the
study does (interior band ``WALL_BAND``): at the state the replay started from and at the
state it left (the pack ``build_pack`` returns). JSON lines in ``--out`` (resumable by seed).

    python benchmarks/reopen_effect.py --kind lognormal --grains 2500 --amplitude 1.0 \\
        --realizations 2 --jobs 2 --out benchmarks/issue16/reopen_effect_lognormal_2500_a1.0.jsonl
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "gpu"))

from cpu_twin import build_pending, unit_arguments, unit_spec  # noqa: E402
from dense_study import ci95, summarize_pack  # noqa: E402


def before_and_after(spec, save_dir: Path | None = None) -> dict:
    """Build one pack (worker), keeping the state the re-open replay started from; with
    ``save_dir``, the pack (after the replay) is saved there as ``seed_<seed>.h5``."""
    from particula_mj.sim import protocol
    from particula_mj.sim.assemble import SUPPORT_GAP, check_pack, grains_without_contact
    from particula_mj.sim.cpu import RELEASED

    start = {}
    real = protocol.settle_for_reopening

    def recording(sim, rounds):
        contacts = sim.contacts()
        alone = grains_without_contact(contacts, sim.status == RELEASED)
        gap = dict(zip(alone.tolist(), sim.gaps(alone, 2 * SUPPORT_GAP * sim.pop.diameter.max())))
        start.update(poses=sim.poses().copy(), contacts=contacts, alone=alone, time=float(sim.data.time),
                     radius=sim.pop.radius.copy(), speed=_all_speeds(sim),
                     gaps=lambda idx, cap: np.array([gap[i] for i in idx]))
        return real(sim, rounds)

    protocol.settle_for_reopening = recording
    t, c = time.perf_counter(), time.process_time()
    try:
        after = protocol.build_pack(spec)
    except Exception as e:  # noqa: BLE001 - reported as a failed realization
        return {"seed": spec.seed, "status": type(e).__name__, "failure": str(e)[:300]}
    finally:
        protocol.settle_for_reopening = real
    if save_dir is not None:
        after.save(Path(save_dir) / f"seed_{spec.seed}.h5")
    cost = {"wall_s": time.perf_counter() - t, "cpu_s": time.process_time() - c}
    p = start["poses"]
    before = replace(after, position=p[:, :3].copy(), quaternion=p[:, 3:].copy(), contacts=start["contacts"],
                     provenance=dict(after.provenance))
    before.provenance.update(check_pack(before, start["radius"], start["gaps"]))
    row = {"seed": spec.seed, "status": "ok", **cost, "sim_time": after.provenance.get("simulated_time"),
           "replay_start_time": start["time"], "reopen": after.provenance.get("reopen"),
           "before": summarize_pack(before), "after": summarize_pack(after)}
    moved = ((after.position - before.position) ** 2).sum(axis=1) ** 0.5 / after.scale
    row["touching_nothing"] = _touching_nothing(after, start)
    row["moved_d"] = {"median": float(sorted(moved)[len(moved) // 2]), "max": float(moved.max()),
                      "over_0.05": int((moved > 0.05).sum())}
    return row


def _all_speeds(sim) -> np.ndarray:
    """(n,) linear speed of every grain at this moment, m/s (0 for grains not live)."""
    out = np.zeros(sim.pop.n)
    live = sim.live()
    out[live] = sim.speeds(live)
    return out


def _touching_nothing(pack, start: dict) -> dict:
    """The grains that touch nothing when the replay starts: how many, their sizes and speeds
    against all grains'."""
    alone = start["alone"]
    d = pack.scale / np.median(pack.scale)
    v = start["speed"]
    q = lambda x: [float(y) for y in np.quantile(x, [0.1, 0.5, 0.9])] if len(x) else []  # noqa: E731
    return {"n": int(len(alone)), "diameter_over_median_q10_50_90": q(d[alone]),
            "all_diameter_over_median_q10_50_90": q(d), "speed_q10_50_90": q(v[alone]), "all_speed_q10_50_90": q(v),
            "smallest_fifth": int((d[alone] <= np.quantile(d, 0.2)).sum())}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    unit_arguments(ap, amplitude=1.0, grains=2500, realizations=2, kind="lognormal")
    args = ap.parse_args(argv)

    from particula_mj.errors import SpecError

    try:
        spec = unit_spec(args)
    except SpecError as e:
        ap.exit(2, f"reopen_effect: {e}\n")
    for row in build_pending(args, spec, before_and_after):
        if row["status"] != "ok":
            print(f"seed {row['seed']}: {row['status']} {row['failure']}", flush=True)
            continue
        b, a = row["before"], row["after"]
        print(f"seed {row['seed']}: porosity {b['porosity_interior']:.4f} -> {a['porosity_interior']:.4f}, "
              f"unsupported {b['unsupported']} -> {a['unsupported']}, coordination {b['coordination']:.2f} -> "
              f"{a['coordination']:.2f}; replay {row['reopen']}; CPU {row['cpu_s']:.0f} s", flush=True)
    rows = [json.loads(line) for line in args.out.read_text().splitlines() if line.strip()]
    ok = [r for r in rows if r["status"] == "ok"]
    for when in ("before", "after"):
        m, h, n = ci95([r[when]["porosity_interior"] for r in ok])
        print(f"{when} the replay: {n} packs, interior porosity {m:.4f} +- {h:.4f}")
    m, h, n = ci95([r["after"]["porosity_interior"] - r["before"]["porosity_interior"] for r in ok])
    print(f"after - before, paired: {m:+.4f} +- {h:.4f}")


if __name__ == "__main__":
    main()
