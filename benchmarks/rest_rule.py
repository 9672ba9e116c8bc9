"""What the rest rule (``sim/rest.py``: fastest grain, or its mean speed over a check) does (issue 16).

Builds packs on backend 'cpu' and prints, per run: CPU and wall s, simulated s, whether it
came to rest (or the failure's line), interior porosity, deepest contact / d_min, and the last
rest phase's fastest grain and fastest mean speed against the settle speed (a fastest grain
above the settle speed at the end means the mean speed decided the rest). Cases:

  frictional  the default spec (friction 0.5, spheres) at ``--n`` grains, ``--protocol``; with
              ``--shape perlin`` its grains are Perlin grains of ``--amplitude`` (32 shapes);
  paper       the paper's frictionless Perlin pack (``gpu/dense_study.py`` ``paper_spec``:
              ``--kind`` monodisperse or log-normal (std/mean 0.5, 0.3-3 mean diameters),
              ``--amplitude``, dense, ``--preset``).

To compare with the rule before this change, run the same command from a checkout of the
earlier commit; rows are tagged with ``--label``. JSON lines in ``--json`` (resumable).

    python benchmarks/rest_rule.py --case paper --n 500 --amplitude 0.3 --preset balanced --seeds 0 1 2
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from accuracy_cost import measure  # noqa: E402
from particula_mj import spec as S  # noqa: E402


def case_spec(case: str, n: int, seed: int, protocol: str, amplitude: float, preset: str,
              shape: str = "sphere", kind: str = "monodisperse") -> tuple[S.PackSpec, float]:
    """The spec and its interior band (mean diameters)."""
    if case == "paper":
        sys.path.insert(0, str(Path(__file__).resolve().parent / "gpu"))
        from dense_study import WALL_BAND, paper_spec

        spec = paper_spec(kind, amplitude, n, preset=preset)
        return S.replace(spec, seed=seed, solver=S.replace(spec.solver, threads=1)), WALL_BAND
    layers = S.PackSpec().layers
    if shape == "perlin":
        grain = S.GrainShape(kind="perlin", amplitude=amplitude, unique_shapes=32)
        layers = (S.replace(layers[0], groups=(S.replace(layers[0].groups[0], shape=grain),)),)
    return S.PackSpec(grain_count=n, seed=seed, protocol=protocol, layers=layers,
                      solver=S.SolverSettings(preset=preset, threads=1)), 1.5


def last_rest(pack) -> dict:
    """The last rest phase of a pack (settling after shaking if it was shaken, else its last
    layer's rest): simulated s, fastest grain and fastest mean speed at its end (m/s), when
    it was damped (s; None: never)."""
    phases = []
    for lay in pack.provenance["layers"]:
        phases += [lay] if "kinetic_energy" in lay else []
        phases += [lay[k]["settle"] for k in ("shake", "protocol_shake") if k in lay]
    rest = phases[-1]
    return {"rest_time": rest["time"], "rest_max_speed": rest["max_speed"], "rest_mean_speed": rest.get("mean_speed"),
            "quenched_after": rest.get("quenched_after")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="frictional", choices=("frictional", "paper"))
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--protocol", default="loose", choices=("loose", "dense"))
    ap.add_argument("--shape", default="sphere", choices=("sphere", "perlin"), help="frictional case's grains")
    ap.add_argument("--amplitude", type=float, default=0.3)
    ap.add_argument("--kind", default="monodisperse", choices=("monodisperse", "lognormal"), help="paper case's sizes")
    ap.add_argument("--preset", default="balanced")
    ap.add_argument("--label", default="after")
    ap.add_argument("--json", default="rest_rule.jsonl")
    args = ap.parse_args()
    path = Path(args.json)
    rows = [json.loads(x) for x in path.read_text().splitlines()] if path.is_file() else []
    protocol = "dense" if args.case == "paper" else args.protocol     # the paper's packs are shaken
    shape = "perlin" if args.case == "paper" else args.shape
    key = (args.case, args.n, protocol, shape, args.amplitude if shape == "perlin" else 0.0, args.preset, args.label)
    if args.case == "paper" and args.kind != "monodisperse":
        key += (args.kind,)
    done = {tuple(r["key"]) + (r["seed"],) for r in rows}
    for seed in args.seeds:
        if key + (seed,) in done:
            continue
        spec, band = case_spec(args.case, args.n, seed, protocol, args.amplitude, args.preset, shape, args.kind)
        row = measure(spec, band, last_rest)
        row.pop("solver", None)
        row.update(key=list(key), seed=seed, load=os.getloadavg()[0])
        rows.append(row)
        with open(path, "a") as f:
            f.write(json.dumps(row, default=float) + "\n")
        print(f"{args.label:6} {args.case} N {args.n} seed {seed}: " + (
            f"CPU {row['cpu_s']:.0f} s wall {row['wall_s']:.0f} s sim {row['sim_s']:.2f} s phi_int "
            f"{row['porosity_interior']:.4f} pen/d {row['pen_over_dmin']:.3f} last rest {row['rest_time']:.2f} s: "
            f"fastest {row['rest_max_speed']:.3g}, mean {row['rest_mean_speed'] or float('nan'):.3g}, settle "
            f"{row['settle_speed']:.3g} m/s, damped from {row['quenched_after']}"
            if row["ok"] else f"{row['error']} (CPU {row['cpu_s']:.0f} s)"), flush=True)
    sel = [r for r in rows if tuple(r["key"]) == key]
    ok = [r for r in sel if r["ok"]]
    if ok:
        phi = np.array([r["porosity_interior"] for r in ok])
        print(f"{args.label}: rested {len(ok)}/{len(sel)}; interior porosity median {np.median(phi):.4f} "
              f"(min {phi.min():.4f}, max {phi.max():.4f}); CPU median {np.median([r['cpu_s'] for r in sel]):.0f} s, "
              f"simulated median {np.median([r['sim_s'] for r in ok]):.2f} s")


if __name__ == "__main__":
    main()
