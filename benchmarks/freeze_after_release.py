"""Burial freezing only once a layer's grains are all released: does the re-open replay's
repair shrink? (issue 16)

The frozen bed of a pour resumes its creep when it is thawed under the pile that grew on it
(``thaw_settling.py``). Here the package's :class:`~particula_mj.sim.burial.BurialFreezer` is
gated for the run so that it freezes nothing while grains of the layer are still parked
(mode ``after``), against the package as it is (``now``) and freezing off (``off``). Loose
pours of ``pour.py`` ('balanced', one MuJoCo thread), seeds given, modes in turn per seed.
Prints and appends (JSON lines) per pack: CPU s, steps, grains frozen, interior porosity,
coordination, the re-open replay's rounds, simulated s and verdict, and its wall s.

    python benchmarks/freeze_after_release.py --n 2000 --seeds 0 1 2 3 4 --modes after now off --json far.jsonl
"""

from __future__ import annotations

import argparse
import json

from accuracy_cost import measure
from particula_mj.sim import burial
from particula_mj.sim.cpu import PARKED
from pour import layer_total, pour_spec, replay_verdict


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--shape", default="sphere", choices=["sphere", "perlin"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--modes", nargs="+", default=["after", "now", "off"], choices=["after", "now", "off"])
    ap.add_argument("--json", help="append the rows (JSON lines) to this file")
    args = ap.parse_args()
    freeze, state = burial.BurialFreezer.__call__, {"mode": "now"}

    def gated(self, sim) -> None:
        if state["mode"] == "after" and (sim.status == PARKED).any():
            return
        freeze(self, sim)

    def extra(pack) -> dict:
        prov = pack.provenance
        return {"replay": replay_verdict(prov), "frozen": layer_total(prov, "frozen"),
                "phases": {k: round(v, 1) for k, v in prov["wall_time"].items()}}

    burial.BurialFreezer.__call__ = gated
    try:
        for seed in args.seeds:
            for mode in args.modes:
                state["mode"] = mode
                spec = pour_spec(args.n, args.shape, seed, threads=1, freeze_depth=0.0 if mode == "off" else None)
                row = measure(spec, 2.0, extra)
                row.pop("solver", None)
                row.update(n=args.n, shape=args.shape, seed=seed, mode=mode)
                if args.json:
                    with open(args.json, "a") as f:
                        f.write(json.dumps(row) + "\n")
                print(seed, mode, round(row["cpu_s"], 1), row.get("steps"), row.get("frozen"),
                      round(row.get("porosity_interior", float("nan")), 4), round(row.get("coordination", float("nan")), 3),
                      row.get("replay"), row.get("phases", {}).get("reopen"), flush=True)
    finally:
        burial.BurialFreezer.__call__ = freeze


if __name__ == "__main__":
    main()
