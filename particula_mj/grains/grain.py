"""The Grain value: one rigid grain shape in its own frame.

Every shape generator in :mod:`particula_mj.grains.shapes` returns a :class:`Grain`. A grain
carries two geometries:

* ``parts``: the convex pieces MuJoCo collides (a convex grain has one part, a CoACD-split
  grain several), each capped to ``max_hull_vertices``: with ``primitive``, the **collided
  solid**, which sizing, every reported measure and the default exports describe
  (:mod:`particula_mj.grains.solid`);
* ``vertices``/``faces``: the full-resolution closed surface, for the surface shape
  metrics (``surface_*``, curvature) and for surface exports on request.

Shapes that MuJoCo has as an exact primitive (sphere, ellipsoid, box, cylinder) also carry
``primitive`` so the scene builder can use the cheaper analytic geom.

The grain frame has its origin at the collided solid's centroid. Lengths are in metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Mapping

import numpy as np


@dataclass(frozen=True, eq=False)
class ConvexPart:
    """One convex piece of a grain.

    Attributes:
        vertices: (k, 3) float, metres, grain frame.
        faces: (f, 3) int, outward-oriented triangles into ``vertices``.
    """

    vertices: np.ndarray
    faces: np.ndarray


@dataclass(frozen=True, eq=False)
class Grain:
    """A rigid grain shape.

    Attributes:
        kind: shape name ('sphere', 'ellipsoid', 'box', 'cylinder', 'perlin',
            'deformed_cube', 'mesh').
        vertices: (n, 3) float, full-resolution surface, metres, grain frame.
        faces: (m, 3) int, outward-oriented triangles.
        parts: convex parts for collision (capped hulls), same frame.
        primitive: ``(geom_type, size)`` when the shape is an exact MuJoCo primitive, e.g.
            ``("sphere", (r,))``, ``("ellipsoid", (a, b, c))``, ``("box", (hx, hy, hz))``,
            ``("cylinder", (r, half_height))``; None otherwise.
        params: the generator's parameters (read-only mapping), for provenance.
    """

    kind: str
    vertices: np.ndarray
    faces: np.ndarray
    parts: tuple[ConvexPart, ...]
    primitive: tuple[str, tuple[float, ...]] | None = None
    params: Mapping = field(default_factory=lambda: MappingProxyType({}))

    def scaled(self, factor: float) -> "Grain":
        """Return the grain uniformly scaled by ``factor`` about its centroid."""
        f = float(factor)
        prim = None
        if self.primitive is not None:
            prim = (self.primitive[0], tuple(f * s for s in self.primitive[1]))
        return replace(
            self,
            vertices=self.vertices * f,
            parts=tuple(ConvexPart(p.vertices * f, p.faces) for p in self.parts),
            primitive=prim,
        )
