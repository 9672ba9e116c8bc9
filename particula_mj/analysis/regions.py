"""Where a pack is measured: its mean diameter, the container and interior regions, its top.

The **top surface** (:func:`top_surface`) is where the pack ends: the solid-fraction profile
of the grains' volume-equivalent spheres is smoothed over one mean diameter, its bulk value
is the median over the heights where it exceeds half its maximum, and the top is the highest
height where it is still at least half that bulk value (linear interpolation). A few stray
grains on the surface do not move it, unlike the highest grain top. With a lid it is capped
at the lid's lower face.

The **interior** (:func:`interior_region`) excludes a band of ``wall_band`` mean diameters
next to the side walls, the floor and the top surface. Near a wall the porosity is 1 and
oscillates back to the bulk value within ~4-5 diameters (Benenati & Brosilow 1962; Mueller
1992), so the band is 4 diameters where the pack is large enough. By default
(``wall_band=None``) the band adapts to the pack (:func:`auto_wall_band`): a quarter of the
pack's smaller extent (its width, or its height up to the top surface) when that is below 4,
so that the interior keeps half the width and half the height, but never below
:data:`MIN_WALL_BAND` (1 diameter: the first, most ordered grain layer at a wall). A
200-grain pack in a cube-like box (~5.6 diameters wide and high) gets a band of ~1.4
diameters. The band used is reported; a small band leaves some of the wall's ordering in
the interior value, which is then a little above the bulk porosity of a large pack.

References:
    Benenati, R. F., Brosilow, C. B. (1962). Void fraction distribution in beds of spheres.
    AIChE Journal 8, 359-361.
    Mueller, G. E. (1992). Radial void fraction distributions in randomly packed fixed beds
    of uniformly sized spheres in cylindrical containers. Powder Technology 72, 269-275.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..container import half_extent, inset_area, round_radius

DEFAULT_WALL_BAND = 4.0
"""Wall band excluded from the interior of a large pack, in mean diameters (the wall effect
decays in ~4-5 d); the automatic band (:func:`auto_wall_band`) is at most this."""
MIN_WALL_BAND = 1.0
"""Smallest automatic wall band, mean diameters."""
AUTO_BAND_SHARE = 0.25
"""The automatic band is this share of the pack's smaller extent (width or height)."""
_POLYGON = 256


def mean_diameter(pack) -> float:
    """Number-mean volume-equivalent diameter of the active grains, m (falls back to the
    target diameter ``scale`` where the equivalent diameter is not finite)."""
    act = np.asarray(pack.active, bool)
    if not act.any():
        raise ValueError("pack: has no active grains to analyse")
    d = np.asarray(pack.equivalent_diameter, float)[act]
    s = np.asarray(pack.scale, float)[act]
    d = np.where(np.isfinite(d) & (d > 0), d, s)
    return float(d.mean())


# -- the area of a disc inside a region's cross-section (exact) -------------------------------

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


@dataclass(frozen=True)
class Region:
    """A measurement region: an axis-aligned box or an upright cylinder.

    Every operation that depends on the region's shape is a method here (inside tests,
    distance to the side wall, areas, the largest inscribed square); the rest of the
    analysis asks the region. The container's own geometry (centred, as built) is
    :mod:`particula_mj.container`; :func:`container_region` turns it into a Region.

    Attributes:
        kind: 'box' or 'cylinder'.
        lower, upper: (3,) corners of the box, or of the cylinder's bounding box, m.
        radius: cylinder radius, m (None for a box); its axis is the vertical line through
            the centre of ``lower``/``upper``.
    """

    kind: str
    lower: tuple[float, float, float]
    upper: tuple[float, float, float]
    radius: float | None = None

    def __post_init__(self):
        if self.kind not in ("box", "cylinder"):
            raise ValueError(f"Region.kind = {self.kind!r}: must be 'box' or 'cylinder'")
        if not all(u > l for l, u in zip(self.lower, self.upper)):
            raise ValueError(f"Region: empty (lower = {self.lower}, upper = {self.upper})")

    @staticmethod
    def box(lower, upper) -> "Region":
        return Region("box", tuple(float(v) for v in lower), tuple(float(v) for v in upper))

    @staticmethod
    def cylinder(radius: float, z0: float, z1: float, centre=(0.0, 0.0)) -> "Region":
        cx, cy = float(centre[0]), float(centre[1])
        r = float(radius)
        if r <= 0:
            raise ValueError(f"Region.radius = {radius!r}: must be > 0")
        return Region("cylinder", (cx - r, cy - r, float(z0)), (cx + r, cy + r, float(z1)), r)

    @property
    def axis(self) -> tuple[float, float]:
        return (0.5 * (self.lower[0] + self.upper[0]), 0.5 * (self.lower[1] + self.upper[1]))

    @property
    def volume(self) -> float:
        h = self.upper[2] - self.lower[2]
        if self.kind == "cylinder":
            return math.pi * self.radius**2 * h
        return (self.upper[0] - self.lower[0]) * (self.upper[1] - self.lower[1]) * h

    def contains(self, pts: np.ndarray) -> np.ndarray:
        """(k,) True where a point of ``pts`` (k, 3) lies inside (lower faces included, upper
        faces and the curved wall excluded)."""
        pts = np.atleast_2d(pts)
        ok = (pts[:, 2] >= self.lower[2]) & (pts[:, 2] < self.upper[2])
        if self.kind == "box":
            for k in (0, 1):
                ok &= (pts[:, k] >= self.lower[k]) & (pts[:, k] < self.upper[k])
            return ok
        ax, ay = self.axis
        return ok & ((pts[:, 0] - ax) ** 2 + (pts[:, 1] - ay) ** 2 < self.radius**2)

    def columns_inside(self, x: np.ndarray, y: np.ndarray, closed: bool = False) -> np.ndarray | None:
        """(len x, len y) True where the vertical line through (x_i, y_j) lies inside a
        cylinder's circle (strictly; with ``closed`` also on it), m; None for a box, whose
        bounding box is the region itself."""
        if self.kind == "box":
            return None
        ax, ay = self.axis
        d2 = (x[:, None] - ax) ** 2 + (y[None, :] - ay) ** 2
        return d2 <= self.radius**2 if closed else d2 < self.radius**2

    def wall_distance(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(len x, len y) horizontal distance from (x_i, y_j) to the nearest side wall, m
        (negative outside a cylinder)."""
        if self.kind == "cylinder":
            ax, ay = self.axis
            return self.radius - np.hypot(x[:, None] - ax, y[None, :] - ay)
        lo, hi = self.lower, self.upper
        dx = np.minimum(x - lo[0], hi[0] - x)[:, None]
        dy = np.minimum(y - lo[1], hi[1] - y)[None, :]
        return np.minimum(dx, dy)

    def inscribed_square_side(self) -> float:
        """Side of the largest square about the axis inside the cross-section, m."""
        half = min(self.upper[0] - self.lower[0], self.upper[1] - self.lower[1]) / 2
        return 2 * half / math.sqrt(2) if self.kind == "cylinder" else 2 * half

    def bounds_test(self, lower: np.ndarray, upper: np.ndarray, centre: np.ndarray,
                    rxy_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Which solids lie wholly inside and which wholly outside, from their bounds.

        Args:
            lower, upper: (k, 3) axis-aligned bounds of each solid, m.
            centre: (k, 3) their centres, m.
            rxy_max: (k,) their largest horizontal distance from the z axis, m.

        Returns:
            (inside, outside): (k,) bool each; solids in neither cross the boundary.
        """
        lo, hi = np.asarray(self.lower), np.asarray(self.upper)
        outside = (upper <= lo).any(axis=1) | (lower >= hi).any(axis=1)
        inside = (lower >= lo).all(axis=1) & (upper <= hi).all(axis=1)
        if self.kind == "cylinder":
            ax, ay = self.axis
            rho = np.hypot(centre[:, 0] - ax, centre[:, 1] - ay)
            rb = 0.5 * np.linalg.norm(upper - lower, axis=1)
            outside |= rho - rb >= self.radius
            axis_at_origin = abs(ax) < 1e-12 and abs(ay) < 1e-12
            inside &= (rxy_max <= self.radius) if axis_at_origin else (rho + rb <= self.radius)
        inside &= ~outside
        return inside, outside

    def disc_breaks(self, centres: np.ndarray) -> np.ndarray:
        """(k, m) horizontal distances from each centre (k, >= 2) at which the area of a disc
        about it inside the cross-section stops being smooth in the disc's radius, m."""
        c = centres
        if self.kind == "box":
            x0, y0 = self.lower[:2]
            x1, y1 = self.upper[:2]
            dx = np.abs(np.column_stack([c[:, 0] - x0, c[:, 0] - x1]))
            dy = np.abs(np.column_stack([c[:, 1] - y0, c[:, 1] - y1]))
            return np.column_stack([dx, dy, np.hypot(dx[:, [0, 0, 1, 1]], dy[:, [0, 1, 0, 1]])])
        ax, ay = self.axis
        D = np.hypot(c[:, 0] - ax, c[:, 1] - ay)
        return np.column_stack([np.abs(self.radius - D), self.radius + D])

    def disc_area(self, cx: np.ndarray, cy: np.ndarray, rho: np.ndarray) -> np.ndarray:
        """Area of the discs centred (cx, cy) of radius rho (broadcast) inside the
        cross-section, m^2."""
        if self.kind == "box":
            x0, y0 = self.lower[:2]
            x1, y1 = self.upper[:2]
            return _disc_rect_area(cx, cy, rho, x0, x1, y0, y1)
        ax, ay = self.axis
        return _disc_disc_area(np.hypot(cx - ax, cy - ay), rho, self.radius)

    def planes(self) -> np.ndarray:
        """(f, 4) half-spaces ``n . x <= d`` bounding the region (cylinder: area-preserving
        256-gon)."""
        z = [[0, 0, -1, -self.lower[2]], [0, 0, 1, self.upper[2]]]
        if self.kind == "box":
            lo, hi = self.lower, self.upper
            return np.array(z + [[-1, 0, 0, -lo[0]], [1, 0, 0, hi[0]], [0, -1, 0, -lo[1]], [0, 1, 0, hi[1]]], float)
        t = 2 * np.pi * np.arange(_POLYGON) / _POLYGON
        apothem = self.radius * math.sqrt(math.pi / _POLYGON / math.tan(math.pi / _POLYGON))
        ax, ay = self.axis
        n = np.column_stack([np.cos(t), np.sin(t), np.zeros_like(t), apothem + ax * np.cos(t) + ay * np.sin(t)])
        return np.vstack([np.array(z, float), n])

    def to_dict(self) -> dict:
        return {"kind": self.kind, "lower": list(self.lower), "upper": list(self.upper),
                "radius": self.radius, "volume": self.volume}


def _container_region(pack, z0: float, z1: float, inset: float = 0.0) -> Region:
    """The container's inside between heights z0 and z1, shrunk by ``inset`` m at the walls."""
    c = pack.container
    hx, hy = half_extent(c)
    return Region(c.kind, (float(-hx + inset), float(-hy + inset), float(z0)),
                  (float(hx - inset), float(hy - inset), float(z1)), round_radius(c, inset))


def container_region(pack, top: float | None = None) -> Region:
    """The container's inside from the floor up to the top surface.

    Args:
        pack: the pack.
        top: height of the top, m (default :func:`top_surface`).
    """
    top = top_surface(pack) if top is None else float(top)
    return _container_region(pack, 0.0, top)


def auto_wall_band(pack, top: float | None = None) -> float:
    """The default wall band, mean diameters: :data:`AUTO_BAND_SHARE` of the pack's smaller
    extent (container width, or height up to ``top``), within [:data:`MIN_WALL_BAND`,
    :data:`DEFAULT_WALL_BAND`].

    Args:
        pack: the pack.
        top: top surface height, m (default :func:`top_surface`).
    """
    d = mean_diameter(pack)
    top = top_surface(pack) if top is None else float(top)
    hx, hy = half_extent(pack.container)
    extent = min(2 * min(hx, hy), top) / d
    return float(min(DEFAULT_WALL_BAND, max(MIN_WALL_BAND, AUTO_BAND_SHARE * extent)))


def interior_region(pack, wall_band: float | None = None, top: float | None = None,
                    floor_band: float | None = None, top_band: float | None = None) -> Region:
    """The interior: the container below the top minus bands next to walls, floor and top.

    Args:
        pack: the pack.
        wall_band: band next to the side walls, in mean diameters (>= 0); None: the
            automatic band (:func:`auto_wall_band`).
        top: top surface height, m (default :func:`top_surface`).
        floor_band, top_band: bands above the floor and below the top, in mean diameters
            (default: ``wall_band``).

    Raises:
        ValueError: the bands leave no interior (says why, and the largest band allowed).
    """
    d = mean_diameter(pack)
    top = top_surface(pack) if top is None else float(top)
    auto = wall_band is None
    wall_band = auto_wall_band(pack, top) if auto else wall_band
    fb = wall_band if floor_band is None else floor_band
    tb = wall_band if top_band is None else top_band
    if min(wall_band, fb, tb) < 0:
        raise ValueError(f"wall_band = {wall_band!r}: bands must be >= 0 mean diameters")
    hx, hy = half_extent(pack.container)
    z0, z1 = fb * d, top - tb * d
    w = wall_band * d
    if z1 <= z0 or min(hx, hy) <= w:
        lim = min(min(hx, hy) / d, top / d / 2 if floor_band is None and top_band is None else math.inf)
        size = (f"the pack is {2 * min(hx, hy) / d:.3g} mean diameters wide and {top / d:.3g} high "
                f"(up to its top surface)")
        if auto:
            raise ValueError(f"no interior region: {size}, and even the smallest automatic band, "
                             f"{MIN_WALL_BAND:g} mean diameter next to the walls, the floor and the top, "
                             f"leaves nothing; give a wall band < {lim:.3g} or build a larger pack")
        raise ValueError(
            f"no interior region: wall_band = {wall_band!r} (floor_band {fb!r}, top_band {tb!r}) mean diameters "
            f"leaves nothing, {size}; use a band < {lim:.3g}")
    return _container_region(pack, z0, z1, w)


def top_surface(pack, threshold: float = 0.5, smoothing: float = 1.0) -> float:
    """Height of the pack's top surface, m (see the module docstring): the analysis one.

    While a pack is shaken, the plateau test uses a cheaper estimator,
    :func:`particula_mj.sim.monitor.in_run_pile_top` (median of per-cell highest grain tops);
    the two are kept apart because that one decides when shaking stops (changing it would
    change packs) and this one follows the solid fraction, unmoved by stray grains.

    Args:
        pack: the pack.
        threshold: fraction of the bulk solid fraction that marks the top.
        smoothing: moving-average window of the profile, in mean diameters.
    """
    act = np.asarray(pack.active, bool)
    d = mean_diameter(pack)
    vol = np.asarray(pack.volume, float)[act]
    deq = np.asarray(pack.equivalent_diameter, float)[act]
    r = np.where(np.isfinite(vol) & (vol > 0), np.cbrt(3 * vol / (4 * np.pi)), deq / 2)
    zc = np.asarray(pack.position, float)[act, 2]
    area = inset_area(pack.container, 0.0)
    dz = d / 20
    z = np.arange(0.0, (zc + r).max() + (smoothing + 0.1) * d, dz)
    prof = np.zeros(len(z))
    step = max(1, (1 << 22) // max(len(z), 1))
    for a in range(0, len(zc), step):
        s = r[a:a + step, None] ** 2 - (z[None, :] - zc[a:a + step, None]) ** 2
        prof += np.pi * np.clip(s, 0, None).sum(axis=0)
    prof /= area
    w = 2 * int(round(smoothing * d / dz / 2)) + 1  # odd: a centred moving average
    sm = np.convolve(prof, np.ones(w) / w, mode="same")
    bulk = float(np.median(sm[sm >= 0.5 * sm.max()]))
    above = np.flatnonzero(sm >= threshold * bulk)
    k = above[-1]
    if k + 1 < len(z):  # interpolate the crossing between k and k + 1
        f = (sm[k] - threshold * bulk) / max(sm[k] - sm[k + 1], 1e-300)
        top = z[k] + min(max(f, 0.0), 1.0) * dz
    else:
        top = z[k]
    if pack.lid is not None and np.isfinite(pack.lid.height):
        top = min(top, float(pack.lid.height))
    return float(top)


__all__ = ["DEFAULT_WALL_BAND", "MIN_WALL_BAND", "AUTO_BAND_SHARE", "auto_wall_band", "mean_diameter", "Region", "container_region", "interior_region", "top_surface"]
