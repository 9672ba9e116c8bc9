"""The MuJoCo renderer: ``mjr_render`` on an offscreen OpenGL context (EGL, then OSMesa, then GLFW).

Shadows and multisampling come from MuJoCo. Needs an OpenGL library (e.g. Mesa's ``libEGL``)
and PyOpenGL; :func:`opengl_platform` probes once per process, in a child process, so a broken
driver cannot crash the caller.
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np

from .scene import BACKGROUND, FLOOR_COLOR, _Camera, _scene_points

_GL_PROBE: dict[str, str | None] = {}

_PROBE = """
import mujoco
from particula_mj.render.gl import _gl_context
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
