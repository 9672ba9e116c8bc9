"""Solid measures: exact polyhedron integrals, MuJoCo primitives, and the solid a grain collides.

The polyhedron functions take a closed, outward-oriented triangle mesh as arrays
(``vertices`` (n, 3) float in metres, ``faces`` (m, 3) int). Volume, centroid and second
moments use the divergence theorem over the tetrahedra that each face spans with the origin,
so they are exact for the polyhedron.

**The collided solid** (:func:`collided_solid`) is the one geometry of a grain that the
package reports: what MuJoCo simulates.

* A grain with an exact MuJoCo primitive (``grain.primitive``: sphere, ellipsoid, box,
  cylinder) is that primitive, measured analytically (:func:`primitive_solid`); its mesh is
  only an inscribed polyhedron for pictures.
* Any other grain is the union of its convex collision parts (``grain.parts``, each the
  hull that MuJoCo builds from the part's vertices). For one part (Perlin grains, deformed
  cubes, convex user meshes) that is exact. For CoACD's several parts of a non-convex mesh
  the parts are treated as disjoint: volume, centroid and second moments are the sums over
  the parts, exactly as MuJoCo sums its geoms into the body's mass and inertia (so the
  reported mass is MuJoCo's; overlaps between parts are counted twice, as MuJoCo counts
  them). The area is the union's outer surface (:func:`union_area`): the parts' faces less
  where they lie on or inside another part (on the example shell it is within 0.5 % of the
  mesh's area; the plain sum of the parts' areas is 2.8 times that).
* A grain without parts (a bare mesh) is its mesh.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull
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


@dataclass(frozen=True)
class CollidedSolid:
    """The solid MuJoCo collides for one grain, in the grain frame.

    Attributes:
        volume: m^3.
        area: surface area, m^2 (several parts: the union's outer surface, :func:`union_area`).
        centroid: (3,) float, m (the origin for grains built by :mod:`.shapes`).
        second_moment: (3, 3) ``integral of x x^T dV`` about ``centroid``, m^5.
        principal_axes: (3,) full axis lengths of the equal-second-moment ellipsoid, m,
            descending.
        principal_extents: (3,) caliper extents along the same directions, m.
        principal_directions: (3, 3) unit directions as rows, same order.
        circumradius: largest distance of the solid from the grain origin, m.
        inradius: radius of the largest origin-centred sphere inside the solid's convex
            hull, m (0 when the origin lies outside it).
        analytic: True for a MuJoCo primitive (exact), False for polyhedra.
    """

    volume: float
    area: float
    centroid: np.ndarray
    second_moment: np.ndarray
    principal_axes: np.ndarray
    principal_extents: np.ndarray
    principal_directions: np.ndarray
    circumradius: float
    inradius: float
    analytic: bool

    @property
    def inertia(self) -> np.ndarray:
        """(3, 3) inertia tensor about the centroid for unit density, m^5 (kg m^2 per kg/m^3)."""
        return np.trace(self.second_moment) * np.eye(3) - self.second_moment


UNION_SAMPLES = 8
"""Grid of the union's area: each triangle is cut into UNION_SAMPLES^2 sub-triangles whose
centres are tested."""
UNION_TOUCH = 1e-3
"""Faces closer than this (relative to the grain's size) to another part count as internal."""
_UNION_AREA: "weakref.WeakKeyDictionary[Grain, float]" = weakref.WeakKeyDictionary()


def union_area(parts) -> float:
    """Outer surface area of a union of convex parts, m^2: every part's faces less the share
    of their area that lies inside, or within :data:`UNION_TOUCH` of the grain size of, another
    part (area-weighted grid of :data:`UNION_SAMPLES`^2 points per triangle).

    Args:
        parts: sequence of :class:`~particula_mj.grains.grain.ConvexPart`.
    """
    k = UNION_SAMPLES
    ij = [(i, j) for i in range(k) for j in range(k - i)]
    up = [[(i + 1 / 3) / k, (j + 1 / 3) / k] for i, j in ij]
    down = [[(i + 2 / 3) / k, (j + 2 / 3) / k] for i, j in ij if i + j < k - 1]
    bary = np.array(up + down)
    weights = np.column_stack([1 - bary.sum(axis=1), bary])                 # (k^2, 3)
    verts = [np.asarray(p.vertices, float) for p in parts]
    hulls = [ConvexHull(v).equations for v in verts]
    lo, hi = np.array([v.min(axis=0) for v in verts]), np.array([v.max(axis=0) for v in verts])
    eps = UNION_TOUCH * float(np.ptp(np.vstack(verts), axis=0).max())
    total = 0.0
    for a, p in enumerate(parts):
        tri = verts[a][np.asarray(p.faces, np.int64)]                           # (m, 3, 3)
        area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        pts = np.einsum("sk,mkc->msc", weights, tri)                            # (m, k^2, 3)
        covered = np.zeros(pts.shape[:2], bool)
        for b, eq in enumerate(hulls):
            if b != a and np.all(lo[b] <= hi[a] + eps) and np.all(hi[b] >= lo[a] - eps):
                covered |= (pts @ eq[:, :3].T + eq[:, 3]).max(axis=-1) <= eps
        total += float((area * (~covered).mean(axis=1)).sum())
    return total


def _primitive_radii(geom_type: str, size: tuple[float, ...]) -> tuple[float, float]:
    s = [float(x) for x in size]
    if geom_type in ("sphere", "ellipsoid"):
        return max(s), min(s)
    if geom_type == "box":
        return math.sqrt(sum(x * x for x in s)), min(s)
    return math.hypot(s[0], s[1]), min(s)                 # cylinder (r, half_height)


def collided_solid(grain: Grain) -> CollidedSolid:
    """Measures of the solid MuJoCo collides for ``grain`` (see the module docstring)."""
    if grain.primitive is not None:
        solid = primitive_solid(*grain.primitive)
        vol, m2 = solid["volume"], solid["second_moment"]
        lengths, dirs = _principal(m2, vol)
        # axis-aligned primitive: each principal direction is a coordinate axis
        extents = solid["extents"][np.argmax(np.abs(dirs), axis=1)]
        outer, inner = _primitive_radii(*grain.primitive)
        return CollidedSolid(vol, solid["area"], np.zeros(3), m2, lengths, extents, dirs, outer, inner, True)
    meshes = [(p.vertices, p.faces) for p in grain.parts] or [(grain.vertices, grain.faces)]
    vols = np.array([volume(v, f) for v, f in meshes])
    vol = float(vols.sum())
    if not vol > 0:
        raise ValueError(f"{grain.kind} grain: its collision parts enclose no volume")
    c = sum(w * centroid(v, f) for w, (v, f) in zip(vols, meshes)) / vol
    m2 = sum(second_moment(v, f, about=c) for v, f in meshes)
    lengths, dirs = _principal(m2, vol)
    pts = np.vstack([np.asarray(v, float) for v, _ in meshes])
    proj = (pts - c) @ dirs.T
    offsets = ConvexHull(pts).equations[:, 3]
    if len(grain.parts) > 1:
        if grain not in _UNION_AREA:
            _UNION_AREA[grain] = union_area(grain.parts)
        area = _UNION_AREA[grain]
    else:
        area = surface_area(*meshes[0])
    return CollidedSolid(vol, area, c, m2, lengths,
                         proj.max(axis=0) - proj.min(axis=0), dirs, float(np.linalg.norm(pts, axis=1).max()),
                         float(max(-offsets.max(), 0.0)), False)


def collided_pieces(grain: Grain) -> list[tuple[np.ndarray, np.ndarray]]:
    """Closed triangle meshes of the collided solid, grain frame: ``[(vertices (k, 3),
    faces (f, 3))]``, one per convex part; a primitive's is its mesh (an inscribed
    tessellation: every vertex on the primitive's surface, so the mesh lies inside it)."""
    if grain.primitive is not None or not grain.parts:
        return [(np.asarray(grain.vertices, float), np.asarray(grain.faces, np.int64))]
    return [(np.asarray(p.vertices, float), np.asarray(p.faces, np.int64)) for p in grain.parts]


__all__ = [
    "face_areas", "surface_area", "volume", "centroid", "second_moment", "inertia_tensor",
    "principal_axes", "primitive_solid", "union_area", "CollidedSolid", "collided_solid", "collided_pieces",
]
