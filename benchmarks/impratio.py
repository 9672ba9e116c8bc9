"""MuJoCo's friction impedance ratio (``solver.impratio``): what it does to a pour's cost, its
rest and its pack, over seeds (issue 16).

MuJoCo's friction is soft: at ``impratio`` 1 a contact below its friction limit still slips
slowly, so a pile creeps while every grain is live. Loose pours of N grains (the scenes of
``pour.py``: 1 cm spheres, or Perlin grains of amplitude 0.2; friction 0.5; 'balanced', one
MuJoCo thread), seeds 0 .. k-1, at each ``--impratio``. Per setting: interior porosity and
coordination (mean and 95 % interval over the seeds), median CPU s, steps and simulated s,
the re-open replay's simulated s and verdicts; against the first setting, seed by seed
(paired, Student t): porosity, coordination, and the CPU ratio. A run that fails is a row
(its error) and counts against its setting. Rows are appended to ``--json`` (JSON lines) as
they finish, so a run can be resumed.

    python benchmarks/impratio.py --n 2000 --shapes sphere --seeds 5 --impratio 1 3 --json impratio.jsonl
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from accuracy_cost import measure
from freezing import ci, paired_differences
from pour import layer_total, pour_spec


def replay_of(pack) -> dict:
    """The re-open replay's simulated s and verdict, and the pour's grains frozen."""
    ro = pack.provenance["reopen"]
    return {"replay_s": ro["time"], "replay_rounds": ro["rounds"], "replay_at_rest": ro["at_rest"],
            "frozen": layer_total(pack.provenance, "frozen")}


def summary(rows: list[dict], base: list[dict]) -> str:
    """One table line for a setting's rows, with paired differences against ``base``."""
    ok = [r for r in rows if r["ok"]]
    if not ok:
        return f"0/{len(rows)} ok: " + "; ".join(sorted({r["error"].split(":")[0] for r in rows}))
    phi = np.array([r["porosity_interior"] for r in ok])
    z = np.array([r["coordination"] for r in ok])
    line = (f"{len(ok)}/{len(rows)} ok, porosity {phi.mean():.4f} +- {ci(phi):.4f}, Z {z.mean():.3f} +- {ci(z):.3f}, "
            f"CPU {np.median([r['cpu_s'] for r in rows]):.1f} s, steps {np.median([r['steps'] for r in ok]):.0f}, "
            f"simulated {np.median([r['sim_s'] for r in ok]):.3f} s, replay {np.median([r['replay_s'] for r in ok]):.3f} s "
            f"({sum(r['replay_at_rest'] for r in ok)} at rest)")
    if rows is not base:
        base_ok = [r for r in base if r["ok"]]
        dphi = paired_differences(ok, base_ok, "porosity_interior")
        dz = paired_differences(ok, base_ok, "coordination")
        cpu = np.exp(paired_differences(
            [{**r, "log_cpu": np.log(r["cpu_s"])} for r in ok], [{**r, "log_cpu": np.log(r["cpu_s"])} for r in base_ok],
            "log_cpu"))
        line += (f"; paired vs {base[0]['impratio']:g}: porosity {dphi.mean():+.4f} +- {ci(dphi):.4f}, "
                 f"Z {dz.mean():+.3f} +- {ci(dz):.3f}, CPU x{np.median(cpu):.2f} ({cpu.min():.2f}-{cpu.max():.2f})")
    return line


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--impratio", type=float, nargs="+", default=[1.0, 3.0], help="the first is the reference")
    ap.add_argument("--wall-band", type=float, default=2.0)
    ap.add_argument("--json", default="impratio.jsonl")
    args = ap.parse_args()
    path = Path(args.json)
    rows = [json.loads(line) for line in path.read_text().splitlines()] if path.is_file() else []
    done = {(r["shape"], r["n"], r["impratio"], r["seed"]) for r in rows}
    for seed in range(args.seeds):
        for shape in args.shapes:
            for imp in args.impratio:
                if (shape, args.n, imp, seed) in done:
                    continue
                row = measure(pour_spec(args.n, shape, seed, threads=1, impratio=imp), args.wall_band, replay_of)
                row.pop("solver", None)
                row.update(shape=shape, n=args.n, impratio=imp, seed=seed)
                rows.append(row)
                with path.open("a") as f:
                    f.write(json.dumps(row) + "\n")
                print(f"{shape} N={args.n} impratio={imp:g} seed={seed}: "
                      + (f"CPU {row['cpu_s']:.1f} s, {row['steps']} steps, porosity {row['porosity_interior']:.4f}, "
                         f"Z {row['coordination']:.3f}, replay {row['replay_s']:.3f} s" if row["ok"] else row["error"]),
                      flush=True)
    for shape in args.shapes:
        sel = {imp: [r for r in rows if r["shape"] == shape and r["n"] == args.n and r["impratio"] == imp
                     and r["seed"] < args.seeds] for imp in args.impratio}
        base = sel[args.impratio[0]]
        for imp in args.impratio:
            if sel[imp] and base:
                print(f"{shape} N={args.n} impratio {imp:g}: {summary(sel[imp], base)}")


if __name__ == "__main__":
    main()
