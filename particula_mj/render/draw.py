"""Draw a pack: :func:`render_pack` with the backend :func:`choose_backend` picks."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .gl import _mujoco, opengl_platform
from .png import write_png
from .raster import _software
from .scene import BACKENDS, _camera, _check_size, _pack_mesh, _scene_points, as_view, grain_colors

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
    from ..pack import Pack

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
