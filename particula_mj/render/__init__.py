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

Modules: :mod:`.scene` (views, colours, the pack mesh, the camera), :mod:`.raster` (the
software renderer), :mod:`.gl` (MuJoCo's), :mod:`.png` (the PNG encoder), :mod:`.draw`
(:func:`render_pack`) and :mod:`.cli` (``particula-mj render``). The names below load on
first use.
"""

from .._lazy import lazy_exports

_EXPORTS = {
    **dict.fromkeys(("COLOR_BY", "BACKENDS", "VIEWS", "PALETTE", "View", "as_view", "colormap", "grain_colors"),
                    ".scene"),
    "render_mesh": ".raster", "opengl_platform": ".gl", "write_png": ".png",
    **dict.fromkeys(("render_pack", "choose_backend"), ".draw"),
    **dict.fromkeys(("add_render_parser", "cmd_render"), ".cli"),
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
__all__ = list(_EXPORTS)
