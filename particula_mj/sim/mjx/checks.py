"""What MJX can simulate, checked on the host before a batch is built.

* :func:`check_mjx_compatible`: geom pairs without a collision function in impl='jax',
  options MuJoCo Warp refuses;
* :func:`estimate_jax_footprint` / :func:`check_jax_fits`: impl='jax' gives every candidate
  geom pair contact slots and builds a dense ``nefc x nv`` Jacobian per world, so its memory
  grows with the square of the grain count; a batch that does not fit is refused.

Needs only numpy and mujoco (jax for the device's memory size).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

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


__all__ = ["IMPLS", "JAX_JACOBIAN_COPIES", "candidate_pairs", "check_mjx_compatible", "JaxFootprint",
           "estimate_jax_footprint", "device_memory_bytes", "check_jax_fits"]
