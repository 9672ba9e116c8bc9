"""Grain solids in the world frame, and their rasterisation on a regular voxel grid.

This is the geometric core shared by the porosity analysis and the voxel-image export. The
solid that is rasterised is the grain *as MuJoCo collided it*:

* a grain whose shape carries an exact primitive (``Grain.primitive``: sphere, ellipsoid,
  box, cylinder) is that primitive, tested analytically;
* any other grain is the union of its convex collision parts (``Grain.parts``); a point lies
  inside a part iff every face-plane inequality ``n . x <= d`` of the part's convex hull holds.

Each grain is rasterised only inside its own axis-aligned bounding box, so memory is the
output array plus one grain's sub-box at a time, whatever the number of grains.

Voxel ``(i, j, k)`` of a :class:`Grid` is the cube of side ``h`` whose lower corner is
``origin + (i, j, k) * h``; a voxel is solid iff its *centre* lies inside a grain (point
sampling). On a grid whose origin is shifted by a uniformly random fraction of a voxel,
the solid-voxel count times ``h**3`` is an unbiased estimate of the solid volume.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

_PRIMITIVES = ("sphere", "ellipsoid", "box", "cylinder")


@dataclass(frozen=True, eq=False)
class ShapeSolid:
    """The rasterised solid of one unit grain shape (target diameter 1 m), grain frame.

    Attributes:
        kind: 'sphere', 'ellipsoid', 'box', 'cylinder' (exact primitives) or 'convex'
            (union of convex parts).
        size: primitive parameters as MuJoCo has them (sphere (r,), ellipsoid (a, b, c),
            box (hx, hy, hz), cylinder (r, half_height)); empty for 'convex'.
        planes: per convex part, (f, 4) float ``[nx, ny, nz, d]``, inside iff ``n . x <= d``
            (box: its six faces; empty for the curved primitives).
        support: (v, 3) float, points whose convex hull is (or closely approximates) the
            solid: hull vertices of the parts, box corners, or a dense sampling of the
            curved primitive's surface.
        part_vertices: per convex part, (k, 3) hull vertices (curved primitives: one
            part, the sampled surface).
        volume: volume of the solid, m^3 (analytic for primitives; sum of the parts' hull
            volumes for 'convex', which is exact when the parts do not overlap).
    """

    kind: str
    size: tuple[float, ...]
    planes: tuple[np.ndarray, ...]
    support: np.ndarray
    part_vertices: tuple[np.ndarray, ...]
    volume: float


def _hull_planes(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    hull = ConvexHull(np.asarray(vertices, float))
    eq = hull.equations  # a.x + off <= 0 inside
    planes = np.column_stack([eq[:, :3], -eq[:, 3]])
    planes = np.unique(np.round(planes, 12), axis=0)
    return planes, hull.points[hull.vertices], float(hull.volume)


def _sphere_points(n: int = 400) -> np.ndarray:
    """(n, 3) near-uniform unit-sphere points (Fibonacci lattice), poles included."""
    k = np.arange(n) + 0.5
    z = np.concatenate([[1.0], 1 - 2 * k[1:-1] / n, [-1.0]])
    phi = np.pi * (3 - np.sqrt(5)) * np.arange(n)
    rho = np.sqrt(np.clip(1 - z * z, 0, None))
    return np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z])


def shape_solid(grain) -> ShapeSolid:
    """Build the rasterisable solid of a :class:`~particula_mj.grains.grain.Grain`.

    Args:
        grain: the unit grain shape (any size works; the solid is in the same units).

    Returns:
        Its :class:`ShapeSolid`.
    """
    prim = grain.primitive
    if prim is not None and prim[0] in _PRIMITIVES:
        kind, size = prim[0], tuple(float(s) for s in prim[1])
        if kind == "sphere":
            r = size[0]
            pts = _sphere_points(64) * r
            return ShapeSolid(kind, size, (), pts, (pts,), 4 / 3 * np.pi * r**3)
        if kind == "ellipsoid":
            pts = _sphere_points(400) * np.asarray(size[:3])
            return ShapeSolid(kind, size, (), pts, (pts,), 4 / 3 * np.pi * np.prod(size[:3]))
        if kind == "box":
            h = np.asarray(size[:3])
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
            planes = np.vstack([np.hstack([np.eye(3), h[:, None]]), np.hstack([-np.eye(3), h[:, None]])])
            return ShapeSolid(kind, size, (planes,), corners, (corners,), float(8 * np.prod(h)))
        r, hh = size[0], size[1]
        t = np.linspace(0, 2 * np.pi, 128, endpoint=False)
        ring = np.column_stack([r * np.cos(t), r * np.sin(t)])
        pts = np.vstack([np.column_stack([ring, np.full(len(t), z)]) for z in (-hh, hh)])
        return ShapeSolid(kind, size, (), pts, (pts,), float(np.pi * r * r * 2 * hh))
    parts = [p.vertices for p in grain.parts] or [grain.vertices]
    planes, verts, vol = [], [], 0.0
    for v in parts:
        pl, hv, hvol = _hull_planes(v)
        planes.append(pl)
        verts.append(hv)
        vol += hvol
    return ShapeSolid("convex", (), tuple(planes), np.vstack(verts), tuple(verts), vol)


@dataclass(frozen=True, eq=False)
class PackSolids:
    """World-frame solids of a pack's grains (the active ones unless asked otherwise).

    Attributes:
        index: (n,) int, grain index in the pack for each row.
        shapes: per unit shape, its :class:`ShapeSolid`.
        shape_id: (n,) int into ``shapes``.
        scale: (n,) float, m.
        position: (n, 3) float, centroid, m.
        rotation: (n, 3, 3) float, grain frame -> world.
        lower, upper: (n, 3) float, axis-aligned bounding box, m.
        rxy_max: (n,) float, largest horizontal distance of the grain from the z axis, m.
        radius: (n,) float, sphere radius for sphere grains, NaN for others, m.
        volume: (n,) float, volume of each solid, m^3.
    """

    index: np.ndarray
    shapes: tuple[ShapeSolid, ...]
    shape_id: np.ndarray
    scale: np.ndarray
    position: np.ndarray
    rotation: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    rxy_max: np.ndarray
    radius: np.ndarray
    volume: np.ndarray

    @property
    def n(self) -> int:
        return len(self.index)

    @property
    def is_sphere(self) -> np.ndarray:
        """(n,) bool, grains that are exact spheres."""
        return np.isfinite(self.radius)

    def world_parts(self, g: int) -> list[np.ndarray]:
        """World-frame hull vertices of each convex part of row ``g`` (curved primitives:
        their sampled surface), m."""
        s = self.shapes[self.shape_id[g]]
        return [(self.scale[g] * v) @ self.rotation[g].T + self.position[g] for v in s.part_vertices]


def pack_solids(pack, include_inactive: bool = False) -> PackSolids:
    """World-frame solids of a pack.

    Args:
        pack: a :class:`~particula_mj.pack.Pack`.
        include_inactive: also include grains of disappeared layers (``pack.active`` False).
            By default they are left out: they were removed from the simulation and other
            grains may occupy their place.

    Returns:
        The :class:`PackSolids`.
    """
    index = np.arange(pack.n) if include_inactive else np.flatnonzero(np.asarray(pack.active, bool))
    shapes = tuple(shape_solid(s) for s in pack.shapes)
    sid = np.asarray(pack.shape_id, int)[index]
    scale = np.asarray(pack.scale, float)[index]
    pos = np.asarray(pack.position, float)[index]
    rot = pack.rotation_matrices()[index] if len(index) else np.zeros((0, 3, 3))
    n = len(index)
    lower, upper = np.empty((n, 3)), np.empty((n, 3))
    rxy = np.empty(n)
    radius = np.full(n, np.nan)
    volume = np.empty(n)
    for k, s in enumerate(shapes):
        rows = np.flatnonzero(sid == k)
        if not len(rows):
            continue
        sc, c, R = scale[rows], pos[rows], rot[rows]
        volume[rows] = s.volume * sc**3
        if s.kind == "sphere":
            r = s.size[0] * sc
            radius[rows] = r
            half = np.repeat(r[:, None], 3, axis=1)
            rxy[rows] = np.hypot(c[:, 0], c[:, 1]) + r
        else:
            world = np.einsum("nij,vj->nvi", R, s.support) * sc[:, None, None] + c[:, None, :]
            rxy[rows] = np.hypot(world[..., 0], world[..., 1]).max(axis=1)
            if s.kind == "ellipsoid":
                half = np.sqrt(((R * np.asarray(s.size[:3])[None, None, :]) ** 2).sum(-1)) * sc[:, None]
            elif s.kind == "cylinder":
                u = R[:, :, 2]
                half = (np.abs(u) * s.size[1] + s.size[0] * np.sqrt(np.clip(1 - u * u, 0, None))) * sc[:, None]
            else:
                lo, hi = world.min(axis=1), world.max(axis=1)
                lower[rows], upper[rows] = lo, hi
                continue
        lower[rows], upper[rows] = c - half, c + half
    return PackSolids(index, shapes, sid, scale, pos, rot, lower, upper, rxy, radius, volume)


@dataclass(frozen=True)
class Grid:
    """A regular grid of cubic voxels.

    Attributes:
        origin: (3,) world coordinates of the lower corner of voxel (0, 0, 0), m.
        voxel_size: edge length h, m.
        shape: (nx, ny, nz) voxel counts.
    """

    origin: tuple[float, float, float]
    voxel_size: float
    shape: tuple[int, int, int]

    @staticmethod
    def covering(lower, upper, voxel_size: float, offset=(0.5, 0.5, 0.5)) -> "Grid":
        """The grid of voxel size ``h`` whose voxel centres sample the box [lower, upper].

        Args:
            lower, upper: (3,) box corners, m.
            voxel_size: h, m.
            offset: (3,) fractions in [0, 1): the first voxel centre lies at
                ``lower + offset * h``. (0.5, 0.5, 0.5) tiles the box exactly when its sides
                are multiples of h; a uniformly random offset gives unbiased volume counts.
        """
        lower, upper = np.asarray(lower, float), np.asarray(upper, float)
        off = np.asarray(offset, float)
        origin = lower + (off - 0.5) * voxel_size
        n = np.maximum(np.floor((upper - lower) / voxel_size - off + 1e-9) + 1, 1).astype(int)
        return Grid(tuple(origin), float(voxel_size), tuple(int(v) for v in n))

    @property
    def n_voxels(self) -> int:
        return int(np.prod(self.shape))

    def centres(self, axis: int) -> np.ndarray:
        """(n_axis,) voxel-centre coordinates along ``axis``, m."""
        return self.origin[axis] + (np.arange(self.shape[axis]) + 0.5) * self.voxel_size


def check_memory(grid: Grid, bytes_per_voxel: float, max_bytes: float, what: str = "voxel grid",
                 voxels_per_diameter: float | None = None) -> None:
    """Raise ValueError if ``grid`` would need more than ``max_bytes``.

    Args:
        grid: the planned grid.
        bytes_per_voxel: bytes of output per voxel (bool 1, + int32 labels 4).
        max_bytes: the cap, bytes.
        what: name used in the message.
        voxels_per_diameter: resolution to name in the message.
    """
    need = grid.n_voxels * bytes_per_voxel
    if need > max_bytes:
        res = f"{voxels_per_diameter:.4g} voxels per mean diameter, " if voxels_per_diameter else ""
        nx, ny, nz = grid.shape
        raise ValueError(
            f"{what} at {res}voxel size {grid.voxel_size:.4g} m ({nx} x {ny} x {nz} voxels) needs "
            f"{need / 2**20:.1f} MiB, more than the memory cap max_bytes = {max_bytes / 2**20:.1f} MiB; "
            "lower the resolution, crop the region, or raise max_bytes")


def _quadratic_interval(a, b, c):
    """Interval of z where a z^2 + 2 b z + c <= 0 (a > 0); empty as (inf, -inf)."""
    disc = b * b - a * c
    ok = disc >= 0
    root = np.sqrt(np.where(ok, disc, 0.0))
    lo = np.where(ok, (-b - root) / a, np.inf)
    hi = np.where(ok, (-b + root) / a, -np.inf)
    return lo, hi


def column_intervals(solids: PackSolids, g: int, xs: np.ndarray, ys: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Where the solid of row ``g`` meets each vertical line (x, y).

    A convex part meets a vertical line in one interval, so a grain is rasterised column by
    column: for every (x, y) of the sub-grid the z interval of each part is found from the
    plane inequalities (convex parts, boxes) or a quadratic (spheres, ellipsoids,
    cylinders), and a voxel is inside iff its centre's z lies in one of the intervals.
    The work is (columns x planes), not (voxels x planes).

    Args:
        solids: the pack's solids.
        g: row.
        xs, ys: (nx,), (ny,) column coordinates, m.

    Returns:
        Per part, ``(zlo, zhi)`` (nx, ny) float arrays (empty columns: zlo > zhi).
    """
    s = solids.shapes[solids.shape_id[g]]
    c, R, sc = solids.position[g], solids.rotation[g], solids.scale[g]
    X = (xs - c[0])[:, None]
    Y = (ys - c[1])[None, :]
    if s.kind == "sphere":
        r = s.size[0] * sc
        rem = r * r - X * X - Y * Y
        root = np.sqrt(np.clip(rem, 0, None))
        return [(np.where(rem >= 0, c[2] - root, np.inf), np.where(rem >= 0, c[2] + root, -np.inf))]
    if s.kind in ("convex", "box"):
        out = []
        for planes in s.planes:
            nw = planes[:, :3] @ R.T
            dw = sc * planes[:, 3]  # planes relative to the centroid c
            b = dw[None, None, :] - nw[:, 0] * X[..., None] - nw[:, 1] * Y[..., None]  # nz * z' <= b
            nz = nw[:, 2]
            up, dn, flat = nz > 1e-12, nz < -1e-12, np.abs(nz) <= 1e-12
            hi = (b[..., up] / nz[up]).min(axis=-1) if up.any() else np.full(b.shape[:2], np.inf)
            lo = (b[..., dn] / nz[dn]).max(axis=-1) if dn.any() else np.full(b.shape[:2], -np.inf)
            if flat.any():
                bad = (b[..., flat] < 0).any(axis=-1)
                lo = np.where(bad, np.inf, lo)
            out.append((lo + c[2], hi + c[2]))
        return out
    if s.kind == "ellipsoid":
        # x'^T A x' <= 1 with A = R diag(1/(s a)^2) R^T, x' = p - c
        A = (R / (sc * np.asarray(s.size[:3])) ** 2) @ R.T
        qa = A[2, 2]
        qb = A[0, 2] * X + A[1, 2] * Y
        qc = A[0, 0] * X * X + 2 * A[0, 1] * X * Y + A[1, 1] * Y * Y - 1
        lo, hi = _quadratic_interval(qa, qb, qc)
        return [(lo + c[2], hi + c[2])]
    # cylinder: |x' - (x'.u) u|^2 <= r^2 and |x'.u| <= hh, u the axis
    r, hh = s.size[0] * sc, s.size[1] * sc
    u = R[:, 2]
    dot = u[0] * X + u[1] * Y  # x'.u without the z' term
    # |x'|^2 - (x'.u)^2 - r^2 <= 0, quadratic in z'
    qa = 1 - u[2] ** 2
    qb = -u[2] * dot
    qc = X * X + Y * Y - dot * dot - r * r
    if qa > 1e-12:
        lo, hi = _quadratic_interval(qa, qb, qc)
    else:  # axis vertical: the lateral condition does not depend on z
        ok = qc <= 0
        lo, hi = np.where(ok, -np.inf, np.inf), np.where(ok, np.inf, -np.inf)
    if abs(u[2]) > 1e-12:  # slab -hh <= dot + u_z z' <= hh
        z1, z2 = (-hh - dot) / u[2], (hh - dot) / u[2]
        lo, hi = np.maximum(lo, np.minimum(z1, z2)), np.minimum(hi, np.maximum(z1, z2))
    else:
        bad = np.abs(dot) > hh
        lo = np.where(bad, np.inf, lo)
    return [(lo + c[2], hi + c[2])]


def inside_points(solids: PackSolids, g: int, pts: np.ndarray) -> np.ndarray:
    """(m,) bool: which of ``pts`` (m, 3) lie inside the solid of row ``g`` (a direct
    point test, used to check :func:`column_intervals`)."""
    s = solids.shapes[solids.shape_id[g]]
    c, R, sc = solids.position[g], solids.rotation[g], solids.scale[g]
    local = (pts - c) @ R / sc
    if s.kind == "sphere":
        return (local**2).sum(axis=1) <= s.size[0] ** 2
    if s.kind in ("convex", "box"):
        out = np.zeros(len(pts), bool)
        for planes in s.planes:
            out |= (local @ planes[:, :3].T <= planes[:, 3]).all(axis=1)
        return out
    if s.kind == "ellipsoid":
        return ((local / np.asarray(s.size[:3])) ** 2).sum(axis=1) <= 1.0
    r, hh = s.size[0], s.size[1]
    return (local[:, 0] ** 2 + local[:, 1] ** 2 <= r * r) & (np.abs(local[:, 2]) <= hh)


def rasterize(solids: PackSolids, grid: Grid, *, solid: np.ndarray | None = None,
              labels: np.ndarray | None = None, rows: np.ndarray | None = None) -> None:
    """Rasterise grains into preallocated arrays (in place).

    Args:
        solids: the pack's world-frame solids.
        grid: the voxel grid.
        solid: (nx, ny, nz) bool array to OR the grains into, or None.
        labels: (nx, ny, nz) integer array; voxels inside grain ``solids.index[g]`` are set
            to ``solids.index[g] + 1`` (where grains overlap, the later row wins), or None.
        rows: rows of ``solids`` to rasterise (default: all).
    """
    h = grid.voxel_size
    org = np.asarray(grid.origin)
    rows = np.arange(solids.n) if rows is None else np.asarray(rows)
    lo_i = np.maximum(np.ceil((solids.lower - org) / h - 0.5).astype(np.int64), 0)
    hi_i = np.minimum(np.floor((solids.upper - org) / h - 0.5).astype(np.int64) + 1, np.asarray(grid.shape))
    hit = rows[(hi_i[rows] > lo_i[rows]).all(axis=1)]
    for g in hit:
        (i0, j0, k0), (i1, j1, k1) = lo_i[g], hi_i[g]
        xs = org[0] + (np.arange(i0, i1) + 0.5) * h
        ys = org[1] + (np.arange(j0, j1) + 0.5) * h
        zs = org[2] + (np.arange(k0, k1) + 0.5) * h
        mask = None
        for zlo, zhi in column_intervals(solids, g, xs, ys):
            m = (zs >= zlo[..., None]) & (zs <= zhi[..., None])
            mask = m if mask is None else mask | m
        sl = (slice(i0, i1), slice(j0, j1), slice(k0, k1))
        if solid is not None:
            solid[sl] |= mask
        if labels is not None:
            labels[sl][mask] = solids.index[g] + 1


def solid_grid(solids: PackSolids, grid: Grid) -> np.ndarray:
    """(nx, ny, nz) bool, True where a voxel centre lies inside a grain."""
    out = np.zeros(grid.shape, bool)
    rasterize(solids, grid, solid=out)
    return out


__all__ = ["ShapeSolid", "shape_solid", "PackSolids", "pack_solids", "Grid", "check_memory",
           "column_intervals", "inside_points", "rasterize", "solid_grid"]
