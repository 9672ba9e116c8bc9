"""MJX backend: many worlds of one model stepped together (``jax.vmap``) on CPU or GPU.

This module is the single host/device boundary for MJX. On the host side it takes a
compiled :class:`mujoco.MjModel` and numpy arrays; the device side only ever sees arrays.
It does not know about :class:`~particula_mj.spec.PackSpec`: a caller (:mod:`.pour`) builds
the model with the scene builder, stages the grains with :func:`.staging.stage_pour`, runs
:class:`MjxBatch` and turns the final poses into packs.

Two MJX implementations, chosen with ``impl``:

* ``'jax'``: MJX's own JAX pipeline. It has no real broadphase: every candidate geom pair
  gets contact slots, and the constraint Jacobian is dense (``nefc x nv`` per world), so
  memory grows with the square of the grain count. :func:`.checks.estimate_jax_footprint` and
  :func:`.checks.check_jax_fits` say whether a scene fits and refuse it otherwise. Its collision
  table also lacks some pairs (ellipsoid/cylinder against box/mesh):
  :func:`.checks.check_mjx_compatible` names them.
* ``'warp'``: MuJoCo Warp through MJX (``mjx.put_model(m, impl='warp')``; MJX 3.17 ships
  its own copy of MuJoCo Warp under ``mujoco.mjx.third_party`` and needs only
  ``warp-lang``). A real broadphase and a sparse Jacobian; fixed contact/constraint budgets
  (``naconmax`` over all worlds, ``njmax`` per world, see :func:`warp_budget`) that are
  checked for overflow after every chunk of steps (:class:`BudgetOverflow`). Float32.

Units are SI. Shapes use ``B`` for worlds, ``n`` for grains, ``nq``/``nv`` for the model.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import mujoco
import numpy as np

from ...errors import BudgetOverflow, SimulationDiverged
from .checks import check_jax_fits, check_mjx_compatible
from .staging import GrainLayout, ReleaseSchedule, grain_layout

# Bits of MuJoCo Warp's per-world ``Data.overflow`` mask (mujoco_warp types.OverflowType) that
# mean a budget was too small, and the budget to raise. ITERATIONS / LS_ITERATIONS (solver
# iteration limit reached) are not budget overflows; they are reported as diagnostics.
_OVERFLOW_BUDGETS = {
    1 << 0: "njmax (constraint rows per world)",
    1 << 1: "njmax_nnz (non-zeros of the sparse constraint Jacobian)",
    1 << 2: "naconmax (broadphase candidate pairs, all worlds)",
    1 << 3: "naconmax (contacts, all worlds)",
    1 << 4: "naccdmax (convex-collision contacts, all worlds)",
    1 << 5: "height-field contacts",
    1 << 7: "nvmax (awake dofs)",
    1 << 8: "EPA horizon buffer",
}
_OVERFLOW_ITERATIONS = (1 << 9) | (1 << 10)


# --- impl='warp' budgets -------------------------------------------------------------------

@dataclass(frozen=True)
class WarpBudget:
    """MuJoCo Warp allocation budgets.

    Attributes:
        naconmax: contacts over all worlds of the batch.
        njmax: constraint rows per world.
        naccdmax: convex-collision (GJK/EPA) contacts over all worlds; None: naconmax.
    """

    naconmax: int
    njmax: int
    naccdmax: int | None = None


def warp_budget(model: mujoco.MjModel, nworld: int, contacts_per_grain: float | None = None,
                safety: float = 1.25, layout: "GrainLayout | None" = None) -> WarpBudget:
    """Contact and constraint budgets sized from the scene.

    A settled pack has a mean coordination of ~6 (monodisperse spheres, ~3 contacts a grain
    counted once) plus wall contacts; convex grains touch with up to 4 points a pair. The
    defaults cover that with room for the impacts of the pour: 6 contacts a grain for
    spheres only, 16 with boxes/meshes/cylinders. Overflow is still checked every chunk.

    Args:
        model: compiled model.
        nworld: worlds in the batch.
        contacts_per_grain: contacts (points) a grain; default from the grain geom types.
        safety: multiplier on top.
        layout: grain layout (default :func:`grain_layout`).

    Returns:
        The budget.
    """
    layout = layout or grain_layout(model)
    n = max(layout.n, 1)
    if contacts_per_grain is None:
        geoms = np.flatnonzero(np.isin(np.asarray(model.geom_bodyid), layout.body))
        types = set(np.asarray(model.geom_type)[geoms].tolist())
        round_only = types <= {int(mujoco.mjtGeom.mjGEOM_SPHERE), int(mujoco.mjtGeom.mjGEOM_CAPSULE),
                               int(mujoco.mjtGeom.mjGEOM_ELLIPSOID)}
        contacts_per_grain = 6.0 if round_only else 16.0
        contacts_per_grain *= max(1.0, len(geoms) / n) ** 0.5  # several convex parts a grain
    ncon_world = int(math.ceil(safety * contacts_per_grain * n)) + 16
    condim = int(np.max(model.geom_condim)) if model.ngeom else 3
    rows = condim if model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC else max(1, 2 * (condim - 1))
    njmax = ncon_world * rows + int(model.neq) * 6 + int(np.sum(model.jnt_limited))
    return WarpBudget(naconmax=int(ncon_world * nworld), njmax=int(njmax))


# --- the batched stepper --------------------------------------------------------------------

@dataclass
class BatchResult:
    """Outcome of :meth:`MjxBatch.run`.

    Attributes:
        qpos: (B, nq) float64 final positions.
        qvel: (B, nv) float64 final velocities.
        steps: steps taken (nsteps rounded up to whole chunks).
        sim_time: simulated seconds.
        wall: seconds: 'init' (data on device), 'first_chunk' (includes JIT/kernel builds
            unless :meth:`MjxBatch.compile` ran first), 'run' (all chunks).
        diagnostics: per chunk (lists of length n_chunks): 'step' (end step), 'max_speed'
            (B,) m/s of released grains, 'kinetic_energy' (B,) J, 'peak_nefc' (B,) and
            'peak_nacon' (all worlds) for warp, 'iteration_limit' (B,) bool (warp: solver hit
            its iteration cap in the chunk).
        trajectory: (n_chunks, B, nq) qpos after each chunk when asked for, else None.
    """

    qpos: np.ndarray
    qvel: np.ndarray
    steps: int
    sim_time: float
    wall: dict[str, float]
    diagnostics: dict[str, list]
    trajectory: np.ndarray | None = None


def track_warp_budgets(d, peak_nefc, peak_nacon, iters):
    """Inside a jitted MuJoCo Warp step: the running peaks of constraint rows (per world) and
    contacts (all worlds), and the solver-iteration overflow flags, updated from ``d``."""
    import jax.numpy as jnp

    impl = d._impl
    return (jnp.maximum(peak_nefc, jnp.max(impl.nefc)), jnp.maximum(peak_nacon, jnp.max(impl.nacon)),
            iters | (jnp.max(impl.overflow) & _OVERFLOW_ITERATIONS))


class MjxBatch:
    """B worlds of one model, stepped in jitted chunks: ``jit(vmap(scan(step)))``.

    Build once per (model, B, impl, chunk) and call :meth:`run` with any initial states of
    that batch size. Grains are held and released per :class:`ReleaseSchedule`.

    Args:
        model: compiled model; checked with :func:`check_mjx_compatible`.
        nworld: B.
        impl: 'jax' or 'warp'.
        chunk_steps: steps per jitted scan; overflow/NaN checks run between chunks.
        budget: impl='warp' budgets; default :func:`warp_budget`.
        memory_bytes: impl='jax' memory to plan with (see :func:`check_jax_fits`).
        layout: grain layout (default :func:`grain_layout`).
        world_fields: impl='warp' only: device-model arrays that differ per world, {attribute
            path: (B, ...) array} (:meth:`.units.MergedPlan.world_fields`); MuJoCo Warp reads
            them as ``field[world]``.

    GPU memory: MuJoCo Warp allocates CUDA memory of its own (graphs, collision scratch) beside
    XLA's; JAX's default grab of 75 % of the GPU at its start made that fail at 1000 Perlin
    grains x 256 worlds on an H100. Set ``XLA_PYTHON_CLIENT_PREALLOCATE=false`` before JAX
    starts (``particula-mj`` and ``benchmarks/realizations.py`` do; a notebook must).
    """

    def __init__(self, model: mujoco.MjModel, nworld: int, *, impl: str = "jax", chunk_steps: int = 200,
                 budget: WarpBudget | None = None, memory_bytes: int | None = None,
                 layout: GrainLayout | None = None, world_fields: dict | None = None):
        check_mjx_compatible(model, impl)
        if nworld < 1:
            raise ValueError(f"nworld = {nworld!r}: must be >= 1")
        if chunk_steps < 1:
            raise ValueError(f"chunk_steps = {chunk_steps!r}: must be >= 1")
        import jax
        from mujoco import mjx
        self.model = model
        self.nworld = int(nworld)
        self.impl = impl
        self.chunk_steps = int(chunk_steps)
        self.layout = layout or grain_layout(model)
        self.footprint = check_jax_fits(model, nworld, memory_bytes) if impl == "jax" else None
        if impl == "warp":
            # MuJoCo Warp also runs on the CPU (slowly): fine for checks, not for speed.
            self.budget = budget or warp_budget(model, nworld, layout=self.layout)
        else:
            self.budget = None
        self._jax, self._mjx = jax, mjx
        self._device = jax.devices()[0]
        self.mx = mjx.put_model(model, impl=impl, device=self._device)
        if impl == "warp":
            self.mx = _quiet_iteration_warnings(self.mx)
        if world_fields:
            if impl != "warp":
                raise ValueError("world_fields: per-world model arrays need impl='warp' (MJX's JAX collision "
                                 "table is fixed when it traces)")
            bad = {k: v.shape for k, v in world_fields.items() if v.shape[0] != self.nworld}
            if bad:
                raise ValueError(f"world_fields: leading dimension must be nworld = {self.nworld}; got {bad}")
            self.mx = jax.device_put(self.mx.tree_replace(dict(world_fields)), self._device)
        self._compiled = None
        # the Data argument is donated: the chunk's output reuses its buffers (one copy of the
        # impl='jax' dense Jacobian less)
        self._chunk = jax.jit(jax.vmap(self._world_chunk, in_axes=(0, 0, 0, None, None)), donate_argnums=(0,))

    # -- device side: arrays only ------------------------------------------------------------
    def _make_data(self, qpos, qvel):
        mjx = self._mjx
        if self.impl == "warp":
            d = mjx.make_data(self.model, impl="warp", naconmax=self.budget.naconmax,
                              njmax=self.budget.njmax, naccdmax=self.budget.naccdmax)
        else:
            d = mjx.make_data(self.mx)
        return d.replace(qpos=qpos.astype(d.qpos.dtype), qvel=qvel.astype(d.qvel.dtype))

    def _world_chunk(self, d, hold_qpos, release_step, vcap, k0):
        """One world: ``chunk_steps`` steps with hold/release and the fall-speed cap."""
        jnp = self._jax.numpy
        lax = self._jax.lax
        lay = self.layout
        q_grain = jnp.asarray(lay.q_grain)
        v_grain = jnp.asarray(lay.v_grain)
        vz_idx = jnp.asarray(lay.dofadr + 2)
        warp = self.impl == "warp"

        def body(carry, _):
            d, k, peak_nefc, peak_nacon, iters = carry
            d = self._mjx.step(self.mx, d)
            k = k + 1
            released = k >= release_step                        # (n,)
            padded = jnp.concatenate([released, jnp.ones((1,), bool)])
            qpos = jnp.where(padded[q_grain], d.qpos, hold_qpos)
            qvel = jnp.where(padded[v_grain], d.qvel, 0.0)
            vz = qvel[vz_idx]
            qvel = qvel.at[vz_idx].set(jnp.where(released, jnp.maximum(vz, -vcap), vz))
            d = d.replace(qpos=qpos, qvel=qvel)
            if warp:
                peak_nefc, peak_nacon, iters = track_warp_budgets(d, peak_nefc, peak_nacon, iters)
            return (d, k, peak_nefc, peak_nacon, iters), None

        zero = jnp.zeros((), jnp.int32)
        (d, k, peak_nefc, peak_nacon, iters), _ = lax.scan(
            body, (d, k0, zero, zero, zero), None, length=self.chunk_steps)
        released = k >= release_step
        v = d.qvel[lay.dofadr[:, None] + jnp.arange(3)]       # (n, 3) linear velocity
        speed = jnp.where(released, jnp.linalg.norm(v, axis=1), 0.0)
        finite = jnp.all(jnp.isfinite(d.qpos)) & jnp.all(jnp.isfinite(d.qvel))
        ke = 0.5 * jnp.sum(d.qvel * self._mass_diag(d))
        overflow = jnp.max(d._impl.overflow) if warp else zero
        stats = dict(max_speed=jnp.max(speed, initial=0.0), finite=finite, kinetic_energy=ke,
                     peak_nefc=peak_nefc, peak_nacon=peak_nacon, overflow=overflow, iterations=iters)
        return d, stats

    def _mass_diag(self, d):
        """Per-dof 'mass' for a cheap kinetic-energy figure: m v^2 for the linear dofs of a
        grain (its mass), I w^2 for the angular ones (diagonal inertia)."""
        m = self.model
        w = np.zeros(m.nv)
        for b, va in zip(self.layout.body, self.layout.dofadr):
            w[va:va + 3] = m.body_mass[b]
            w[va + 3:va + 6] = m.body_inertia[b]
        return self._jax.numpy.asarray(w, dtype=d.qvel.dtype) * d.qvel

    # -- host side ----------------------------------------------------------------------------
    def init(self, qpos: np.ndarray, qvel: np.ndarray | None = None):
        """Put B initial states on the device.

        Args:
            qpos: (B, nq).
            qvel: (B, nv); default zeros.

        Returns:
            A batched ``mjx.Data``.
        """
        jax = self._jax
        qpos = np.asarray(qpos, float)
        qvel = np.zeros((self.nworld, self.model.nv)) if qvel is None else np.asarray(qvel, float)
        if qpos.shape != (self.nworld, self.model.nq):
            raise ValueError(f"qpos shape {qpos.shape}: must be (B, nq) = ({self.nworld}, {self.model.nq})")
        if qvel.shape != (self.nworld, self.model.nv):
            raise ValueError(f"qvel shape {qvel.shape}: must be (B, nv) = ({self.nworld}, {self.model.nv})")
        dtype = np.float32 if self.impl == "warp" or not jax.config.jax_enable_x64 else np.float64
        d = jax.vmap(self._make_data)(jax.numpy.asarray(qpos, dtype), jax.numpy.asarray(qvel, dtype))
        # commit every leaf to the device: the chunk's outputs are committed, and inputs that
        # are not would make the second chunk compile again (same shapes, other shardings)
        return jax.device_put(d, self._device)

    def _args(self, d, hold, release, vcap, k):
        jnp = self._jax.numpy
        return (d, jnp.asarray(hold, d.qpos.dtype), jnp.asarray(release, jnp.int32),
                jnp.asarray(vcap, d.qpos.dtype), jnp.asarray(k, jnp.int32))

    def compile(self, qpos: np.ndarray | None = None) -> float:
        """Trace, lower and compile the chunk function ahead of the run.

        Args:
            qpos: (B, nq) a representative state (default: qpos0 in every world).

        Returns:
            Wall seconds spent (XLA compile; Warp kernels are built at the first call).
        """
        qpos = np.tile(self.model.qpos0, (self.nworld, 1)) if qpos is None else qpos
        t0 = time.perf_counter()
        d = self.init(qpos)
        args = self._args(d, qpos, np.zeros((self.nworld, self.layout.n), np.int32), math.inf, 0)
        self._compiled = self._chunk.lower(*args).compile()
        return time.perf_counter() - t0

    def run(self, qpos: np.ndarray, qvel: np.ndarray | None = None, schedule: ReleaseSchedule | None = None,
            *, nsteps: int, keep_trajectory: bool = False,
            callback: Callable[[int, dict], None] | None = None) -> BatchResult:
        """Step B worlds ``nsteps`` steps (rounded up to whole chunks).

        Args:
            qpos: (B, nq) initial positions; held grains stay at these poses until released.
            qvel: (B, nv) initial velocities (default zeros).
            schedule: release schedule (default: every grain free at once, no speed cap).
            nsteps: steps to take.
            keep_trajectory: also return qpos after each chunk.
            callback: called after each chunk with (step, chunk stats as numpy).

        Returns:
            The final states and diagnostics.

        Raises:
            BudgetOverflow: impl='warp' ran out of a budget (the message names it).
            SimulationDiverged: a world's state is no longer finite.
        """
        jax = self._jax
        schedule = schedule or ReleaseSchedule.immediate(self.nworld, self.layout.n)
        if schedule.release_step.shape != (self.nworld, self.layout.n):
            raise ValueError(f"release_step shape {schedule.release_step.shape}: must be (B, n) = "
                             f"({self.nworld}, {self.layout.n})")
        fn = self._compiled or self._chunk
        t0 = time.perf_counter()
        d = self.init(qpos, qvel)
        jax.block_until_ready(d.qpos)
        wall = {"init": time.perf_counter() - t0}
        nchunks = max(1, math.ceil(nsteps / self.chunk_steps))
        diag: dict[str, list] = {k: [] for k in ("step", "max_speed", "kinetic_energy", "peak_nefc",
                                                 "peak_nacon", "iteration_limit", "chunk_wall")}
        traj = []
        t_run = time.perf_counter()
        for c in range(nchunks):
            tc = time.perf_counter()
            d, stats = fn(*self._args(d, qpos, schedule.release_step, schedule.max_fall_speed, c * self.chunk_steps))
            stats = jax.tree.map(np.asarray, stats)
            dt_c = time.perf_counter() - tc
            if c == 0:
                wall["first_chunk"] = dt_c
            step = (c + 1) * self.chunk_steps
            self._check(stats, step)
            diag["step"].append(step)
            diag["max_speed"].append(stats["max_speed"])
            diag["kinetic_energy"].append(stats["kinetic_energy"])
            diag["peak_nefc"].append(stats["peak_nefc"])
            diag["peak_nacon"].append(int(np.max(stats["peak_nacon"])))
            diag["iteration_limit"].append(stats["iterations"] != 0)
            diag["chunk_wall"].append(dt_c)
            if keep_trajectory:
                traj.append(np.asarray(d.qpos, float))
            if callback is not None:
                callback(step, stats)
        wall["run"] = time.perf_counter() - t_run
        steps = nchunks * self.chunk_steps
        return BatchResult(np.asarray(d.qpos, float), np.asarray(d.qvel, float), steps,
                           steps * float(self.model.opt.timestep), wall, diag,
                           np.stack(traj) if keep_trajectory else None)

    def _check(self, stats: dict, step: int) -> None:
        check_chunk_stats(stats, step, self.impl, self.budget)


def check_chunk_stats(stats: dict, step: int, impl: str, budget: WarpBudget | None) -> None:
    """Raise if a chunk's stats ('finite' (B,), and for impl='warp' 'overflow' (B,) bit masks
    and 'peak_nacon' / 'peak_nefc') show a diverged world or an exhausted budget.

    Raises:
        SimulationDiverged: a world's state is no longer finite.
        BudgetOverflow: a MuJoCo Warp budget ran out (the message names it and its peak).
    """
    bad = np.flatnonzero(~np.asarray(stats["finite"], bool))
    if bad.size:
        raise SimulationDiverged(
            f"world(s) {bad.tolist()[:8]} became NaN/inf by step {step} (impl='{impl}'); "
            "try a smaller timestep, more solver iterations or softer contacts (larger solref)")
    if impl != "warp":
        return
    flags = np.bitwise_or.reduce(np.asarray(stats["overflow"], np.int64).ravel())
    hit = [name for bit, name in _OVERFLOW_BUDGETS.items() if flags & bit]
    if hit:
        worlds = np.flatnonzero(np.asarray(stats["overflow"]) & sum(_OVERFLOW_BUDGETS)).tolist()
        raise BudgetOverflow(
            f"MuJoCo Warp budget overflow by step {step} in world(s) {worlds[:8]}: {', '.join(hit)}. "
            f"Budgets: naconmax={budget.naconmax} (peak nacon {int(np.max(stats['peak_nacon']))}), "
            f"njmax={budget.njmax} (peak nefc {int(np.max(stats['peak_nefc']))}); raise them "
            "(warp_budget(contacts_per_grain=...)) and run again")




def _quiet_iteration_warnings(mx):
    """Stop MuJoCo Warp printing 'solver iterations limit reached' from every world at every
    step (a CG pile at a fixed iteration count always hits it); the flag is still set and
    reported in ``diagnostics['iteration_limit']``. Budget overflows keep printing."""
    try:
        flags = int(mx.opt._impl.warn_overflow)
        return mx.tree_replace({"opt._impl.warn_overflow": flags & ~_OVERFLOW_ITERATIONS})
    except Exception:  # pragma: no cover - field moved in another MJX version
        return mx


__all__ = ["WarpBudget", "warp_budget", "BatchResult", "MjxBatch", "track_warp_budgets", "check_chunk_stats"]
