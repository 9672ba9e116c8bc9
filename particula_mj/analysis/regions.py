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

from ..container import half_extent, inset_area, is_round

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


@dataclass(frozen=True)
class Region:
    """A measurement region: an axis-aligned box or an upright cylinder.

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
                  (float(hx - inset), float(hy - inset), float(z1)), float(hx - inset) if is_round(c) else None)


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
    """Height of the pack's top surface, m (see the module docstring).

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
