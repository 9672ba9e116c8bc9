"""Cheap in-run measures of a pack: the pile's top surface and its interior solid fraction.

These run every few hundredths of a simulated second while a pack is shaken (the plateau
test of :mod:`.compaction`), so they cost O(n) numpy work and no geometry beyond each grain's
volume-equivalent sphere. The full analysis (exact clipping of the real grain shapes, voxel
images, profiles) is :mod:`particula_mj.analysis.porosity`.

**Interior region.** In the container's frame (floor z = 0, axis the z axis), the container's
inside shrunk by ``wall_band`` mean diameters next to the side walls and the floor, and
capped ``top_band`` mean diameters below the top surface. Bands are capped so that the region
keeps at least half the container's width and half the pack's height; the region is
recomputed at every check (the top sinks as the pack compacts).

**Top surface.** The footprint is cut into square cells of two mean diameters; in each cell
the highest grain top (centroid height + equivalent radius) is taken, and the surface is the
median of those cell maxima. A few grains perched on the surface do not move it.

**Solid volume in the region.** Each grain counts as its volume-equivalent sphere (radius
``(3V / 4 pi)^(1/3)``), ``V`` the volume of the solid MuJoCo collides (:func:`collision_volumes`:
the exact primitive, or the sum of the convex parts' hull volumes), which sizing makes the
grain's nominal volume (:mod:`particula_mj.grains.sizing`). The share of a sphere of radius ``r`` whose
centre is at ``c`` lying in the slab ``a <= x <= b`` is ``G((b - c) / r) - G((a - c) / r)``
with ``G(t) = (2 + 3t - t^3) / 4`` on [-1, 1] (clamped outside); the share inside the region
is the product of the three axes' slab shares (box) or of the radial and vertical shares
(cylinder: the curved wall is treated as the tangent plane at the sphere's nearest point).
That is exact for a sphere crossing one face of the region, and errs only for the few
spheres cut by an edge (a few of a percent of the boundary layer). The solid fraction is the
clipped solid volume over the region's volume.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..container import half_extent, inset_area, share_inside, slab_share
from ..grains.solid import collided_solid
from ..pack import ContainerGeometry

WALL_BAND = 2.0
"""Default band next to the side walls and floor left out of the interior, mean diameters."""
TOP_BAND = 2.0
"""Default band below the top surface left out of the interior, mean diameters."""
TOP_CELL = 2.0
"""Cell size of the top-surface estimate, mean diameters."""


@dataclass(frozen=True)
class Interior:
    """An interior measurement.

    Attributes:
        solid_fraction: solid volume / region volume (1 - porosity).
        top: top surface height above the floor, m.
        lower, upper: (3,) bounding box of the region, m (cylinder: its bounding box).
        volume: region volume, m^3.
        grains: number of grains with some volume in the region.
    """

    solid_fraction: float
    top: float
    lower: tuple[float, float, float]
    upper: tuple[float, float, float]
    volume: float
    grains: int

    @property
    def porosity(self) -> float:
        return 1.0 - self.solid_fraction


def shape_collision_volume(grain) -> float:
    """Volume of the solid MuJoCo collides for a unit shape, m^3
    (:func:`~particula_mj.grains.solid.collided_solid`)."""
    return float(collided_solid(grain).volume)


def collision_volumes(shapes, shape_id: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """(n,) collided volume of every grain, m^3 (:func:`shape_collision_volume` x scale^3).

    Args:
        shapes: unit shapes; shape_id: (n,) index into them; scale: (n,) diameters, m.
    """
    unit = np.array([shape_collision_volume(g) for g in shapes])
    return unit[np.asarray(shape_id)] * np.asarray(scale, float) ** 3


def top_surface(c: ContainerGeometry, pos: np.ndarray, radius: np.ndarray, d_mean: float) -> float:
    """Height of the pile's top surface (median of per-cell highest grain tops), m.

    Args:
        c: the container.
        pos: (k, 3) centroids in the container frame, m.
        radius: (k,) equivalent-sphere radii, m.
        d_mean: mean diameter, m.
    """
    if len(pos) == 0:
        return 0.0
    cell = TOP_CELL * d_mean
    half = np.array([c.size[0] / 2, c.size[1] / 2])
    ncell = np.maximum(1, np.floor(2 * half / cell).astype(int))
    ij = np.clip(((pos[:, :2] + half) / (2 * half) * ncell).astype(int), 0, ncell - 1)
    key = ij[:, 0] * ncell[1] + ij[:, 1]
    top = np.full(ncell[0] * ncell[1], -np.inf)
    np.maximum.at(top, key, pos[:, 2] + radius)
    return float(np.median(top[np.isfinite(top)]))


def interior_solid_fraction(c: ContainerGeometry, pos: np.ndarray, volume: np.ndarray,
                            wall_band: float = WALL_BAND, top_band: float = TOP_BAND,
                            top: float | None = None) -> Interior:
    """Solid fraction of the interior region (see the module docstring).

    Args:
        c: the container.
        pos: (k, 3) grain centroids in the container frame, m.
        volume: (k,) grain volumes, m^3.
        wall_band: band next to side walls and floor, mean (volume-equivalent) diameters.
        top_band: band below the top surface, mean diameters.
        top: top surface height, m (default: :func:`top_surface`).

    Returns:
        The measurement; solid_fraction is NaN for an empty pack.
    """
    pos = np.asarray(pos, float).reshape(-1, 3)
    volume = np.asarray(volume, float)
    if len(pos) == 0:
        return Interior(math.nan, 0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.0, 0)
    r = np.cbrt(3.0 * volume / (4.0 * math.pi))
    d = float(2 * r.mean())
    top = top_surface(c, pos, r, d) if top is None else float(top)
    width = min(c.size[0], c.size[1])
    w = min(wall_band * d, width / 4)
    z0 = min(wall_band * d, top / 4)
    z1 = max(top - top_band * d, z0 + 0.5 * (top - z0))
    share = share_inside(c, pos, r, w, slab_share(pos[:, 2], r, z0, z1))
    vol = inset_area(c, w) * (z1 - z0)
    hx, hy = half_extent(c)
    hx, hy = hx - w, hy - w
    lower, upper = (-hx, -hy, z0), (hx, hy, z1)
    solid = float((share * volume).sum())
    return Interior(solid / vol if vol > 0 else math.nan, top, tuple(map(float, lower)),
                    tuple(map(float, upper)), float(vol), int((share > 0).sum()))


def pack_interior(pack, wall_band: float = WALL_BAND, top_band: float = TOP_BAND) -> Interior:
    """:func:`interior_solid_fraction` of a built :class:`~particula_mj.pack.Pack` (active
    grains, their collided volumes; with a lid, the top is capped at the lid's lower face)."""
    act = np.asarray(pack.active, bool)
    pos = pack.position[act]
    vol = collision_volumes(pack.shapes, pack.shape_id, pack.scale)[act]
    top = None
    if pack.lid is not None and np.isfinite(pack.lid.height):
        r = np.cbrt(3.0 * vol / (4.0 * math.pi))
        top = min(top_surface(pack.container, pos, r, float(2 * r.mean())), float(pack.lid.height))
    return interior_solid_fraction(pack.container, pos, vol, wall_band, top_band, top)


__all__ = ["Interior", "WALL_BAND", "TOP_BAND", "top_surface", "interior_solid_fraction",
           "pack_interior", "collision_volumes", "shape_collision_volume"]
