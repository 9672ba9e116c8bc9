"""What a picture shows: views, grain colours, the pack as one triangle mesh, the camera.

Shared by both renderers (:mod:`.raster`, :mod:`.gl`). The camera follows MuJoCo's free
camera: it looks at ``lookat`` from ``distance`` along the direction set by ``azimuth``
(degrees about +z, from +x) and ``elevation`` (degrees, negative looks down);
``distance=None`` fits the scene in the frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

COLOR_BY = ("size", "group", "layer")
BACKENDS = ("auto", "mujoco", "software")

PALETTE = np.array([
    (0.122, 0.467, 0.706), (1.000, 0.498, 0.055), (0.173, 0.627, 0.173), (0.839, 0.153, 0.157),
    (0.580, 0.404, 0.741), (0.549, 0.337, 0.294), (0.890, 0.467, 0.761), (0.498, 0.498, 0.498),
    (0.737, 0.741, 0.133), (0.090, 0.745, 0.812)])
"""Categorical colours (Tableau 10) for groups and layers, RGB in [0, 1]."""

_VIRIDIS = np.array([
    (0.267, 0.005, 0.329), (0.283, 0.141, 0.458), (0.254, 0.265, 0.530), (0.207, 0.372, 0.553),
    (0.164, 0.471, 0.558), (0.128, 0.567, 0.551), (0.135, 0.659, 0.518), (0.267, 0.749, 0.441),
    (0.478, 0.821, 0.318), (0.741, 0.873, 0.150), (0.993, 0.906, 0.144)])

BACKGROUND = (1.0, 1.0, 1.0)
FLOOR_COLOR = (0.80, 0.80, 0.78)


@dataclass(frozen=True)
class View:
    """A camera, as MuJoCo's free camera.

    Attributes:
        azimuth: degrees about +z of the viewing direction, from +x.
        elevation: degrees of the viewing direction above the horizontal (negative: looking
            down on the pack).
        distance: camera distance from ``lookat``, m; None fits the scene in the frame.
        lookat: point looked at, m; None: the centre of the scene (refined by the fit).
        fovy: vertical field of view, degrees.
        margin: frame margin of the fit (1.0: the scene touches the image border).
    """

    azimuth: float = 45.0
    elevation: float = -25.0
    distance: float | None = None
    lookat: tuple[float, float, float] | None = None
    fovy: float = 30.0
    margin: float = 1.08

    def __post_init__(self):
        for name in ("azimuth", "elevation", "fovy", "margin"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v)):
                raise ValueError(f"view.{name} = {v!r}: must be a finite number")
        if not -90 < self.elevation < 90:
            raise ValueError(f"view.elevation = {self.elevation!r}: must be in (-90, 90) degrees")
        if not 1 <= self.fovy <= 120:
            raise ValueError(f"view.fovy = {self.fovy!r}: must be in [1, 120] degrees")
        if self.distance is not None and not (math.isfinite(self.distance) and self.distance > 0):
            raise ValueError(f"view.distance = {self.distance!r}: must be a number > 0 (m) or None")
        if not self.margin >= 1:
            raise ValueError(f"view.margin = {self.margin!r}: must be >= 1")


VIEWS = {
    "iso": View(45.0, -25.0),
    "front": View(90.0, -8.0),
    "side": View(0.0, -8.0),
    "top": View(90.0, -89.0),
}
"""Named views: 'iso' (from a corner, above), 'front' (along +y), 'side' (along +x), 'top'."""


def as_view(view) -> View:
    """A :class:`View` from a name in :data:`VIEWS`, a View, or a dict of View fields."""
    if isinstance(view, View):
        return view
    if isinstance(view, str):
        if view not in VIEWS:
            raise ValueError(f"view = {view!r}: must be one of {', '.join(map(repr, VIEWS))} or a View")
        return VIEWS[view]
    if isinstance(view, dict):
        return View(**view)
    raise ValueError(f"view = {view!r}: must be one of {', '.join(map(repr, VIEWS))}, a View or a dict")


# -- colours ---------------------------------------------------------------------------------

def colormap(values: np.ndarray, vmin: float | None = None, vmax: float | None = None) -> np.ndarray:
    """Map values to viridis colours.

    Args:
        values: (n,) float.
        vmin, vmax: range mapped onto the colour map (default: the values' range).

    Returns:
        (n, 3) float RGB in [0, 1]; a constant input maps to the middle colour.
    """
    x = np.asarray(values, float)
    lo = np.nanmin(x) if vmin is None else vmin
    hi = np.nanmax(x) if vmax is None else vmax
    t = np.full_like(x, 0.5) if not hi > lo else np.clip((x - lo) / (hi - lo), 0, 1)
    s = t * (len(_VIRIDIS) - 1)
    k = np.minimum(s.astype(int), len(_VIRIDIS) - 2)
    f = (s - k)[:, None]
    return _VIRIDIS[k] * (1 - f) + _VIRIDIS[k + 1] * f


def grain_colors(pack, color_by="size") -> tuple[np.ndarray, dict]:
    """Per-grain colours of a pack, and what they mean.

    Args:
        pack: a :class:`~particula_mj.pack.Pack`.
        color_by: 'size' (equivalent diameter, viridis), 'group' or 'layer' (categorical,
            :data:`PALETTE`); or an array: (n,) values per grain (e.g. coordination numbers,
            mapped with viridis over their range) or (n, 3) RGB in [0, 1].

    Returns:
        ``(colors, legend)``: (n, 3) float RGB in [0, 1]; legend ``{'kind': 'continuous',
        'label', 'vmin', 'vmax'}`` for size and values, ``{'kind': 'categorical', 'labels',
        'colors'}`` for group and layer, ``{'kind': 'rgb'}`` for given colours.

    Raises:
        ValueError: ``color_by`` is not one of :data:`COLOR_BY` or an array of n values / n RGB rows.
    """
    if not isinstance(color_by, str):
        c = np.asarray(color_by, float)
        if c.shape == (pack.n,):
            return colormap(c), {"kind": "continuous", "label": "value", "vmin": float(np.nanmin(c)),
                                 "vmax": float(np.nanmax(c))}
        if c.shape == (pack.n, 3) and np.all((c >= 0) & (c <= 1)):
            return c, {"kind": "rgb"}
        raise ValueError(f"color_by: an array must have shape ({pack.n},) or ({pack.n}, 3) with RGB in [0, 1], "
                         f"got {c.shape}")
    if color_by not in COLOR_BY:
        raise ValueError(f"color_by = {color_by!r}: must be one of {', '.join(map(repr, COLOR_BY))} or an array")
    if color_by == "size":
        d = np.asarray(pack.equivalent_diameter, float)
        return colormap(d), {"kind": "continuous", "label": "equivalent diameter (m)",
                             "vmin": float(d.min()), "vmax": float(d.max())}
    if color_by == "group":
        idx = np.asarray(pack.group, int)
        labels = list(pack.group_names)
    else:
        idx = np.asarray(pack.layer, int)
        names = [layer.name for layer in pack.spec.layers]
        labels = [names[k] if k < len(names) else f"layer {k}" for k in range(max(len(names), idx.max() + 1))]
    colors = PALETTE[np.arange(len(labels)) % len(PALETTE)]
    return colors[idx], {"kind": "categorical", "labels": labels, "colors": colors.tolist()}


# -- scene -----------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class _Mesh:
    """World-frame triangles with per-corner normals and colours."""

    vertices: np.ndarray        # (v, 3)
    faces: np.ndarray           # (f, 3)
    corner_normals: np.ndarray  # (f, 3, 3)
    corner_colors: np.ndarray   # (f, 3, 3)
    owner: np.ndarray           # (f,) int: grain index, -1 for the floor
    cull: np.ndarray            # (f,) bool: closed surface (back faces can be dropped)


def _corner_normals(v: np.ndarray, f: np.ndarray, crease_deg: float = 35.0) -> np.ndarray:
    """Smooth vertex normals, replaced by the face normal across sharp edges: (f, 3, 3)."""
    from ..grains.metrics import vertex_normals

    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    fn /= np.maximum(np.linalg.norm(fn, axis=1, keepdims=True), 1e-300)
    vn = vertex_normals(v, f)[f]                                  # (f, 3, 3)
    sharp = np.einsum("fkc,fc->fk", vn, fn) < math.cos(math.radians(crease_deg))
    return np.where(sharp[:, :, None], fn[:, None, :], vn)


def _floor(pack) -> tuple[np.ndarray, np.ndarray]:
    """A thin floor slab under the container footprint (top face at z = 0)."""
    c = pack.container
    w = max(c.size[0], c.size[1]) * 1.08
    t = 0.02 * w
    if c.kind == "cylinder":
        k = 96
        a = np.linspace(0, 2 * np.pi, k, endpoint=False)
        ring = np.column_stack([np.cos(a), np.sin(a)]) * (w / 2)
        v = np.vstack([np.column_stack([ring, np.zeros(k)]), np.column_stack([ring, np.full(k, -t)]),
                       [[0, 0, 0], [0, 0, -t]]])
        i, j = np.arange(k), (np.arange(k) + 1) % k
        top = np.column_stack([np.full(k, 2 * k), i, j])
        bottom = np.column_stack([np.full(k, 2 * k + 1), k + j, k + i])
        side = np.vstack([np.column_stack([i, k + i, k + j]), np.column_stack([i, k + j, j])])
        return v, np.vstack([top, bottom, side])
    hx, hy = c.size[0] * 1.08 / 2, c.size[1] * 1.08 / 2
    v = np.array([[x, y, z] for z in (0.0, -t) for y in (-hy, hy) for x in (-hx, hx)])
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def _pack_mesh(pack, colors: np.ndarray, grains: np.ndarray, floor: bool) -> _Mesh:
    """All grains' surfaces in the world frame, plus the floor."""
    rot = pack.rotation_matrices()
    sid = np.asarray(pack.shape_id, int)
    scale = np.asarray(pack.scale, float)
    pos = np.asarray(pack.position, float)
    verts, faces, normals, cols, owner = [], [], [], [], []
    base = 0
    for k in np.unique(sid[grains]):
        rows = grains[sid[grains] == k]
        s = pack.shapes[k]
        v = np.asarray(s.vertices, float)
        f = np.asarray(s.faces, np.int64)
        cn = _corner_normals(v, f)                                        # unit frame
        w = np.einsum("nij,vj->nvi", rot[rows], v) * scale[rows, None, None] + pos[rows, None, :]
        verts.append(w.reshape(-1, 3))
        faces.append((f[None] + (base + len(v) * np.arange(len(rows)))[:, None, None]).reshape(-1, 3))
        normals.append(np.einsum("nij,fcj->nfci", rot[rows], cn).reshape(-1, 3, 3))
        cols.append(np.repeat(colors[rows], len(f), axis=0))
        owner.append(np.repeat(rows, len(f)))
        base += len(v) * len(rows)
    cull = [np.ones(sum(len(o) for o in owner), bool)]
    if floor:
        v, f = _floor(pack)
        verts.append(v)
        faces.append(f + base)
        normals.append(_corner_normals(v, f, crease_deg=10.0))
        cols.append(np.tile(FLOOR_COLOR, (len(f), 1)))
        owner.append(np.full(len(f), -1))
        cull.append(np.ones(len(f), bool))
    cols = np.vstack(cols)
    return _Mesh(np.vstack(verts), np.vstack(faces), np.vstack(normals).astype(np.float32),
                 np.repeat(cols[:, None, :], 3, axis=1).astype(np.float32), np.concatenate(owner),
                 np.concatenate(cull))


# -- camera ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Camera:
    eye: np.ndarray
    forward: np.ndarray
    right: np.ndarray
    up: np.ndarray
    lookat: np.ndarray
    distance: float
    fovy: float


def _basis(view: View) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    az, el = math.radians(view.azimuth), math.radians(view.elevation)
    f = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    r = np.cross(f, [0.0, 0.0, 1.0])
    r /= np.linalg.norm(r)
    return f, r, np.cross(r, f)


def _camera(view: View, points: np.ndarray, aspect: float) -> _Camera:
    """Place the camera; with ``distance=None`` fit ``points`` (k, 3) in the frame."""
    f, r, u = _basis(view)
    lo, hi = points.min(axis=0), points.max(axis=0)
    look = np.asarray(view.lookat, float) if view.lookat is not None else (lo + hi) / 2
    ty = math.tan(math.radians(view.fovy) / 2) / view.margin
    tx = ty * aspect
    dist = view.distance
    if dist is None:
        for _ in range(3):          # fit the distance, then centre the projection; repeat
            p = points - look
            a, b, c = p @ r, p @ u, p @ f
            dist = float(np.max(np.maximum(np.abs(a) / tx, np.abs(b) / ty) - c))
            if view.lookat is not None:
                break
            z = c + dist
            sa, sb = a / z, b / z
            look = look + r * (sa.max() + sa.min()) / 2 * dist + u * (sb.max() + sb.min()) / 2 * dist
        p = points - look
        a, b, c = p @ r, p @ u, p @ f
        dist = float(np.max(np.maximum(np.abs(a) / tx, np.abs(b) / ty) - c))
    return _Camera(look - dist * f, f, r, u, look, float(dist), view.fovy)


def _scene_points(pack, grains: np.ndarray, floor: bool) -> np.ndarray:
    pos = np.asarray(pack.position, float)[grains]
    rad = pack.bounding_radius()[grains][:, None]
    pts = [pos - rad, pos + rad]
    if floor:
        pts.append(_floor(pack)[0])
    pts = np.vstack(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    return corners


def _check_size(width, height) -> None:
    for name, v in (("width", width), ("height", height)):
        if not (isinstance(v, (int, np.integer)) and not isinstance(v, bool) and 16 <= v <= 8192):
            raise ValueError(f"{name} = {v!r}: must be an integer number of pixels in [16, 8192]")
