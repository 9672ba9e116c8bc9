"""Container geometry in one place: footprint, inside tests, areas and volumes, sphere shares.

A container (:class:`~particula_mj.spec.Container` as asked for, or
:class:`~particula_mj.pack.ContainerGeometry` as built; anything with ``kind`` and ``size``)
is a box or an upright cylinder standing on the floor z = 0, its axis the z axis. ``size`` is
the inner (x, y, z) in metres; a cylinder's x (= y) is its diameter. Every branch on the
container's kind lives here; the rest of the package asks these functions.

Sphere shares: the share of a sphere of radius ``r`` centred at ``c`` lying in the slab
``a <= x <= b`` is ``G((b - c) / r) - G((a - c) / r)`` with ``G(t) = (2 + 3t - t^3) / 4`` on
[-1, 1] (clamped outside); a cylinder's curved wall counts as the tangent plane at the
sphere's nearest point.
"""

from __future__ import annotations

import math

import numpy as np

KINDS = ("box", "cylinder")


def is_round(c) -> bool:
    """The container is a cylinder (else a box)."""
    return c.kind == "cylinder"


def half_extent(c) -> tuple[float, float]:
    """(hx, hy): half the inner width along x and y, m (a cylinder: its radius twice)."""
    if is_round(c):
        return c.size[0] / 2, c.size[0] / 2
    return c.size[0] / 2, c.size[1] / 2


def footprint_size(c) -> tuple[float, float]:
    """(x, y) inner widths, m (a cylinder: its diameter twice)."""
    return (c.size[0], c.size[0]) if is_round(c) else (c.size[0], c.size[1])


def footprint_area(c) -> float:
    """Inner cross-section area, m^2."""
    return math.pi * c.size[0] ** 2 / 4 if is_round(c) else c.size[0] * c.size[1]


def prism_volume(c, x: float, y: float, z: float) -> float:
    """Volume of a container of this kind with inner widths x, y (a cylinder: diameter x) and
    height z, m^3."""
    return math.pi * x * x / 4 * z if is_round(c) else x * y * z


def inset_area(c, inset: float) -> float:
    """Cross-section area of the footprint shrunk by ``inset`` m at every side wall, m^2."""
    hx, hy = half_extent(c)
    if is_round(c):
        return math.pi * (hx - inset) ** 2
    return 4 * (hx - inset) * (hy - inset)


def lid_area(c, gap: float) -> float:
    """Area of a lid that leaves ``gap`` m to every side wall, m^2."""
    if is_round(c):
        return math.pi * (c.size[0] / 2 - gap) ** 2
    return (c.size[0] - 2 * gap) * (c.size[1] - 2 * gap)


def lid_geom(c, gap: float, thickness: float) -> tuple[str, list[float]]:
    """MuJoCo geom type ('cylinder' or 'box') and size of a lid of ``thickness`` m leaving
    ``gap`` m to every side wall."""
    if is_round(c):
        return "cylinder", [c.size[0] / 2 - gap, thickness / 2, 0]
    return "box", [c.size[0] / 2 - gap, c.size[1] / 2 - gap, thickness / 2]


def lattice_half_extent(c, clearance: float) -> tuple[float, float]:
    """(hx, hy) of the largest centred rectangle inside the footprint, less ``clearance`` m
    (a cylinder: its inscribed square), m."""
    if is_round(c):
        h = c.size[0] / 2 / math.sqrt(2) - clearance
        return h, h
    return c.size[0] / 2 - clearance, c.size[1] / 2 - clearance


def random_in_footprint(c, margin: np.ndarray | float, rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 2) uniform random x-y points at least ``margin`` inside the container's walls."""
    margin = np.broadcast_to(np.asarray(margin, float), (n,))
    if is_round(c):
        r = np.maximum(c.size[0] / 2 - margin, 0.0) * np.sqrt(rng.random(n))
        a = 2 * math.pi * rng.random(n)
        return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
    hx = np.maximum(c.size[0] / 2 - margin, 0.0)
    hy = np.maximum(c.size[1] / 2 - margin, 0.0)
    return np.stack([(2 * rng.random(n) - 1) * hx, (2 * rng.random(n) - 1) * hy], axis=1)


def inside_container(c, pos: np.ndarray, radius: np.ndarray, tol: float = 0.0) -> np.ndarray:
    """(k,) True where a grain's centroid lies within the container walls and above the floor
    (``tol`` m of slack; ``radius`` is only used for the floor test at half a radius)."""
    x, y, z = pos[:, 0], pos[:, 1], pos[:, 2]
    if is_round(c):
        lateral = np.hypot(x, y) <= c.size[0] / 2 + tol
    else:
        lateral = (np.abs(x) <= c.size[0] / 2 + tol) & (np.abs(y) <= c.size[1] / 2 + tol)
    return lateral & (z >= -0.5 * radius - tol)


def escaped(c, pos: np.ndarray, slack: float, floor: np.ndarray | float,
            ceiling: float = math.inf) -> np.ndarray:
    """(k,) True where a centroid ``pos`` (k, 3) is more than ``slack`` m beyond the side
    walls, below ``floor`` or above ``ceiling`` (m). NaN coordinates do not count."""
    x, y, z = pos[:, 0], pos[:, 1], pos[:, 2]
    if is_round(c):
        out = np.hypot(x, y) > c.size[0] / 2 + slack
    else:
        out = (np.abs(x) > c.size[0] / 2 + slack) | (np.abs(y) > c.size[1] / 2 + slack)
    return out | (z < floor) | (z > ceiling)


def sphere_share(t: np.ndarray) -> np.ndarray:
    """Share of a unit sphere's volume below the plane x = t (t in radii)."""
    t = np.clip(t, -1.0, 1.0)
    return (2.0 + 3.0 * t - t ** 3) / 4.0


def slab_share(centre: np.ndarray, radius: np.ndarray, low: float, high: float) -> np.ndarray:
    """(k,) share of each sphere's volume between the planes ``low`` and ``high`` of one axis.

    Args:
        centre: (k,) sphere centres along the axis, m.
        radius: (k,) radii, m.
        low, high: slab bounds, m.
    """
    return sphere_share((high - centre) / radius) - sphere_share((low - centre) / radius)


def share_inside(c, pos: np.ndarray, radius: np.ndarray, inset: float, vertical: np.ndarray) -> np.ndarray:
    """(k,) share of each sphere (centres ``pos`` (k, >= 2), radii (k,)) inside the footprint
    shrunk by ``inset`` m at every side wall, times ``vertical`` (k,), its share inside a z range."""
    hx, hy = half_extent(c)
    if is_round(c):
        return vertical * sphere_share((hx - inset - np.hypot(pos[:, 0], pos[:, 1])) / radius)
    hx, hy = hx - inset, hy - inset
    return vertical * slab_share(pos[:, 0], radius, -hx, hx) * slab_share(pos[:, 1], radius, -hy, hy)


__all__ = ["KINDS", "is_round", "half_extent", "footprint_size", "footprint_area", "prism_volume", "inset_area",
           "lid_area", "lid_geom", "lattice_half_extent", "random_in_footprint", "inside_container", "escaped",
           "sphere_share", "slab_share", "share_inside"]
