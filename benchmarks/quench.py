"""What the quench (``solver.quench_after``) does to a pack that would rest without it (issue 16).

Frictionless packs of N grains (``pour.py``'s scenes with friction 0 for grains and walls;
protocol ``--protocol``) built twice per seed: quenched from the start of every rest phase
(``quench_after`` = 0.01 s) and never quenched (inf). Prints the interior porosity and
coordination of both with 95 % intervals over the seeds, the difference quenched - not
(Welch 95 % interval) and the CPU s; runs that do not rest are counted. JSON lines in
``--json`` (resumable).

    python benchmarks/quench.py --n 300 --shapes sphere perlin --seeds 5 --protocol dense
"""

from __future__ import annotations

import argparse
import json
import math
import os
from pathlib import Path

import numpy as np
from scipy.stats import ttest_ind

from accuracy_cost import measure
from freezing import ci
from pour import pour_spec

SETTINGS = {"quenched": 0.01, "never": math.inf}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--protocol", default="loose", choices=("loose", "dense"))
    ap.add_argument("--wall-band", type=float, default=1.5)
    ap.add_argument("--json", default="quench.jsonl")
    args = ap.parse_args()
    path = Path(args.json)
    rows = [json.loads(x) for x in path.read_text().splitlines()] if path.is_file() else []
    done = {(r["shape"], r["n"], r["protocol"], r["setting"], r["seed"]) for r in rows}
    for seed in range(args.seeds):
        for shape in args.shapes:
            for name, after in SETTINGS.items():
                if (shape, args.n, args.protocol, name, seed) in done:
                    continue
                spec = pour_spec(args.n, shape, seed, friction=0.0, protocol=args.protocol, quench_after=after, threads=1)
                row = measure(spec, args.wall_band)
                row.update(shape=shape, n=args.n, protocol=args.protocol, setting=name, seed=seed, load=os.getloadavg()[0])
                row.pop("solver", None)
                rows.append(row)
                with open(path, "a") as f:
                    f.write(json.dumps(row, default=float) + "\n")
                print(f"{shape:6} {args.protocol} N {args.n} {name:8} seed {seed}: " + (
                    f"phi {row['porosity_interior']:.4f} Z {row['coordination']:.3f} CPU {row['cpu_s']:.1f} s"
                    if row["ok"] else row["error"]), flush=True)
    for shape in args.shapes:
        sel = {k: [r for r in rows if r["shape"] == shape and r["n"] == args.n and r["protocol"] == args.protocol
                   and r["setting"] == k] for k in SETTINGS}
        for k, rs in sel.items():
            ok = [r for r in rs if r["ok"]]
            if ok:
                phi = np.array([r["porosity_interior"] for r in ok])
                z = np.array([r["coordination"] for r in ok])
                print(f"{shape:6} {k:8} rested {len(ok)}/{len(rs)}: porosity {phi.mean():.4f} +- {ci(phi):.4f}, "
                      f"Z {z.mean():.3f} +- {ci(z):.3f}, CPU median {np.median([r['cpu_s'] for r in rs]):.1f} s")
            else:
                print(f"{shape:6} {k:8} rested 0/{len(rs)}")
        a = [r for r in sel["quenched"] if r["ok"]]
        b = [r for r in sel["never"] if r["ok"]]
        if len(a) >= 2 and len(b) >= 2:
            for field in ("porosity_interior", "coordination"):
                x, y = np.array([r[field] for r in a]), np.array([r[field] for r in b])
                c = ttest_ind(x, y, equal_var=False).confidence_interval(0.95)
                print(f"  {field} quenched - never: {x.mean() - y.mean():+.4f}, 95 % CI [{c.low:+.4f}, {c.high:+.4f}]")


if __name__ == "__main__":
    main()
