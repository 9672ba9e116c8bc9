"""The paper's headline study on one GPU, its backend check and its throughput (issue 17).

Al Ibrahim et al. (2019, Figs. 14 and 16): dense (shaken), frictionless packs of 2500 Perlin
grains (frequency 3, octaves 3, lacunarity 0.5, persistence 0.5; density 2650 kg/m^3;
restitution 0.1; shaken translationally and rotationally at 0.0002 x the container size),
porosity against Perlin amplitude, monodisperse and log-normal. Each (size, amplitude) is one
MJX batch of B realizations (backend 'mjx' semantics: the batch's worlds share the grains of
its first spec), the whole protocol batched (sim/mjx/protocol.py).

Modes (several may be given; each writes under --out and prints a table last):

  --check         backend agreement: 16 realizations of a 500-grain dense frictionless Perlin
                  pack (amplitude 0.3) and of a 500-sphere compacted pack, on backend 'mjx'
                  (this device) and backend 'cpu' (a process pool on this host, run at the
                  same time); interior porosity, coordination, lid force.
  --study         the sweep, resumable: every finished (size, amplitude) unit is appended to
                  study.csv (one row a realization) and skipped when the script runs again
                  with the same --out (or --resume CSV); units are started only while the
                  time budget allows.
  --throughput B  full protocols of the 2500-grain monodisperse pack (amplitude 0.3) at batch
                  sizes B (e.g. 64 256); realizations per hour with compile time apart.
  --cpu-rate S    the 16-core pool, beside the GPU work: 16 CPU build_pack processes of that
                  pack for S seconds of wall time; simulated seconds per wall second (the pack
                  does not finish in that time).

Run on the device (PYTHONPATH=/tmp/site, see docs/mjx.md "Running on a GPU"), e.g.

    python3 benchmarks/gpu/dense_study.py --check --study --budget-s 500 --out $OUT

`--quick` shrinks everything (N = 30, B = 2, two amplitudes) to check the script on a CPU
(impl='warp' when warp-lang is importable, else 'jax').
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import pickle
import sys
import time
import warnings
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

os.environ.setdefault("XLA_PYTHON_CLIENT_PREALLOCATE", "false")  # MuJoCo Warp allocates beside JAX
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from particula_mj import spec as S  # noqa: E402
from particula_mj.plan.presets import PRESETS  # noqa: E402

AMPLITUDES = (0.0, 0.2, 0.4, 1.0, 0.1, 0.3, 0.6, 0.8)
"""Study amplitudes in the order they are run (the curve's shape first, then the rest)."""
KINDS = ("monodisperse", "lognormal")
D = 0.01
"""Mean grain diameter, m."""
LOGNORMAL = dict(mean=D, std=0.5 * D, min_diameter=0.3 * D, max_diameter=3.0 * D)
"""The paper's PDFLogNorm_mean_1_std_0.5 (a log-normal of the diameter itself, mean 1, std 0.5
mean diameters), truncated at 0.3 and 3 mean diameters (1.2 % and 0.5 % of the grains by
number lie outside)."""
PROGRESS_CHUNKS = 20
"""A batch logs where its worlds are every this many chunks."""
WALL_BAND = 2.0
"""Interior region: this many mean diameters from walls, floor and top (summaries)."""
FIELDS = ("kind", "amplitude", "grains", "world", "seed", "library_seed", "batch", "preset", "timestep", "iterations",
          "max_hull_vertices", "status", "porosity_bulk", "porosity_interior", "coordination", "max_pen_over_d",
          "unsupported", "sim_time_done", "shake_time", "shake_reason", "final_max_speed", "final_mean_speed",
          "lid_force", "lid_target", "batch_wall_s", "batch_compile_s", "batch_steps", "phase_times", "quenched",
          "failure", "rattles", "mean_pen_over_d", "median_pen_over_d", "overlapping_contacts")


def paper_spec(kind: str, amplitude: float, n: int, *, preset: str, protocol: str = "dense", seed: int = 2019,
               shape: str = "perlin", iterations: int | None = None) -> S.PackSpec:
    """The paper's pack: frictionless grains, dense (or compacted), in an auto-sized box;
    ``iterations``: the solver's iteration cap instead of the preset's."""
    size = S.SizeDistribution(kind="constant", diameter=D) if kind == "monodisperse" else \
        S.SizeDistribution(kind="lognormal", **LOGNORMAL)
    grain = S.GrainShape(kind="perlin", amplitude=amplitude, frequency=3.0, octaves=3, lacunarity=0.5,
                         persistence=0.5, subdivisions=3, unique_shapes=32) if shape == "perlin" else S.GrainShape()
    group = S.GrainGroup(name="grains", shape=grain, size=size, density=2650.0, friction=0.0, restitution=0.1)
    return S.PackSpec(name=f"{kind}_{shape}_{amplitude:g}", grain_count=n, seed=seed, protocol=protocol,
                      layers=(S.Layer(groups=(group,), rest_time=0.1),),
                      shaking=S.Shaking(translational=True, rotational=True, amplitude=0.0002, rotation=0.0002),
                      lid=S.Lid(pressure=1000.0),
                      solver=S.SolverSettings(preset=preset, iterations=iterations),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.0), auto_size=True, friction=0.0))


def default_impl() -> str:
    try:
        import warp  # noqa: F401

        return "warp"
    except ImportError:
        return "jax"


def ci95(x) -> tuple[float, float, int]:
    """(mean, 95 % half-width (Student t), count) of the finite values."""
    from scipy import stats

    x = np.asarray([v for v in x if v is not None and math.isfinite(v)], float)
    if len(x) == 0:
        return math.nan, math.nan, 0
    if len(x) == 1:
        return float(x[0]), math.nan, 1
    return float(x.mean()), float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x))), len(x)


# --- one MJX batch of the protocol ---------------------------------------------------------

def contact_depths(pack) -> dict:
    """Depth of the grain-grain contacts that overlap, over the smaller grain's diameter:
    'mean_pen_over_d' and 'median_pen_over_d' (NaN without such a contact), and
    'overlapping_contacts' (their count)."""
    c = pack.contacts
    grains = (c.pairs >= 0).all(axis=1) & (c.distance < 0)
    if not grains.any():
        return {"mean_pen_over_d": math.nan, "median_pen_over_d": math.nan, "overlapping_contacts": 0}
    smaller = np.minimum(pack.scale[c.pairs[grains, 0]], pack.scale[c.pairs[grains, 1]])
    depth = -c.distance[grains] / smaller
    return {"mean_pen_over_d": float(depth.mean()), "median_pen_over_d": float(np.median(depth)),
            "overlapping_contacts": int(grains.sum())}


def summarize_pack(pack) -> dict:
    """Porosity and coordination of one pack; ``pack`` may be the path of a saved pack (a
    worker process loads it: packs do not pickle), which is then deleted."""
    from particula_mj.pack import Pack
    from particula_mj.sim.batch import summarize

    if isinstance(pack, str):
        path, pack = pack, Pack.load(pack)
        os.unlink(path)

    s = summarize(pack, 0.0, WALL_BAND)
    return {"porosity_bulk": s.porosity_bulk, "porosity_interior": s.porosity_interior,
            "coordination": s.coordination_mean, "max_pen_over_d": s.max_penetration_over_d,
            **contact_depths(pack),
            "unsupported": pack.provenance.get("unsupported_grains"),
            "without_contact": pack.provenance.get("grains_without_contact"),
            "lid_force": pack.lid.force if pack.lid is not None else math.nan,
            "lid_target": pack.lid.target_force if pack.lid is not None else math.nan}


def submit_summaries(pool, packs, folder: Path) -> list:
    """Save each pack under ``folder`` and summarise it in ``pool`` (None for a failed world)."""
    folder.mkdir(parents=True, exist_ok=True)
    jobs = []
    for k, p in enumerate(packs):
        if p is None:
            jobs.append(None)
            continue
        path = folder / f"pack_{time.time_ns()}_{k}.h5"
        p.save(str(path))
        jobs.append(pool.submit(summarize_pack, str(path)))
    return jobs


def run_batch(spec: S.PackSpec, nworld: int, impl: str, max_time: float, log=print, pool=None):
    """Plan, run and finish one batch of one spec's realizations (through MJX).

    Returns:
        (per-world rows without summaries, packs (None: failed), batch info, final qpos (B, nq)).
    """
    unit_rows, unit_packs, info, qpos, _ = run_units([spec], nworld, impl, max_time, log, pool, merge=False)
    return unit_rows[0], unit_packs[0], info, qpos


def run_units(specs: list, nworld: int, impl: str, max_time: float, log=print, pool=None, merge: bool = True,
              deadline: float | None = None, resume: dict | None = None, own_libraries: bool = False):
    """Plan the realizations of each spec (a *unit*: one shape/size setting), run them all as
    one batch and finish their packs. ``merge``: one MuJoCo Warp batch holding every unit's
    meshes (sim/mjx/units.py, stepped by MuJoCo Warp directly); else (one spec) through MJX.
    ``own_libraries`` (with ``merge``): each realization is planned alone, so it has the grains
    its own seed draws (as on backend 'cpu') instead of its unit's first realization's; the
    realizations' interval then covers the shape draw too, at a plan per world. Where each
    world draws its own sizes (log-normal), every world is given the smallest of their preset
    timesteps (:func:`~particula_mj.sim.mjx.units.shared_timestep`: one batch has one) and
    keeps its own fall-speed cap and container.
    ``deadline`` (time.time()): stop there and return the batch's checkpoint instead of packs;
    ``resume``: such a checkpoint.

    Returns:
        (rows per unit, packs per unit (None: failed), batch info, final qpos (B, nq),
        checkpoint or None).
    """
    from particula_mj.sim.batch import realization_specs
    from particula_mj.sim.mjx.protocol import PHASE_NAMES as PHASES
    from particula_mj.sim.mjx.protocol import finish_protocol_packs, new_stepper, plan_protocol_batch, run_protocol
    from particula_mj.sim.mjx.units import merge_plans, plan_own_worlds

    t0 = time.perf_counter()
    # worlds are staged in the pool (ballistic columns: ~2 s a world of 2500 grains on one core,
    # 17 of the 30 s a batch of 8 took to plan here; the same columns, seed by seed, either way)
    mapper = pool.map if pool is not None and nworld * len(specs) > 1 else map
    if own_libraries and not merge:
        raise ValueError("own_libraries needs a merged batch (impl 'warp')")
    groups = [realization_specs(s, nworld) for s in specs]
    if own_libraries:
        plans = plan_own_worlds([r for g in groups for r in g], impl)
    else:
        plans = [plan_protocol_batch(g, impl, map=mapper) for g in groups]
    plan = merge_plans(plans) if merge else plans[0]
    stepper = new_stepper(plan, impl)
    chunk_wall = []
    last = [time.perf_counter()]

    def on_chunk(step, stats, phase):
        now = time.perf_counter()
        chunk_wall.append(now - last[0])
        last[0] = now
        if len(chunk_wall) % PROGRESS_CHUNKS == 0:  # a progress line: where the worlds are
            counts = {PHASES[k]: int(v) for k, v in zip(*np.unique(phase, return_counts=True))}
            log(f"    {step * plan.opts.timestep:.2f} s simulated, {np.median(chunk_wall[-PROGRESS_CHUNKS:]):.2f} s a "
                f"chunk, phases {counts}")

    last[0] = time.perf_counter()
    res = run_protocol(stepper, plan, max_time=max_time, on_chunk=on_chunk, deadline=deadline, resume=resume)
    t1 = time.perf_counter()
    t_plan = t1 - t0 - res.wall["run"]  # planning, staging, the merge and the device data's set-up
    steady = float(np.median(chunk_wall[1:])) if len(chunk_wall) > 1 else math.nan
    # the first chunk's excess over a steady chunk: XLA compile (MJX), Warp's kernel loads and
    # the CUDA graph's capture
    compile_s = res.wall["first_chunk"] - steady
    B = plan.nworld
    info = {"name": "+".join(s.name for s in specs), "B": B, "units": len(specs), "impl": impl,
            "stepper": type(stepper).__name__, "grains": plans[0].pop.n, "steps": res.steps,
            "sim_time": res.sim_time, "plan_s": t_plan, "run_s": res.wall["run"], "host_s": res.wall["host"],
            "first_chunk_s": chunk_wall[0] if chunk_wall else math.nan, "steady_chunk_s": steady,
            "compile_s": compile_s, "run_wo_compile_s": res.wall["run"] - compile_s,
            "chunk_steps": stepper.chunk_steps, "timestep": plan.opts.timestep, "iterations": plan.opts.iterations,
            "peak_nacon": res.diagnostics["peak_nacon"], "naconmax": stepper.budget.naconmax if stepper.budget else None,
            "peak_nefc": res.diagnostics["peak_nefc"], "njmax": stepper.budget.njmax if stepper.budget else None,
            "done": int(res.done.sum()), "container": list(plans[0].pop.container.size),
            "world_steps_per_s": B * stepper.chunk_steps / steady if steady > 0 else math.nan}
    if res.checkpoint is not None:      # stopped by the deadline: nothing is finished yet
        log(f"  {info['name']}: stopped at {res.sim_time:.2f} s simulated by the deadline, {info['done']}/{B} done; "
            "checkpoint kept")
        return None, None, dict(info, phases=[PHASES[p] for p in res.phase]), res.qpos, res.checkpoint
    parts = plan.unit_results(res) if merge else [(plan, res)]
    plan_packs = [finish_protocol_packs(p, r, {"mjx": {"impl": impl, "steps": res.steps, "merged_units": len(plans)}},
                                        strict=False) for p, r in parts]
    info["finish_s"] = time.perf_counter() - t1
    info["speed_trace"] = speed_traces(res.worlds)
    # each spec's worlds as (plan, result, index in that plan, pack), one plan or one a world
    per_plan = len(parts) // len(specs)
    unit_worlds = [[(*parts[k], j, plan_packs[k][j]) for k in range(u * per_plan, (u + 1) * per_plan)
                    for j in range(len(parts[k][0].specs))] for u in range(len(specs))]
    packs = [[e[3] for e in entries] for entries in unit_worlds]
    unit_rows = []
    for entries, spec in zip(unit_worlds, specs):
        shape = spec.layers[0].groups[0].shape
        rows = []
        for w, (p, r, j, pack) in enumerate(entries):
            world = r.worlds[j]
            ev = world["events"]
            done_t = next((e[1] for e in ev if e[0] == "done"), math.nan)
            shakes = world.get("shakes", [])
            rows.append({"world": w, "seed": p.specs[j].seed, "library_seed": p.library_seed, "batch": B,
                         "preset": spec.solver.preset, "timestep": p.opts.timestep, "iterations": p.opts.iterations,
                         "max_hull_vertices": shape.max_hull_vertices, "grains": p.pop.n,
                         "status": "ok" if pack is not None else world["phase"],
                         "sim_time_done": done_t, "shake_time": shakes[-1]["time"] if shakes else math.nan,
                         "shake_reason": shakes[-1]["reason"] if shakes else "",
                         "final_max_speed": ev[-1][2] if ev else math.nan,
                         "final_mean_speed": ev[-1][3] if ev else math.nan,
                         "batch_wall_s": res.wall["run"], "batch_compile_s": compile_s, "batch_steps": res.steps,
                         "phase_times": ";".join(f"{e[0]} {e[1]:.2f}" for e in ev),
                         "quenched": ";".join(f"{q[0]} {q[2]:.2f}" for q in world.get("quenched", [])),
                         "failure": world.get("failure", ""),
                         "rattles": ";".join(f"{q[0]} {q[1]:.2f} {q[2]:.3g}" for q in world.get("rattles", []))})
        unit_rows.append(rows)
    log(f"  {info['name']} B={B} ({len(specs)} units): {info['done']}/{B} done, {res.steps} steps "
        f"({res.sim_time:.2f} s), run {res.wall['run']:.1f} s (first chunk {info['first_chunk_s']:.1f} s), "
        f"{info['world_steps_per_s']:.0f} world-steps/s, peak contacts {info['peak_nacon']} of {info['naconmax']}")
    return unit_rows, packs, info, res.qpos, None


def speed_traces(worlds: list[dict]) -> np.ndarray:
    """(B, c, 3) float32: each world's rest-rule trace (``run_protocol``'s ``speed_trace``:
    simulated s, fastest grain m/s, fastest window-mean m/s per chunk), NaN after it ended."""
    c = max((len(w["speed_trace"]) for w in worlds), default=0)
    out = np.full((len(worlds), c, 3), np.nan, np.float32)
    for i, w in enumerate(worlds):
        if w["speed_trace"]:
            out[i, :len(w["speed_trace"])] = w["speed_trace"]
    return out


# --- the study -----------------------------------------------------------------------------

def read_rows(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def append_rows(path: Path, rows: list[dict]) -> None:
    new = not path.is_file()
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, FIELDS, extrasaction="ignore")
        if new:
            w.writeheader()
        w.writerows(rows)


class Pending:
    """Rows waiting for their packs' summaries (worker processes); written to ``path`` once
    complete, or, at the end, without them (status 'gpu_only': the unit's final poses are in
    qpos/, from which its packs can be rebuilt and summarised later)."""

    def __init__(self, path: Path):
        self.path, self.items = path, []

    def add(self, rows: list[dict], jobs: list) -> None:
        self.items.append((rows, jobs))
        self.flush()

    def flush(self, wait_until: float | None = None) -> None:
        keep = []
        for rows, jobs in self.items:
            if wait_until is not None:
                for j in jobs:
                    if j is not None and not j.done():
                        try:
                            j.result(timeout=max(0.0, wait_until - time.time()))
                        except Exception:  # noqa: BLE001 - a timeout or a failed summary
                            pass
            if all(j is None or j.done() for j in jobs) or wait_until is not None:
                for r, j in zip(rows, jobs):
                    if j is not None and j.done() and j.exception() is None:
                        r.update(j.result())
                    elif j is not None and r["status"] == "ok":
                        r["status"] = "gpu_only"
                append_rows(self.path, rows)
            else:
                keep.append((rows, jobs))
        self.items = keep


def refuse(message: str) -> None:
    """Bad input found while running: one line on stderr, exit status 2."""
    print(f"dense_study.py: {message}", file=sys.stderr)
    raise SystemExit(2)


def grain_draws(rows: list[dict]) -> dict[tuple[str, float], bool]:
    """Per unit (kind, amplitude) of study rows: True where every world has its own seed's
    grains (``--own-libraries``: library seed = seed), False where they share one library.
    Units of one world, which could be either, are left out."""
    own: dict[tuple[str, float], list[bool]] = {}
    for r in rows:
        own.setdefault((r["kind"], float(r["amplitude"])), []).append(r["library_seed"] == r["seed"])
    return {unit: all(v) for unit, v in own.items() if len(v) > 1}


def study(out: Path, args, pool, log, pending: Pending) -> None:
    """Run the study's units that are not in study.csv yet, while the budget lasts (summaries
    are made in ``pool`` while the GPU runs the next unit)."""
    path = out / "study.csv"
    rows = read_rows(path)
    if args.resume and Path(args.resume).is_file() and not rows:
        rows = read_rows(Path(args.resume))
        other = {(r["grains"], r["preset"]) for r in rows} - {(str(args.grains), args.preset)}
        if other:
            refuse(f"--resume {args.resume}: has rows of (grains, preset) {sorted(other)}, "
                   f"not this run's ({args.grains}, {args.preset!r})")
        cap = args.iterations or PRESETS[args.preset].iterations
        caps = sorted({int(r["iterations"]) for r in rows} - {cap})
        if caps:
            refuse(f"--resume {args.resume}: has rows with solver iterations {caps}, not this run's {cap}; "
                   "resume a CSV made with the same cap")
        mixed = sorted(unit for unit, own in grain_draws(rows).items() if own != args.own_libraries)
        if mixed:
            have = "their own" if not args.own_libraries else "their unit's first seed's"
            refuse(f"--resume {args.resume}: units {mixed} have worlds with {have} grains, and this "
                   f"run {'has' if args.own_libraries else 'has no'} --own-libraries; resume a CSV made the same way")
        if rows:
            append_rows(path, rows)
    done = {(r["kind"], float(r["amplitude"])) for r in rows}
    for kind in args.kinds:
        todo = [a for a in args.amplitudes if (kind, a) not in done]
        for k in range(0, len(todo), args.units_per_batch):
            amps = todo[k:k + args.units_per_batch]
            left = args.deadline - time.time()
            if left < args.min_batch_s:
                log(f"  skip {kind} {amps}: {left:.0f} s left (run again to resume)")
                continue
            specs = [paper_spec(kind, a, args.grains, preset=args.preset, iterations=args.iterations) for a in amps]
            ckpt = out / (f"checkpoint_{kind}_{'_'.join(f'{a:g}' for a in amps)}_{args.realizations}_{args.preset}"
                          f"{'_own' if args.own_libraries else ''}{f'_it{args.iterations}' if args.iterations else ''}.pkl")
            resume = pickle.loads(ckpt.read_bytes()) if ckpt.is_file() else None
            if resume is not None:
                log(f"  {kind} {amps}: resuming from {resume['step']} steps")
            try:
                unit_rows, packs, info, qpos, checkpoint = run_units(
                    specs, args.realizations, args.impl, args.max_time, log, pool, merge=args.impl == "warp",
                    deadline=args.deadline - args.finish_reserve_s, resume=resume, own_libraries=args.own_libraries)
            except Exception as e:  # noqa: BLE001 - one batch's failure is reported, the sweep goes on
                log(f"  {kind} {amps}: {type(e).__name__}: {e}")
                with open(out / "study_batches.jsonl", "a") as f:
                    f.write(json.dumps({"kind": kind, "amplitudes": amps, "error": f"{type(e).__name__}: {e}"}) + "\n")
                continue
            if checkpoint is not None:
                tmp = ckpt.with_suffix(".part")
                tmp.write_bytes(pickle.dumps(checkpoint))
                tmp.replace(ckpt)
                with open(out / "study_batches.jsonl", "a") as f:
                    f.write(json.dumps(dict(info, kind=kind, amplitudes=amps, stopped="deadline"), default=float) + "\n")
                continue
            ckpt.unlink(missing_ok=True)
            np.savez_compressed(out / "qpos" / f"{kind}_{'_'.join(f'{a:g}' for a in amps)}.npz",
                                qpos=qpos.astype(np.float32), speed_trace=info.pop("speed_trace"))
            with open(out / "study_batches.jsonl", "a") as f:
                f.write(json.dumps(dict(info, kind=kind, amplitudes=amps)) + "\n")
            for amp, rows_u, packs_u in zip(amps, unit_rows, packs):
                if not any(p is not None for p in packs_u):
                    log(f"  {kind} {amp:g}: no world finished; not recorded (run again)")
                    continue
                for r in rows_u:
                    r.update(kind=kind, amplitude=amp)
                pending.add(rows_u, submit_summaries(pool, packs_u, out / "packs"))


def write_study_table(out: Path, log) -> None:
    table = study_table(read_rows(out / "study.csv"))
    (out / "study.txt").write_text(table + "\n")
    log(table)


def study_table(rows: list[dict]) -> str:
    lines = ["| size | amplitude | n ok / run | interior porosity (95 % CI) | bulk porosity | coordination | "
             "simulated s | batch wall s |", "|---|---:|---:|---|---|---|---:|---:|"]
    keys = sorted({(r["kind"], float(r["amplitude"])) for r in rows})
    for kind, amp in keys:
        sel = [r for r in rows if r["kind"] == kind and float(r["amplitude"]) == amp]
        ok = [r for r in sel if r["status"] == "ok"]
        f = lambda k: [float(r[k]) for r in ok if r.get(k) not in (None, "")]  # noqa: E731
        pi, pb, co = ci95(f("porosity_interior")), ci95(f("porosity_bulk")), ci95(f("coordination"))
        lines.append(f"| {kind} | {amp:g} | {len(ok)} / {len(sel)} | {pi[0]:.4f} +- {pi[1]:.4f} | {pb[0]:.4f} +- "
                     f"{pb[1]:.4f} | {co[0]:.2f} +- {co[1]:.2f} | {np.nanmedian(f('sim_time_done')):.2f} | "
                     f"{float(sel[0]['batch_wall_s']):.0f} |")
    return "\n".join(lines)


# --- the backend check ---------------------------------------------------------------------

def cpu_pack(spec, save_dir: Path | None = None) -> dict:
    """Build one pack on backend 'cpu' (worker) and summarise it; with ``save_dir``, the pack
    is also saved there as ``seed_<seed>.h5``."""
    from particula_mj.sim.protocol import build_pack
    from particula_mj.sim.settle import ViolentRattleWarning

    t, c = time.perf_counter(), time.process_time()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            pack = build_pack(spec)
        except Exception as e:  # noqa: BLE001 - reported as a failed realization
            return {"seed": spec.seed, "status": type(e).__name__, "failure": str(e)[:300],
                    "wall_s": time.perf_counter() - t, "cpu_s": time.process_time() - c}
    if save_dir is not None:
        pack.save(Path(save_dir) / f"seed_{spec.seed}.h5")
    row = summarize_pack(pack)
    row.update(seed=spec.seed, status="ok", wall_s=time.perf_counter() - t, cpu_s=time.process_time() - c,
               sim_time=pack.provenance.get("simulated_time"), steps=pack.provenance.get("steps"),
               rest_phases=rest_phases(pack.provenance.get("layers", [])),
               reopen=pack.provenance.get("reopen"), phase_wall_s=pack.provenance.get("wall_time"),
               rattles=[str(w.message).split(":")[0] for w in caught if issubclass(w.category, ViolentRattleWarning)])
    return row


def rest_phases(layers: list) -> list:
    """Each rest phase of a CPU pack's ``provenance['layers']``: (name, simulated s it took,
    fastest grain at its end m/s, when it was damped s or None)."""
    out = []
    for k, layer in enumerate(layers):
        shake = layer.get("protocol_shake")
        settle = shake.get("settle") if shake else layer
        if settle and "max_speed" in settle:
            name = "settling after shaking" if shake else f"layer {k}"
            out.append((name, settle.get("time"), settle.get("max_speed"), settle.get("quenched_after")))
    return out


def check(out: Path, args, pool, log):
    """Both check packs on 'mjx' (here) and 'cpu' (pool, submitted first so they overlap).

    Returns:
        A function that waits for the summaries and the CPU packs and writes check.json/txt.
    """
    from particula_mj.sim.batch import realization_specs

    cases = {"perlin_dense": paper_spec("monodisperse", 0.3, args.check_grains, preset=args.preset),
             "sphere_compacted": paper_spec("monodisperse", 0.0, args.check_grains, preset=args.preset,
                                            protocol="compacted", shape="sphere")}
    t0 = time.perf_counter()
    cpu_jobs = {name: [pool.submit(cpu_pack, s) for s in realization_specs(spec, args.check_realizations)]
                for name, spec in cases.items()} if not args.no_cpu else {}
    result, waiting = {}, []
    for name, spec in cases.items():
        rows, packs, info, _ = run_batch(spec, args.check_realizations, args.impl, args.max_time, log)
        waiting.append((name, rows, submit_summaries(pool, packs, out / "packs")))
        result[name] = {"mjx": rows, "mjx_batch": info, "spec": S.dumps(spec)}

    def finish() -> None:
        for name, rows, jobs in waiting:
            for r, j in zip(rows, jobs):
                if j is not None:
                    r.update(j.result())
        (out / "check.json").write_text(json.dumps(result, indent=1, default=float))  # the MJX side first
        for name, jobs in cpu_jobs.items():  # then the CPU packs finished by the deadline
            cpu = []
            for j in jobs:
                try:
                    cpu.append(j.result(timeout=max(0.0, args.deadline - time.time())))
                except Exception as e:  # noqa: BLE001 - not finished in time (or failed)
                    cpu.append({"status": "unfinished" if not j.done() else type(e).__name__})
            result[name]["cpu"] = cpu
            result[name]["cpu_wall_s"] = time.perf_counter() - t0
            (out / "check.json").write_text(json.dumps(result, indent=1, default=float))
        table = check_table(result)
        (out / "check.txt").write_text(table + "\n")
        log(table)

    return finish


def check_table(result: dict) -> str:
    lines = ["| case | backend | n ok | interior porosity | bulk porosity | coordination | lid force / target (min, max) |",
             "|---|---|---:|---|---|---|---|"]
    for name, r in result.items():
        for backend in ("mjx", "cpu"):
            ok = [x for x in r.get(backend, []) if x.get("status") == "ok"]
            pi, pb, co = (ci95([x[k] for x in ok]) for k in ("porosity_interior", "porosity_bulk", "coordination"))
            ratio = [x["lid_force"] / x["lid_target"] for x in ok if math.isfinite(x.get("lid_target", math.nan))]
            lid = f"{min(ratio):.4f}, {max(ratio):.4f}" if ratio else "-"
            lines.append(f"| {name} | {backend} | {len(ok)} / {len(r.get(backend, []))} | {pi[0]:.4f} +- {pi[1]:.4f} | "
                         f"{pb[0]:.4f} +- {pb[1]:.4f} | {co[0]:.2f} +- {co[1]:.2f} | {lid} |")
    return "\n".join(lines)


# --- throughput ----------------------------------------------------------------------------

def throughput(out: Path, args, pool, log) -> None:
    """Steady step rates of the 2500-grain monodisperse study batch at batch sizes B (U =
    min(8, B) amplitudes merged, B / U realizations each), each for ``--partial-time`` s
    simulated (the pour and its start: the rate, not packs). Realizations per hour follow as
    3600 x world-steps/s / (steps a realization needs, from the study)."""
    for b in args.throughput:
        if args.deadline - time.time() < 90:
            log(f"  skip throughput B={b}: out of time")
            continue
        units = min(len(AMPLITUDES), b)
        specs = [paper_spec("monodisperse", a, args.grains, preset=args.preset) for a in sorted(AMPLITUDES)[:units]]
        try:
            _, _, info, _, _ = run_units(specs, b // units, args.impl, args.partial_time, log, pool,
                                         merge=args.impl == "warp", deadline=args.deadline - 30)
        except Exception as e:  # noqa: BLE001 - e.g. out of GPU memory at this B
            log(f"  throughput B={b}: {type(e).__name__}: {e}")
            info = {"B": b, "error": f"{type(e).__name__}: {e}"}
        info["partial_time"] = args.partial_time
        with open(out / "throughput.jsonl", "a") as f:
            f.write(json.dumps(info, default=float) + "\n")
        log(f"  throughput B={b}: {info.get('world_steps_per_s', math.nan):.0f} world-steps/s "
            f"(plan {info.get('plan_s', math.nan):.0f} s, first chunk {info.get('first_chunk_s', math.nan):.1f} s)")


def _cpu_progress(spec, seconds: float, path: str) -> None:
    """Worker: build_pack for ``seconds`` of wall time, writing (wall, simulated, phase) lines."""
    import signal

    from particula_mj.sim import protocol, settle

    t0 = time.perf_counter()
    last = [0.0]

    def update(self, released, sim_time, energy, phase):
        now = time.perf_counter() - t0
        if now - last[0] > 2.0:
            last[0] = now
            with open(path, "a") as f:
                f.write(f"{now:.2f} {sim_time:.4f} {released} {phase.replace(' ', '_')}\n")

    settle.Progress.update = update
    signal.alarm(int(seconds))
    try:
        protocol.build_pack(spec)
    except BaseException:  # noqa: BLE001 - the alarm ends it
        pass


def start_cpu_rate(out: Path, args) -> list:
    """Start the 16-core pool: ``args.cpu_workers`` CPU build_pack processes of the 2500-grain
    pack, each for ``args.cpu_rate`` s of wall time (the pack does not finish in that time); they
    run beside the GPU work."""
    import multiprocessing as mp

    from particula_mj.sim.batch import realization_specs

    specs = realization_specs(paper_spec("monodisperse", 0.3, args.grains, preset=args.preset), args.cpu_workers)
    procs = []
    for k, s in enumerate(specs):
        p = mp.get_context("spawn").Process(target=_cpu_progress,
                                            args=(s, args.cpu_rate, str(out / f"cpu_progress_{k}.txt")))
        p.start()
        procs.append(p)
    return procs


def finish_cpu_rate(out: Path, args, procs: list, log) -> None:
    """Wait for the pool, then report each process's simulated seconds per wall second."""
    for p in procs:
        p.join(args.cpu_rate + 60)
        if p.is_alive():
            p.kill()
    rates = []
    for k in range(len(procs)):
        f = out / f"cpu_progress_{k}.txt"
        if f.is_file():
            lines = [ln.split() for ln in f.read_text().splitlines() if ln.strip()]
            if lines:
                rates.append({"process": k, "wall": float(lines[-1][0]), "sim": float(lines[-1][1]),
                              "released": int(lines[-1][2]), "phase": lines[-1][3], "trace": lines})
            f.unlink()
    (out / "cpu_rate.json").write_text(json.dumps({"workers": args.cpu_workers, "seconds": args.cpu_rate,
                                                    "grains": args.grains, "preset": args.preset,
                                                    "processes": rates}, indent=1))
    sims = [r["sim"] / r["wall"] for r in rates if r["wall"] > 0]
    log(f"CPU pool: {len(rates)} processes, simulated s per wall s: median {np.median(sims) if sims else math.nan:.4f}; "
        f"phases {[r['phase'] for r in rates]}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="dense_study_out")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--study", action="store_true")
    ap.add_argument("--throughput", type=int, nargs="*", default=[])
    ap.add_argument("--cpu-rate", type=float, default=0.0, help="seconds of the CPU pool's run (0: none)")
    ap.add_argument("--cpu-workers", type=int, default=16)
    ap.add_argument("--no-cpu", action="store_true", help="--check without the CPU side")
    ap.add_argument("--resume", default=None, help="a study.csv of an earlier run")
    ap.add_argument("--budget-s", type=float, default=500.0, help="wall seconds for the whole script")
    ap.add_argument("--units-per-batch", type=int, default=8, help="study units (amplitudes) merged into one batch")
    ap.add_argument("--own-libraries", action="store_true",
                    help="each realization with the grains its own seed draws (a plan a world), not its unit's first")
    ap.add_argument("--min-batch-s", type=float, default=120.0, help="start a study batch only with this much time left")
    ap.add_argument("--finish-reserve-s", type=float, default=60.0, help="wall s kept for packs and summaries")
    ap.add_argument("--grains", type=int, default=2500)
    ap.add_argument("--realizations", type=int, default=8)
    ap.add_argument("--check-grains", type=int, default=500)
    ap.add_argument("--check-realizations", type=int, default=16)
    ap.add_argument("--amplitudes", type=float, nargs="*", default=list(AMPLITUDES))
    ap.add_argument("--kinds", nargs="*", default=list(KINDS))
    ap.add_argument("--preset", default="fast")
    ap.add_argument("--iterations", type=int, default=None,
                    help="the study's solver iteration cap instead of the preset's (its rows record it)")
    ap.add_argument("--max-time", type=float, default=15.0, help="simulated seconds before a batch stops")
    ap.add_argument("--impl", default=None)
    ap.add_argument("--workers", type=int, default=15, help="summary / CPU-pack processes")
    ap.add_argument("--partial-time", type=float, default=1.0, help="simulated s of a throughput batch")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    args.impl = args.impl or default_impl()
    if args.iterations is not None and args.iterations < 1:
        ap.error(f"--iterations {args.iterations}: must be an integer >= 1")
    if args.own_libraries and args.impl != "warp":
        ap.error(f"--own-libraries needs --impl warp (a merged batch), not {args.impl!r}")
    if args.quick:
        args.grains, args.realizations, args.check_grains, args.check_realizations = 30, 2, 30, 2
        args.amplitudes, args.workers = args.amplitudes[:2], 2
    args.deadline = time.time() + args.budget_s
    args._pending = []
    out = Path(args.out)
    (out / "qpos").mkdir(parents=True, exist_ok=True)
    logf = open(out / "log.txt", "a")

    def log(msg):
        print(msg, flush=True)
        logf.write(msg + "\n")
        logf.flush()

    log(f"dense_study {' '.join(sys.argv[1:])}: impl={args.impl}, {os.cpu_count()} CPUs")
    import multiprocessing as mp

    cpu_procs = start_cpu_rate(out, args) if args.cpu_rate > 0 else []
    pool = ProcessPoolExecutor(args.workers, mp_context=mp.get_context("spawn"))
    try:
        finish_check = check(out, args, pool, log) if args.check else None
        pending = Pending(out / "study.csv")
        if args.study:
            study(out, args, pool, log, pending)
        if args.throughput:
            throughput(out, args, pool, log)
        if finish_check is not None:
            finish_check()
        for p in [pending, *args._pending]:
            p.flush(wait_until=max(args.deadline, time.time() + 30))
        if args.study:
            write_study_table(out, log)
    finally:  # CPU packs still running at the deadline are stopped, not waited for
        procs = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
    if cpu_procs:
        finish_cpu_rate(out, args, cpu_procs, log)


if __name__ == "__main__":
    main()
