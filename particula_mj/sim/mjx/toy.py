"""A tiny MuJoCo scene (free spheres or convex meshes in a rectangular box) for the MJX tests
and benchmarks: a stand-in for the scene builder that needs only numpy and mujoco."""

from __future__ import annotations

from typing import Sequence

import mujoco
import numpy as np


def toy_sphere_box(radii: Sequence[float], half_extent: tuple[float, float] = (0.05, 0.05), *,
                   height: float = 0.2, walls: str = "plane", timestep: float = 0.004,
                   solver: str = "CG", iterations: int = 20, ls_iterations: int = 10,
                   solref: float = 0.02, friction: float = 0.5, density: float = 2650.0,
                   positions: np.ndarray | None = None, extra_grain_type: str | None = None,
                   meshes: Sequence[np.ndarray] | None = None) -> mujoco.MjModel:
    """Free spheres (or convex meshes) in a rectangular box: a stand-in for the scene builder
    in tests and benchmarks.

    The floor is the plane z = 0; the four walls are inward-facing planes (``walls='plane'``)
    or 1 cm thick boxes (``walls='box'``) at x = +-hx, y = +-hy.

    Args:
        radii: (n,) sphere radii, m.
        half_extent: (hx, hy) inner half sizes, m.
        height: wall height (box walls), m.
        walls: 'plane' or 'box'.
        timestep: s.
        solver: 'CG' or 'Newton'.
        iterations, ls_iterations: solver and line-search iterations.
        solref: contact time constant, s.
        friction: sliding friction of every geom.
        density: kg/m^3.
        positions: (n, 3) initial body positions; default a loose grid above the floor.
        extra_grain_type: add one more free grain of this geom type ('ellipsoid', 'cylinder',
            'box') for compatibility tests.
        meshes: convex grain shapes, each a (k, 3) vertex array (m, centred); grain i is
            ``meshes[i % len(meshes)]`` instead of a sphere (``radii`` then only sets the layout).

    Returns:
        The compiled model.
    """
    radii = np.asarray(radii, float)
    hx, hy = half_extent
    spec = mujoco.MjSpec()
    spec.option.timestep = timestep
    spec.option.solver = {"CG": mujoco.mjtSolver.mjSOL_CG, "Newton": mujoco.mjtSolver.mjSOL_NEWTON}[solver]
    spec.option.iterations = iterations
    spec.option.ls_iterations = ls_iterations
    wb = spec.worldbody
    fr = [friction, 0.005, 0.0001]
    wb.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[hx * 2, hy * 2, 0.1], friction=fr,
                solref=[solref, 1])
    for name, axis, sign, half in (("wall_px", 0, 1, hx), ("wall_nx", 0, -1, hx),
                                   ("wall_py", 1, 1, hy), ("wall_ny", 1, -1, hy)):
        if walls == "plane":
            pos = [0.0, 0.0, height / 2]
            pos[axis] = sign * half
            normal = np.zeros(3)
            normal[axis] = -sign
            quat = np.zeros(4)
            mujoco.mju_quatZ2Vec(quat, normal)
            wb.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[hx * 2, hy * 2, 0.1], pos=pos,
                        quat=quat, friction=fr, solref=[solref, 1])
        elif walls == "box":
            t = 0.005
            pos = [0.0, 0.0, height / 2]
            pos[axis] = sign * (half + t)
            size = [hx + 2 * t, hy + 2 * t, height / 2]
            size[axis] = t
            wb.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, size=size, pos=pos, friction=fr,
                        solref=[solref, 1])
        else:
            raise ValueError(f"walls = {walls!r}: must be 'plane' or 'box'")
    n = len(radii)
    if positions is None:
        c = 2.2 * radii.max() if n else 1.0
        nx = max(1, int(2 * hx // c))
        ny = max(1, int(2 * hy // c))
        k = np.arange(n)
        positions = np.stack([(k % nx - (nx - 1) / 2) * c, (k // nx % ny - (ny - 1) / 2) * c,
                              radii.max() * 1.5 + (k // (nx * ny)) * c], 1)
    for k, verts in enumerate(meshes or ()):
        spec.add_mesh(name=f"shape{k}", uservert=np.asarray(verts, float).ravel().tolist())
    for i, (r, p) in enumerate(zip(radii, np.asarray(positions, float))):
        b = wb.add_body(name=f"grain{i}", pos=p.tolist())
        b.add_freejoint()
        if meshes:
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"shape{i % len(meshes)}", density=density,
                       friction=fr, solref=[solref, 1])
        else:
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0], density=density, friction=fr,
                       solref=[solref, 1])
    if extra_grain_type is not None:
        t = {"ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
             "box": mujoco.mjtGeom.mjGEOM_BOX}[extra_grain_type]
        r = float(radii.mean()) if n else 0.01
        b = wb.add_body(name="odd_grain", pos=[0.0, 0.0, height])
        b.add_freejoint()
        b.add_geom(name="odd", type=t, size=[r, 0.7 * r, 0.5 * r], density=density, friction=fr)
    return spec.compile()
