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
CYLINDER_SEGMENTS = 48
"""Flat wall segments that simulate a cylinder (their inscribed circle is the nominal wall)."""


def is_round(c) -> bool:
    """The container is a cylinder (else a box)."""
    return c.kind == "cylinder"


def half_extent(c) -> tuple[float, float]:
    """(hx, hy): half the inner width along x and y, m (a cylinder: its radius twice)."""
    if is_round(c):
        return c.size[0] / 2, c.size[0] / 2
    return c.size[0] / 2, c.size[1] / 2


def round_radius(c, inset: float = 0.0) -> float | None:
    """Radius of a cylinder's footprint shrunk by ``inset`` m, m; None for a box."""
    return float(c.size[0] / 2 - inset) if is_round(c) else None


def footprint_widths(kind: str, x: float, y: float) -> tuple[float, float]:
    """Inner widths (x, y) of a container of ``kind`` asked for with an x by y footprint, m:
    a box keeps them; a cylinder's becomes the circle of equal area (diameter sqrt(x y), or
    x when x == y)."""
    if kind == "cylinder":
        d = x if x == y else math.sqrt(x * y)
        return d, d
    return x, y


def side_walls(c) -> tuple[np.ndarray, np.ndarray]:
    """The side walls as simulated: outward unit normals (k, 3) of their inner faces and each
    face's distance from the axis (k,), m; a box has 4, a cylinder ``CYLINDER_SEGMENTS``."""
    if is_round(c):
        a = 2 * np.pi * np.arange(CYLINDER_SEGMENTS) / CYLINDER_SEGMENTS
        normals = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)
        return normals, np.full(len(a), c.size[0] / 2)
    normals = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    return normals, np.array([c.size[0], c.size[0], c.size[1], c.size[1]]) / 2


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


def slab_geom(c, thickness: float, gap: float = 0.0, grow: float = 1.0) -> tuple[str, list[float]]:
    """MuJoCo geom type ('cylinder' or 'box') and size of a slab of ``thickness`` m over the
    footprint scaled by ``grow`` and then leaving ``gap`` m to every side wall (the lid:
    ``gap`` > 0; a floor drawn wider than the container: ``grow`` > 1)."""
    if is_round(c):
        return "cylinder", [c.size[0] * grow / 2 - gap, thickness / 2, 0]
    return "box", [c.size[0] * grow / 2 - gap, c.size[1] * grow / 2 - gap, thickness / 2]


def slab_mesh(c, thickness: float, grow: float = 1.0, segments: int = 96) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh (vertices (v, 3) m, faces (f, 3)) of a slab of ``thickness`` m under the
    footprint, top face at z = 0, as wide as the container's larger width times ``grow`` (a
    cylinder: a ``segments``-gon)."""
    w = max(c.size[0], c.size[1]) * grow
    t = thickness
    if is_round(c):
        k = segments
        a = np.linspace(0, 2 * np.pi, k, endpoint=False)
        ring = np.column_stack([np.cos(a), np.sin(a)]) * (w / 2)
        v = np.vstack([np.column_stack([ring, np.zeros(k)]), np.column_stack([ring, np.full(k, -t)]),
                       [[0, 0, 0], [0, 0, -t]]])
        i, j = np.arange(k), (np.arange(k) + 1) % k
        top = np.column_stack([np.full(k, 2 * k), i, j])
        bottom = np.column_stack([np.full(k, 2 * k + 1), k + j, k + i])
        side = np.vstack([np.column_stack([i, k + i, k + j]), np.column_stack([i, k + j, j])])
        return v, np.vstack([top, bottom, side])
    hx, hy = c.size[0] * grow / 2, c.size[1] * grow / 2
    v = np.array([[x, y, z] for z in (0.0, -t) for y in (-hy, hy) for x in (-hx, hx)])
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def footprint_outline(c, segments: int = 64) -> np.ndarray:
    """(m, 2) corners of the footprint's outline, counter-clockwise (a cylinder: a
    ``segments``-gon with its corners on the wall), m."""
    hx, hy = half_extent(c)
    if is_round(c):
        t = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
        return np.column_stack([hx * np.cos(t), hy * np.sin(t)])
    return np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])


def wall_boxes(c, height: float, segments: int) -> list[tuple[tuple, tuple, tuple]]:
    """(half sizes, centre, quaternion) of the boxes that make the side walls, ``height`` m
    tall and ``c.wall_thickness`` m thick (a cylinder: ``segments`` panels whose inscribed
    circle is the inner wall)."""
    t = c.wall_thickness
    x, y = c.size[0] / 2, c.size[1] / 2
    hz = height / 2
    if not is_round(c):
        out = [((t / 2, y + t, hz), (sx * (x + t / 2), 0, hz), (1, 0, 0, 0)) for sx in (-1, 1)]
        return out + [((x + t, t / 2, hz), (0, sy * (y + t / 2), hz), (1, 0, 0, 0)) for sy in (-1, 1)]
    r = x
    half_w = (r + t) * math.tan(math.pi / segments) * 1.02
    out = []
    for k in range(segments):
        a = 2 * math.pi * k / segments
        out.append(((t / 2, half_w, hz), ((r + t / 2) * math.cos(a), (r + t / 2) * math.sin(a), hz),
                    (math.cos(a / 2), 0, 0, math.sin(a / 2))))
    return out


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


def uniform_in_volume(c, rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 3) uniform random points in the container's inner volume (x, y, then z drawn with
    ``rng.uniform``; a cylinder: radius as R sqrt(u), then angle, then z)."""
    if is_round(c):
        rad = c.size[0] / 2 * np.sqrt(rng.random(n))
        t = rng.uniform(0, 2 * np.pi, n)
        return np.column_stack([rad * np.cos(t), rad * np.sin(t), rng.uniform(0, c.size[2], n)])
    hx, hy = c.size[0] / 2, c.size[1] / 2
    return np.column_stack([rng.uniform(-hx, hx, n), rng.uniform(-hy, hy, n), rng.uniform(0, c.size[2], n)])


def pull_inside_side_walls(c, pos: np.ndarray, radius: np.ndarray) -> None:
    """Move sphere centres ``pos`` (k, >= 2) in place, horizontally, so that each sphere of
    ``radius`` (k,) m lies inside the side walls (a box: clip each axis; a cylinder: scale
    towards the axis)."""
    if is_round(c):
        R = c.size[0] / 2
        rho = np.hypot(pos[:, 0], pos[:, 1])
        f = np.where(rho > R - radius, (R - radius) / np.maximum(rho, 1e-300), 1.0)
        pos[:, :2] *= f[:, None]
        return
    hx, hy = c.size[0] / 2, c.size[1] / 2
    pos[:, 0] = np.clip(pos[:, 0], -hx + radius, hx - radius)
    pos[:, 1] = np.clip(pos[:, 1], -hy + radius, hy - radius)


def enclosing_size(kind: str, centres: np.ndarray, radius: np.ndarray) -> tuple[float, float, float]:
    """Inner (x, y, z) size of the smallest container of ``kind`` about the z axis, floor at
    z = 0, holding spheres at ``centres`` (k, 3) of ``radius`` (k,), m."""
    top = float((centres[:, 2] + radius).max())
    if kind == "cylinder":
        w = 2 * (np.hypot(centres[:, 0], centres[:, 1]) + radius).max()
        return (w, w, top)
    return (2 * float((np.abs(centres[:, 0]) + radius).max()), 2 * float((np.abs(centres[:, 1]) + radius).max()), top)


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


def side_wall_gaps(c, centre: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                   rxy_max: np.ndarray) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Each side wall's gap to k solids, with its outward normal and the nearest wall point.

    Args:
        c: the container.
        centre: (k, 3) solid centres, m.
        lower, upper: (k, 3) axis-aligned bounds of the solids, m.
        rxy_max: (k,) largest horizontal distance of each solid from the z axis, m.

    Returns:
        One (gap (k,) m, normal (3,) or (k, 3), wall point (k, 3) m) per side wall (a box:
        -x, +x, -y, +y; a cylinder: its curved wall, normal and point radial per solid).
    """
    if is_round(c):
        R = c.size[0] / 2
        rho = np.maximum(np.hypot(centre[:, 0], centre[:, 1]), 1e-300)
        n = np.column_stack([centre[:, 0] / rho, centre[:, 1] / rho, np.zeros(len(centre))])
        return [(R - rxy_max, n, np.column_stack([n[:, :2] * R, centre[:, 2]]))]
    out = []
    for k in (0, 1):
        for sign in (-1, 1):
            half = c.size[k] / 2
            gap = half - sign * (upper[:, k] if sign > 0 else lower[:, k])
            n = np.zeros(3)
            n[k] = sign
            p = centre.copy()
            p[:, k] = sign * half
            out.append((gap, n, p))
    return out


def within_side_walls(c, lower: np.ndarray, upper: np.ndarray, rxy_max: np.ndarray, band: float) -> np.ndarray:
    """(k,) True where a solid (bounds ``lower``/``upper`` (k, 3), largest horizontal
    distance from the axis ``rxy_max`` (k,), m) stays ``band`` m or more inside every side wall."""
    if is_round(c):
        return rxy_max <= c.size[0] / 2 - band
    ok = (lower[:, 0] >= -c.size[0] / 2 + band) & (upper[:, 0] <= c.size[0] / 2 - band)
    return ok & (lower[:, 1] >= -c.size[1] / 2 + band) & (upper[:, 1] <= c.size[1] / 2 - band)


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


__all__ = ["KINDS", "CYLINDER_SEGMENTS", "is_round", "half_extent", "round_radius", "side_walls", "footprint_widths", "footprint_size", "footprint_area", "prism_volume", "inset_area",
           "lid_area", "slab_geom", "slab_mesh", "footprint_outline", "wall_boxes", "lattice_half_extent", "random_in_footprint", "uniform_in_volume",
           "pull_inside_side_walls", "enclosing_size", "inside_container", "escaped",
           "side_wall_gaps", "within_side_walls",
           "sphere_share", "slab_share", "share_inside"]
