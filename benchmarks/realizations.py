"""Benchmark: MJX realizations on one GPU, impl='jax' vs impl='warp', spheres (issue 8).

One device call runs everything (see docs/mjx.md, "Running on a GPU"):

    export PYTHONPATH=/tmp/site:$PWD; python3 benchmarks/realizations.py

For each (impl, N grains, B worlds) of a priority-ordered list, until a wall-clock budget is
spent: build the batch (impl='jax' first checks that it fits), compile the chunk function
(timed apart), stage a column pour (stage_pour) and step it for the pour duration (3 s
simulated) or until the per-configuration time cap, checking for NaN and Warp budget
overflow after every chunk. Reported: compile seconds (XLA lower+compile, plus the first
chunk's extra time, which holds the Warp kernel builds), steady batch-steps per second,
world-steps per second, realizations per hour for the whole pour (steady, and counting one
compile), XLA memory of the compiled chunk, and a physical check of finished pours (grains
inside the box). A CPU MuJoCo baseline (one pour per N on one core, same scene and rules)
runs alongside in a process pool. JSON and a text table go to $OUT (or ./out).

On a machine without CUDA, ``--quick`` runs a tiny version of the same plan (impl='jax';
impl='warp' too when warp-lang is importable, on the CPU) to check the script.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import os
import platform
import sys
import time
import traceback
from functools import lru_cache
from pathlib import Path

# as MjxBatch does, but before this script's own first JAX call (see mjx.backend.MjxBatch)
os.environ.setdefault("XLA_PYTHON_CLIENT_PREALLOCATE", "false")
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


if str(ROOT) not in sys.path:  # run as a script from anywhere: the package is the checkout's
    sys.path.insert(0, str(ROOT))


def _backend():
    """particula_mj.sim.mjx, whose names load on first use: its backend, staging and toy
    modules need only numpy, mujoco and jax, so the device machine needs none of the
    package's other dependencies."""
    from particula_mj.sim import mjx

    return mjx


def _pour():
    """particula_mj.sim.mjx.pour (its device side needs numpy, mujoco and jax only)."""
    from particula_mj.sim.mjx import pour

    return pour


RADIUS = 0.01          # m, sphere radius (DESIGN's measured 1000-sphere pour)
# --timestep / --cg-iterations override these (through the environment, so that the spawned
# CPU-baseline processes see the same values)
TIMESTEP = float(os.environ.get("REALIZATIONS_TIMESTEP", 0.004))    # s
POUR_TIME = 3.0        # s simulated: a 1000-sphere CPU pour is at rest after ~3 s
ITERATIONS = int(os.environ.get("REALIZATIONS_CG_ITERATIONS", 10))  # CG iterations
PERLIN_ITERATIONS = 50  # --grains perlin: at CG 10 Warp's (float32) Perlin pours let grains out
LS_ITERATIONS = 5
CHUNK = 50             # steps per jitted chunk (overflow/NaN check in between)
DROP = 4 * RADIUS      # m, drop height of the CPU pour (2 diameters) -> fall-speed cap

PLAN = [  # (impl, N, B), most informative first
    ("warp", 100, 1), ("jax", 100, 1),
    ("warp", 100, 64), ("jax", 100, 64),
    ("warp", 250, 8), ("jax", 250, 8),
    ("warp", 500, 8), ("jax", 500, 1),
    ("warp", 1000, 8), ("jax", 1000, 1),
    ("warp", 100, 256), ("jax", 100, 256),
    ("warp", 1000, 64), ("warp", 500, 64), ("warp", 250, 64),
    ("warp", 1000, 256), ("warp", 500, 256), ("warp", 250, 256),
    ("warp", 1000, 1), ("warp", 500, 1), ("warp", 250, 1),
    ("jax", 250, 1), ("warp", 100, 8), ("jax", 100, 8),
]
QUICK_PLAN = [("warp", 8, 1), ("jax", 8, 1), ("warp", 8, 4), ("jax", 8, 4), ("jax", 27, 2), ("jax", 2000, 1)]


PERLIN_SHAPES = 16     # distinct Perlin grains in a 'perlin' scene (grain i: shape i % 16)


@lru_cache(maxsize=None)
def perlin_meshes(count: int = PERLIN_SHAPES) -> tuple:
    """Collision hulls (<= 32 vertices) of ``count`` Perlin grains, amplitude 0.2, the sphere's
    volume (equivalent diameter 2 RADIUS); needs the package (scipy, trimesh)."""
    sys.path.insert(0, str(ROOT))
    from particula_mj.grains.shapes import make_grain
    from particula_mj.spec import GrainShape
    shape = GrainShape(kind="perlin", amplitude=0.2, max_hull_vertices=32)
    return tuple(make_grain(shape, 2 * RADIUS, seed=k).parts[0].vertices for k in range(count))


def scene(n: int, grains: str = "sphere"):
    """N spheres of radius RADIUS (or Perlin grains of that volume: ``grains='perlin'``) in a
    square box sized for a ~1.3 x pile-height wall.

    Returns (model, half_extent, wall height)."""
    mb = _backend()
    vol = n * 4 / 3 * math.pi * RADIUS**3
    bulk = vol / 0.6                                   # random loose packing ~ 0.6 solid
    side = max(6 * RADIUS, 0.2 * (n / 1000) ** (1 / 3))
    height = 1.3 * bulk / side**2 + 4 * RADIUS
    m = mb.toy_sphere_box([RADIUS] * n, (side / 2, side / 2), height=height, timestep=TIMESTEP,
                          iterations=ITERATIONS, ls_iterations=LS_ITERATIONS, solref=0.02,
                          meshes=perlin_meshes() if grains == "perlin" else None)
    return m, (side / 2, side / 2), height


def staged(m, half, height, nworld, seed=0):
    mb = _backend()
    return mb.stage_pour(m, seed, nworld, half_extent=(half[0] - 0.001, half[1] - 0.001),
                         z_start=height, drop_height=DROP)


def inside_fraction(qpos, m, half, height):
    mb = _backend()
    lay = mb.grain_layout(m)
    pos, _ = mb.grain_poses(qpos, lay)
    tol = 0.5 * RADIUS
    ok = ((np.abs(pos[..., 0]) <= half[0] + tol) & (np.abs(pos[..., 1]) <= half[1] + tol)
          & (pos[..., 2] >= -tol) & (pos[..., 2] <= height + RADIUS))
    return float(ok.mean()), float(pos[..., 2].mean())


def run_config(impl, n, nworld, cap_s, pour_steps, grains="sphere"):
    import jax
    mb = _backend()
    rec = dict(impl=impl, N=n, B=nworld, grains=grains, pour_steps=pour_steps, timestep=TIMESTEP)
    m, half, height = scene(n, grains)
    if impl == "jax":
        fp = mb.estimate_jax_footprint(m)
        rec["jax_footprint"] = dict(pairs=fp.pairs, ncon=fp.ncon, nefc=fp.nefc, nv=fp.nv,
                                    est_bytes_per_world=fp.bytes_per_world)
    t0 = time.perf_counter()
    try:
        batch = mb.MjxBatch(m, nworld, impl=impl, chunk_steps=CHUNK)
    except ValueError as exc:
        rec.update(status="refused", reason=str(exc))
        return rec
    rec["build_s"] = time.perf_counter() - t0
    if batch.budget is not None:
        rec["budget"] = dict(naconmax=batch.budget.naconmax, njmax=batch.budget.njmax)
    st = staged(m, half, height, nworld)
    rec["compile_s"] = batch.compile(st.qpos)
    try:
        ma = batch._compiled.memory_analysis()
        rec["xla_bytes"] = dict(argument=int(ma.argument_size_in_bytes), output=int(ma.output_size_in_bytes),
                                temp=int(ma.temp_size_in_bytes), alias=int(ma.alias_size_in_bytes))
    except Exception:  # noqa: BLE001
        pass
    t_start = time.perf_counter()
    walls = []

    def cb(step, stats):
        walls.append(time.perf_counter())
        if time.perf_counter() - t_start > cap_s and step < pour_steps:
            raise _Cap(step)

    try:
        res = batch.run(st.qpos, st.qvel, st.schedule, nsteps=pour_steps, callback=cb)
        steps_done, qpos, diag = res.steps, res.qpos, res.diagnostics
        rec["finished_pour"] = True
        rec["first_chunk_s"] = res.wall["first_chunk"]
        chunk_walls = diag["chunk_wall"]
    except _Cap as cap:
        steps_done, qpos, diag = cap.step, None, None
        rec["finished_pour"] = False
        chunk_walls = list(np.diff([t_start] + walls))
        rec["first_chunk_s"] = chunk_walls[0]
    except (mb.BudgetOverflow, mb.SimulationDiverged) as exc:
        rec.update(status="failed", reason=f"{type(exc).__name__}: {exc}")
        return rec
    steady = chunk_walls[1:] if len(chunk_walls) > 1 else chunk_walls
    sec_per_step = float(np.median(steady)) / CHUNK
    rec["steps_done"] = int(steps_done)
    rec["sim_time_done"] = steps_done * TIMESTEP
    rec["batch_steps_per_s"] = 1.0 / sec_per_step
    rec["world_steps_per_s"] = nworld / sec_per_step
    rec["jit_s"] = rec["compile_s"] + max(0.0, rec["first_chunk_s"] - float(np.median(steady)))
    pour_s = pour_steps * sec_per_step
    rec["pour_wall_s"] = pour_s
    rec["realizations_per_hour"] = nworld * 3600.0 / pour_s
    rec["realizations_per_hour_with_compile"] = nworld * 3600.0 / (pour_s + rec["jit_s"])
    if diag is not None:
        rec["peak_nacon"] = int(max(diag["peak_nacon"]))
        rec["peak_nefc"] = int(np.max(np.stack(diag["peak_nefc"])))
        rec["iteration_limit_share"] = float(np.mean(np.stack(diag["iteration_limit"])))
        rec["final_max_speed"] = float(np.max(diag["max_speed"][-1]))
        rec["inside_fraction"], rec["mean_z"] = inside_fraction(qpos, m, half, height)
        rec["finite"] = bool(np.isfinite(qpos).all())
    try:
        stats = jax.devices()[0].memory_stats() or {}
        rec["device_peak_bytes"] = int(stats.get("peak_bytes_in_use", 0))
    except Exception:  # noqa: BLE001
        pass
    rec["status"] = "ok"
    return rec


class _Cap(Exception):
    def __init__(self, step):
        self.step = step


def cpu_pour(n, pour_steps, grains="sphere"):
    """One pour on one CPU core with MuJoCo (float64), same scene, staging and rules."""
    import mujoco
    mb = _backend()
    m, half, height = scene(n, grains)
    st = staged(m, half, height, 1)
    lay = mb.grain_layout(m)
    d = mujoco.MjData(m)
    d.qpos[:] = st.qpos[0]
    hold = st.qpos[0].copy()
    rel = st.schedule.release_step[0]
    qmask = np.concatenate([rel, [0]])[lay.q_grain]
    vmask = np.concatenate([rel, [0]])[lay.v_grain]
    vz = lay.dofadr + 2
    vcap = st.schedule.max_fall_speed
    t0 = time.perf_counter()
    for k in range(1, pour_steps + 1):
        mujoco.mj_step(m, d)
        if k <= rel.max():
            held_q, held_v = k < qmask, k < vmask
            d.qpos[held_q] = hold[held_q]
            d.qvel[held_v] = 0.0
        d.qvel[vz] = np.maximum(d.qvel[vz], -vcap)
    wall = time.perf_counter() - t0
    inside, mean_z = inside_fraction(d.qpos[None], m, half, height)
    return dict(impl="cpu", N=n, B=1, grains=grains, steps=pour_steps, pour_wall_s=wall, steps_per_s=pour_steps / wall,
                realizations_per_hour_per_core=3600.0 / wall, inside_fraction=inside, mean_z=mean_z,
                ncon_final=int(d.ncon))


def correctness(impls):
    """MJX vs CPU MuJoCo on a 3-sphere scene (100 steps of 2 ms, hold/release/cap rules), and a
    deliberately tiny Warp budget that must raise BudgetOverflow."""
    import mujoco
    mb = _backend()
    m = mb.toy_sphere_box([0.010, 0.009, 0.011], (0.025, 0.025), timestep=0.002)
    st = mb.stage_pour(m, seed=1, nworld=4, half_extent=(0.024, 0.024), z_start=0.004, drop_height=0.02)
    lay = mb.grain_layout(m)
    d = mujoco.MjData(m)
    d.qpos[:] = st.qpos[0]
    ref = []
    for k in range(1, 101):
        mujoco.mj_step(m, d)
        for g in range(lay.n):
            va = lay.dofadr[g]
            d.qvel[va + 2] = max(d.qvel[va + 2], -st.schedule.max_fall_speed)
        if k % 10 == 0:
            ref.append(d.qpos.copy())
    ref_pos = mb.grain_poses(np.array(ref), lay)[0]
    out = {}
    for impl in impls:
        try:
            res = mb.MjxBatch(m, 4, impl=impl, chunk_steps=10).run(st.qpos, st.qvel, st.schedule, nsteps=100,
                                                                   keep_trajectory=True)
            err = np.abs(mb.grain_poses(res.trajectory[:, 0], lay)[0] - ref_pos).max(axis=(1, 2))
            out[impl] = dict(max_pos_err_m=float(err.max()), first_chunk_err_m=float(err[0]),
                             finite=bool(np.isfinite(res.qpos).all()))
        except Exception as exc:  # noqa: BLE001
            out[impl] = dict(error=f"{type(exc).__name__}: {exc}")
    if "warp" in impls:
        try:
            mb.MjxBatch(m, 4, impl="warp", chunk_steps=10, budget=mb.WarpBudget(naconmax=2, njmax=64)).run(
                st.qpos, st.qvel, st.schedule, nsteps=50)
            out["overflow_check"] = "NOT raised"
        except mb.BudgetOverflow as exc:
            out["overflow_check"] = f"raised: {str(exc)[:160]}"
        except Exception as exc:  # noqa: BLE001
            out["overflow_check"] = f"other error {type(exc).__name__}: {exc}"
    return out


def device_info():
    info = dict(python=platform.python_version(), host_cpus=os.cpu_count())
    try:
        import jax
        import mujoco
        info.update(jax=jax.__version__, mujoco=mujoco.__version__,
                    devices=[str(d) for d in jax.devices()],
                    device_kind=jax.devices()[0].device_kind)
    except Exception as exc:  # noqa: BLE001
        info["error"] = repr(exc)
    try:
        import warp
        info["warp"] = warp.__version__
    except Exception:  # noqa: BLE001
        info["warp"] = None
    try:
        import subprocess
        info["nvidia_smi"] = subprocess.run(
            ["nvidia-smi", "--query-gpu=name,memory.total,driver_version", "--format=csv,noheader"],
            capture_output=True, text=True, timeout=20).stdout.strip()
    except Exception:  # noqa: BLE001
        info["nvidia_smi"] = None
    return info


def table(results):
    head = (f"{'impl':5} {'N':>5} {'B':>4} {'status':8} {'jit s':>7} {'steps/s':>9} {'wsteps/s':>10} "
            f"{'sim s':>6} {'real/h':>9} {'r/h+jit':>9} {'GiB':>6} {'inside':>6}")
    lines = [head, "-" * len(head)]
    for r in results:
        if r.get("impl") == "cpu" and "steps_per_s" in r:
            lines.append(f"{'cpu':5} {r['N']:>5} {'1':>4} {'1 core':8} {'':>7} {r['steps_per_s']:>9.1f} "
                         f"{r['steps_per_s']:>10.1f} {r['steps'] * TIMESTEP:>6.2f} "
                         f"{r['realizations_per_hour_per_core']:>9.1f} {'':>9} {'':>6} {r['inside_fraction']:>6.3f}")
            continue
        if r.get("status") != "ok":
            lines.append(f"{r['impl']:5} {r.get('N', '?'):>5} {r.get('B', '?'):>4} {r.get('status', '?'):8} "
                         f"{(r.get('reason') or '')[:90]}")
            continue
        xb = r.get("xla_bytes", {})
        gib = (xb.get("argument", 0) + xb.get("temp", 0) + xb.get("output", 0)) / 2**30
        lines.append(
            f"{r['impl']:5} {r['N']:>5} {r['B']:>4} {'ok' if r['finished_pour'] else 'partial':8} {r['jit_s']:>7.1f} "
            f"{r['batch_steps_per_s']:>9.1f} {r['world_steps_per_s']:>10.0f} {r['sim_time_done']:>6.2f} "
            f"{r['realizations_per_hour']:>9.0f} {r['realizations_per_hour_with_compile']:>9.0f} {gib:>6.2f} "
            f"{r.get('inside_fraction', float('nan')):>6.3f}")
    return "\n".join(lines)


def mjx_check(folder: Path, out: Path, impl: str, solver: str | None = None, iterations: int | None = None,
              max_time: float | None = None, tag: str = "", settle_factor: float | None = None) -> dict:
    """Pour a batch staged on the host by ``run_specs_mjx``'s planner (scene.mjb, staged.npz
    in ``folder``, written here by :func:`prepare_check`) until rest; the final qpos go to
    ``out/mjx_check.npz`` for :func:`compare_check` to turn into packs."""
    import jax  # noqa: F401
    import mujoco
    mb, mp_ = _backend(), _pour()
    m = mujoco.MjModel.from_binary_path(str(folder / "scene.mjb"))
    if solver:
        m.opt.solver = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON}[solver]
    if iterations:
        m.opt.iterations = iterations
    z = np.load(folder / "staged.npz")
    st = mb.StagedPour(z["qpos"], z["qvel"], mb.ReleaseSchedule(z["release_step"], float(z["vcap"])),
                       float(z["cell"]), tuple(int(v) for v in z["grid"]), float(z["top"]))
    t0 = time.perf_counter()
    batch = mb.MjxBatch(m, st.qpos.shape[0], impl=impl, chunk_steps=int(z["chunk"]))
    snaps, snap_steps = [], []

    def keep(steps, qpos):
        snap_steps.append(steps)
        snaps.append(qpos.astype(np.float32))

    if settle_factor is None:
        settle_factor = mp_.FREEZE_SPEED_FACTOR  # as run_specs_mjx
    res = mp_.pour_until_rest(batch, st, settle_speed=settle_factor * float(z["settle_speed"]),
                              max_time=max_time or float(z["max_time"]), min_time=float(z["min_time"]), on_segment=keep)
    wall = time.perf_counter() - t0
    np.savez(out / f"mjx_check{tag}.npz", qpos=res.qpos, steps=res.steps, at_rest=res.at_rest, max_speed=res.max_speed,
             wall=wall, impl=impl, snapshots=np.stack(snaps), snapshot_steps=np.array(snap_steps))
    rec = dict(impl=impl, solver=solver, iterations=int(m.opt.iterations), settle_factor=settle_factor,
               B=int(st.qpos.shape[0]), nq=int(m.nq),
               steps=res.steps, sim_time=res.sim_time,
               at_rest=res.at_rest, wall_s=wall, first_chunk_s=res.wall["compile"], **res.diagnostics)
    (out / f"mjx_check{tag}.json").write_text(json.dumps(rec, indent=1, default=float))
    return rec


def check_spec(grains: int = 250):
    """The small scene of the backend check: constant 1 cm spheres, loose pour, auto-sized box.

    Contact settings are pinned (pyramidal cones, solimp 0.9 / 0.95 over 0.1 mm: preset
    'balanced' as of the first GPU check) so that later preset changes cannot make the
    backends' runs of one check differ."""
    from particula_mj import spec as S
    solver = S.SolverSettings(max_layer_time=10.0, cone="pyramidal", solimp=(0.9, 0.95, 1e-4))
    return S.PackSpec(name="mjx_check", grain_count=grains, seed=8, layers=(S.Layer(rest_time=0.1),),
                      container=S.Container(size=(1.0, 1.0, 0.5)), solver=solver)


def prepare_check(folder: Path, realizations: int, grains: int) -> None:
    """Host (needs the package): plan the MJX batch of ``realizations`` of :func:`check_spec`
    with run_specs_mjx's planner and write the model and staged pour for :func:`mjx_check`."""
    import mujoco
    from particula_mj.sim.mjx import pour as mp_
    from particula_mj.sim.batch import realization_specs
    folder.mkdir(parents=True, exist_ok=True)
    plan = mp_.plan_batch(realization_specs(check_spec(grains), realizations), "warp")
    mujoco.mj_saveModel(plan.mjx_model, str(folder / "scene.mjb"), None)
    st = plan.staged
    np.savez(folder / "staged.npz", qpos=st.qpos, qvel=st.qvel, release_step=st.schedule.release_step,
             vcap=st.schedule.max_fall_speed, cell=st.cell, grid=np.array(st.grid), top=st.top,
             chunk=max(1, int(round(mp_.CHUNK_SECONDS / plan.opts.timestep))), settle_speed=plan.opts.settle_speed,
             max_time=plan.opts.max_layer_time, min_time=plan.specs[0].layers[0].rest_time)


def compare_check(result: Path, realizations: int, grains: int, wall_band: float, workers: int) -> dict:
    """Host: packs and summaries from the device's final qpos, versus backend 'cpu' packs of
    the same specs; mean, std and 95% CI of the porosities of each backend."""
    from particula_mj.sim.mjx import pour as mp_
    from particula_mj.analysis.summary import summarize
    from particula_mj.sim.batch import METRICS, SweepTable, realization_specs, run_specs
    specs = realization_specs(check_spec(grains), realizations)
    z = np.load(result)
    plan = mp_.plan_batch(specs, "warp")
    packs = mp_.finish_packs(plan, z["qpos"], {"steps": int(z["steps"])})
    mjx = [summarize(p, float(z["wall"]) / len(packs), wall_band) for p in packs]
    cpu = run_specs(specs, "cpu", workers=workers, wall_band=wall_band)
    raw = {m: np.array([[getattr(s, m) for s in mjx], [getattr(s, m) for s in cpu]], float) for m in METRICS}
    table = SweepTable("backend", ("mjx-" + str(z["impl"]), "cpu"), raw, np.array([[s.seed for s in mjx]] * 2))
    print(table.format(), flush=True)
    rows = table.to_rows()
    for r in rows:
        print({k: round(v, 4) if isinstance(v, float) else v for k, v in r.items()}, flush=True)
    return dict(rows=rows, raw={m: v.tolist() for m, v in raw.items()})


def _cpu_pour_wall(args):
    return cpu_pour(*args)["pour_wall_s"]


def cpu_pool(ns, workers: int, pour_steps: int, out: Path | None = None, grains: str = "sphere") -> list[dict]:
    """``workers`` CPU pours of each N at once in a process pool (one per core): measured
    realizations per hour of the whole host."""
    recs = []
    with mp.get_context("spawn").Pool(workers) as pool:
        pool.map(_cpu_pour_wall, [(8, 50, grains)] * workers)  # warm the workers (imports)
        for n in ns:
            t0 = time.perf_counter()
            walls = pool.map(_cpu_pour_wall, [(n, pour_steps, grains)] * workers)
            wall = time.perf_counter() - t0
            rec = dict(impl="cpu-pool", N=n, grains=grains, workers=workers, pours=workers, wall_s=wall,
                       mean_pour_s=float(np.mean(walls)), realizations_per_hour=workers * 3600.0 / wall)
            print(json.dumps(rec), flush=True)
            recs.append(rec)
            if out is not None:
                (out / f"cpu_pool{'' if grains == 'sphere' else '_' + grains}.json").write_text(json.dumps(recs, indent=1))
    return recs


def steps_per_pour(quick: bool = False) -> int:
    """Steps of one pour (POUR_TIME at TIMESTEP; 100 for --quick), in whole chunks."""
    steps = 100 if quick else int(round(POUR_TIME / TIMESTEP))
    return int(math.ceil(steps / CHUNK) * CHUNK)


def _positive(kind):
    def parse(text):
        value = kind(text)
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{text!r}: must be > 0")
        return value
    return parse


def main(argv=None):
    global TIMESTEP, ITERATIONS
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget-s", type=float, default=470.0, help="wall seconds for the GPU plan")
    ap.add_argument("--cap-s", type=float, default=25.0, help="stepping seconds per configuration")
    ap.add_argument("--quick", action="store_true", help="tiny plan for a CPU check")
    ap.add_argument("--no-cpu", action="store_true", help="skip the CPU MuJoCo baseline")
    ap.add_argument("--out", default=os.environ.get("OUT", "out"))
    ap.add_argument("--mjx-check", metavar="DIR", help="only pour the host-staged batch in DIR (scene.mjb, staged.npz)")
    ap.add_argument("--impl", default="warp", help="impl for --mjx-check")
    ap.add_argument("--solver", help="--mjx-check: override the solver (CG, Newton)")
    ap.add_argument("--iterations", type=int, help="--mjx-check: override the solver iterations")
    ap.add_argument("--max-time", type=float, help="--mjx-check: override the time limit, s simulated")
    ap.add_argument("--tag", default="", help="--mjx-check: output name suffix")
    ap.add_argument("--settle-factor", type=float, default=None,
                    help="--mjx-check: freeze a world when its fastest grain is below this x the settle speed "
                         "(default: mjx.pour.FREEZE_SPEED_FACTOR, as backend 'mjx')")
    ap.add_argument("--cpu-pool", type=int, default=0, metavar="W",
                    help="only time W CPU pours at once per N in a W-process pool")
    ap.add_argument("--prepare-check", metavar="DIR", help="host: stage the backend check's batch into DIR")
    ap.add_argument("--compare-check", metavar="NPZ", help="host: compare the device's mjx_check.npz with backend cpu")
    ap.add_argument("--check-realizations", type=int, default=16)
    ap.add_argument("--check-grains", type=int, default=250)
    ap.add_argument("--grains", choices=("sphere", "perlin"), default="sphere",
                    help="grain shape of the timing plan and --cpu-pool (perlin: amplitude 0.2 hulls, 32 vertices)")
    ap.add_argument("--plan", help="timing plan as impl:N:B,... (default: the built-in plan)")
    ap.add_argument("--skip-correctness", action="store_true",
                    help="timing plan: skip the MJX-vs-CPU and overflow checks (a short device call)")
    ap.add_argument("--timestep", type=_positive(float), help=f"timing plan and --cpu-pool: timestep, s (default {TIMESTEP})")
    ap.add_argument("--cg-iterations", type=_positive(int),
                    help=f"timing plan and --cpu-pool: CG iterations (default {ITERATIONS}; {PERLIN_ITERATIONS} "
                         "with --grains perlin)")
    args = ap.parse_args(argv)
    if args.timestep is not None:
        TIMESTEP = args.timestep
        os.environ["REALIZATIONS_TIMESTEP"] = repr(args.timestep)
    cg = args.cg_iterations if args.cg_iterations is not None else PERLIN_ITERATIONS if args.grains == "perlin" else None
    if cg is not None:
        ITERATIONS = cg
        os.environ["REALIZATIONS_CG_ITERATIONS"] = str(cg)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.prepare_check:
        return prepare_check(Path(args.prepare_check), args.check_realizations, args.check_grains)
    if args.compare_check:
        rec = compare_check(Path(args.compare_check), args.check_realizations, args.check_grains, 1.0, os.cpu_count() or 1)
        (out / "mjx_vs_cpu.json").write_text(json.dumps(rec, indent=1, default=float))
        return
    if args.mjx_check or args.cpu_pool:
        if args.mjx_check:
            rec = mjx_check(Path(args.mjx_check), out, args.impl, args.solver, args.iterations, args.max_time, args.tag,
                            args.settle_factor)
            print("mjx_check:", json.dumps(rec, default=float), flush=True)
        if args.cpu_pool:
            cpu_pool((100, 250, 500, 1000), args.cpu_pool, steps_per_pour(), out, args.grains)
        return
    t_begin = time.perf_counter()
    plan = QUICK_PLAN if args.quick else PLAN
    if args.plan:
        plan = [(i, int(n), int(b)) for i, n, b in (item.split(":") for item in args.plan.split(","))]
    tag = ("" if args.grains == "sphere" else "_" + args.grains) + (f"_dt{TIMESTEP * 1e3:g}ms" if args.timestep else "") \
        + (f"_cg{ITERATIONS}" if args.cg_iterations else "")
    pour_steps = steps_per_pour(args.quick)
    cpu_ns = (8, 27) if args.quick else (100, 250, 500, 1000)
    pool = None
    cpu_jobs = []
    if not args.no_cpu:
        pool = mp.get_context("spawn").Pool(len(cpu_ns))
        cpu_jobs = [pool.apply_async(cpu_pour, (n, pour_steps, args.grains)) for n in cpu_ns]
    info = device_info()
    print("device:", json.dumps(info), flush=True)
    try:
        import warp  # noqa: F401
        have_warp = True
    except Exception:  # noqa: BLE001
        have_warp = False
    results = []
    checks = {} if args.skip_correctness else correctness(["jax", "warp"] if have_warp else ["jax"])
    print("correctness:", json.dumps(checks), flush=True)

    def save():
        payload = dict(device=info, correctness=checks, settings=dict(grains=args.grains, radius=RADIUS, timestep=TIMESTEP, pour_time=POUR_TIME,
                                                  pour_steps=pour_steps, iterations=ITERATIONS,
                                                  ls_iterations=LS_ITERATIONS, chunk=CHUNK, drop=DROP),
                       results=results, elapsed_s=time.perf_counter() - t_begin)
        (out / f"realizations_gpu{tag}.json").write_text(json.dumps(payload, indent=1, default=float))
        (out / f"realizations_gpu{tag}.txt").write_text(table(results) + "\n")

    for impl, n, nworld in plan:
        left = args.budget_s - (time.perf_counter() - t_begin)
        if left < 20:
            print(f"budget spent: stop before {impl} N={n} B={nworld}", flush=True)
            break
        if impl == "warp" and not have_warp:
            results.append(dict(impl=impl, N=n, B=nworld, status="skipped", reason="warp-lang not importable"))
            continue
        t0 = time.perf_counter()
        try:
            rec = run_config(impl, n, nworld, min(args.cap_s, max(5.0, left - 15)), pour_steps, args.grains)
        except Exception as exc:  # noqa: BLE001 - record and go on
            rec = dict(impl=impl, N=n, B=nworld, status="error", reason=f"{type(exc).__name__}: {exc}",
                       trace=traceback.format_exc()[-2000:])
        rec["config_wall_s"] = time.perf_counter() - t0
        results.append(rec)
        print(json.dumps({k: v for k, v in rec.items() if k != "trace"}, default=float), flush=True)
        save()
    for job in cpu_jobs:
        try:
            results.append(job.get(timeout=max(1.0, args.budget_s + 60 - (time.perf_counter() - t_begin))))
        except Exception as exc:  # noqa: BLE001
            results.append(dict(impl="cpu", status="error", reason=repr(exc)))
    if pool is not None:
        pool.terminate()
    save()
    print(table(results), flush=True)


if __name__ == "__main__":
    main()
