"""Shape metrics of a closed triangle mesh: volume, area, sphericity, curvature, inertia.

All functions take a closed, outward-oriented triangle mesh as arrays (``vertices`` (n, 3)
float in metres, ``faces`` (m, 3) int) and return plain numbers or arrays. Solid integrals
(volume, centroid, second moments) use the divergence theorem over the tetrahedra that each
face spans with the origin, so they are exact for the polyhedron.

:func:`grain_metrics` gathers everything for one :class:`~particula_mj.grains.grain.Grain`
into a frozen :class:`GrainMetrics`. They describe the solid that is simulated: for the
exact MuJoCo primitives (``grain.primitive`` set: sphere, ellipsoid, box, cylinder) volume,
area, sphericity, inertia and principal axes are analytic (:func:`primitive_solid`), because
the primitive's mesh is only its inscribed polyhedron (a 1280-face sphere mesh has 0.86 %
less volume than the sphere); the mesh values are kept as ``mesh_volume``/``mesh_area``.
Mean curvature always comes from the full-resolution mesh. Other grains are measured on
their full-resolution mesh (``grain.vertices``/``grain.faces``), not on the capped
collision hulls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.special import elliprg

from particula_mj.grains.grain import Grain

# Second moment of a uniform solid ellipsoid: integral of x^2 dV = V a^2 / 5.
_ELLIPSOID_MOMENT = 5.0


def _corners(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces, dtype=np.int64)
    return v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]


def face_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Triangle areas, (m,) float, m^2."""
    a, b, c = _corners(vertices, faces)
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def surface_area(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Total surface area, m^2."""
    return float(face_areas(vertices, faces).sum())


def volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Enclosed volume, m^3 (positive for an outward-oriented closed mesh)."""
    a, b, c = _corners(vertices, faces)
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Centroid of the enclosed solid (uniform density), (3,) float, metres."""
    a, b, c = _corners(vertices, faces)
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    vol = det.sum() / 6.0
    if not abs(vol) > 0:
        raise ValueError("mesh: encloses zero volume; a closed surface is required")
    return (det[:, None] * (a + b + c)).sum(axis=0) / (24.0 * vol)


def second_moment(vertices: np.ndarray, faces: np.ndarray, about: np.ndarray | None = None) -> np.ndarray:
    """Second moment of volume ``integral of x x^T dV`` (unit density), (3, 3) float, m^5.

    Args:
        vertices: (n, 3) float, metres.
        faces: (m, 3) int, outward-oriented.
        about: (3,) point the moments are taken about; default the solid's centroid.

    Returns:
        (3, 3) symmetric matrix. Uses the simplex formula
        ``integral = det/120 * (sum_i v_i v_i^T + s s^T)`` with ``s = v0 + v1 + v2`` per
        origin-face tetrahedron.
    """
    v = np.asarray(vertices, dtype=float)
    c = centroid(v, faces) if about is None else np.asarray(about, dtype=float)
    a, b, d = _corners(v - c, faces)
    det = np.einsum("ij,ij->i", a, np.cross(b, d))
    s = a + b + d
    outer = (np.einsum("ij,ik->ijk", a, a) + np.einsum("ij,ik->ijk", b, b)
             + np.einsum("ij,ik->ijk", d, d) + np.einsum("ij,ik->ijk", s, s))
    return np.einsum("i,ijk->jk", det, outer) / 120.0


def inertia_tensor(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Inertia tensor about the centroid for unit density, (3, 3) float, kg m^2 per kg/m^3.

    Multiply by the density (kg/m^3) to get kg m^2.
    """
    m2 = second_moment(vertices, faces)
    return np.trace(m2) * np.eye(3) - m2


def _principal(m2: np.ndarray, vol: float) -> tuple[np.ndarray, np.ndarray]:
    """Descending equal-moment ellipsoid axis lengths and their directions (rows)."""
    evals, evecs = np.linalg.eigh(m2)
    order = np.argsort(evals)[::-1]
    evals, dirs = np.clip(evals[order], 0.0, None), evecs[:, order].T
    return 2.0 * np.sqrt(_ELLIPSOID_MOMENT * evals / vol), dirs


def principal_axes(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Principal axes of the solid.

    Returns:
        ``(lengths, extents, directions)``:
        lengths: (3,) float, metres, descending: full axis lengths ``2 a_i`` of the
        ellipsoid with the same volume-normalised second moments (``a_i = sqrt(5 l_i / V)``
        with ``l_i`` the eigenvalues of the central second-moment matrix);
        extents: (3,) float, metres: caliper extents (max - min of the vertices'
        projections) along the same directions;
        directions: (3, 3) float, unit principal directions as rows, in the same order.
    """
    v = np.asarray(vertices, dtype=float)
    vol = volume(v, faces)
    lengths, dirs = _principal(second_moment(v, faces), vol)
    proj = (v - centroid(v, faces)) @ dirs.T
    extents = proj.max(axis=0) - proj.min(axis=0)
    return lengths, extents, dirs


def primitive_solid(geom_type: str, size: tuple[float, ...]) -> dict:
    """Exact solid measures of a centred, axis-aligned MuJoCo primitive.

    Args:
        geom_type: 'sphere', 'ellipsoid', 'box' or 'cylinder' (axis z).
        size: MuJoCo size: (r,), (a, b, c), half-sizes (hx, hy, hz), (r, half_height).

    Returns:
        dict with ``volume`` (m^3), ``area`` (m^2; the ellipsoid's through Carlson's
        R_G: ``4 pi a b c R_G(a^-2, b^-2, c^-2)``), ``second_moment`` ((3, 3) diagonal,
        ``integral x x^T dV``, m^5) and ``extents`` ((3,) per-axis lengths, m).
    """
    s = [float(x) for x in size]
    if geom_type == "sphere":
        r = s[0]
        vol, area = 4.0 / 3.0 * math.pi * r ** 3, 4.0 * math.pi * r ** 2
        m2, ext = [vol * r * r / 5.0] * 3, [2 * r] * 3
    elif geom_type == "ellipsoid":
        a, b, c = s
        vol = 4.0 / 3.0 * math.pi * a * b * c
        area = 4.0 * math.pi * a * b * c * float(elliprg(a ** -2, b ** -2, c ** -2))
        m2, ext = [vol * x * x / 5.0 for x in s], [2 * x for x in s]
    elif geom_type == "box":
        hx, hy, hz = s
        vol, area = 8.0 * hx * hy * hz, 8.0 * (hx * hy + hy * hz + hz * hx)
        m2, ext = [vol * x * x / 3.0 for x in s], [2 * x for x in s]
    elif geom_type == "cylinder":
        r, hh = s
        vol = 2.0 * math.pi * r * r * hh
        area = 2.0 * math.pi * r * r + 4.0 * math.pi * r * hh
        m2, ext = [vol * r * r / 4.0, vol * r * r / 4.0, vol * hh * hh / 3.0], [2 * r, 2 * r, 2 * hh]
    else:
        raise ValueError(f"primitive = {geom_type!r}: must be one of 'sphere', 'ellipsoid', 'box', 'cylinder'")
    return {"volume": vol, "area": area, "second_moment": np.diag(m2), "extents": np.array(ext)}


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
    """Shape metrics of one grain (full-resolution mesh).

    Attributes:
        volume: m^3.
        area: surface area, m^2.
        sphericity: Wadell sphericity pi^(1/3) (6V)^(2/3) / A.
        equivalent_diameter: diameter of the equal-volume sphere, m.
        mean_curvature: area-weighted mean of the vertex mean curvature, 1/m.
        mean_curvature_normalized: ``mean_curvature * equivalent_diameter / 2``
            (dimensionless; 1 for a sphere).
        curvature_histogram: counts of vertices per bin of mean curvature.
        curvature_bin_edges: bin edges, 1/m (len = counts + 1).
        principal_axes: full axis lengths of the equal-second-moment ellipsoid, m,
            descending (from the inertia tensor).
        principal_extents: caliper extents along the same principal directions, m.
        inertia: (3 x 3) inertia tensor about the centroid for unit density, m^5
            (kg m^2 per kg/m^3), in the grain frame.
        convexity: volume / volume of the convex hull of the vertices (1 if convex).
        n_vertices: vertices of the full-resolution mesh.
        n_faces: triangles of the full-resolution mesh.
        n_parts: convex collision parts.
        max_part_vertices: largest vertex count among the collision parts.
        parts_volume: summed volume of the convex collision parts, m^3 (overlaps counted
            twice); ``parts_volume / mesh_volume`` shows what the hull cap keeps.
        analytic: True when volume, area, sphericity, inertia and axes are the exact
            primitive's (see :func:`primitive_solid`), False when from the mesh.
        mesh_volume: volume of the full-resolution mesh, m^3.
        mesh_area: area of the full-resolution mesh, m^2.
        vertex_curvature: (n,) float mean curvature per vertex, 1/m (not in ``to_dict``
            unless asked).
    """

    volume: float
    area: float
    sphericity: float
    equivalent_diameter: float
    mean_curvature: float
    mean_curvature_normalized: float
    curvature_histogram: tuple[int, ...]
    curvature_bin_edges: tuple[float, ...]
    principal_axes: tuple[float, float, float]
    principal_extents: tuple[float, float, float]
    inertia: tuple[tuple[float, float, float], ...]
    convexity: float
    n_vertices: int
    n_faces: int
    n_parts: int
    max_part_vertices: int
    parts_volume: float
    analytic: bool
    mesh_volume: float
    mesh_area: float
    vertex_curvature: np.ndarray = field(repr=False, compare=False, default=None)

    def to_dict(self, per_vertex: bool = False) -> dict:
        """Plain, JSON-ready dict (lists for tuples); ``per_vertex`` adds ``vertex_curvature``."""
        out = {
            "volume": self.volume,
            "area": self.area,
            "sphericity": self.sphericity,
            "equivalent_diameter": self.equivalent_diameter,
            "mean_curvature": self.mean_curvature,
            "mean_curvature_normalized": self.mean_curvature_normalized,
            "curvature_histogram": {"counts": list(self.curvature_histogram),
                                    "bin_edges": list(self.curvature_bin_edges)},
            "principal_axes": list(self.principal_axes),
            "principal_extents": list(self.principal_extents),
            "inertia": [list(r) for r in self.inertia],
            "convexity": self.convexity,
            "n_vertices": self.n_vertices,
            "n_faces": self.n_faces,
            "n_parts": self.n_parts,
            "max_part_vertices": self.max_part_vertices,
            "parts_volume": self.parts_volume,
            "analytic": self.analytic,
            "mesh_volume": self.mesh_volume,
            "mesh_area": self.mesh_area,
        }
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
        bins: number of histogram bins for the vertex mean curvature.

    Returns:
        A :class:`GrainMetrics`: analytic solid measures for primitives, mesh measures
        otherwise; curvature from the full-resolution mesh in both cases.
    """
    v, f = grain.vertices, grain.faces
    mesh_vol = volume(v, f)
    mesh_area = surface_area(v, f)
    if grain.primitive is not None:
        solid = primitive_solid(*grain.primitive)
        vol, area, m2 = solid["volume"], solid["area"], solid["second_moment"]
        lengths, dirs = _principal(m2, vol)
        # axis-aligned primitive: each principal direction is a coordinate axis
        extents = solid["extents"][np.argmax(np.abs(dirs), axis=1)]
    else:
        vol, area = mesh_vol, mesh_area
        m2 = second_moment(v, f)
        lengths, extents, _ = principal_axes(v, f)
    h, h_area = mean_curvature(v, f)
    h_mean = float((h * h_area).sum() / h_area.sum())
    d_eq = equivalent_diameter(vol)
    counts, edges = np.histogram(h, bins=bins, range=_histogram_range(h, 2.0 / d_eq))
    inertia = np.trace(m2) * np.eye(3) - m2
    return GrainMetrics(
        volume=float(vol),
        area=float(area),
        sphericity=sphericity(vol, area),
        equivalent_diameter=d_eq,
        mean_curvature=h_mean,
        mean_curvature_normalized=h_mean * d_eq / 2.0,
        curvature_histogram=tuple(int(c) for c in counts),
        curvature_bin_edges=tuple(float(e) for e in edges),
        principal_axes=tuple(float(x) for x in lengths),
        principal_extents=tuple(float(x) for x in extents),
        inertia=tuple(tuple(float(x) for x in row) for row in inertia),
        convexity=min(mesh_vol / _hull_volume(v), 1.0),
        n_vertices=int(len(v)),
        n_faces=int(len(f)),
        n_parts=len(grain.parts),
        max_part_vertices=max((len(p.vertices) for p in grain.parts), default=0),
        parts_volume=float(sum(volume(p.vertices, p.faces) for p in grain.parts)),
        analytic=grain.primitive is not None,
        mesh_volume=mesh_vol,
        mesh_area=mesh_area,
        vertex_curvature=h,
    )


__all__ = [
    "face_areas", "surface_area", "volume", "centroid", "second_moment", "inertia_tensor",
    "principal_axes", "primitive_solid", "sphericity", "equivalent_diameter", "vertex_normals", "mean_curvature",
    "GrainMetrics", "grain_metrics",
]
