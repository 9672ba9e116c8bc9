"""The software renderer: a numpy z-buffer triangle rasterizer (no OpenGL, no matplotlib).

Back-face culling, perspective-correct smooth normals, two lights, a depth-darkening
ambient-occlusion term, silhouette lines and supersampling. About 2 s for 300 grains and 10 s
for 1000 grains at 800 x 600 on a 2-core machine.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .png import _to_uint8, write_png
from .scene import BACKGROUND, _Camera, _camera, _check_size, _corner_normals, _Mesh, as_view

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
