"""Porosity of a pack: whole container, interior, profiles and REV curve.

Two independent estimates of the solid volume in a region:

* **voxel**: the grains (as MuJoCo collided them, see :mod:`.raster`) are point-sampled on a
  cubic grid of ``voxels_per_diameter`` voxels per mean grain diameter, ``n_offsets`` times
  with the grid shifted by a uniformly random fraction of a voxel. Each shifted count is an
  unbiased estimate of the solid volume; the reported porosity is their mean and the
  uncertainty the 95 % confidence half-width of that mean (Student t, ``n_offsets - 1``
  degrees of freedom). Overlapping grains are counted once.
* **mesh**: the exact volumes of grains fully inside the region, plus the clipped volume of
  grains that cross its boundary: exact for spheres (integral over height of the analytic
  area of a disc cut by the region's cross-section), exact for convex polytopes cut by a
  box (half-space clipping of each hull), and with the cylinder approximated by an
  area-preserving 256-gon otherwise. Overlap lenses between interpenetrating spheres are
  subtracted (pairs of other shapes: overlaps are counted twice).

Conventions: the container floor is z = 0, its axis the z axis; lengths in metres; porosity
is the pore fraction of the region's volume.

The regions (container, interior) and the top surface come from :mod:`.regions`.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.spatial import ConvexHull, cKDTree

from .raster import Grid, PackSolids, check_memory, pack_solids, rasterize
from .regions import (AUTO_BAND_SHARE, DEFAULT_WALL_BAND, MIN_WALL_BAND, Region, auto_wall_band,  # noqa: F401
                      container_region, interior_region, mean_diameter, top_surface)

DEFAULT_VOXELS_PER_DIAMETER = 20.0
DEFAULT_OFFSETS = 4
DEFAULT_MAX_BYTES = 2 * 2**30
"""Default memory cap for one voxel grid, bytes (2 GiB)."""
_GAUSS = np.polynomial.legendre.leggauss(16)


# -- exact(ish) solid volume in a region ------------------------------------------------------

def _S(x, rho):
    """Antiderivative of sqrt(rho^2 - x^2) on [-rho, rho]."""
    x = np.clip(x, -rho, rho)
    return 0.5 * (x * np.sqrt(np.clip(rho * rho - x * x, 0, None)) + rho * rho * np.arcsin(x / np.where(rho > 0, rho, 1)))


def _quadrant(a, b, rho):
    """Area of {x >= a, y >= b} inside the disc of radius rho about the origin."""
    w = np.sqrt(np.clip(rho * rho - b * b, 0, None))
    l2 = np.clip(a, -w, w)
    mid = _S(w, rho) - _S(l2, rho) - b * (w - l2)
    l1 = np.clip(a, -rho, -w)
    l3 = np.clip(a, w, rho)
    outer = 2 * (_S(-w, rho) - _S(l1, rho)) + 2 * (_S(rho, rho) - _S(l3, rho))
    return np.where(b >= rho, 0.0, np.where(b >= 0, mid, mid + outer))


def _disc_rect_area(cx, cy, rho, x0, x1, y0, y1):
    """Area of the disc (cx, cy, rho) inside the rectangle [x0, x1] x [y0, y1]."""
    q = lambda a, b: _quadrant(a - cx, b - cy, rho)  # noqa: E731
    return np.clip(q(x0, y0) - q(x1, y0) - q(x0, y1) + q(x1, y1), 0, None)


def _disc_disc_area(dist, rho, R):
    """Area of the intersection of discs of radii rho and R with centres ``dist`` apart."""
    dist = np.asarray(dist, float)
    small = np.minimum(rho, R)
    full = np.pi * small * small
    ds = np.maximum(dist, 1e-300)
    c1 = np.clip((ds * ds + rho * rho - R * R) / np.maximum(2 * ds * rho, 1e-300), -1, 1)
    c2 = np.clip((ds * ds + R * R - rho * rho) / (2 * ds * R), -1, 1)
    k = (-dist + rho + R) * (dist + rho - R) * (dist - rho + R) * (dist + rho + R)
    lens = rho * rho * np.arccos(c1) + R * R * np.arccos(c2) - 0.5 * np.sqrt(np.clip(k, 0, None))
    return np.where(dist >= rho + R, 0.0, np.where(dist <= np.abs(R - rho), full, lens))


def sphere_volume_in_region(centres, radii, region: Region) -> np.ndarray:
    """Volume of each sphere inside ``region``, m^3.

    Integrates the analytic cross-section area (disc inside a rectangle or a disc) over
    height with 16-point Gauss-Legendre quadrature between every height where that area
    is not smooth (nodes crowded to the ends of each piece by z = t^2 (3 - 2t), which
    smooths the root-type kinks there), so the result is exact to ~1e-9 of the sphere
    volume.

    Args:
        centres: (n, 3) float, m.
        radii: (n,) float, m.
        region: the region.

    Returns:
        (n,) float.
    """
    c = np.atleast_2d(np.asarray(centres, float))
    r = np.broadcast_to(np.asarray(radii, float), (len(c),))
    if len(c) == 0:
        return np.zeros(0)
    z0, z1 = region.lower[2], region.upper[2]
    a = np.maximum(c[:, 2] - r, z0)
    b = np.minimum(c[:, 2] + r, z1)
    if region.kind == "box":
        x0, y0 = region.lower[:2]
        x1, y1 = region.upper[:2]
        dx = np.abs(np.column_stack([c[:, 0] - x0, c[:, 0] - x1]))
        dy = np.abs(np.column_stack([c[:, 1] - y0, c[:, 1] - y1]))
        dist = np.column_stack([dx, dy, np.hypot(dx[:, [0, 0, 1, 1]], dy[:, [0, 1, 0, 1]])])
    else:
        ax, ay = region.axis
        D = np.hypot(c[:, 0] - ax, c[:, 1] - ay)
        dist = np.column_stack([np.abs(region.radius - D), region.radius + D])
    dz = np.sqrt(np.clip(r[:, None] ** 2 - dist**2, 0, None))
    bp = np.column_stack([a, b, c[:, 2:3] - dz, c[:, 2:3] + dz])
    bp = np.sort(np.clip(bp, a[:, None], b[:, None]), axis=1)
    lo, hi = bp[:, :-1], bp[:, 1:]
    x, wts = _GAUSS
    t = 0.5 * (x + 1)  # nodes on (0, 1), mapped by z = lo + (hi - lo) t^2 (3 - 2 t): nodes
    wts = 0.5 * wts * 6 * t * (1 - t)  # crowd the ends, where the area has root-type kinks
    zq = lo[..., None] + (hi - lo)[..., None] * (t * t * (3 - 2 * t))  # (n, m, g)
    rho = np.sqrt(np.clip(r[:, None, None] ** 2 - (zq - c[:, 2, None, None]) ** 2, 0, None))
    cx, cy = c[:, 0, None, None], c[:, 1, None, None]
    if region.kind == "box":
        area = _disc_rect_area(cx, cy, rho, x0, x1, y0, y1)
    else:
        area = _disc_disc_area(np.hypot(cx - ax, cy - ay), rho, region.radius)
    return ((hi - lo) * (area * wts).sum(axis=-1)).sum(axis=1)


def _clip_convex(vertices: np.ndarray, planes: np.ndarray) -> float:
    """Volume of the convex hull of ``vertices`` (k, 3) inside the half-spaces ``planes``
    (f, 4), ``n . x <= d``: one half-space intersection of the hull's facets with the
    region planes that cut it."""
    from scipy.spatial import HalfspaceIntersection

    v = np.asarray(vertices, float)
    scale = float(np.ptp(v, axis=0).max()) or 1.0
    S = v @ planes[:, :3].T - planes[:, 3]
    eps = 1e-12 * scale
    cut = (S > eps).any(axis=0)
    hull = ConvexHull(v)
    if not cut.any():
        return float(hull.volume)
    if (S[:, cut] >= -eps).all(axis=0).any():
        return 0.0
    region = planes[cut]
    hs = np.vstack([hull.equations, np.column_stack([region[:, :3], -region[:, 3]])])  # A x + b <= 0
    norms = np.linalg.norm(hs[:, :3], axis=1)
    inside = (S[:, cut] <= 0).all(axis=1)
    x0 = v[inside].mean(axis=0) if inside.sum() >= 4 else None
    if x0 is None or (hs[:, :3] @ x0 + hs[:, 3]).max() > -1e-9 * scale:
        from scipy.optimize import linprog  # Chebyshev centre: the deepest interior point

        res = linprog(np.r_[0, 0, 0, -1.0], A_ub=np.column_stack([hs[:, :3], norms]), b_ub=-hs[:, 3],
                      bounds=[(None, None)] * 3 + [(0, None)], method="highs")
        if not res.success or res.x[3] <= 1e-9 * scale:
            return 0.0
        x0 = res.x[:3]
    try:
        pts = HalfspaceIntersection(hs, x0).intersections
        return float(ConvexHull(pts).volume)
    except Exception:  # degenerate (flat) remainder  # noqa: BLE001
        return 0.0


def _lens_volume(r1, r2, dist):
    return np.pi * (r1 + r2 - dist) ** 2 * (dist**2 + 2 * dist * (r1 + r2) - 3 * (r1 - r2) ** 2) / (12 * dist)


def _sphere_overlaps(solids: PackSolids):
    """Pairs of overlapping spheres: (i, j) rows, lens volumes, lens centres."""
    sph = np.flatnonzero(solids.is_sphere)
    if len(sph) < 2:
        return np.zeros(0), np.zeros((0, 3))
    c, r = solids.position[sph], solids.radius[sph]
    pairs = cKDTree(c).query_pairs(2 * r.max(), output_type="ndarray")
    if not len(pairs):
        return np.zeros(0), np.zeros((0, 3))
    i, j = pairs[:, 0], pairs[:, 1]
    v = c[j] - c[i]
    dist = np.linalg.norm(v, axis=1)
    ok = (dist < r[i] + r[j]) & (dist > np.abs(r[i] - r[j]))
    i, j, v, dist = i[ok], j[ok], v[ok], dist[ok]
    vol = _lens_volume(r[i], r[j], dist)
    t = (dist**2 + r[i] ** 2 - r[j] ** 2) / (2 * dist**2)
    return vol, c[i] + t[:, None] * v


def _inside(region: Region, pts: np.ndarray) -> np.ndarray:
    pts = np.atleast_2d(pts)
    ok = (pts[:, 2] >= region.lower[2]) & (pts[:, 2] < region.upper[2])
    if region.kind == "box":
        for k in (0, 1):
            ok &= (pts[:, k] >= region.lower[k]) & (pts[:, k] < region.upper[k])
        return ok
    ax, ay = region.axis
    return ok & ((pts[:, 0] - ax) ** 2 + (pts[:, 1] - ay) ** 2 < region.radius**2)


@dataclass(frozen=True)
class PorosityResult:
    """Porosity of one region by one method.

    Attributes:
        porosity: pore fraction of the region.
        uncertainty: 95 % confidence half-width (voxel); for 'mesh' the numerical error
            bound of the quadrature and clipping (~1e-6), not counting double-counted
            overlaps of non-spherical grains.
        solid_volume: m^3.
        region_volume: m^3.
        method: 'voxel' or 'mesh'.
        region: the region as a dict.
        voxel_size: m (voxel only).
        voxels_per_diameter: (voxel only).
        samples: porosity of each random grid offset (voxel only).
        overlap_volume: sphere-sphere overlap volume subtracted, m^3 (mesh only).
    """

    porosity: float
    uncertainty: float
    solid_volume: float
    region_volume: float
    method: str
    region: dict
    voxel_size: float | None = None
    voxels_per_diameter: float | None = None
    samples: tuple[float, ...] = field(default=())
    overlap_volume: float | None = None

    def to_dict(self) -> dict:
        out = asdict(self)
        out["samples"] = list(self.samples)
        return out


def mesh_porosity(pack, region: Region, solids: PackSolids | None = None) -> PorosityResult:
    """Porosity of ``region`` from exact grain volumes and clipping (module docstring).

    Args:
        pack: the pack.
        region: where to measure.
        solids: precomputed :func:`~.raster.pack_solids` (optional).
    """
    sol = pack_solids(pack) if solids is None else solids
    lo, hi = np.asarray(region.lower), np.asarray(region.upper)
    outside = (sol.upper <= lo).any(axis=1) | (sol.lower >= hi).any(axis=1)
    inside = (sol.lower >= lo).all(axis=1) & (sol.upper <= hi).all(axis=1)
    if region.kind == "cylinder":
        ax, ay = region.axis
        rho = np.hypot(sol.position[:, 0] - ax, sol.position[:, 1] - ay)
        rb = 0.5 * np.linalg.norm(sol.upper - sol.lower, axis=1)
        outside |= rho - rb >= region.radius
        axis_at_origin = abs(ax) < 1e-12 and abs(ay) < 1e-12
        inside &= (sol.rxy_max <= region.radius) if axis_at_origin else (rho + rb <= region.radius)
    inside &= ~outside
    total = float(sol.volume[inside].sum())
    cross = np.flatnonzero(~inside & ~outside)
    sph = cross[sol.is_sphere[cross]]
    total += float(sphere_volume_in_region(sol.position[sph], sol.radius[sph], region).sum())
    planes = region.planes()
    for g in cross[~sol.is_sphere[cross]]:
        s = sol.shapes[sol.shape_id[g]]
        parts = sol.world_parts(g)
        clipped = sum(_clip_convex(p, planes) for p in parts)
        if s.kind in ("ellipsoid", "cylinder"):  # sampled surface: rescale to the exact volume
            hull = sum(ConvexHull(p).volume for p in parts)
            clipped *= sol.volume[g] / hull
        total += clipped
    lens, where = _sphere_overlaps(sol)
    overlap = float(lens[_inside(region, where)].sum()) if len(lens) else 0.0
    total -= overlap
    vol = region.volume
    return PorosityResult(1 - total / vol, 1e-6, total, vol, "mesh", region.to_dict(), overlap_volume=overlap)


# -- voxel estimates ---------------------------------------------------------------------------

def _t95(k: int) -> float:
    from scipy.stats import t

    return float(t.ppf(0.975, k - 1)) if k >= 2 else math.nan


class _Counter:
    """Counts of solid voxels and voxels inside regions on one grid."""

    def __init__(self, grid: Grid, solid: np.ndarray):
        self.grid, self.solid = grid, solid
        self.c = [grid.centres(k) for k in range(3)]

    def _range(self, k, lo, hi):
        c = self.c[k]
        return int(np.searchsorted(c, lo, "left")), int(np.searchsorted(c, hi, "left"))

    def _sub(self, region: Region):
        """Solid sub-array over the region's bounding box, its (x, y) column mask, x, y, z."""
        (i0, i1), (j0, j1), (k0, k1) = (self._range(k, region.lower[k], region.upper[k]) for k in range(3))
        sub = self.solid[i0:i1, j0:j1, k0:k1]
        x, y = self.c[0][i0:i1], self.c[1][j0:j1]
        if region.kind == "cylinder":
            ax, ay = region.axis
            mask = (x[:, None] - ax) ** 2 + (y[None, :] - ay) ** 2 < region.radius**2
        else:
            mask = np.ones((len(x), len(y)), bool)
        return sub, mask, x, y, self.c[2][k0:k1]

    def columns(self, region: Region):
        """Per-column solid counts in the region's z range, column mask, layer count, x, y."""
        sub, mask, x, y, z = self._sub(region)
        return np.count_nonzero(sub, axis=2), mask, len(z), x, y

    def count(self, region: Region) -> tuple[int, int]:
        col, mask, nz, _, _ = self.columns(region)
        return int(col[mask].sum()), int(mask.sum()) * nz

    def layers(self, region: Region):
        """Per voxel layer in the region's z range: (z centres, solid counts, voxel counts)."""
        sub, mask, _, _, z = self._sub(region)
        solid = np.count_nonzero(sub[mask], axis=0) if len(z) else np.zeros(0, int)
        return z, solid, np.full(len(z), int(mask.sum()))


def _voxel_grids(pack, solids, lower, upper, h, n_offsets, seed, max_bytes, vpd):
    rng = np.random.default_rng(seed)
    for k in range(n_offsets):
        grid = Grid.covering(lower, upper, h, rng.random(3))
        check_memory(grid, 1, max_bytes, "porosity voxel grid", vpd)
        solid = np.zeros(grid.shape, bool)
        rasterize(solids, grid, solid=solid)
        yield _Counter(grid, solid)


def voxel_porosity(pack, regions, voxels_per_diameter: float = DEFAULT_VOXELS_PER_DIAMETER,
                   n_offsets: int = DEFAULT_OFFSETS, seed: int = 0,
                   max_bytes: float = DEFAULT_MAX_BYTES, solids: PackSolids | None = None):
    """Porosity of one or more regions by random-offset voxel counting.

    Args:
        pack: the pack.
        regions: a :class:`Region` or a list of them (voxelised together once per offset).
        voxels_per_diameter: resolution, voxels per mean diameter.
        n_offsets: random grid offsets (>= 2 for an uncertainty).
        seed: seed of the offsets.
        max_bytes: memory cap for the voxel grid (one byte per voxel), bytes.
        solids: precomputed :func:`~.raster.pack_solids` (optional).

    Returns:
        A :class:`PorosityResult`, or a list of them for a list of regions.

    Raises:
        ValueError: the grid would exceed ``max_bytes``.
    """
    single = isinstance(regions, Region)
    regs = [regions] if single else list(regions)
    if voxels_per_diameter <= 0 or n_offsets < 1:
        raise ValueError(f"voxels_per_diameter = {voxels_per_diameter!r}, n_offsets = {n_offsets!r}: "
                         "must be > 0 and >= 1")
    h = mean_diameter(pack) / voxels_per_diameter
    sol = pack_solids(pack) if solids is None else solids
    lower = np.min([r.lower for r in regs], axis=0)
    upper = np.max([r.upper for r in regs], axis=0)
    samples = [[] for _ in regs]
    for counter in _voxel_grids(pack, sol, lower, upper, h, n_offsets, seed, max_bytes, voxels_per_diameter):
        for k, reg in enumerate(regs):
            s, t = counter.count(reg)
            samples[k].append((s, t))
    out = []
    for reg, smp in zip(regs, samples):
        phi = np.array([1 - s / t for s, t in smp])
        unc = _t95(len(phi)) * phi.std(ddof=1) / math.sqrt(len(phi)) if len(phi) > 1 else math.nan
        mean = float(phi.mean())
        out.append(PorosityResult(mean, float(unc), (1 - mean) * reg.volume, reg.volume, "voxel",
                                  reg.to_dict(), h, float(voxels_per_diameter), tuple(float(p) for p in phi)))
    return out[0] if single else out


# -- profiles and the REV curve --------------------------------------------------------------

def _binned(values, solid, total, edges):
    idx = np.digitize(values, edges) - 1
    ok = (idx >= 0) & (idx < len(edges) - 1)
    s = np.bincount(idx[ok], weights=solid[ok], minlength=len(edges) - 1)
    t = np.bincount(idx[ok], weights=total[ok], minlength=len(edges) - 1)
    return s, t


def _wall_distance(region: Region, x, y):
    if region.kind == "cylinder":
        ax, ay = region.axis
        return region.radius - np.hypot(x[:, None] - ax, y[None, :] - ay)
    lo, hi = region.lower, region.upper
    dx = np.minimum(x - lo[0], hi[0] - x)[:, None]
    dy = np.minimum(y - lo[1], hi[1] - y)[None, :]
    return np.minimum(dx, dy)


def _check_settings(wall_band: float | None, voxels_per_diameter: float, n_offsets: int) -> None:
    """ValueError naming the first setting out of range (checked before any voxel work)."""
    if wall_band is not None and not (isinstance(wall_band, (int, float)) and math.isfinite(wall_band)
                                      and wall_band >= 0):
        raise ValueError(f"wall_band = {wall_band!r}: must be a finite number >= 0 (mean diameters)")
    if not (isinstance(voxels_per_diameter, (int, float)) and math.isfinite(voxels_per_diameter)
            and voxels_per_diameter > 0):
        raise ValueError(f"voxels_per_diameter = {voxels_per_diameter!r}: must be a finite number > 0")
    if not (isinstance(n_offsets, int) and n_offsets >= 1):
        raise ValueError(f"n_offsets = {n_offsets!r}: must be an integer >= 1")


def porosity_report(pack, wall_band: float | None = None,
                    voxels_per_diameter: float = DEFAULT_VOXELS_PER_DIAMETER,
                    n_offsets: int = DEFAULT_OFFSETS, seed: int = 0, bin_width: float = 0.1,
                    rev_sizes: int = 12, max_bytes: float = DEFAULT_MAX_BYTES) -> dict:
    """Everything about porosity, from one set of voxelisations (plain, JSON-ready dict).

    Voxelises the container from the floor to one diameter above the top surface
    ``n_offsets`` times and reports: the top surface; bulk (container below the top) and
    interior porosity by voxels and by mesh volumes; the vertical profile (container
    footprint); the profile against distance to the side walls in the interior height range
    (for a cylinder also as a radial profile); and the REV curve (cubes of growing side
    about the centre of the pack, up to the largest that fits in the container below the top).

    Args:
        pack: the pack.
        wall_band: interior band, mean diameters; None: adapted to the pack
            (:func:`auto_wall_band`). The band used is reported as 'wall_band'.
        voxels_per_diameter: resolution.
        n_offsets: random grid offsets.
        seed: seed of the offsets.
        bin_width: profile bin width, mean diameters (at least one voxel).
        rev_sizes: number of cube sizes in the REV curve.
        max_bytes: memory cap for one voxel grid, bytes.

    Returns:
        dict with keys 'mean_diameter', 'top', 'voxel_size', 'bulk', 'interior', 'vertical',
        'wall', 'radial' (cylinders) and 'rev'; lengths in m, and the same in mean diameters
        where noted (``*_d``).
    """
    _check_settings(wall_band, voxels_per_diameter, n_offsets)
    d = mean_diameter(pack)
    top = top_surface(pack)
    sol = pack_solids(pack)
    bulk = container_region(pack, top)
    band_rule = "automatic" if wall_band is None else "given"
    try:
        inner = interior_region(pack, wall_band, top)
        inner_err = None
    except ValueError as exc:
        inner, inner_err = None, str(exc)
    wall_band = auto_wall_band(pack, top) if wall_band is None else wall_band
    h = d / voxels_per_diameter
    dom = Region(bulk.kind, bulk.lower, (bulk.upper[0], bulk.upper[1], top + d), bulk.radius)
    bw = max(bin_width * d, h)
    z_edges = np.arange(0.0, top + d + bw, bw)
    wall_ref = inner if inner is not None else bulk
    wall_z = Region(bulk.kind, (bulk.lower[0], bulk.lower[1], wall_ref.lower[2]),
                    (bulk.upper[0], bulk.upper[1], wall_ref.upper[2]), bulk.radius)
    half_w = min(bulk.upper[0] - bulk.lower[0], bulk.upper[1] - bulk.lower[1]) / 2
    w_edges = np.arange(0.0, half_w + bw, bw)
    centre = np.array([*bulk.axis, top / 2])
    side_max = min(top, 2 * half_w / (math.sqrt(2) if bulk.kind == "cylinder" else 1.0))
    sizes = np.geomspace(min(d, side_max), side_max, rev_sizes) if side_max > 0 else np.zeros(0)
    cubes = [Region.box(centre - s / 2, centre + s / 2) for s in sizes]
    regs = [bulk] + ([inner] if inner is not None else [])
    counts = {k: [] for k in range(len(regs))}
    vert = np.zeros((2, len(z_edges) - 1))
    wall = np.zeros((2, len(w_edges) - 1))
    rev = np.zeros((len(cubes), n_offsets))
    for k, ctr in enumerate(_voxel_grids(pack, sol, dom.lower, dom.upper, h, n_offsets, seed, max_bytes,
                                         voxels_per_diameter)):
        for j, reg in enumerate(regs):
            counts[j].append(ctr.count(reg))
        z, s, t = ctr.layers(dom)
        vert += np.array(_binned(z, s.astype(float), t.astype(float), z_edges))
        col, mask, nz, x, y = ctr.columns(wall_z)
        dist = _wall_distance(bulk, x, y)
        wall += np.array(_binned(dist[mask], col[mask].astype(float), np.full(int(mask.sum()), float(nz)), w_edges))
        for c, cube in enumerate(cubes):
            s_, t_ = ctr.count(cube)
            rev[c, k] = 1 - s_ / t_ if t_ else np.nan

    def voxel_result(j, reg):
        phi = np.array([1 - s / t for s, t in counts[j]])
        unc = _t95(len(phi)) * phi.std(ddof=1) / math.sqrt(len(phi)) if len(phi) > 1 else math.nan
        return PorosityResult(float(phi.mean()), float(unc), float((1 - phi.mean()) * reg.volume), reg.volume,
                              "voxel", reg.to_dict(), h, float(voxels_per_diameter),
                              tuple(float(p) for p in phi)).to_dict()

    def prof(sums, edges, name):
        with np.errstate(invalid="ignore", divide="ignore"):
            phi = 1 - sums[0] / sums[1]
        mid = 0.5 * (edges[:-1] + edges[1:])
        ok = sums[1] > 0
        return {name: mid[ok].tolist(), f"{name}_d": (mid[ok] / d).tolist(), "porosity": phi[ok].tolist()}

    out = {
        "mean_diameter": d,
        "top": top,
        "top_d": top / d,
        "voxel_size": h,
        "voxels_per_diameter": float(voxels_per_diameter),
        "n_offsets": int(n_offsets),
        "wall_band": float(wall_band),
        "wall_band_rule": band_rule,
        "bulk": {"voxel": voxel_result(0, bulk), "mesh": mesh_porosity(pack, bulk, sol).to_dict()},
        "interior": (None if inner is None else
                     {"voxel": voxel_result(1, inner), "mesh": mesh_porosity(pack, inner, sol).to_dict()}),
        "vertical": prof(vert, z_edges, "z"),
        "wall": {**prof(wall, w_edges, "distance"), "z_range": [wall_z.lower[2], wall_z.upper[2]]},
        "rev": {"size": sizes.tolist(), "size_d": (sizes / d).tolist(), "centre": centre.tolist(),
                "porosity": np.nanmean(rev, axis=1).tolist() if len(cubes) else []},
    }
    if inner_err:
        out["interior_error"] = inner_err
    if bulk.kind == "cylinder":
        w = out["wall"]
        out["radial"] = {"r": [bulk.radius - x for x in w["distance"]],
                         "r_d": [(bulk.radius - x) / d for x in w["distance"]], "porosity": w["porosity"]}
    return out


__all__ = ["DEFAULT_WALL_BAND", "MIN_WALL_BAND", "AUTO_BAND_SHARE", "auto_wall_band", "DEFAULT_VOXELS_PER_DIAMETER",
           "DEFAULT_OFFSETS", "DEFAULT_MAX_BYTES",
           "Region", "PorosityResult", "mean_diameter", "top_surface", "container_region", "interior_region",
           "sphere_volume_in_region", "mesh_porosity", "voxel_porosity", "porosity_report"]
