"""Shape metrics of a grain: sphericity, curvature, and everything :func:`grain_metrics` reports.

The functions take a closed, outward-oriented triangle mesh as arrays (``vertices`` (n, 3)
float in metres, ``faces`` (m, 3) int) and return plain numbers or arrays. The exact solid
integrals (volume, area, centroid, second moments, principal axes, MuJoCo primitives) live
in :mod:`particula_mj.grains.solid` and are re-exported here.

:func:`grain_metrics` gathers everything for one :class:`~particula_mj.grains.grain.Grain`
into a frozen :class:`GrainMetrics`. Two geometries, named apart:

* the **collided solid** (:func:`~particula_mj.grains.solid.collided_solid`: the exact
  primitive, or the union of the capped convex hulls MuJoCo collides) gives ``volume``,
  ``area``, ``sphericity``, ``equivalent_diameter``, ``principal_axes``, ``inertia``: what is
  simulated, and what a pack reports per grain;
* the **full-resolution surface** (``grain.vertices``/``grain.faces``) gives the
  ``surface_*`` fields, the mean curvature and the convexity: the shape study of Al Ibrahim
  et al. (2019, Figs. 3-4) is about this surface (the curvature of a capped hull sits on its
  edges and means nothing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from particula_mj.grains.grain import Grain
from particula_mj.grains.solid import (  # noqa: F401  (re-exported)
    centroid,
    collided_solid,
    face_areas,
    inertia_tensor,
    primitive_solid,
    principal_axes,
    second_moment,
    surface_area,
    volume,
)


def sphericity(vol: float, area: float) -> float:
    """Wadell sphericity ``pi^(1/3) (6 V)^(2/3) / A`` (1 for a sphere).

    References:
        Wadell, H. (1935). Volume, shape, and roundness of quartz particles. J. Geol. 43(3).
    """
    return float(math.pi ** (1.0 / 3.0) * (6.0 * vol) ** (2.0 / 3.0) / area)


def equivalent_diameter(vol: float) -> float:
    """Diameter of the sphere of equal volume, ``(6 V / pi)^(1/3)``, metres."""
    return float((6.0 * vol / math.pi) ** (1.0 / 3.0))


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals, (n, 3) float (outward for an outward mesh)."""
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces, dtype=np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    fn = np.cross(b - a, c - a)  # length = 2 x area
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, f[:, k], fn)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(norm > 0, norm, 1.0)


def mean_curvature(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Discrete mean curvature per vertex (cotangent Laplace-Beltrami, mixed Voronoi areas).

    The mean-curvature normal at vertex i is
    ``K_i = 1/(2 A_i) sum_j (cot alpha_ij + cot beta_ij) (x_i - x_j) = 2 H_i n_i``
    with ``A_i`` the mixed area (Voronoi area in non-obtuse triangles; half or a quarter of
    the triangle area in obtuse ones). ``H_i = K_i . n_i / 2`` is signed with the
    area-weighted outward vertex normal ``n_i``: positive where the surface is convex
    (1/r on a sphere of radius r), negative in concave regions.

    Args:
        vertices: (n, 3) float, metres.
        faces: (m, 3) int, outward-oriented closed mesh.

    Returns:
        ``(H, areas)``: (n,) float mean curvature, 1/m; (n,) float mixed areas, m^2
        (they sum to the surface area). Vertices in no face get H = 0, area 0.

    References:
        Meyer, M., Desbrun, M., Schroeder, P., Barr, A. H. (2003). Discrete
        differential-geometry operators for triangulated 2-manifolds. Visualization and
        Mathematics III, 35-57.
    """
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces, dtype=np.int64)
    n = len(v)
    p = [v[f[:, k]] for k in range(3)]
    # corner k sits at p[k]; its edges go to p[k+1] and p[k+2]
    e1 = [p[(k + 1) % 3] - p[k] for k in range(3)]
    e2 = [p[(k + 2) % 3] - p[k] for k in range(3)]
    dots = np.stack([np.einsum("ij,ij->i", e1[k], e2[k]) for k in range(3)], axis=1)   # (m, 3)
    cross2 = np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]), axis=1)                 # 2 x area
    tiny = np.finfo(float).tiny
    cot = dots / np.maximum(cross2, tiny)[:, None]                                       # (m, 3)
    tri_area = 0.5 * cross2

    lap = np.zeros((n, 3))
    for k in range(3):
        i, j = f[:, (k + 1) % 3], f[:, (k + 2) % 3]   # the edge opposite corner k
        w = cot[:, k][:, None] * (v[i] - v[j])
        for c in range(3):
            lap[:, c] += np.bincount(i, weights=w[:, c], minlength=n)
            lap[:, c] -= np.bincount(j, weights=w[:, c], minlength=n)

    # mixed areas
    obtuse = dots < 0                                  # (m, 3): corner k is obtuse
    any_obtuse = obtuse.any(axis=1)
    sq = [np.einsum("ij,ij->i", e, e) for e in e1]     # |p[k+1] - p[k]|^2 per k
    area = np.zeros(n)
    for k in range(3):
        # Voronoi part of corner k: 1/8 (|x_k - x_{k+1}|^2 cot(corner k+2)
        #                               + |x_k - x_{k+2}|^2 cot(corner k+1))
        voronoi = (sq[k] * cot[:, (k + 2) % 3] + sq[(k + 2) % 3] * cot[:, (k + 1) % 3]) / 8.0
        a_k = np.where(any_obtuse, np.where(obtuse[:, k], tri_area / 2.0, tri_area / 4.0), voronoi)
        area += np.bincount(f[:, k], weights=a_k, minlength=n)

    normals = vertex_normals(v, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where(area > 0, np.einsum("ij,ij->i", lap, normals) / (4.0 * area), 0.0)
    return h, area


@dataclass(frozen=True)
class GrainMetrics:
    """Shape metrics of one grain: its collided solid, and its full-resolution surface.

    Attributes:
        volume: collided solid, m^3.
        area: collided solid's surface area, m^2.
        sphericity: Wadell sphericity of the collided solid, pi^(1/3) (6V)^(2/3) / A.
        equivalent_diameter: diameter of the sphere of the collided volume, m.
        principal_axes: full axis lengths of the collided solid's equal-second-moment
            ellipsoid, m, descending.
        principal_extents: caliper extents of the collided solid along those directions, m.
        inertia: (3 x 3) collided solid's inertia tensor about its centroid for unit
            density, m^5 (kg m^2 per kg/m^3), grain frame.
        analytic: True when the collided solid is an exact MuJoCo primitive.
        n_parts: convex collision parts.
        max_part_vertices: largest vertex count among the collision parts.
        surface_volume: volume of the full-resolution surface mesh, m^3.
        surface_area: area of the surface mesh, m^2.
        surface_sphericity: Wadell sphericity of the surface mesh.
        surface_equivalent_diameter: diameter of the sphere of the surface volume, m.
        mean_curvature: area-weighted mean of the surface's vertex mean curvature, 1/m.
        mean_curvature_normalized: ``mean_curvature * surface_equivalent_diameter / 2``
            (dimensionless; 1 for a sphere).
        curvature_histogram: counts of surface vertices per bin of mean curvature.
        curvature_bin_edges: bin edges, 1/m (len = counts + 1).
        convexity: surface volume / volume of its convex hull (1 if convex).
        n_vertices: vertices of the surface mesh.
        n_faces: triangles of the surface mesh.
        vertex_curvature: (n,) float surface mean curvature per vertex, 1/m (not in
            ``to_dict`` unless asked).
    """

    volume: float
    area: float
    sphericity: float
    equivalent_diameter: float
    principal_axes: tuple[float, float, float]
    principal_extents: tuple[float, float, float]
    inertia: tuple[tuple[float, float, float], ...]
    analytic: bool
    n_parts: int
    max_part_vertices: int
    surface_volume: float
    surface_area: float
    surface_sphericity: float
    surface_equivalent_diameter: float
    mean_curvature: float
    mean_curvature_normalized: float
    curvature_histogram: tuple[int, ...]
    curvature_bin_edges: tuple[float, ...]
    convexity: float
    n_vertices: int
    n_faces: int
    vertex_curvature: np.ndarray = field(repr=False, compare=False, default=None)

    def to_dict(self, per_vertex: bool = False) -> dict:
        """Plain, JSON-ready dict (lists for tuples); ``per_vertex`` adds ``vertex_curvature``."""
        out = {}
        for name in self.__dataclass_fields__:
            if name == "vertex_curvature":
                continue
            value = getattr(self, name)
            if name == "curvature_histogram":
                out[name] = {"counts": list(value), "bin_edges": list(self.curvature_bin_edges)}
            elif name != "curvature_bin_edges":
                out[name] = [list(r) for r in value] if name == "inertia" else (
                    list(value) if isinstance(value, tuple) else value)
        out["geometry"] = {"collided": "volume, area, sphericity, equivalent_diameter, principal_axes, "
                                      "principal_extents, inertia",
                           "surface": "surface_*, mean_curvature*, curvature_histogram, convexity"}
        if per_vertex and self.vertex_curvature is not None:
            out["vertex_curvature"] = [float(x) for x in self.vertex_curvature]
        return out


def _hull_volume(vertices: np.ndarray) -> float:
    from scipy.spatial import ConvexHull

    return float(ConvexHull(np.asarray(vertices, dtype=float)).volume)


def _histogram_range(values: np.ndarray, typical: float) -> tuple[float, float]:
    """A histogram range that holds ``values`` and is never narrower than 1e-6 x ``typical``
    (flat faces give curvatures that differ only by rounding, too close for numpy to bin)."""
    lo, hi = float(values.min()), float(values.max())
    pad = 1e-6 * max(abs(lo), abs(hi), abs(typical))
    if hi - lo >= 2.0 * pad:
        return lo, hi
    return lo - pad, hi + pad


def grain_metrics(grain: Grain, bins: int = 20) -> GrainMetrics:
    """All metrics of one grain.

    Args:
        grain: the grain (any size; metrics are in its units, metres).
        bins: number of histogram bins for the surface's vertex mean curvature.

    Returns:
        A :class:`GrainMetrics`: the collided solid's measures (analytic for primitives)
        and the full-resolution surface's (``surface_*``, curvature, convexity).
    """
    v, f = grain.vertices, grain.faces
    solid = collided_solid(grain)
    surf_vol = volume(v, f)
    surf_area = surface_area(v, f)
    surf_d = equivalent_diameter(surf_vol)
    h, h_area = mean_curvature(v, f)
    h_mean = float((h * h_area).sum() / h_area.sum())
    counts, edges = np.histogram(h, bins=bins, range=_histogram_range(h, 2.0 / surf_d))
    return GrainMetrics(
        volume=float(solid.volume),
        area=float(solid.area),
        sphericity=sphericity(solid.volume, solid.area),
        equivalent_diameter=equivalent_diameter(solid.volume),
        principal_axes=tuple(float(x) for x in solid.principal_axes),
        principal_extents=tuple(float(x) for x in solid.principal_extents),
        inertia=tuple(tuple(float(x) for x in row) for row in solid.inertia),
        analytic=solid.analytic,
        n_parts=len(grain.parts),
        max_part_vertices=max((len(p.vertices) for p in grain.parts), default=0),
        surface_volume=surf_vol,
        surface_area=surf_area,
        surface_sphericity=sphericity(surf_vol, surf_area),
        surface_equivalent_diameter=surf_d,
        mean_curvature=h_mean,
        mean_curvature_normalized=h_mean * surf_d / 2.0,
        curvature_histogram=tuple(int(c) for c in counts),
        curvature_bin_edges=tuple(float(e) for e in edges),
        convexity=min(surf_vol / _hull_volume(v), 1.0),
        n_vertices=int(len(v)),
        n_faces=int(len(f)),
        vertex_curvature=h,
    )


__all__ = [
    "face_areas", "surface_area", "volume", "centroid", "second_moment", "inertia_tensor",
    "principal_axes", "primitive_solid", "collided_solid",
    "sphericity", "equivalent_diameter", "vertex_normals", "mean_curvature",
    "GrainMetrics", "grain_metrics",
]
