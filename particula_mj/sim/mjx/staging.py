"""Staging a batched pour: grains on a lattice above the container, released on a schedule.

Deposition that batches (see ``docs/mjx.md``): grains are staged on a lattice above the
container (non-overlapping cells, random jitter and orientation per world) and are held
frozen in their cell (pose reset, velocity zeroed after every step) until their release
step; once released their downward speed is capped at ``sqrt(2 g h_drop)``, the speed a
grain of the CPU pour has when it lands after a drop of ``h_drop``. Both rules are
per-world ``jnp.where`` selections, so they vmap.

Host side only (numpy, mujoco): :func:`stage_pour` gives each world its initial state and
release schedule from its own seed stream (:func:`world_rngs`), and :class:`GrainLayout` says
where each grain lives in qpos/qvel. Units are SI; ``B`` worlds, ``n`` grains.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

WALL_CLEARANCE = 0.02
"""Staging clearance from the walls, in largest grain diameters."""


def batch_key(spec) -> str:
    """What the specs of one batch share: everything but the seed."""
    from dataclasses import replace

    return repr(replace(spec, seed=0))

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


def ballistic_column(radius: np.ndarray, half_extent: tuple[float, float], z_start: float,
                     rng: np.random.Generator, candidates: int = 8) -> np.ndarray:
    """(n, 3) centres of spheres of ``radius`` (n,) dropped one by one, in a random order, onto
    a column above ``z_start`` (ballistic deposition): of ``candidates`` random x-y positions
    inside the footprint, each sphere takes the one where it rests lowest, touching no other."""
    r = np.asarray(radius, float)
    n = len(r)
    hx, hy = float(half_extent[0]), float(half_extent[1])
    pos = np.zeros((n, 3))
    done = np.zeros(n, bool)
    for g in rng.permutation(n):
        rg = r[g]
        xy = np.stack([rng.uniform(-hx + rg, hx - rg, candidates), rng.uniform(-hy + rg, hy - rg, candidates)], 1)
        z = np.full(candidates, z_start + rg)
        if done.any():
            other, reach2 = pos[done], (rg + r[done]) ** 2
            h2 = ((xy[:, None, :] - other[None, :, :2]) ** 2).sum(-1)                 # (candidates, k)
            lift = np.where(h2 < reach2, other[:, 2] + np.sqrt(np.maximum(reach2 - h2, 0.0)), -np.inf)
            z = np.maximum(z, lift.max(axis=1))
        best = int(np.argmin(z))
        pos[g] = (xy[best, 0], xy[best, 1], z[best])
        done[g] = True
    return pos


def _column_world(task) -> tuple[np.ndarray, np.ndarray]:
    """One world of :func:`stage_column` (a module-level function: it may run in a process pool)."""
    radius, half_extent, z_start, seed, stream, candidates = task
    rng = world_rngs(seed, 1, stream)[0]
    pos = ballistic_column(radius, half_extent, z_start, rng, candidates)
    return pos, _random_quaternions(rng, len(radius))


def stage_column(model: mujoco.MjModel, seeds, *, half_extent: tuple[float, float], z_start: float,
                 drop_height: float, candidates: int = 8, stream: int = 0, layout: GrainLayout | None = None,
                 map=map) -> StagedPour:
    """Stage grains of any sizes in a dense random column above the container, one world a seed.

    A lattice (:func:`stage_pour`) sizes every cell by the largest grain, so a wide size
    distribution makes a column far taller than the pack (2500 log-normal grains of 0.3-3
    mean diameters: 6.2 m, against 0.57 m here). Here each grain's bounding sphere is dropped
    onto the column built so far (:func:`ballistic_column`), and the column then falls as a
    whole at the fall-speed cap ``v = sqrt(2 g drop_height)``: a grain is released once the
    column has fallen to it (``(z - r - z_start) / v``), so no two grains touch in flight and
    they reach the pile in the order of their height, at the landing speed of a CPU-pour grain.
    Orientations are uniformly random.

    Args:
        model: compiled model (grains: free-joint bodies).
        seeds: (B,) one seed a world; world i draws from :func:`world_rngs` (seeds[i], stream).
        half_extent: (hx, hy) half sizes of the footprint the grains stay inside, m.
        z_start: z of the column's bottom, m.
        drop_height: h of the fall-speed cap, m (> 0).
        candidates: x-y positions tried a grain.
        stream: which of the seed's streams (e.g. the bed's index).
        layout: the grains to stage (default every grain, :func:`grain_layout`).
        map: a map function for the worlds (e.g. a process pool's ``map``).

    Returns:
        The staged pour (``cell``: mean bounding diameter; ``grid``: (0, 0, 0)).

    Raises:
        ValueError: a footprint smaller than the largest grain, or ``drop_height`` <= 0.
    """
    layout = layout or grain_layout(model)
    seeds = [int(x) for x in seeds]
    n, nworld = layout.n, len(seeds)
    if not drop_height or drop_height <= 0:
        raise ValueError(f"drop_height = {drop_height!r}: must be > 0 m (the column falls at sqrt(2 g h))")
    r = np.asarray(layout.rbound, float)
    half = (float(half_extent[0]), float(half_extent[1]))
    if n and min(half) <= r.max():
        raise ValueError(f"half_extent = {tuple(half_extent)!r}: smaller than the largest grain ({r.max():.4g} m)")
    gz = -float(model.opt.gravity[2]) or 9.81
    vcap = math.sqrt(2 * gz * drop_height)
    dt = float(model.opt.timestep)
    qpos = np.tile(np.asarray(model.qpos0, float), (nworld, 1))
    release = np.zeros((nworld, n), np.int32)
    top = float(z_start)
    worlds = map(_column_world, [(r, half, float(z_start), sd, stream, candidates) for sd in seeds])
    for w, (pos, quat) in enumerate(worlds):
        qpos[w, layout.qposadr[:, None] + np.arange(3)] = pos
        qpos[w, layout.qposadr[:, None] + np.arange(3, 7)] = quat
        release[w] = np.round((pos[:, 2] - r - z_start) / vcap / dt).astype(np.int32)
        if n:
            top = max(top, float((pos[:, 2] + r).max()))
    cell = float(2 * r.mean()) if n else 0.0
    return StagedPour(qpos, np.zeros((nworld, model.nv)), ReleaseSchedule(release, vcap), cell, (0, 0, 0), top)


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


__all__ = ["GrainLayout", "grain_layout", "ReleaseSchedule", "world_rngs", "StagedPour", "stage_pour", "grain_poses"]
