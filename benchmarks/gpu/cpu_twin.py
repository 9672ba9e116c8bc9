"""The CPU side of a study unit: the same realizations on backend 'cpu', for the GPU/CPU check.

Builds, one after another (or ``--jobs`` at a time), the realizations of the study's
``paper_spec(kind, amplitude, grains, preset)`` (seeds ``sim.batch.realization_specs``, the
seeds the GPU batch's worlds use) with ``build_pack`` and summarises each as the study does
(interior band ``WALL_BAND`` mean diameters). JSON lines in ``--out`` (resumable: a seed that
is there is skipped); prints the mean interior porosity with its 95 % interval last.

    python benchmarks/gpu/cpu_twin.py --grains 500 --amplitude 0.3 --realizations 16 \
        --out benchmarks/gpu/results/cpu_twin_mono_500_a0.3.jsonl
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from dense_study import ci95, cpu_pack, paper_spec  # noqa: E402


def at_least_one(text: str) -> int:
    """argparse type: an integer >= 1 (otherwise a one-line usage error, exit 2)."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 1")
    return value


def unit_arguments(ap: argparse.ArgumentParser, amplitude: float = 0.3, grains: int = 500,
                   realizations: int = 16, kind: str = "monodisperse") -> None:
    """The options that name a study unit and its realizations, and where the rows go."""
    ap.add_argument("--kind", default=kind, choices=("monodisperse", "lognormal"))
    ap.add_argument("--amplitude", type=float, default=amplitude)
    ap.add_argument("--grains", type=int, default=grains)
    ap.add_argument("--realizations", type=at_least_one, default=realizations)
    ap.add_argument("--preset", default="balanced")
    ap.add_argument("--jobs", type=at_least_one, default=1)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--save-dir", type=Path, default=None, help="also save each pack there (seed_<seed>.h5)")
    ap.add_argument("--iterations", type=at_least_one, default=None,
                    help="the solver's iteration cap instead of the preset's")


def batch_arguments(ap: argparse.ArgumentParser) -> None:
    """The options that name a study batch: its kind, its units' amplitudes (in the batch's
    order), grains, realizations a unit and preset."""
    ap.add_argument("--kind", required=True, choices=("monodisperse", "lognormal"))
    ap.add_argument("--amplitudes", type=float, nargs="+", required=True, help="the batch's units, in its order")
    ap.add_argument("--grains", type=at_least_one, default=2500)
    ap.add_argument("--realizations", type=at_least_one, default=8)
    ap.add_argument("--preset", default="balanced")
    ap.add_argument("--iterations", type=at_least_one, default=None,
                    help="the solver's iteration cap instead of the preset's (the study's batches: the preset's)")


def batch_world_specs(args) -> list:
    """The world specs of the batch that :func:`batch_arguments` names, in its world order
    (unit after unit, each unit's realizations in order), with the one timestep that worlds
    drawing their own sizes share in it (``units.shared_timestep``) and ``--iterations`` if
    given (the same worlds and timestep, another solver cap)."""
    from particula_mj.sim.batch import realization_specs
    from particula_mj.sim.mjx.units import shared_timestep

    iterations = getattr(args, "iterations", None)
    return shared_timestep([r for a in args.amplitudes
                            for r in realization_specs(paper_spec(args.kind, a, args.grains, preset=args.preset,
                                                                  iterations=iterations), args.realizations)])


def unit_spec(args):
    """The study's spec for the unit the options name, one MuJoCo thread a pack."""
    from particula_mj import spec as S

    spec = paper_spec(args.kind, args.amplitude, args.grains, preset=args.preset,
                      iterations=args.iterations)
    return S.replace(spec, solver=S.replace(spec.solver, threads=1))


def build_pending(args, spec, worker, **extra):
    """Build the realizations not yet in ``args.out`` with ``worker(spec, save_dir=)`` (a pool
    of ``args.jobs``), appending each row (with ``extra``, the unit's names and the solver's
    iteration cap, None for the preset's) as it comes; yields the rows."""
    from particula_mj.sim.batch import realization_specs

    done = set()
    if args.out.is_file():
        done = {json.loads(line)["seed"] for line in args.out.read_text().splitlines() if line.strip()}
    todo = [s for s in realization_specs(spec, args.realizations) if s.seed not in done]
    if args.save_dir is not None:
        args.save_dir.mkdir(parents=True, exist_ok=True)
    with ProcessPoolExecutor(args.jobs) as pool:
        for row in pool.map(partial(worker, save_dir=args.save_dir), todo):
            row.update(kind=args.kind, amplitude=args.amplitude, grains=args.grains, preset=args.preset,
                       iterations=spec.solver.iterations, **extra,
                       load=os.getloadavg()[0], time=time.strftime("%Y-%m-%d %H:%M"))
            with open(args.out, "a") as f:
                f.write(json.dumps(row, default=float) + "\n")
            yield row


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    unit_arguments(ap)
    ap.add_argument("--quench-after", type=float, default=None,
                    help="solver.quench_after, simulated s (default: the spec's, which the GPU side uses)")
    ap.add_argument("--shake-seconds", type=float, default=None,
                    help="shake exactly this many simulated s (shaking.duration, with a plateau window of half "
                         "of it, so the plateau rule cannot stop it sooner); default: the spec's plateau rule")
    ap.add_argument("--freeze-depth", type=float, default=None,
                    help="solver.freeze_depth, mean diameters (0: no burial freezing in the pour, as in the GPU batch)")
    args = ap.parse_args(argv)

    from particula_mj import spec as S
    from particula_mj.errors import SpecError

    try:
        spec = unit_spec(args)
        if args.quench_after is not None:
            spec = S.replace(spec, solver=S.replace(spec.solver, quench_after=args.quench_after))
        if args.freeze_depth is not None:
            spec = S.replace(spec, solver=S.replace(spec.solver, freeze_depth=args.freeze_depth))
        if args.shake_seconds is not None:
            spec = S.replace(spec, shaking=S.replace(spec.shaking, duration=args.shake_seconds,
                                                     plateau_window=args.shake_seconds / 2))
    except SpecError as e:                      # a bad option value: one line, exit 2
        ap.exit(2, f"cpu_twin: {e}\n")
    for row in build_pending(args, spec, cpu_pack, quench_after=spec.solver.quench_after,
                             shake_seconds=args.shake_seconds, freeze_depth=spec.solver.freeze_depth):
        print(f"seed {row['seed']}: {row['status']} porosity {row.get('porosity_interior', float('nan')):.4f} "
              f"CPU {row['cpu_s']:.0f} s, simulated {row.get('sim_time') or float('nan'):.2f} s", flush=True)
    rows = [json.loads(line) for line in args.out.read_text().splitlines() if line.strip()]
    ok = [r for r in rows if r["status"] == "ok"]
    m, h, n = ci95([r["porosity_interior"] for r in ok])
    print(f"{args.kind} amplitude {args.amplitude:g}, {args.grains} grains, backend 'cpu': {n} of {len(rows)} at rest, "
          f"interior porosity {m:.4f} +- {h:.4f}")


if __name__ == "__main__":
    main()
