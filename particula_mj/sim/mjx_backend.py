"""MJX backend: many worlds of one model stepped together (``jax.vmap``) on CPU or GPU.

This module is the single host/device boundary for MJX. On the host side it takes a
compiled :class:`mujoco.MjModel` and numpy arrays; the device side only ever sees arrays.
It does not know about :class:`~particula_mj.spec.PackSpec`: a caller (``sim/batch.py``)
builds the model with the scene builder, stages the grains with :func:`stage_pour`, runs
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

Deposition that batches (see ``docs/mjx.md``): grains are staged on a lattice above the
container (non-overlapping cells, random jitter and orientation per world) and are held
frozen in their cell (pose reset, velocity zeroed after every step) until their release
step; once released their downward speed is capped at ``sqrt(2 g h_drop)``, the speed a
grain of the CPU pour has when it lands after a drop of ``h_drop``. Both rules are
per-world ``jnp.where`` selections, so they vmap.

Units are SI. Shapes use ``B`` for worlds, ``n`` for grains, ``nq``/``nv`` for the model.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from typing import Callable, Sequence

import mujoco
import numpy as np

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


class BudgetOverflow(RuntimeError):
    """A MuJoCo Warp run outgrew a budget; the message names the budget to raise."""


class SimulationDiverged(FloatingPointError):
    """A world's state became NaN/inf."""


# --- grains, staging, release --------------------------------------------------------------

@dataclass(frozen=True)
class GrainLayout:
    """Where each grain (a body with a free joint) lives in qpos/qvel.

    Attributes:
        body: (n,) body ids.
        qposadr: (n,) first qpos index (position x, y, z then quaternion w, x, y, z).
        dofadr: (n,) first dof index (linear velocity in the world frame, then angular).
        rbound: (n,) radius of a sphere about the body origin holding all its geoms, m
            (meshes: their farthest vertex).
        q_grain: (nq,) grain index of each qpos entry, n where it belongs to no grain.
        v_grain: (nv,) grain index of each dof, n where it belongs to no grain.
    """

    body: np.ndarray
    qposadr: np.ndarray
    dofadr: np.ndarray
    rbound: np.ndarray
    q_grain: np.ndarray
    v_grain: np.ndarray

    @property
    def n(self) -> int:
        return int(len(self.body))


def grain_layout(model: mujoco.MjModel) -> GrainLayout:
    """Find the grains: every body whose joint is a free joint.

    Args:
        model: compiled model.

    Returns:
        The layout.
    """
    jfree = np.flatnonzero(np.asarray(model.jnt_type) == mujoco.mjtJoint.mjJNT_FREE)
    body = np.asarray(model.jnt_bodyid)[jfree].astype(int)
    qadr = np.asarray(model.jnt_qposadr)[jfree].astype(int)
    vadr = np.asarray(model.jnt_dofadr)[jfree].astype(int)
    n = len(body)
    q_grain = np.full(model.nq, n, dtype=np.int32)
    v_grain = np.full(model.nv, n, dtype=np.int32)
    for i, (qa, va) in enumerate(zip(qadr, vadr)):
        q_grain[qa:qa + 7] = i
        v_grain[va:va + 6] = i
    rbound = np.zeros(n)
    gbody = np.asarray(model.geom_bodyid)
    for i, b in enumerate(body):
        gs = np.flatnonzero(gbody == b)
        if len(gs):
            rbound[i] = max(_geom_reach(model, g) for g in gs)
    return GrainLayout(body, qadr, vadr, rbound, q_grain, v_grain)


def _geom_reach(model: mujoco.MjModel, g: int) -> float:
    """Farthest point of geom ``g`` from its body's origin, m. A mesh is bounded by its
    vertices (MuJoCo's ``geom_rbound`` of a mesh is its bounding box's corner, up to ~1.7x
    farther); other geoms by ``geom_pos`` + ``geom_rbound``."""
    pos = np.asarray(model.geom_pos[g], float)
    mesh = int(model.geom_dataid[g]) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH else -1
    if mesh < 0:
        return float(np.linalg.norm(pos) + model.geom_rbound[g])
    start, count = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(model.geom_quat[g], float))
    verts = np.asarray(model.mesh_vert[start:start + count], float) @ rot.reshape(3, 3).T + pos
    return float(np.linalg.norm(verts, axis=1).max())


@dataclass(frozen=True)
class ReleaseSchedule:
    """When each grain of each world is let go, and how fast it may fall.

    Attributes:
        release_step: (B, n) int, step index (counted from the start of the run) from which
            grain i moves; before it the grain is held at its initial pose. 0: free at once.
        max_fall_speed: m/s, cap on the downward speed of released grains (the landing
            speed of a CPU-pour grain dropped from h: sqrt(2 g h)); inf: no cap.
    """

    release_step: np.ndarray
    max_fall_speed: float = math.inf

    @staticmethod
    def immediate(nworld: int, n: int) -> "ReleaseSchedule":
        return ReleaseSchedule(np.zeros((nworld, n), np.int32))

    @property
    def last_release(self) -> int:
        return int(self.release_step.max()) if self.release_step.size else 0


def world_rngs(seed: int, nworld: int, first_world: int = 0) -> list[np.random.Generator]:
    """One independent generator per world, derived from ``seed``; world i's stream does not
    depend on the batch size (``SeedSequence(seed, spawn_key=(i,))``)."""
    return [np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(first_world + i,)))
            for i in range(nworld)]


def _random_quaternions(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 4) uniformly random unit quaternions (w, x, y, z) (Shoemake's method)."""
    u1, u2, u3 = rng.random((3, n))
    a, b = np.sqrt(1 - u1), np.sqrt(u1)
    return np.stack([a * np.sin(2 * np.pi * u2), a * np.cos(2 * np.pi * u2),
                     b * np.sin(2 * np.pi * u3), b * np.cos(2 * np.pi * u3)], 1)[:, [3, 0, 1, 2]]


@dataclass(frozen=True)
class StagedPour:
    """Initial states and release schedule of a batched pour (see :func:`stage_pour`).

    Attributes:
        qpos: (B, nq) initial positions (grains on their lattice cells).
        qvel: (B, nv) zeros.
        schedule: the release schedule.
        cell: lattice cell edge, m.
        grid: (nx, ny, nz) lattice cells.
        top: z of the top of the column, m.
    """

    qpos: np.ndarray
    qvel: np.ndarray
    schedule: ReleaseSchedule
    cell: float
    grid: tuple[int, int, int]
    top: float


def stage_pour(model: mujoco.MjModel, seed: int, nworld: int, *, half_extent: tuple[float, float],
               z_start: float, drop_height: float | None = None, rate: float | None = None,
               order: str = "random", spacing: float = 1.05, center: tuple[float, float] = (0.0, 0.0),
               first_world: int = 0, layout: GrainLayout | None = None) -> StagedPour:
    """Stage every grain on a lattice column above the container and schedule its release.

    Cells are ``spacing x 2 max(rbound)`` wide, so no two staged grains overlap whatever
    their orientation. Each world draws its own assignment of grains to cells (which library
    shape and size lands where), lateral jitter within the cell's slack and orientation.
    Column layers are released bottom first, one every ``nx ny / rate`` seconds.

    Args:
        model: compiled model (grains: free-joint bodies).
        seed: root seed; world i uses :func:`world_rngs` stream i.
        nworld: worlds B.
        half_extent: (hx, hy) half sizes of the rectangle the lattice must stay inside, m
            (a box's inner half sizes less a wall clearance; a cylinder: r / sqrt(2)).
        z_start: z of the bottom of the lowest lattice layer, m (above the container rim or
            the expected pile top).
        drop_height: h in the fall-speed cap sqrt(2 g h), m; None: no cap.
        rate: grains released per second; None: a layer every cell / v_cap (one empty layer
            between arriving layers), or all at once without a cap.
        order: 'random', 'fining_upward' (largest rbound released first) or
            'coarsening_upward'.
        spacing: cell size over the largest grain's bounding diameter (>= 1).
        center: (x, y) of the lattice centre, m.
        first_world: index of this batch's first world in the seed streams.
        layout: grain layout (default :func:`grain_layout`).

    Returns:
        The staged pour.

    Raises:
        ValueError: a bad argument, or a footprint too small for one grain.
    """
    layout = layout or grain_layout(model)
    n = layout.n
    if spacing < 1:
        raise ValueError(f"spacing = {spacing!r}: must be >= 1 (cells must hold the largest grain)")
    if order not in ("random", "fining_upward", "coarsening_upward"):
        raise ValueError(f"order = {order!r}: must be 'random', 'fining_upward' or 'coarsening_upward'")
    cell = spacing * 2 * float(layout.rbound.max()) if n else 1.0
    nx, ny = int(2 * half_extent[0] // cell), int(2 * half_extent[1] // cell)
    if nx < 1 or ny < 1:
        raise ValueError(f"half_extent = {tuple(half_extent)!r}: smaller than one lattice cell ({cell:.4g} m)")
    per_layer = nx * ny
    nz = max(1, math.ceil(n / per_layer))
    gz = -float(model.opt.gravity[2]) or 9.81
    vcap = math.sqrt(2 * gz * drop_height) if drop_height else math.inf
    if rate is not None:
        layer_dt = per_layer / float(rate)
    elif math.isfinite(vcap):
        layer_dt = cell / vcap
    else:
        layer_dt = 0.0
    dt = float(model.opt.timestep)
    # cell centres, bottom layer first, row-major inside a layer
    ix, iy, iz = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    ix, iy, iz = (a.transpose(2, 1, 0).reshape(-1)[:n] for a in (ix, iy, iz))
    cx = center[0] + (ix - (nx - 1) / 2) * cell
    cy = center[1] + (iy - (ny - 1) / 2) * cell
    cz = z_start + (iz + 0.5) * cell
    release_layer = np.round(iz * layer_dt / dt).astype(np.int32)
    qpos = np.tile(np.asarray(model.qpos0, float), (nworld, 1))
    qvel = np.zeros((nworld, model.nv))
    release = np.zeros((nworld, n), np.int32)
    for w, rng in enumerate(world_rngs(seed, nworld, first_world)):
        if order == "random":
            cell_of = rng.permutation(n)  # grain g sits in cell cell_of[g]
        else:
            # rank by size (ties broken at random), then shuffle within each layer
            key = layout.rbound + rng.random(n) * 1e-12
            rank = np.argsort(-key if order == "fining_upward" else key, kind="stable")
            cell_of = np.empty(n, int)
            slots = np.arange(n)
            for z in range(nz):
                s = slots[z * per_layer:(z + 1) * per_layer]
                cell_of[rank[s]] = rng.permutation(s)
        slack = np.maximum(cell - 2 * layout.rbound, 0) / 2
        jitter = (rng.random((n, 2)) * 2 - 1) * slack[:, None]
        pos = np.stack([cx[cell_of] + jitter[:, 0], cy[cell_of] + jitter[:, 1], cz[cell_of]], 1)
        quat = _random_quaternions(rng, n)
        for g in range(n):
            qa = layout.qposadr[g]
            qpos[w, qa:qa + 3] = pos[g]
            qpos[w, qa + 3:qa + 7] = quat[g]
        release[w] = release_layer[cell_of]
    return StagedPour(qpos, qvel, ReleaseSchedule(release, vcap), cell, (nx, ny, nz), float(z_start + nz * cell))


def grain_poses(qpos: np.ndarray, layout: GrainLayout) -> tuple[np.ndarray, np.ndarray]:
    """Split a batch of qpos into grain positions and orientations.

    Args:
        qpos: (B, nq) or (nq,).
        layout: grain layout.

    Returns:
        positions (..., n, 3) m and quaternions (..., n, 4) (w, x, y, z), unit length.
    """
    q = np.asarray(qpos)
    idx = layout.qposadr[:, None] + np.arange(7)
    g = q[..., idx]
    quat = g[..., 3:]
    quat = quat / np.linalg.norm(quat, axis=-1, keepdims=True)
    return g[..., :3], quat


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


# --- a tiny scene for tests and benchmarks -----------------------------------------------

def toy_sphere_box(radii: Sequence[float], half_extent: tuple[float, float] = (0.05, 0.05), *,
                   height: float = 0.2, walls: str = "plane", timestep: float = 0.004,
                   solver: str = "CG", iterations: int = 20, ls_iterations: int = 10,
                   solref: float = 0.02, friction: float = 0.5, density: float = 2650.0,
                   positions: np.ndarray | None = None, extra_grain_type: str | None = None,
                   meshes: Sequence[np.ndarray] | None = None) -> mujoco.MjModel:
    """Free spheres (or convex meshes) in a rectangular box: a stand-in for the scene builder
    in tests and benchmarks.

    The floor is the plane z = 0; the four walls are inward-facing planes (``walls='plane'``)
    or 1 cm thick boxes (``walls='box'``) at x = +-hx, y = +-hy.

    Args:
        radii: (n,) sphere radii, m.
        half_extent: (hx, hy) inner half sizes, m.
        height: wall height (box walls), m.
        walls: 'plane' or 'box'.
        timestep: s.
        solver: 'CG' or 'Newton'.
        iterations, ls_iterations: solver and line-search iterations.
        solref: contact time constant, s.
        friction: sliding friction of every geom.
        density: kg/m^3.
        positions: (n, 3) initial body positions; default a loose grid above the floor.
        extra_grain_type: add one more free grain of this geom type ('ellipsoid', 'cylinder',
            'box') for compatibility tests.
        meshes: convex grain shapes, each a (k, 3) vertex array (m, centred); grain i is
            ``meshes[i % len(meshes)]`` instead of a sphere (``radii`` then only sets the layout).

    Returns:
        The compiled model.
    """
    radii = np.asarray(radii, float)
    hx, hy = half_extent
    spec = mujoco.MjSpec()
    spec.option.timestep = timestep
    spec.option.solver = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON}[solver]
    spec.option.iterations = iterations
    spec.option.ls_iterations = ls_iterations
    wb = spec.worldbody
    fr = [friction, 0.005, 0.0001]
    wb.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[hx * 2, hy * 2, 0.1], friction=fr,
                solref=[solref, 1])
    for name, axis, sign, half in (("wall_px", 0, 1, hx), ("wall_nx", 0, -1, hx),
                                   ("wall_py", 1, 1, hy), ("wall_ny", 1, -1, hy)):
        if walls == "plane":
            pos = [0.0, 0.0, height / 2]
            pos[axis] = sign * half
            normal = np.zeros(3)
            normal[axis] = -sign
            quat = np.zeros(4)
            mujoco.mju_quatZ2Vec(quat, normal)
            wb.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[hx * 2, hy * 2, 0.1], pos=pos,
                        quat=quat, friction=fr, solref=[solref, 1])
        elif walls == "box":
            t = 0.005
            pos = [0.0, 0.0, height / 2]
            pos[axis] = sign * (half + t)
            size = [hx + 2 * t, hy + 2 * t, height / 2]
            size[axis] = t
            wb.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, size=size, pos=pos, friction=fr,
                        solref=[solref, 1])
        else:
            raise ValueError(f"walls = {walls!r}: must be 'plane' or 'box'")
    n = len(radii)
    if positions is None:
        c = 2.2 * radii.max() if n else 1.0
        nx = max(1, int(2 * hx // c))
        ny = max(1, int(2 * hy // c))
        k = np.arange(n)
        positions = np.stack([(k % nx - (nx - 1) / 2) * c, (k // nx % ny - (ny - 1) / 2) * c,
                              radii.max() * 1.5 + (k // (nx * ny)) * c], 1)
    for k, verts in enumerate(meshes or ()):
        spec.add_mesh(name=f"shape{k}", uservert=np.asarray(verts, float).ravel().tolist())
    for i, (r, p) in enumerate(zip(radii, np.asarray(positions, float))):
        b = wb.add_body(name=f"grain{i}", pos=p.tolist())
        b.add_freejoint()
        if meshes:
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"shape{i % len(meshes)}", density=density,
                       friction=fr, solref=[solref, 1])
        else:
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0], density=density, friction=fr,
                       solref=[solref, 1])
    if extra_grain_type is not None:
        t = {"ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
             "box": mujoco.mjtGeom.mjGEOM_BOX}[extra_grain_type]
        r = float(radii.mean()) if n else 0.01
        b = wb.add_body(name="odd_grain", pos=[0.0, 0.0, height])
        b.add_freejoint()
        b.add_geom(name="odd", type=t, size=[r, 0.7 * r, 0.5 * r], density=density, friction=fr)
    return spec.compile()


# --- PackSpecs (sim/batch.py's backend='mjx'): see sim/mjx_pour.py --------------------------

def run_specs_mjx(specs, out_dir=None, wall_band: float = 4.0, **kwargs):
    """Build PackSpecs with MJX, the realizations of one spec as one batch (see
    :func:`particula_mj.sim.mjx_pour.run_specs_mjx`, which this forwards to)."""
    from .mjx_pour import run_specs_mjx as _run

    return _run(specs, out_dir=out_dir, wall_band=wall_band, **kwargs)


__all__ = [
    "IMPLS", "JAX_JACOBIAN_COPIES", "candidate_pairs", "check_mjx_compatible", "JaxFootprint",
    "estimate_jax_footprint", "device_memory_bytes", "check_jax_fits", "WarpBudget", "warp_budget",
    "BudgetOverflow", "SimulationDiverged", "GrainLayout", "grain_layout", "ReleaseSchedule",
    "world_rngs", "StagedPour", "stage_pour", "grain_poses", "BatchResult", "MjxBatch", "toy_sphere_box",
    "run_specs_mjx",
]
