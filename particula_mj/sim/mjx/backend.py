"""MJX backend: many worlds of one model stepped together (``jax.vmap``) on CPU or GPU.

This module is the single host/device boundary for MJX. On the host side it takes a
compiled :class:`mujoco.MjModel` and numpy arrays; the device side only ever sees arrays.
It does not know about :class:`~particula_mj.spec.PackSpec`: a caller (:mod:`.pour`) builds
the model with the scene builder, stages the grains with :func:`.staging.stage_pour`, runs
:class:`MjxBatch` and turns the final poses into packs.

Two MJX implementations, chosen with ``impl``:

* ``'jax'``: MJX's own JAX pipeline. It has no real broadphase: every candidate geom pair
  gets contact slots, and the constraint Jacobian is dense (``nefc x nv`` per world), so
  memory grows with the square of the grain count. :func:`estimate_jax_footprint` and
  :func:`check_jax_fits` say whether a scene fits and refuse it otherwise. Its collision
  table also lacks some pairs (ellipsoid/cylinder against box/mesh):
  :func:`check_mjx_compatible` names them.
* ``'warp'``: MuJoCo Warp through MJX (``mjx.put_model(m, impl='warp')``; MJX 3.17 ships
  its own copy of MuJoCo Warp under ``mujoco.mjx.third_party`` and needs only
  ``warp-lang``). A real broadphase and a sparse Jacobian; fixed contact/constraint budgets
  (``naconmax`` over all worlds, ``njmax`` per world, see :func:`warp_budget`) that are
  checked for overflow after every chunk of steps (:class:`BudgetOverflow`). Float32.

Units are SI. Shapes use ``B`` for worlds, ``n`` for grains, ``nq``/``nv`` for the model.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from typing import Callable

import mujoco
import numpy as np

from ...errors import BudgetOverflow, SimulationDiverged
from .staging import GrainLayout, ReleaseSchedule, grain_layout

IMPLS = ("jax", "warp")

# --- geom-pair support -----------------------------------------------------------------

_GEOM_NAMES = {int(t): mujoco.mjtGeom(t).name.removeprefix("mjGEOM_").lower()
               for t in range(int(mujoco.mjtGeom.mjNGEOMTYPES))}

# Contacts emitted per pair by MJX's JAX collision functions (mujoco-mjx 3.17,
# mjx/_src/collision_driver.py, ``_COLLISION_FUNC[...].ncon``). Used only when that private
# table cannot be imported; pairs missing here are unsupported by impl='jax'.
_JAX_NCON_FALLBACK = {
    (0, 2): 1, (0, 3): 2, (0, 6): 4, (0, 4): 1, (0, 5): 3, (0, 7): 4,
    (1, 2): 4, (1, 3): 4, (1, 6): 4, (1, 7): 4,
    (2, 2): 1, (2, 3): 1, (2, 5): 1, (2, 4): 1, (2, 6): 1, (2, 7): 1,
    (3, 3): 1, (3, 6): 2, (3, 4): 1, (3, 5): 2, (3, 7): 2,
    (4, 4): 1, (4, 5): 1, (5, 5): 4, (6, 6): 4, (6, 7): 4, (7, 7): 4,
}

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

JAX_JACOBIAN_COPIES = 5
"""Dense ``nefc x nv`` arrays one impl='jax' world needs at once (the Jacobian in the carried
Data and the step's and solver's temporaries): the factor of :func:`estimate_jax_footprint`.
Calibrated with XLA's memory analysis of the compiled chunk (CPU, 100 spheres, B = 1): 5.3
Jacobians without donating the Data argument, about one less with donation (we donate)."""


def _jax_ncon_table() -> dict[tuple[int, int], int]:
    try:
        from mujoco.mjx._src import collision_driver
        return {(int(a), int(b)): int(f.ncon) for (a, b), f in collision_driver._COLLISION_FUNC.items()}
    except Exception:  # pragma: no cover - private table moved: use the copy
        return dict(_JAX_NCON_FALLBACK)


def candidate_pairs(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Geom pairs that MuJoCo's filters let collide (MJX's ``geom_pairs`` rule, vectorized).

    Same bodies and welded bodies never collide; parent/child bodies do not when the
    filterparent flag is on; plane-plane and plane-hfield are skipped; the geoms'
    contype/conaffinity must match on a bit; excluded body pairs are dropped; explicit
    ``<pair>`` elements are added.

    Args:
        model: compiled model.

    Returns:
        (g1, g2): (k,) int arrays, ordered so that geom_type[g1] <= geom_type[g2].
    """
    ng = model.ngeom
    gtype = np.asarray(model.geom_type)
    contype = np.asarray(model.geom_contype)
    conaff = np.asarray(model.geom_conaffinity)
    body = np.asarray(model.geom_bodyid)
    weld = np.asarray(model.body_weldid)[body]
    weld_parent = np.asarray(model.body_weldid)[np.asarray(model.body_parentid)[weld]]
    i, j = np.triu_indices(ng, k=1)
    ok = (contype[i] & conaff[j]) | (contype[j] & conaff[i])
    ok = ok.astype(bool) & (weld[i] != weld[j])
    if not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT:
        parent = (weld[i] != 0) & (weld[j] != 0) & ((weld[i] == weld_parent[j]) | (weld[j] == weld_parent[i]))
        ok &= ~parent
    plane, hfield = int(mujoco.mjtGeom.mjGEOM_PLANE), int(mujoco.mjtGeom.mjGEOM_HFIELD)
    ti, tj = gtype[i], gtype[j]
    ok &= ~((ti == plane) & (tj == plane))
    ok &= ~(((ti == plane) & (tj == hfield)) | ((ti == hfield) & (tj == plane)))
    if model.nexclude:
        sig = np.asarray(model.exclude_signature)
        b1, b2 = np.minimum(body[i], body[j]), np.maximum(body[i], body[j])
        ok &= ~np.isin((b1.astype(np.int64) << 16) + b2, sig)
    i, j = i[ok], j[ok]
    if model.npair:
        pi, pj = np.asarray(model.pair_geom1), np.asarray(model.pair_geom2)
        i, j = np.concatenate([i, pi]), np.concatenate([j, pj])
        key = np.unique(np.stack([np.minimum(i, j), np.maximum(i, j)], 1), axis=0)
        i, j = key[:, 0], key[:, 1]
    swap = gtype[i] > gtype[j]
    g1, g2 = np.where(swap, j, i), np.where(swap, i, j)
    return g1.astype(int), g2.astype(int)


def _geom_label(model: mujoco.MjModel, g: int) -> str:
    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g)
    return f"geom {g}" + (f" '{name}'" if name else "")


def check_mjx_compatible(model: mujoco.MjModel, impl: str) -> None:
    """Refuse a model that the chosen MJX implementation cannot simulate.

    impl='jax' refuses geom pairs without a collision function in MJX's JAX table
    (ellipsoid or cylinder against box or mesh, height fields against ellipsoid/cylinder),
    margins on mesh pairs, the PGS solver and flex. impl='warp' collides every pair; it
    refuses PGS, sleeping without the Newton solver, and a dense Jacobian with nv > 60.

    Args:
        model: compiled model.
        impl: 'jax' or 'warp'.

    Raises:
        ValueError: naming the unsupported geom pair (types and geom ids) or option.
    """
    if impl not in IMPLS:
        raise ValueError(f"impl = {impl!r}: must be one of {', '.join(map(repr, IMPLS))}")
    if model.opt.solver == mujoco.mjtSolver.mjSOL_PGS:
        raise ValueError(f"solver = 'PGS': MJX impl='{impl}' supports only 'CG' and 'Newton'")
    if model.nflex:
        raise ValueError(f"flex objects: not supported by this backend (impl='{impl}')")
    if impl == "warp":
        if (model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP
                and model.opt.solver != mujoco.mjtSolver.mjSOL_NEWTON):
            raise ValueError("sleep = true with solver 'CG': MuJoCo Warp sleeps only with the Newton "
                             "solver; switch sleeping off for impl='warp' (or use Newton)")
        if model.opt.jacobian == mujoco.mjtJacobian.mjJAC_DENSE and model.nv > 60:
            raise ValueError(f"jacobian = 'dense' with nv = {model.nv}: MuJoCo Warp allows a dense "
                             "Jacobian only for nv <= 60; use 'auto' or 'sparse'")
        return
    table = _jax_ncon_table()
    g1, g2 = candidate_pairs(model)
    gtype = np.asarray(model.geom_type)
    t1, t2 = gtype[g1], gtype[g2]
    for a, b in sorted(set(zip(t1.tolist(), t2.tolist()))):
        if (a, b) not in table:
            k = int(np.flatnonzero((t1 == a) & (t2 == b))[0])
            raise ValueError(
                f"geom pair ({_GEOM_NAMES[a]}, {_GEOM_NAMES[b]}) ({_geom_label(model, g1[k])} and "
                f"{_geom_label(model, g2[k])}): MJX impl='jax' has no collision function for it; "
                "use impl='warp', or convert those grains to meshes (or the walls to planes)")
    mesh, hfield = int(mujoco.mjtGeom.mjGEOM_MESH), int(mujoco.mjtGeom.mjGEOM_HFIELD)
    margin = np.asarray(model.geom_margin)
    nomargin = np.isin(t1, (mesh, hfield)) | np.isin(t2, (mesh, hfield))
    bad = nomargin & ((margin[g1] + margin[g2]) > 0)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"geom pair ({_GEOM_NAMES[int(t1[k])]}, {_GEOM_NAMES[int(t2[k])]}) "
            f"({_geom_label(model, g1[k])} and {_geom_label(model, g2[k])}): a contact margin on a "
            "mesh/height-field pair is not supported by MJX impl='jax'; set margin = 0")


# --- impl='jax' footprint ------------------------------------------------------------------

@dataclass(frozen=True)
class JaxFootprint:
    """What one impl='jax' world allocates (contacts exist for every candidate pair).

    Attributes:
        pairs: candidate geom pairs (each gets contact slots every step).
        ncon: contact slots per world.
        nefc: constraint rows per world (pyramidal: 2 (condim - 1) per contact).
        nv: degrees of freedom.
        bytes_per_world: estimated device bytes per world, dominated by
            JAX_JACOBIAN_COPIES dense ``nefc x nv`` float arrays.
    """

    pairs: int
    ncon: int
    nefc: int
    nv: int
    bytes_per_world: int

    def describe(self) -> str:
        return (f"{self.pairs:,} candidate pairs -> {self.ncon:,} contact slots, {self.nefc:,} "
                f"constraint rows x {self.nv:,} dofs dense, ~{self.bytes_per_world / 2**30:.2f} GiB a world")


def _numeric(model: mujoco.MjModel, name: str) -> int:
    i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, name)
    return int(model.numeric_data[model.numeric_adr[i]]) if i >= 0 else -1


def estimate_jax_footprint(model: mujoco.MjModel, float_bytes: int = 4) -> JaxFootprint:
    """Contact slots, constraint rows and memory one impl='jax' world needs.

    Follows MJX's ``make_condim``: pairs are grouped by (types, mesh ids, condim); each
    group gets ``ncon`` slots per pair (capped by the model's ``max_geom_pairs`` /
    ``max_contact_points`` numerics when present).

    Args:
        model: compiled model (check it with :func:`check_mjx_compatible` first).
        float_bytes: 4 (float32, MJX default) or 8 (jax_enable_x64).

    Returns:
        The footprint.
    """
    table = _jax_ncon_table()
    g1, g2 = candidate_pairs(model)
    gtype = np.asarray(model.geom_type)
    dataid = np.asarray(model.geom_dataid)
    condim_g = np.asarray(model.geom_condim)
    prio = np.asarray(model.geom_priority)
    condim = np.where(prio[g1] > prio[g2], condim_g[g1],
                      np.where(prio[g1] < prio[g2], condim_g[g2], np.maximum(condim_g[g1], condim_g[g2])))
    max_pairs = _numeric(model, "max_geom_pairs")
    max_points = _numeric(model, "max_contact_points")
    keys = np.stack([gtype[g1], gtype[g2], dataid[g1], dataid[g2], condim], 1)
    ncon_by_dim: dict[int, int] = {}
    if len(keys):
        uniq, counts = np.unique(keys, axis=0, return_counts=True)
        for (a, b, _, _, c), cnt in zip(uniq.tolist(), counts.tolist()):
            if max_pairs > -1 and not {a, b} & {0, 1}:
                cnt = min(cnt, max_pairs)
            ncon_by_dim[c] = ncon_by_dim.get(c, 0) + table.get((a, b), 1) * cnt
    if max_points > -1:
        ncon_by_dim = {c: min(v, max_points) for c, v in ncon_by_dim.items()}
    elliptic = model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    rows = 0
    for c, v in ncon_by_dim.items():
        rows += v * (1 if c == 1 else (c if elliptic else 2 * (c - 1)))
    ncon = sum(ncon_by_dim.values())
    nefc = rows + int(model.neq) * 6 + int(np.sum(model.jnt_limited)) + int(np.sum(model.dof_frictionloss > 0))
    nv = int(model.nv)
    dense = JAX_JACOBIAN_COPIES * nefc * nv + 2 * nv * nv
    small = 40 * nefc + 30 * ncon + 50 * nv + 100 * model.nbody
    return JaxFootprint(int(len(g1)), int(ncon), int(nefc), nv, int(float_bytes * (dense + small)))


def device_memory_bytes() -> int:
    """Memory available to one JAX device: the GPU's allocator limit, else 75% of host RAM."""
    import jax
    dev = jax.devices()[0]
    try:
        stats = dev.memory_stats() or {}
    except Exception:  # pragma: no cover - backend without stats
        stats = {}
    if stats.get("bytes_limit"):
        return int(stats["bytes_limit"])
    try:
        return int(0.75 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError):  # pragma: no cover
        return 8 * 2**30


def check_jax_fits(model: mujoco.MjModel, nworld: int, memory_bytes: int | None = None) -> JaxFootprint:
    """Refuse an impl='jax' batch that would not fit in device memory.

    The limit is ``nworld x bytes_per_world <= memory_bytes`` with
    :func:`estimate_jax_footprint`'s per-world bytes: the dense constraint Jacobian of every
    candidate pair. Spheres (1 contact slot a pair, 4 rows): ~100 grains fit hundreds of
    worlds on an 80 GB GPU, ~500 grains only a few, 1000 grains not one (~50 GiB a world).

    Args:
        model: compiled model.
        nworld: worlds in the batch (B).
        memory_bytes: device memory to plan with; default :func:`device_memory_bytes`.

    Returns:
        The footprint, when it fits.

    Raises:
        ValueError: with the footprint, the need and the largest batch that fits.
    """
    fp = estimate_jax_footprint(model)
    limit = device_memory_bytes() if memory_bytes is None else int(memory_bytes)
    need = fp.bytes_per_world * int(nworld)
    if need > limit:
        fit = limit // max(fp.bytes_per_world, 1)
        hint = (f"at most {fit} world(s) fit" if fit >= 1 else "not even one world fits")
        raise ValueError(
            f"impl='jax' with {nworld} world(s) needs ~{need / 2**30:.1f} GiB but {limit / 2**30:.1f} GiB "
            f"are available ({fp.describe()}); {hint}. Use impl='warp' (real broadphase, sparse "
            "Jacobian), fewer worlds or fewer grains")
    return fp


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

    @property
    def steps_per_second(self) -> float:
        """World-steps per wall second over the chunks after the first (batch steps x B)."""
        n = len(self.diagnostics.get("chunk_wall", []))
        if n < 2:
            return float("nan")
        chunk = self.steps / n
        return float(self.qpos.shape[0] * chunk * (n - 1) / sum(self.diagnostics["chunk_wall"][1:]))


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
    """

    def __init__(self, model: mujoco.MjModel, nworld: int, *, impl: str = "jax", chunk_steps: int = 200,
                 budget: WarpBudget | None = None, memory_bytes: int | None = None,
                 layout: GrainLayout | None = None):
        check_mjx_compatible(model, impl)
        if nworld < 1:
            raise ValueError(f"nworld = {nworld!r}: must be >= 1")
        if chunk_steps < 1:
            raise ValueError(f"chunk_steps = {chunk_steps!r}: must be >= 1")
        # MuJoCo Warp allocates CUDA memory (graphs, collision scratch) beside XLA; JAX's
        # default grab of 75 % of the GPU made that fail at 1000 Perlin grains x 256 worlds
        # on an H100. Takes effect only if JAX has not started its GPU backend yet.
        os.environ.setdefault("XLA_PYTHON_CLIENT_PREALLOCATE", "false")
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
                impl = d._impl
                peak_nefc = jnp.maximum(peak_nefc, jnp.max(impl.nefc))
                peak_nacon = jnp.maximum(peak_nacon, jnp.max(impl.nacon))
                iters = iters | (jnp.max(impl.overflow) & _OVERFLOW_ITERATIONS)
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
        bad = np.flatnonzero(~np.asarray(stats["finite"], bool))
        if bad.size:
            raise SimulationDiverged(
                f"world(s) {bad.tolist()[:8]} became NaN/inf by step {step} (impl='{self.impl}'); "
                "try a smaller timestep, more solver iterations or softer contacts (larger solref)")
        if self.impl != "warp":
            return
        flags = np.bitwise_or.reduce(np.asarray(stats["overflow"], np.int64).ravel())
        hit = [name for bit, name in _OVERFLOW_BUDGETS.items() if flags & bit]
        if hit:
            worlds = np.flatnonzero(np.asarray(stats["overflow"]) & sum(_OVERFLOW_BUDGETS)).tolist()
            raise BudgetOverflow(
                f"MuJoCo Warp budget overflow by step {step} in world(s) {worlds[:8]}: {', '.join(hit)}. "
                f"Budgets: naconmax={self.budget.naconmax} (peak nacon {int(np.max(stats['peak_nacon']))}), "
                f"njmax={self.budget.njmax} (peak nefc {int(np.max(stats['peak_nefc']))}); raise them "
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


__all__ = [
    "IMPLS", "JAX_JACOBIAN_COPIES", "candidate_pairs", "check_mjx_compatible", "JaxFootprint",
    "estimate_jax_footprint", "device_memory_bytes", "check_jax_fits", "WarpBudget", "warp_budget",
    "BudgetOverflow", "SimulationDiverged", "BatchResult", "MjxBatch",
]
