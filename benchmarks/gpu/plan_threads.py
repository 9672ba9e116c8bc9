"""Wall time of planning a study unit's worlds each with its own grains (``--own-libraries``),
one after another against in threads (``sim.mjx.units.plan_own_worlds``).

Plans the first ``--worlds`` realizations of the study's ``paper_spec(kind, amplitude,
grains)`` with 1 thread and with ``--threads``, in alternating order ``--repeats`` times, and
prints the wall times and their ratio (median over the repeats). No GPU is needed.

    python benchmarks/gpu/plan_threads.py --kind lognormal --grains 2500 --worlds 4 --threads 2
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from cpu_twin import at_least_one  # noqa: E402
from dense_study import paper_spec  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kind", default="lognormal", choices=("monodisperse", "lognormal"))
    ap.add_argument("--amplitude", type=float, default=1.0)
    ap.add_argument("--grains", type=at_least_one, default=2500)
    ap.add_argument("--worlds", type=at_least_one, default=4)
    ap.add_argument("--threads", type=at_least_one, default=2)
    ap.add_argument("--repeats", type=at_least_one, default=2)
    ap.add_argument("--impl", default="warp", choices=("jax", "warp"))
    args = ap.parse_args(argv)

    from particula_mj.sim.batch import realization_specs
    from particula_mj.sim.mjx.units import plan_own_worlds

    specs = realization_specs(paper_spec(args.kind, args.amplitude, args.grains, preset="balanced"), args.worlds)
    plan_own_worlds(specs[:1], args.impl, threads=1)       # imports and first-call costs out of the timing
    times = {1: [], args.threads: []}
    for k in range(args.repeats):
        for t in ((1, args.threads) if k % 2 == 0 else (args.threads, 1)):
            t0 = time.perf_counter()
            plan_own_worlds(specs, args.impl, threads=t)
            times[t].append(time.perf_counter() - t0)
    serial, threaded = statistics.median(times[1]), statistics.median(times[args.threads])
    print(f"{args.kind} amplitude {args.amplitude:g}, {args.grains} grains, {args.worlds} worlds, impl {args.impl}, "
          f"{args.repeats} repeats")
    print("| threads | wall s (median) | all |\n|---:|---:|---|")
    for t in times:
        print(f"| {t} | {statistics.median(times[t]):.1f} | {', '.join(f'{x:.1f}' for x in times[t])} |")
    print(f"threaded / serial: {threaded / serial:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
