"""Convex hulls: outward-oriented hull meshes, face planes, and vertex-capped hulls.

MuJoCo collides every mesh geom as its convex hull and limits hull size with
``maxhullvert``; MJX wants small hulls. :func:`cap_hull` reduces a hull with many vertices to
at most ``max_vertices`` by greedy volume-maximising insertion: start from a large
tetrahedron of extreme points, then repeatedly add the hull vertex whose addition enlarges
the reduced hull's volume the most. That gain is exact and cheap: a point ``p`` outside the
reduced hull adds the cone over the faces it sees, ``sum_f A_f max(0, n_f . p + b_f) / 3``
(face area ``A_f``, outward unit normal ``n_f``, offset ``b_f``). The reduced hull is a subset of
the original vertices and lies inside the original hull; it is what MuJoCo collides when
these vertices are handed to it (MuJoCo's qhull of them gives the same hull), and the grain
is then rescaled so that this solid has the size the spec asks for
(:mod:`particula_mj.grains.sizing`).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from particula_mj.grains.grain import ConvexPart


def _qhull(points: np.ndarray) -> ConvexHull:
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < 4:
        raise ValueError(f"points: shape {pts.shape}: a 3-D hull needs (n >= 4, 3) points")
    if not np.all(np.isfinite(pts)):
        raise ValueError("points: contain NaN or infinity")
    try:
        return ConvexHull(pts)
    except QhullError as exc:
        raise ValueError(f"points: degenerate (flat or coincident), no 3-D hull: {str(exc).splitlines()[0]}") from None


def convex_hull(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Convex hull as a closed, outward-oriented triangle mesh.

    Args:
        points: (n, 3) float, n >= 4, not all coplanar.

    Returns:
        ``(vertices, faces)``: (k, 3) float, only the hull's vertices; (f, 3) int,
        triangles oriented counter-clockwise seen from outside.
    """
    pts = np.asarray(points, dtype=float)
    hull = _qhull(pts)
    simplices = hull.simplices.copy()
    a, b, c = pts[simplices[:, 0]], pts[simplices[:, 1]], pts[simplices[:, 2]]
    flip = np.einsum("ij,ij->i", np.cross(b - a, c - a), hull.equations[:, :3]) < 0
    simplices[flip] = simplices[flip][:, [0, 2, 1]]
    used = np.unique(simplices)
    remap = np.full(len(pts), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return pts[used].copy(), remap[simplices]


def hull_planes(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Face planes of the convex hull: ``normals @ x + offsets <= 0`` inside.

    Args:
        points: (n, 3) float.

    Returns:
        ``(normals, offsets)``: (f, 3) float unit outward normals; (f,) float offsets
        (metres; ``-offsets`` is each plane's signed distance from the origin).
    """
    eq = _qhull(points).equations
    return eq[:, :3].copy(), eq[:, 3].copy()


def _initial_simplex(p: np.ndarray) -> list[int]:
    """Indices of four points spanning a large tetrahedron."""
    i0 = int(np.argmax(np.linalg.norm(p - p.mean(axis=0), axis=1)))
    i1 = int(np.argmax(np.linalg.norm(p - p[i0], axis=1)))
    axis = p[i1] - p[i0]
    axis /= np.linalg.norm(axis)
    rel = p - p[i0]
    i2 = int(np.argmax(np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)))
    normal = np.cross(axis, p[i2] - p[i0])
    normal /= np.linalg.norm(normal)
    i3 = int(np.argmax(np.abs(rel @ normal)))
    return [i0, i1, i2, i3]


def cap_hull(points: np.ndarray, max_vertices: int) -> np.ndarray:
    """Hull vertices reduced to at most ``max_vertices``.

    Args:
        points: (n, 3) float.
        max_vertices: int >= 4.

    Returns:
        (k, 3) float, k <= max_vertices: the hull's vertices if there are few enough,
        else a subset chosen by greedy volume-maximising insertion (always holding the
        point farthest from the points' mean).
    """
    if not (isinstance(max_vertices, (int, np.integer)) and max_vertices >= 4):
        raise ValueError(f"max_hull_vertices = {max_vertices!r}: must be an integer >= 4")
    pts = np.asarray(points, dtype=float)
    hull = _qhull(pts)
    p = pts[hull.vertices]
    if len(p) <= max_vertices:
        return p.copy()
    scale = np.ptp(p, axis=0).max()
    sel = _initial_simplex(p)
    for _ in range(4 * max_vertices):
        h = _qhull(p[sel])
        sel = [sel[i] for i in h.vertices]
        if len(sel) >= max_vertices:
            break
        gain, height = _volume_gain(p, h)
        j = int(np.argmax(gain))
        if height[j].max() <= 1e-12 * scale:
            break
        sel.append(j)
    return p[_exchange(p, sel)].copy()


def _volume_gain(p: np.ndarray, h: ConvexHull) -> tuple[np.ndarray, np.ndarray]:
    """Volume each point of ``p`` would add to hull ``h`` ((n,) m^3), and its heights over
    the faces ((n, f) m, positive outside)."""
    q = h.points
    a, b, c = q[h.simplices[:, 0]], q[h.simplices[:, 1]], q[h.simplices[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    height = p @ h.equations[:, :3].T + h.equations[:, 3]
    return np.clip(height, 0.0, None) @ area / 3.0, height


EXCHANGE_PASSES = 1
"""Vertex-exchange passes after the greedy insertion: each selected vertex (but the first,
the farthest point) is replaced by the point that maximises the hull's volume without it
(+1 % of a sphere's volume at 32 vertices; a second pass adds < 0.3 %)."""


def _exchange(p: np.ndarray, sel: list[int]) -> list[int]:
    sel = list(sel)
    if len(sel) <= 4:
        return sel
    vol = _qhull(p[sel]).volume
    for _ in range(EXCHANGE_PASSES):
        for k in range(1, len(sel)):
            h = _qhull(p[sel[:k] + sel[k + 1:]])
            gain, _ = _volume_gain(p, h)
            j = int(np.argmax(gain))
            if j != sel[k] and j not in sel and h.volume + gain[j] > vol * (1 + 1e-9):
                sel[k], vol = j, h.volume + gain[j]
    return sel


def convex_part(points: np.ndarray, max_vertices: int) -> ConvexPart:
    """A :class:`ConvexPart`: the (capped) hull of ``points`` as an outward mesh.

    Args:
        points: (n, 3) float.
        max_vertices: cap on the part's vertices (MuJoCo ``maxhullvert``), >= 4.
    """
    v, f = convex_hull(cap_hull(points, max_vertices))
    return ConvexPart(vertices=v, faces=f)


__all__ = ["convex_hull", "hull_planes", "cap_hull", "convex_part"]
