"""PackSpecs -> packs through MJX: the realizations of one spec poured as one batch.

:func:`run_specs_mjx` is what ``sim/batch.py`` calls for ``backend='mjx'``. Specs that differ
only by their seed (the realizations of one spec) become one MJX batch, one world each:

1. host, CPU builder: the population (``plan_population``) and the MuJoCo scene
   (``scene_layout`` / ``new_scene`` / ``add_grains``) of the group's first spec, every grain
   added and marked released (collisions and gravity on, no parking);
2. host: :func:`~.checks.check_mjx_compatible`, and each world staged with
   :func:`~.staging.stage_pour` from its own spec's seed (so a world's pack depends on its
   spec, not on the batch it ran in);
3. device: :func:`pour_until_rest` steps the batch until every world is at rest (fastest
   released grain below the settle speed at the ends of two chunks in a row; a world at
   rest is frozen, like a sleeping island) or the spec's ``solver.max_layer_time`` has
   passed (an error, as on the CPU);
4. host: one CPU ``mj_forward`` per world with the final state gives the contacts (float64),
   and the pack is assembled and checked exactly as the CPU pour's (``assemble_pack`` /
   ``check_pack``) and summarised with ``analysis.summary.summarize``.

Specs with several beds, shaking or a lid run the whole protocol batched (:mod:`.protocol`);
what does not batch (cementing or disappearing beds, shaking during a bed's release, a lid in
height mode) is refused with a ValueError before anything runs (use backend 'cpu').

The device side (:func:`pour_until_rest`) needs only numpy, mujoco and jax: the host side
imports the rest of the package when it is called, so ``benchmarks/realizations.py`` can import
this module on a device machine that lacks the package's other dependencies.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Sequence

import mujoco
import numpy as np

from ...errors import LayerNotSettled
from .backend import MjxBatch, WarpBudget
from .checks import IMPLS, check_mjx_compatible
from .staging import WALL_CLEARANCE, batch_key, ReleaseSchedule, StagedPour, grain_layout, stage_pour

if TYPE_CHECKING:  # host side only: the CPU simulation loads the rest of the package
    from ..cpu import Simulation

REST_CHUNKS = 2
"""Consecutive chunk ends with every world's fastest grain below the settle speed = at rest."""
CHUNK_SECONDS = 0.05
"""Simulated seconds per jitted chunk (NaN / budget checks and the rest test in between)."""
FREEZE_SPEED_FACTOR = 0.5
"""A world is frozen once its fastest grain is below this x the spec's settle speed (at two
chunk ends in a row). Measured (benchmarks/RESULTS.md, "the porosity check"; 16 worlds of 250
spheres, MuJoCo Warp): freezing at the settle speed itself left the packs 0.007 looser in
bulk porosity than backend 'cpu' (outside the 95 % intervals), at half of it they agreed in
bulk and interior porosity, for 1.85x the simulated time."""
STAGING_SPACING = 1.05
"""Staging lattice cell over the largest grain's bounding diameter (see :func:`plan_batch`)."""


# --- device side: numpy, mujoco, jax only ---------------------------------------------------

@dataclass
class PourResult:
    """Outcome of :func:`pour_until_rest`.

    Attributes:
        qpos, qvel: (B, nq), (B, nv) final states (float64 copies of the device's float32).
        steps: steps taken.
        sim_time: simulated seconds.
        at_rest: every world at rest at the end.
        max_speed: (B,) fastest released grain of each world at the end, m/s.
        wall: seconds: 'compile' (first chunk, JIT and kernel builds included), 'run' (all).
        diagnostics: peak Warp contacts / constraint rows, chunks, segments.
    """

    qpos: np.ndarray
    qvel: np.ndarray
    steps: int
    sim_time: float
    at_rest: bool
    max_speed: np.ndarray
    wall: dict[str, float]
    diagnostics: dict[str, Any] = field(default_factory=dict)


def pour_until_rest(batch: MjxBatch, staged: StagedPour, *, settle_speed: float, max_time: float,
                    min_time: float = 0.0, segment_time: float = 0.1, on_segment=None) -> PourResult:
    """Step a staged batch until every world is at rest, or ``max_time`` simulated seconds.

    The first segment covers the release of the last layer and its fall through the column
    (plus ``min_time``); then segments of ``segment_time`` s follow. A world is at rest once
    its fastest released grain has been below ``settle_speed`` at the ends of
    :data:`REST_CHUNKS` chunks in a row; from the next segment on it is frozen (every grain
    held at its pose, as the CPU pour's sleeping islands are), so a world's pack does not
    depend on how long the other worlds of its batch take, and a float32 pile cannot creep
    (MuJoCo Warp's piles compact slowly while stepped at rest, see docs/mjx.md). A segment
    continues the previous one's state: held grains sit at their poses, so the state carries
    on as the hold pose.

    Args:
        batch: the MJX batch (its ``chunk_steps`` sets the check interval).
        staged: staged initial states and release schedule (:func:`~.staging.stage_pour`).
        settle_speed: m/s.
        max_time: simulated seconds before giving up (the result then has ``at_rest`` False).
        min_time: simulated seconds to run at least after the last release.
        segment_time: simulated seconds per further segment (the freezing granularity).
        on_segment: optional callable(steps, qpos (B, nq)) after each segment.

    Returns:
        The final states; ``diagnostics['rest_time']`` (B,) s at which each world came to
        rest (NaN: never).

    Raises:
        BudgetOverflow, SimulationDiverged: from the batch.
    """
    dt = float(batch.model.opt.timestep)
    top = staged.top
    fall = top / staged.schedule.max_fall_speed if math.isfinite(staged.schedule.max_fall_speed) else \
        math.sqrt(2 * top / max(-float(batch.model.opt.gravity[2]), 1e-9))
    first = staged.schedule.last_release + int(math.ceil((1.2 * fall + min_time) / dt))
    seg = max(batch.chunk_steps, int(round(segment_time / dt)))
    max_steps = int(math.ceil(max_time / dt))
    qpos, qvel = staged.qpos, staged.qvel
    release = staged.schedule.release_step.astype(np.int64)
    frozen_step = np.iinfo(np.int32).max // 2
    nw = batch.nworld
    calm = np.zeros(nw, int)
    frozen = np.zeros(nw, bool)
    rest_time = np.full(nw, np.nan)
    done, nseg = 0, 0
    peaks = {"peak_nacon": 0, "peak_nefc": 0}
    wall = {"compile": math.nan, "run": 0.0}
    speed = np.full(nw, np.inf)
    while True:
        n = min(first if nseg == 0 else seg, max(max_steps - done, batch.chunk_steps))
        rel = np.maximum(release - done, 0)
        rel[frozen] = frozen_step
        qvel = np.where(frozen[:, None], 0.0, qvel)
        res = batch.run(qpos, qvel, ReleaseSchedule(rel.astype(np.int32), staged.schedule.max_fall_speed),
                        nsteps=n)
        if nseg == 0:
            wall["compile"] = res.wall.get("first_chunk", math.nan)
        wall["run"] += res.wall["run"] + res.wall["init"]
        nseg += 1
        qpos, qvel = res.qpos, res.qvel
        for step, s in zip(res.diagnostics["step"], res.diagnostics["max_speed"]):
            speed = np.where(frozen, 0.0, np.asarray(s, float))
            calm = np.where(speed < settle_speed, calm + 1, 0)
            newly = (calm >= REST_CHUNKS) & np.isnan(rest_time)
            rest_time[newly] = (done + step) * dt
        done += res.steps
        frozen |= calm >= REST_CHUNKS
        if on_segment is not None:
            on_segment(done, qpos)
        if res.diagnostics["peak_nacon"]:
            peaks["peak_nacon"] = max(peaks["peak_nacon"], int(max(res.diagnostics["peak_nacon"])))
            peaks["peak_nefc"] = max(peaks["peak_nefc"], int(np.max(np.stack(res.diagnostics["peak_nefc"]))))
        if frozen.all() or done >= max_steps:
            break
    return PourResult(qpos, qvel, done, done * dt, bool(frozen.all()), speed, wall,
                      dict(peaks, segments=nseg, chunk_steps=batch.chunk_steps, rest_time=rest_time.tolist()))


# --- host side: specs, scene, packs ----------------------------------------------------------

def _cpu_only(what: str) -> ValueError:
    return ValueError(f"backend 'mjx' cannot batch {what}; use backend 'cpu' (or 'dask') for such specs")


def is_plain_pour(spec) -> bool:
    """One loose bed without shaking or lid: the staged pour of :func:`pour_until_rest`."""
    return (spec.protocol == "loose" and not spec.uses_lid and len(spec.layers) == 1
            and spec.layers[0].shake == "none")


def check_batchable(spec) -> None:
    """Refuse a spec whose protocol does not batch (:func:`.protocol.check_protocol_batchable`).

    Every other spec batches: a plain loose pour by :func:`pour_until_rest`, the rest (beds,
    shaking, a lid) by :func:`.protocol.run_protocol`. Realizations share the grains (shapes
    and sizes) of the batch's first spec.

    Raises:
        ValueError: names the reason and suggests backend 'cpu'.
    """
    from .protocol import check_protocol_batchable

    check_protocol_batchable(spec)


def group_specs(specs: Sequence) -> list[list[int]]:
    """Indices of ``specs`` grouped by everything but the seed (first-seen order)."""
    groups: dict[str, list[int]] = {}
    for i, s in enumerate(specs):
        groups.setdefault(batch_key(s), []).append(i)
    return list(groups.values())


@dataclass
class BatchPlan:
    """Host-side state of one MJX batch (see :func:`plan_batch`).

    Attributes:
        specs: the batch's specs, one a world.
        pop, opts, layout: population, solver options, scene layout (of the first spec).
        mjspec: the scene (every grain added, released).
        sim: the CPU simulation of the scene, every grain released (float64: the packs'
            poses and contacts).
        mjx_model: the model handed to MJX (sleeping off).
        staged: staged pour, world i from ``specs[i].seed``.
    """

    specs: list
    pop: Any
    opts: Any
    layout: Any
    mjspec: mujoco.MjSpec
    sim: "Simulation"
    mjx_model: mujoco.MjModel
    staged: StagedPour

    @property
    def nworld(self) -> int:
        return len(self.specs)

    @property
    def shape_library_seed(self) -> int | None:
        """Seed of the spec whose random shapes (Perlin, deformed cube) every world of the
        batch uses (the first spec's), or None when no shape is random."""
        from ...plan.population import RANDOM_SHAPE_KINDS

        random = any(g.shape.kind in RANDOM_SHAPE_KINDS for layer in self.specs[0].layers for g in layer.groups)
        return int(self.specs[0].seed) if random else None


def plan_batch(specs: Sequence, impl: str, spacing: float | None = None) -> BatchPlan:
    """Build the scene of a batch of specs that differ only by seed and stage every world.

    Raises:
        ValueError: a spec that does not batch (:func:`check_batchable`), specs that differ by
            more than the seed, or a pair of geoms ``impl`` cannot collide.
    """
    from ...container import lattice_half_extent
    from ...scene import builder
    from ..cpu import Simulation
    from ...plan.population import plan_population
    from ..assemble import new_pack_scene

    specs = list(specs)
    for s in specs:
        check_batchable(s)
        if not is_plain_pour(s):
            raise ValueError("plan_batch stages one loose bed without shaking or lid; "
                             "plan beds, shaking and lids with protocol.plan_protocol_batch")
    if len({batch_key(s) for s in specs}) != 1:
        raise ValueError("one MJX batch holds specs that differ only by their seed")
    spec = specs[0]
    pop = plan_population(spec)
    opts, layout, mjs, _ = new_pack_scene(spec, pop)  # no lid, no shaker: check_batchable
    idx = np.arange(pop.n)
    builder.add_grains(mjs, pop, idx, opts, layout)
    builder.set_released_in_spec(mjs, idx)
    sim = Simulation.all_released(pop, opts, mjs, layout)  # the packs' contacts and poses
    mjx_model = mjs.compile()
    mjx_model.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    check_mjx_compatible(mjx_model, impl)
    d_max = float(2 * pop.radius.max())
    half = lattice_half_extent(pop.container, WALL_CLEARANCE * d_max)
    drop = opts.drop_height * float(pop.diameter.mean())
    lay = grain_layout(mjx_model)
    spacing = STAGING_SPACING if spacing is None else spacing
    worlds = [stage_pour(mjx_model, int(s.seed), 1, half_extent=half, z_start=float(pop.container.size[2]),
                            drop_height=drop, rate=opts.deposition_rate, spacing=spacing, layout=lay) for s in specs]
    staged = StagedPour(np.concatenate([w.qpos for w in worlds]), np.concatenate([w.qvel for w in worlds]),
                           ReleaseSchedule(np.concatenate([w.schedule.release_step for w in worlds]),
                                              worlds[0].schedule.max_fall_speed),
                           worlds[0].cell, worlds[0].grid, worlds[0].top)
    return BatchPlan(specs, pop, opts, layout, mjs, sim, mjx_model, staged)


def finish_packs(plan: BatchPlan, qpos: np.ndarray, provenance: dict | None = None) -> list:
    """One Pack per world from final ``qpos`` (B, nq): contacts by a CPU ``mj_forward``
    (float64, every grain awake), assembled and checked as the CPU pour's packs.

    Raises:
        RunFailed: a grain ended outside the container (``check_pack``).
    """
    from ..assemble import finish_pack, provenance as base_provenance

    sim = plan.sim
    packs = []
    for w, spec in enumerate(plan.specs):
        sim.reset_state(qpos[w])
        prov = base_provenance(spec, plan.opts, "mjx", world=w, batch_size=plan.nworld,
                               shape_library_seed=plan.shape_library_seed, **(provenance or {}))
        packs.append(finish_pack(spec, sim, prov))
    return packs


def _default_impl() -> str:
    try:
        import jax

        return "warp" if jax.devices()[0].platform == "gpu" else "jax"
    except Exception:  # noqa: BLE001
        return "jax"


def run_specs_mjx(specs: Sequence, out_dir: str | None = None, wall_band: float | None = None, impl: str | None = None,
                  max_batch: int | None = None, chunk_time: float = CHUNK_SECONDS,
                  budget: WarpBudget | None = None) -> list:
    """Build every spec with MJX, the realizations of one spec batched; results in input order.

    Args:
        specs: the packs to build (see the module docstring for what batches).
        out_dir: folder to write the packs to (None: not written).
        wall_band: interior band for the summaries, mean diameters (None: adapted to each pack).
        impl: 'warp' (default where JAX sees a GPU) or 'jax' (default elsewhere).
        max_batch: most worlds per batch (None: a whole group of realizations).
        chunk_time: simulated seconds per jitted chunk.
        budget: impl='warp' budgets (default :func:`~.backend.warp_budget`).

    Returns:
        One :class:`~particula_mj.analysis.summary.Summary` per spec.

    Raises:
        ValueError: a spec that does not batch (the message says why and suggests 'cpu').
        LayerNotSettled: a batch not at rest after ``solver.max_layer_time``.
    """
    impl = impl or _default_impl()
    if impl not in IMPLS:
        raise ValueError(f"impl = {impl!r}: must be one of {', '.join(IMPLS)}")
    specs = list(specs)
    for s in specs:
        check_batchable(s)
    out: list = [None] * len(specs)
    for group in group_specs(specs):
        step = max_batch or len(group)
        for k in range(0, len(group), step):
            ids = group[k:k + step]
            if not is_plain_pour(specs[ids[0]]):
                _run_protocol_group(specs, ids, impl, chunk_time, budget, out_dir, wall_band, out)
                continue
            t0 = time.perf_counter()
            plan = plan_batch([specs[i] for i in ids], impl)
            t_plan = time.perf_counter() - t0
            chunk = max(1, int(round(chunk_time / plan.opts.timestep)))
            batch = MjxBatch(plan.mjx_model, plan.nworld, impl=impl, chunk_steps=chunk, budget=budget)
            rest = plan.specs[0].layers[0].rest_time
            res = pour_until_rest(batch, plan.staged, settle_speed=FREEZE_SPEED_FACTOR * plan.opts.settle_speed,
                                  max_time=plan.opts.max_layer_time, min_time=rest)
            if not res.at_rest:
                raise LayerNotSettled(
                    f"MJX batch of {plan.nworld} world(s): not at rest after {res.sim_time:.2f} s simulated (fastest "
                    f"grain {float(res.max_speed.max()):.3g} m/s, freezing below {FREEZE_SPEED_FACTOR} x the settle "
                    f"speed {plan.opts.settle_speed:.3g} m/s): "
                    "raise solver.max_layer_time or solver.settle_speed")
            t1 = time.perf_counter()
            packs = finish_packs(plan, res.qpos, _batch_provenance(impl, res, chunk))
            wall = (t_plan + res.wall["run"]) / plan.nworld + (time.perf_counter() - t1) / plan.nworld
            _save_and_summarize(packs, [specs[i] for i in ids], ids, out, wall, wall_band, out_dir)
    return out


def _run_protocol_group(specs, ids, impl, chunk_time, budget, out_dir, wall_band, out) -> None:
    """One batch of a spec with beds, shaking or a lid (:mod:`.protocol`); fills ``out``.

    Raises:
        LayerNotSettled: a world that failed or did not finish (its message).
    """
    from .protocol import finish_protocol_packs, new_stepper, plan_protocol_batch, run_protocol

    t0 = time.perf_counter()
    plan = plan_protocol_batch([specs[i] for i in ids], impl)
    stepper = new_stepper(plan, impl, chunk_time, budget)
    t_plan = time.perf_counter() - t0
    res = run_protocol(stepper, plan)
    bad = [w for w in range(plan.nworld) if not res.done[w]]
    if bad:
        w = bad[0]
        raise LayerNotSettled(f"MJX batch of {plan.nworld} world(s): {len(bad)} did not finish, e.g. world {w} (seed "
                              f"{plan.specs[w].seed}): {res.worlds[w].get('failure')}; raise solver.max_layer_time "
                              "or solver.settle_speed, or use backend 'cpu'")
    t1 = time.perf_counter()
    packs = finish_protocol_packs(plan, res, _batch_provenance(impl, res, stepper.chunk_steps))
    wall = (t_plan + res.wall["run"] + time.perf_counter() - t1) / plan.nworld
    _save_and_summarize(packs, [specs[i] for i in ids], ids, out, wall, wall_band, out_dir)


def _batch_provenance(impl: str, res, chunk_steps: int) -> dict:
    """The batch's share of each pack's provenance: MJX implementation, steps, time, budgets."""
    return {"mjx": {"impl": impl, "steps": res.steps, "simulated_time": res.sim_time,
                    "chunk_steps": chunk_steps, "wall": res.wall, **res.diagnostics},
            "steps": res.steps, "simulated_time": res.sim_time}


def _save_and_summarize(packs: list, specs: Sequence, ids: Sequence[int], out: list, wall: float,
                        wall_band: float | None, out_dir: str | None) -> None:
    """Write each pack (when ``out_dir``) and put its summary at ``out[ids[k]]``."""
    from pathlib import Path

    from ...analysis.summary import summarize

    for i, spec, pack in zip(ids, specs, packs):
        path = ""
        if out_dir:
            path = str(Path(out_dir) / f"{spec.name}_seed{spec.seed}.h5")
            pack.save(path)
        out[i] = summarize(pack, wall, wall_band, path)
