"""Pictures of packs and grains: MuJoCo's offscreen renderer, or a numpy software rasterizer.

:func:`render_pack` draws a pack's grains (full-resolution surfaces, world frame) on the
container floor, coloured by size, group or layer, and returns an RGB image; with ``path``
it also writes a PNG. Two backends draw the same scene through the same camera:

* ``'mujoco'``: MuJoCo's OpenGL renderer (``mjr_render``) on an offscreen context, EGL
  first, then OSMesa, then GLFW; shadows and multisampling come from MuJoCo. Needs an
  OpenGL library (e.g. Mesa's ``libEGL``) and PyOpenGL.
* ``'software'``: a z-buffer triangle rasterizer written with numpy (no OpenGL, no
  matplotlib): back-face culling, perspective-correct smooth normals, two lights, a
  depth-darkening ambient-occlusion term, silhouette lines and supersampling. About 2 s
  for 300 grains and 10 s for 1000 grains at 800 x 600 on a 2-core machine.

``backend='auto'`` (the default) uses MuJoCo when an OpenGL context can be made (probed
once per process in a child process, so a broken driver cannot crash the caller), else
the software rasterizer; the environment variable ``PARTICULA_MJ_RENDER`` (``mujoco`` or
``software``) overrides the choice.

The camera follows MuJoCo's free camera: it looks at ``lookat`` from ``distance`` along
the direction set by ``azimuth`` (degrees about +z, from +x) and ``elevation`` (degrees,
negative looks down); ``distance=None`` fits the scene in the frame.
"""

from __future__ import annotations

import math
import os
import struct
import subprocess
import sys
import zlib
from dataclasses import dataclass, replace
from pathlib import Path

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
    from .grains.metrics import vertex_normals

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


# -- software rasterizer ---------------------------------------------------------------------

_FRAGMENT_BUDGET = 2_000_000
_KEY_SHIFT = 31


def _rasterize(mesh: _Mesh, cam: _Camera, width: int, height: int) -> dict:
    """Z-buffer of the triangles: per pixel the nearest triangle (or -1) and its depth."""
    rel = mesh.vertices - cam.eye
    xc, yc, zc = rel @ cam.right, rel @ cam.up, rel @ cam.forward
    focal = (height / 2) / math.tan(math.radians(cam.fovy) / 2)
    near = 1e-6 * cam.distance
    with np.errstate(divide="ignore", invalid="ignore"):
        sx = width / 2 + focal * xc / zc
        sy = height / 2 - focal * yc / zc
    f = mesh.faces
    v0, v1, v2 = (mesh.vertices[f[:, k]] for k in range(3))
    fn = np.cross(v1 - v0, v2 - v0)
    front = np.einsum("ij,ij->i", fn, v0 - cam.eye) < 0
    keep = (zc[f] > near).all(axis=1) & (front | ~mesh.cull)
    X, Y = sx[f], sy[f]
    x0 = np.ceil(X.min(axis=1) - 0.5)
    x1 = np.floor(X.max(axis=1) - 0.5)
    y0 = np.ceil(Y.min(axis=1) - 0.5)
    y1 = np.floor(Y.max(axis=1) - 0.5)
    with np.errstate(invalid="ignore"):
        keep &= (x1 >= np.maximum(x0, 0)) & (y1 >= np.maximum(y0, 0)) & (x0 < width) & (y0 < height)
    tri = np.flatnonzero(keep)
    if len(tri) == 0:                          # nothing in front of the camera
        return {"face": np.full((height, width), -1, np.int64), "sx": sx, "sy": sy, "zc": zc}
    x0, x1 = np.clip(x0[tri], 0, width - 1).astype(np.int64), np.clip(x1[tri], 0, width - 1).astype(np.int64)
    y0, y1 = np.clip(y0[tri], 0, height - 1).astype(np.int64), np.clip(y1[tri], 0, height - 1).astype(np.int64)
    X, Y = X[tri], Y[tri]
    invz = 1.0 / zc[f[tri]]
    iz_lo, iz_hi = invz.min(), invz.max()
    scale = (2 ** 30 - 1) / max(iz_hi - iz_lo, 1e-300)
    zbuf = np.full(width * height, np.iinfo(np.int64).max, np.int64)
    # group triangles by their bounding-box size (powers of two) and test pixel grids
    bw = np.maximum(1, 2 ** np.ceil(np.log2(x1 - x0 + 1)).astype(np.int64))
    bh = np.maximum(1, 2 ** np.ceil(np.log2(y1 - y0 + 1)).astype(np.int64))
    bucket = bw * (1 << 20) + bh
    order = np.argsort(bucket, kind="stable")
    starts = np.flatnonzero(np.r_[True, bucket[order][1:] != bucket[order][:-1]])
    ends = np.r_[starts[1:], len(order)]
    for s0, s1 in zip(starts, ends):
        if s0 == s1:
            continue
        w_, h_ = int(bw[order[s0]]), int(bh[order[s0]])
        gx, gy = np.meshgrid(np.arange(w_), np.arange(h_))
        gx, gy = gx.ravel(), gy.ravel()
        step = max(1, _FRAGMENT_BUDGET // (w_ * h_))
        for c0 in range(s0, s1, step):
            idx = order[c0:min(c0 + step, s1)]
            px = x0[idx, None] + gx[None, :]
            py = y0[idx, None] + gy[None, :]
            cx, cy = px + 0.5, py + 0.5
            Xa, Ya = X[idx], Y[idx]
            area = (Xa[:, 1] - Xa[:, 0]) * (Ya[:, 2] - Ya[:, 0]) - (Xa[:, 2] - Xa[:, 0]) * (Ya[:, 1] - Ya[:, 0])
            ok = np.abs(area) > 1e-12
            inv = np.where(ok, 1.0 / np.where(ok, area, 1.0), 0.0)[:, None]
            b0 = ((Xa[:, 1, None] - cx) * (Ya[:, 2, None] - cy) - (Xa[:, 2, None] - cx) * (Ya[:, 1, None] - cy)) * inv
            b1 = ((Xa[:, 2, None] - cx) * (Ya[:, 0, None] - cy) - (Xa[:, 0, None] - cx) * (Ya[:, 2, None] - cy)) * inv
            b2 = 1.0 - b0 - b1
            eps = -1e-7
            inside = (b0 >= eps) & (b1 >= eps) & (b2 >= eps) & (px <= x1[idx, None]) & (py <= y1[idx, None])
            inside &= ok[:, None]
            if not inside.any():
                continue
            iz = b0 * invz[idx, 0, None] + b1 * invz[idx, 1, None] + b2 * invz[idx, 2, None]
            q = ((iz_hi - iz) * scale).astype(np.int64)             # 0 = nearest
            key = (q << _KEY_SHIFT) | np.broadcast_to(idx[:, None], q.shape)
            np.minimum.at(zbuf, (py * width + px)[inside], key[inside])
    hit = zbuf != np.iinfo(np.int64).max
    local = np.where(hit, zbuf & ((1 << _KEY_SHIFT) - 1), -1)
    face = np.where(hit, tri[np.where(hit, local, 0)], -1)
    return {"face": face.reshape(height, width), "sx": sx, "sy": sy, "zc": zc}


def _shade(mesh: _Mesh, cam: _Camera, raster: dict, width: int, height: int,
           ambient_occlusion: bool = True, outlines: bool = True) -> np.ndarray:
    """Colour the z-buffer: Lambert + specular with two camera-fixed lights, AO, outlines."""
    face = raster["face"]
    img = np.empty((height, width, 3), np.float32)
    img[:] = BACKGROUND
    fy, fx = np.nonzero(face >= 0)
    fid = face[fy, fx]
    if len(fid) == 0:
        return img
    tri = mesh.faces[fid]
    X, Y, Z = raster["sx"][tri], raster["sy"][tri], raster["zc"][tri]
    cx, cy = fx + 0.5, fy + 0.5
    area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    area = np.where(np.abs(area) > 1e-12, area, 1e-12)
    b0 = ((X[:, 1] - cx) * (Y[:, 2] - cy) - (X[:, 2] - cx) * (Y[:, 1] - cy)) / area
    b1 = ((X[:, 2] - cx) * (Y[:, 0] - cy) - (X[:, 0] - cx) * (Y[:, 2] - cy)) / area
    b = np.clip(np.column_stack([b0, b1, 1 - b0 - b1]), 0, 1) / Z           # perspective-correct
    depth = 1.0 / b.sum(axis=1)
    b *= depth[:, None]
    n = np.einsum("pk,pkc->pc", b, mesh.corner_normals[fid])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    col = np.einsum("pk,pkc->pc", b, mesh.corner_colors[fid])
    to_eye = -cam.forward
    flip = n @ to_eye < 0                      # two-sided lighting for open surfaces
    n[flip] *= -1
    key = -cam.forward + 0.55 * cam.up - 0.45 * cam.right
    fill = -cam.forward - 0.2 * cam.up + 0.8 * cam.right
    key, fill = key / np.linalg.norm(key), fill / np.linalg.norm(fill)
    diffuse = 0.72 * np.clip(n @ key, 0, 1) + 0.22 * np.clip(n @ fill, 0, 1)
    half = key + to_eye
    half /= np.linalg.norm(half)
    spec = 0.18 * np.clip(n @ half, 0, 1) ** 40
    light = 0.30 + diffuse
    if ambient_occlusion:
        light = light * _occlusion(fy, fx, depth, raster["face"].shape, cam)
    rgb = np.clip(col * light[:, None] + spec[:, None], 0, 1)
    if outlines:
        owner = np.full(face.shape, -2, np.int64)
        owner[fy, fx] = mesh.owner[fid]
        zbuf = np.full(face.shape, np.inf)
        zbuf[fy, fx] = depth
        edge = np.zeros(face.shape, bool)
        for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            o2 = np.roll(owner, (dy, dx), axis=(0, 1))
            z2 = np.roll(zbuf, (dy, dx), axis=(0, 1))
            edge |= (o2 != owner) & (z2 > zbuf + 1e-3 * cam.distance)
        e = edge[fy, fx] & (mesh.owner[fid] >= 0)
        rgb[e] *= 0.45
    img[fy, fx] = rgb
    return img


def _occlusion(fy, fx, depth, shape, cam: _Camera) -> np.ndarray:
    """Depth darkening (Luft et al. 2006): pixels behind their blurred neighbourhood get darker.

    The blur runs on a 4x coarser grid (normalised convolution over the covered pixels)."""
    from scipy.ndimage import gaussian_filter, map_coordinates

    h, w = shape
    k = 4
    hc, wc = -(-h // k), -(-w // k)
    d = np.zeros(hc * wc)
    m = np.zeros(hc * wc)
    cell = (fy // k) * wc + fx // k
    np.add.at(d, cell, depth)
    np.add.at(m, cell, 1.0)
    sigma = max(0.5, 0.012 * max(h, w) / k)
    blurred = gaussian_filter(d.reshape(hc, wc), sigma) / np.maximum(gaussian_filter(m.reshape(hc, wc), sigma), 1e-9)
    at = map_coordinates(blurred, [(fy + 0.5) / k - 0.5, (fx + 0.5) / k - 0.5], order=1, mode="nearest")
    behind = np.clip((depth - at) / (0.01 * cam.distance), 0, None)
    return 1.0 - 0.55 * (1 - np.exp(-behind))


def _downsample(img: np.ndarray, s: int) -> np.ndarray:
    if s == 1:
        return img
    h, w, c = img.shape
    return img.reshape(h // s, s, w // s, s, c).mean(axis=(1, 3))


def _to_uint8(img: np.ndarray) -> np.ndarray:
    return np.clip(np.round(img * 255), 0, 255).astype(np.uint8)


def _software(mesh: _Mesh, cam: _Camera, width: int, height: int, supersample: int) -> np.ndarray:
    s = int(supersample)
    raster = _rasterize(mesh, cam, width * s, height * s)
    return _to_uint8(_downsample(_shade(mesh, cam, raster, width * s, height * s), s))


def render_mesh(vertices, faces, vertex_colors=None, face_colors=None, width: int = 400, height: int = 400,
                view="iso", path: str | Path | None = None, supersample: int = 2,
                color=(0.78, 0.66, 0.48), crease_angle: float = 35.0) -> np.ndarray:
    """Draw one closed triangle mesh with the software rasterizer (e.g. a grain coloured by
    its per-vertex mean curvature).

    Args:
        vertices: (v, 3) float, m.
        faces: (f, 3) int, outward-oriented triangles.
        vertex_colors: (v, 3) float RGB in [0, 1], interpolated across faces.
        face_colors: (f, 3) float RGB in [0, 1] (used when ``vertex_colors`` is None).
        width, height: image size, pixels.
        view: a name in :data:`VIEWS`, a :class:`View` or a dict of its fields.
        path: also write the image as PNG here.
        supersample: samples per pixel along each axis (anti-aliasing).
        color: RGB used when no colours are given.
        crease_angle: degrees; corners whose smooth normal is farther than this from the
            face normal are shaded flat (0: flat facets everywhere, 180: smooth everywhere).

    Returns:
        (height, width, 3) uint8 RGB image.
    """
    v = np.asarray(vertices, float)
    f = np.asarray(faces, np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"vertices {v.shape} and faces {f.shape}: must be (v, 3) and (f, 3), f > 0")
    if vertex_colors is not None:
        cc = np.asarray(vertex_colors, float)[f]
    elif face_colors is not None:
        cc = np.repeat(np.asarray(face_colors, float)[:, None, :], 3, axis=1)
    else:
        cc = np.tile(np.asarray(color, float), (len(f), 3, 1))
    mesh = _Mesh(v, f, _corner_normals(v, f, crease_angle).astype(np.float32), cc.astype(np.float32),
                 np.zeros(len(f), np.int64), np.ones(len(f), bool))
    _check_size(width, height)
    cam = _camera(as_view(view), v, width / height)
    img = _software(mesh, cam, width, height, supersample)
    if path is not None:
        write_png(path, img)
    return img


# -- MuJoCo backend --------------------------------------------------------------------------

_GL_PROBE: dict[str, str | None] = {}

_PROBE = """
import mujoco
from particula_mj.render import _gl_context
ctx, name = _gl_context(16, 16)
m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="1"/></worldbody></mujoco>')
mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150)
print(name)
"""


def _gl_context(width: int, height: int):
    """An offscreen OpenGL context (EGL, OSMesa, then GLFW), made current: (context, name)."""
    errors = []
    for name in ("egl", "osmesa", "glfw"):
        try:
            if name == "egl":
                from mujoco.egl import GLContext
            elif name == "osmesa":
                from mujoco.osmesa import GLContext
            else:
                from mujoco.glfw import GLContext
            ctx = GLContext(width, height)
            ctx.make_current()
            return ctx, name
        except Exception as exc:  # noqa: BLE001 - any failure means "try the next platform"
            errors.append(f"{name}: {type(exc).__name__}: {exc}")
    raise RuntimeError("no OpenGL context could be made (" + "; ".join(errors) + ")")


def opengl_platform() -> str | None:
    """The OpenGL platform MuJoCo can render with here ('egl', 'osmesa', 'glfw') or None.

    Probed once per process in a child process (a few seconds), so that a broken driver
    cannot crash the caller."""
    if "platform" not in _GL_PROBE:
        try:
            out = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=120)
            lines = out.stdout.strip().splitlines()
            _GL_PROBE["platform"] = lines[-1] if out.returncode == 0 and lines else None
        except (OSError, subprocess.SubprocessError):
            _GL_PROBE["platform"] = None
    return _GL_PROBE["platform"]


def _mujoco_model(pack, colors: np.ndarray, grains: np.ndarray, floor: bool, size: int):
    import mujoco

    s = mujoco.MjSpec()
    s.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    s.visual.global_.offwidth = size
    s.visual.global_.offheight = size
    s.visual.quality.shadowsize = 4096
    s.visual.quality.offsamples = 8
    s.visual.headlight.ambient = [0.25, 0.25, 0.25]
    s.visual.headlight.diffuse = [0.45, 0.45, 0.45]
    s.visual.headlight.specular = [0.05, 0.05, 0.05]
    s.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX, builtin=mujoco.mjtBuiltin.mjBUILTIN_FLAT,
                  rgb1=list(BACKGROUND), rgb2=list(BACKGROUND), width=16, height=16)
    s.add_material(name="grain", specular=0.25, shininess=0.3, reflectance=0.0)
    extent = float(np.ptp(_scene_points(pack, grains, floor), axis=0).max())
    s.worldbody.add_light(pos=[-0.6 * extent, -0.9 * extent, 2.5 * extent], dir=[0.25, 0.35, -1.0],
                          diffuse=[0.65, 0.65, 0.65], specular=[0.15, 0.15, 0.15], castshadow=True,
                          type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    if floor:
        c = pack.container
        t = 0.02 * max(c.size[:2]) * 1.08
        if c.kind == "cylinder":
            s.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[c.size[0] * 1.08 / 2, t / 2, 0],
                                 pos=[0, 0, -t / 2], rgba=[*FLOOR_COLOR, 1], contype=0, conaffinity=0)
        else:
            s.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, pos=[0, 0, -t / 2], rgba=[*FLOOR_COLOR, 1],
                                 size=[c.size[0] * 1.08 / 2, c.size[1] * 1.08 / 2, t / 2], contype=0, conaffinity=0)
    for i in grains:
        shape = pack.shapes[pack.shape_id[i]]
        mesh = s.add_mesh(name=f"g{i}", uservert=(np.asarray(shape.vertices) * pack.scale[i]).ravel().tolist(),
                          userface=np.asarray(shape.faces).ravel().tolist())
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        s.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"g{i}", pos=pack.position[i].tolist(),
                             quat=pack.quaternion[i].tolist(), rgba=[*colors[i], 1.0], material="grain",
                             contype=0, conaffinity=0)
    model = s.compile()
    model.stat.extent = extent
    return model


def _mujoco(pack, colors, grains, floor, cam: _Camera, width: int, height: int) -> np.ndarray:
    import mujoco

    model = _mujoco_model(pack, colors, grains, floor, max(width, height))
    model.vis.global_.fovy = cam.fovy
    model.vis.map.znear = max(1e-4, 0.2 * cam.distance / model.stat.extent * 0.05)
    model.vis.map.zfar = 10.0 * cam.distance / model.stat.extent + 10.0
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ctx, _ = _gl_context(width, height)
    try:
        con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
        scene = mujoco.MjvScene(model, maxgeom=len(grains) + 16)
        scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = True
        mcam = mujoco.MjvCamera()
        mcam.type = mujoco.mjtCamera.mjCAMERA_FREE
        mcam.lookat[:] = cam.lookat
        mcam.distance = cam.distance
        f = cam.forward
        mcam.azimuth = math.degrees(math.atan2(f[1], f[0]))
        mcam.elevation = math.degrees(math.asin(np.clip(f[2], -1, 1)))
        mujoco.mjv_updateScene(model, data, mujoco.MjvOption(), None, mcam, mujoco.mjtCatBit.mjCAT_ALL, scene)
        rect = mujoco.MjrRect(0, 0, width, height)
        mujoco.mjr_render(rect, scene, con)
        img = np.empty((height, width, 3), np.uint8)
        mujoco.mjr_readPixels(img, None, rect, con)
        con.free()
    finally:
        ctx.free()
    return np.flipud(img).copy()


# -- public ----------------------------------------------------------------------------------

def _check_size(width, height) -> None:
    for name, v in (("width", width), ("height", height)):
        if not (isinstance(v, (int, np.integer)) and not isinstance(v, bool) and 16 <= v <= 8192):
            raise ValueError(f"{name} = {v!r}: must be an integer number of pixels in [16, 8192]")


def choose_backend(backend: str = "auto") -> str:
    """The backend :func:`render_pack` would use: 'mujoco' or 'software'.

    Raises:
        ValueError: ``backend`` is not one of :data:`BACKENDS`, or the environment variable
            ``PARTICULA_MJ_RENDER`` names something else.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend = {backend!r}: must be one of {', '.join(map(repr, BACKENDS))}")
    if backend == "auto":
        env = os.environ.get("PARTICULA_MJ_RENDER", "").strip().lower()
        if env:
            if env not in ("mujoco", "software"):
                raise ValueError(f"PARTICULA_MJ_RENDER = {env!r}: must be 'mujoco' or 'software'")
            return env
        return "mujoco" if opengl_platform() else "software"
    return backend


def render_pack(pack, path: str | Path | None = None, color_by="size", width: int = 800, height: int = 600,
                view="iso", backend: str = "auto", floor: bool = True, include_inactive: bool = True,
                grains=None, supersample: int = 2) -> np.ndarray:
    """Draw a pack's grains, coloured by size, group or layer.

    Args:
        pack: a :class:`~particula_mj.pack.Pack` (or a path to a pack file).
        path: also write the image as PNG here.
        color_by: 'size' (equivalent diameter, viridis), 'group' or 'layer', or per-grain
            values / RGB colours (see :func:`grain_colors`, which also gives the legend).
        width, height: image size, pixels.
        view: a name in :data:`VIEWS` ('iso', 'front', 'side', 'top'), a :class:`View`, or
            a dict of View fields.
        backend: 'auto', 'mujoco' (OpenGL) or 'software' (see the module docstring).
        floor: draw the container floor.
        include_inactive: also draw grains of layers that disappeared.
        grains: draw only these grains: indices, or an (n,) bool mask (e.g. a cut-away);
            the camera is fitted to them.
        supersample: software backend: samples per pixel along each axis.

    Returns:
        (height, width, 3) uint8 RGB image.

    Raises:
        ValueError: a bad argument (names it and what is allowed).
        RuntimeError: ``backend='mujoco'`` and no OpenGL context could be made.
    """
    from .pack import Pack

    if isinstance(pack, (str, Path)):
        pack = Pack.load(pack)
    _check_size(width, height)
    if not (isinstance(supersample, (int, np.integer)) and 1 <= supersample <= 4):
        raise ValueError(f"supersample = {supersample!r}: must be an integer in [1, 4]")
    colors, _ = grain_colors(pack, color_by)
    view = as_view(view)
    which = choose_backend(backend)
    keep = np.ones(pack.n, bool) if include_inactive else np.asarray(pack.active, bool).copy()
    if grains is not None:
        sel = np.asarray(grains)
        if sel.dtype == bool:
            if sel.shape != (pack.n,):
                raise ValueError(f"grains: a mask must have shape ({pack.n},), got {sel.shape}")
            keep &= sel
        else:
            if sel.size and (not np.issubdtype(sel.dtype, np.integer) or sel.min() < 0 or sel.max() >= pack.n):
                raise ValueError(f"grains: indices must be integers in [0, {pack.n})")
            mask = np.zeros(pack.n, bool)
            mask[sel.astype(int)] = True
            keep &= mask
    grains = np.flatnonzero(keep)
    if len(grains) == 0:
        raise ValueError("the pack has no grains to draw")
    cam = _camera(view, _scene_points(pack, grains, floor), width / height)
    if which == "mujoco":
        img = _mujoco(pack, colors, grains, floor, cam, width, height)
    else:
        img = _software(_pack_mesh(pack, colors, grains, floor), cam, width, height, supersample)
    if path is not None:
        write_png(path, img)
    return img


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB(A) uint8 image as PNG (zlib, per-row adaptive filters; no extra packages).

    Args:
        path: output file.
        image: (h, w, 3) or (h, w, 4) uint8 (float images in [0, 1] are converted).

    Returns:
        The path written.
    """
    img = np.asarray(image)
    if img.dtype != np.uint8:
        img = _to_uint8(np.asarray(img, float))
    if img.ndim != 3 or img.shape[2] not in (3, 4):
        raise ValueError(f"image shape {img.shape}: must be (h, w, 3) or (h, w, 4)")
    h, w, c = img.shape
    raw = img.reshape(h, w * c).astype(np.int16)
    left = np.zeros_like(raw)
    left[:, c:] = raw[:, :-c]
    up = np.zeros_like(raw)
    up[1:] = raw[:-1]
    upleft = np.zeros_like(raw)
    upleft[1:, c:] = raw[:-1, :-c]
    p = left + up - upleft
    pa, pb, pc = np.abs(p - left), np.abs(p - up), np.abs(p - upleft)
    paeth = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, upleft))
    cands = np.stack([raw, raw - left, raw - up, raw - (left + up) // 2, raw - paeth]) % 256
    cost = np.abs(cands.astype(np.int8).astype(np.int32)).sum(axis=2)        # (5, h)
    best = cost.argmin(axis=0)
    rows = cands[best, np.arange(h)].astype(np.uint8)
    data = np.column_stack([best.astype(np.uint8), rows]).tobytes()

    def chunk(tag: bytes, payload: bytes) -> bytes:
        return struct.pack(">I", len(payload)) + tag + payload + struct.pack(">I", zlib.crc32(tag + payload))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2 if c == 3 else 6, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b""))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(png)
    return path


# -- CLI -------------------------------------------------------------------------------------

def add_render_parser(sub) -> None:
    """The ``particula-mj render`` subcommand."""
    p = sub.add_parser("render", help="draw a pack to a PNG image",
                       description="Draw a pack file's grains on the container floor (MuJoCo's OpenGL renderer "
                                   "where available, else a software rasterizer) and write a PNG.")
    p.add_argument("pack", help="pack file (.h5) written by 'particula-mj run'")
    p.add_argument("--out", default="pack.png", help="PNG output (default pack.png)")
    p.add_argument("--color-by", dest="color_by", choices=COLOR_BY, default="size",
                   help="colour grains by size (equivalent diameter), group or layer (default size)")
    p.add_argument("--width", type=int, default=800, help="pixels (default 800)")
    p.add_argument("--height", type=int, default=600, help="pixels (default 600)")
    p.add_argument("--view", choices=tuple(VIEWS), default="iso", help="camera direction (default iso)")
    p.add_argument("--azimuth", type=float, help="degrees about z (overrides the view's)")
    p.add_argument("--elevation", type=float, help="degrees, negative looks down (overrides the view's)")
    p.add_argument("--backend", choices=BACKENDS, default="auto", help="renderer (default auto)")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(handler=cmd_render)


def cmd_render(args) -> int:
    """Handler of ``particula-mj render``."""
    from .pack import Pack

    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise ValueError(f"--out = '{args.out}': must end in .png")
    if not out.parent.exists():
        raise ValueError(f"--out = '{args.out}': folder {str(out.parent)!r} does not exist")
    view = as_view(args.view)
    if args.azimuth is not None:
        view = replace(view, azimuth=args.azimuth)
    if args.elevation is not None:
        view = replace(view, elevation=args.elevation)
    pack = Pack.load(args.pack)
    backend = choose_backend(args.backend)
    render_pack(pack, out, color_by=args.color_by, width=args.width, height=args.height, view=view,
                backend=backend)
    if not args.quiet:
        print(f"wrote {out} ({args.width} x {args.height}, {pack.n} grains, {backend} renderer)")
    return 0


__all__ = ["COLOR_BY", "BACKENDS", "VIEWS", "PALETTE", "View", "as_view", "colormap", "grain_colors",
           "render_pack", "render_mesh", "write_png", "choose_backend", "opengl_platform"]
