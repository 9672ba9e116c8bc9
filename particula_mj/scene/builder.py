"""Scene building with mujoco.MjSpec: container, optional shaker and lid, grains.

Only what a scene calls for is compiled:

* no shaking -> the container is static world geometry (no body, joints or actuators);
  shaking -> a container body on slide (x, y, z) and/or hinge (x, y) joints driven by
  position actuators about its bottom centre;
* no lid -> no lid body; a lid -> one body on a vertical slide joint with one actuator
  (zero force while parked; at press time a force motor, and for a prescribed height a
  joint limit at that height, see sim.compaction);
* frictionless grains -> condim 1 contacts; cemented grains -> static geoms (no joint,
  welded to the world, or to the container when it shakes, so they never collide with the
  container or each other);
* grains not yet released are "parked": no collisions, gravity compensated, asleep.

Grain ``i`` is body ``grain{i}`` with a free joint ``grain{i}``; its geoms are
``grain{i}_{k}``. The container floor's top face is z = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ..container import CYLINDER_SEGMENTS, lid_area, slab_geom, wall_boxes
from ..pack import ContainerGeometry
from ..plan.population import Population
from ..plan.presets import SolverOptions, damping_ratio
from ..spec import Lid, Shaking

GEOM = mujoco.mjtGeom
_PRIMITIVE = {"sphere": GEOM.mjGEOM_SPHERE, "ellipsoid": GEOM.mjGEOM_ELLIPSOID,
              "box": GEOM.mjGEOM_BOX, "cylinder": GEOM.mjGEOM_CYLINDER}
LID_THICKNESS_FRACTION = 0.05
LID_GAP_FRACTION = 0.01


@dataclass(frozen=True)
class SceneLayout:
    """Derived geometry of the scene.

    Attributes:
        wall_height: simulated wall height (>= container height, room to drop grains), m.
        park_origin: (3,) where parked grains wait, m.
        park_spacing: distance between parked grains, m.
        lid_area: lid area, m^2 (0 without lid).
        lid_thickness: m.
        lid_park_height: z of the lid's lower face while parked, m.
    """

    wall_height: float
    park_origin: tuple[float, float, float]
    park_spacing: float
    lid_area: float
    lid_thickness: float
    lid_park_height: float


def scene_layout(pop: Population, drop_height: float, with_lid: bool) -> SceneLayout:
    c = pop.container
    d_max = float(2 * pop.radius.max())
    d_mean = float(pop.diameter.mean())
    wall_height = c.size[2] + (drop_height + 2.0) * max(d_max, d_mean)
    width = max(c.size[0], c.size[1])
    park = (2.0 * width + 10 * d_max, 0.0, wall_height + 10 * d_max)
    gap = LID_GAP_FRACTION * min(c.size[0], c.size[1])
    area = lid_area(c, gap)
    thick = LID_THICKNESS_FRACTION * min(c.size[0], c.size[1])
    return SceneLayout(wall_height, park, 1.2 * d_max, area if with_lid else 0.0, thick,
                       wall_height + 2 * d_max)


def new_scene(pop: Population, opts: SolverOptions, gravity: float, shaking: Shaking | None,
              lid: Lid | None, layout: SceneLayout) -> mujoco.MjSpec:
    """A scene with the container (static, or on a shaker when ``shaking`` is given) and,
    when ``lid`` is given, a parked lid. Grains are added with :func:`add_grains`."""
    s = mujoco.MjSpec()
    s.modelname = "particula_mj_pack"
    o = s.option
    o.timestep = opts.timestep
    o.gravity = [0.0, 0.0, -gravity]
    o.solver = {"Newton": mujoco.mjtSolver.mjSOL_NEWTON, "CG": mujoco.mjtSolver.mjSOL_CG,
                "PGS": mujoco.mjtSolver.mjSOL_PGS}[opts.solver]
    o.iterations = opts.iterations
    o.tolerance = opts.tolerance
    o.cone = mujoco.mjtCone.mjCONE_ELLIPTIC if opts.cone == "elliptic" else mujoco.mjtCone.mjCONE_PYRAMIDAL
    o.impratio = opts.impratio
    o.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    if opts.sleep:
        o.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
        o.sleep_tolerance = opts.sleep_tolerance
    s.compiler.degree = False
    # MuJoCo's arena (contacts, constraints) must hold a whole pile: ~64 KiB per grain
    s.memory = max(64 << 20, pop.n * (64 << 10))
    _add_container(s, pop.container, layout, opts, shaking)
    if lid is not None:
        _add_lid(s, pop.container, layout, opts, lid, gravity)
    return s


def _wall_geoms(c: ContainerGeometry, height: float):
    """(type, size, pos, quat) of the floor and walls of container ``c``."""
    t = c.wall_thickness
    x, y = c.size[0] / 2, c.size[1] / 2
    out = [(GEOM.mjGEOM_BOX, (x + t, y + t, t / 2), (0, 0, -t / 2), (1, 0, 0, 0))]
    return out + [(GEOM.mjGEOM_BOX, size, pos, quat) for size, pos, quat in wall_boxes(c, height, CYLINDER_SEGMENTS)]


def _add_container(s: mujoco.MjSpec, c: ContainerGeometry, layout: SceneLayout, opts: SolverOptions,
                   shaking: Shaking | None) -> None:
    parent = s.worldbody
    if shaking is not None:
        parent = s.worldbody.add_body(name="container", pos=[0, 0, 0])
        parent.gravcomp = 1.0
        # an actuated tree never sleeps by default, and keeps every grain it touches awake;
        # allowed, the resting container and pack sleep (the shaker turns sleeping off)
        parent.sleep = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        axes = []
        if shaking.translational:
            axes += [("container_x", mujoco.mjtJoint.mjJNT_SLIDE, (1, 0, 0)),
                     ("container_y", mujoco.mjtJoint.mjJNT_SLIDE, (0, 1, 0)),
                     ("container_z", mujoco.mjtJoint.mjJNT_SLIDE, (0, 0, 1))]
        if shaking.rotational:
            axes += [("container_rx", mujoco.mjtJoint.mjJNT_HINGE, (1, 0, 0)),
                     ("container_ry", mujoco.mjtJoint.mjJNT_HINGE, (0, 1, 0))]
        for name, jtype, axis in axes:
            parent.add_joint(name=name, type=jtype, axis=list(axis), pos=[0, 0, 0])
    friction = c.friction
    for k, (gtype, size, pos, quat) in enumerate(_wall_geoms(c, layout.wall_height)):
        g = parent.add_geom(name=f"wall{k}", type=gtype, size=list(size), pos=list(pos), quat=list(quat),
                            friction=[friction, 0.005, 0.0001], condim=1 if friction == 0 else 3,
                            solref=[opts.solref_timeconst, 1.0], solimp=list(opts.solimp) + [0.5, 2.0],
                            rgba=[0.6, 0.6, 0.65, 0.3])
        if shaking is not None:
            g.density = 5000.0


def add_shaker_actuators(s: mujoco.MjSpec, kp: float | dict[str, float], kv: float | dict[str, float],
                         act_range: dict[str, float] | None = None) -> None:
    """Position servos on every container joint (called by the shaking protocol).

    Each servo has integrator dynamics: its ctrl is the target's velocity (m/s or rad/s)
    and its activation the target position, which MuJoCo therefore ramps linearly at every
    step between the random targets the shaker sets; the force is
    ``kp (act - q) - kv qdot``.

    Args:
        s: the scene (with a 'container' body).
        kp, kv: stiffness (N/m or N m/rad) and damping (N s/m or N m s/rad), one value for
            every joint or one per joint name.
        act_range: per joint name, the largest allowed |target| (m or rad); None: unlimited.
    """
    for j in s.joints:
        if j.name.startswith("container_"):
            p = kp[j.name] if isinstance(kp, dict) else kp
            v = kv[j.name] if isinstance(kv, dict) else kv
            a = s.add_actuator(name=f"act_{j.name}", target=j.name, trntype=mujoco.mjtTrn.mjTRN_JOINT,
                               dyntype=mujoco.mjtDyn.mjDYN_INTEGRATOR,
                               gainprm=[p] + [0] * 9, biasprm=[0, -p, -v] + [0] * 7,
                               biastype=mujoco.mjtBias.mjBIAS_AFFINE)
            if act_range is not None and j.name in act_range:
                a.actlimited = mujoco.mjtLimited.mjLIMITED_TRUE
                a.actrange = [-act_range[j.name], act_range[j.name]]


def lid_mass(lid: Lid, area: float, gravity: float) -> float:
    """The lid's mass, kg: ``lid.mass``, or that of a dead weight of pressure x area (its
    weight is compensated; the mass sets how it moves, and MuJoCo's contact softness, which
    is scaled by the compiled masses: a light lid under a large force sinks into grains)."""
    return float(lid.mass) if lid.mass is not None else lid.pressure * area / gravity


def _add_lid(s: mujoco.MjSpec, c: ContainerGeometry, layout: SceneLayout, opts: SolverOptions, lid: Lid,
             gravity: float) -> None:
    gap = LID_GAP_FRACTION * min(c.size[0], c.size[1])
    th = layout.lid_thickness
    body = s.worldbody.add_body(name="lid", pos=[0, 0, layout.lid_park_height + th / 2])
    # weight compensated: the actuator alone sets the force on the pack, and the parked lid
    # floats with zero actuator force
    body.gravcomp = 1.0
    body.add_joint(name="lid", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1], damping=0.0)
    kind, size = slab_geom(c, th, gap=gap)
    g = body.add_geom(name="lid", type=_PRIMITIVE[kind], size=size, friction=[c.friction, 0.005, 0.0001],
                      condim=1 if c.friction == 0 else 3, solref=[opts.solref_timeconst, 1.0],
                      solimp=list(opts.solimp) + [0.5, 2.0], rgba=[0.8, 0.3, 0.2, 0.4])
    g.mass = lid_mass(lid, layout.lid_area, gravity)
    # one actuator, zero force while parked (the lid floats, weight compensated); the press
    # (sim.compaction) sets its gain/bias at run time
    s.add_actuator(name="lid", target="lid", trntype=mujoco.mjtTrn.mjTRN_JOINT,
                   gainprm=[1.0] + [0] * 9, biasprm=[0] * 10, biastype=mujoco.mjtBias.mjBIAS_AFFINE)
    s.add_exclude(bodyname1="lid", bodyname2="world")
    if any(b.name == "container" for b in s.bodies):
        s.add_exclude(bodyname1="lid", bodyname2="container")


def _mesh_name(sid: int, diameter: float, k: int) -> str:
    return f"shape{sid}_{diameter:.9g}_{k}"


def add_grains(s: mujoco.MjSpec, pop: Population, indices: np.ndarray, opts: SolverOptions,
               layout: SceneLayout, static_poses: np.ndarray | None = None) -> None:
    """Add grains ``indices`` to ``s``: parked (free joint, no collisions, no gravity), or,
    with ``static_poses``, as static colliding geometry (no joint) at those (k, 7) poses
    (x, y, z, qw, qx, qy, qz), welded to the 'container' body when the scene has one (poses
    in its frame, see :func:`to_frame`), else to the world."""
    existing = {m.name for m in s.meshes}
    rows = max(1, int(math.sqrt(len(indices))))
    parent = s.worldbody
    if static_poses is not None:
        parent = s.body("container") or s.worldbody
    for j, i in enumerate(indices):
        i = int(i)
        grain = pop.shapes[pop.shape_id[i]]
        d = float(pop.diameter[i])
        collide = 0
        if static_poses is None:
            px = layout.park_origin[0] + (j % rows) * layout.park_spacing
            py = layout.park_origin[1] + (j // rows) * layout.park_spacing
            body = parent.add_body(name=f"grain{i}", pos=[px, py, layout.park_origin[2]])
            body.add_freejoint(name=f"grain{i}")
            body.gravcomp = 1.0
        else:
            q = static_poses[j]
            body = parent.add_body(name=f"grain{i}", pos=q[:3].tolist(), quat=q[3:7].tolist())
            collide = 1
        mu = float(pop.friction[i])
        common = dict(friction=[mu, 0.005, 0.0001], condim=1 if mu == 0 else 3,
                      solref=[opts.solref_timeconst, damping_ratio(float(pop.restitution[i]))],
                      solimp=list(opts.solimp) + [0.5, 2.0], contype=collide, conaffinity=collide)
        if grain.primitive is not None:
            kind, size = grain.primitive
            size = [d * v for v in size] + [0.0] * (3 - len(size))
            g = body.add_geom(name=f"grain{i}_0", type=_PRIMITIVE[kind], size=size, **common)
            g.density = float(pop.density[i])
            continue
        for k, part in enumerate(grain.parts):
            name = _mesh_name(int(pop.shape_id[i]), d, k)
            if name not in existing:
                s.add_mesh(name=name, uservert=(part.vertices * d).ravel().tolist())
                existing.add(name)
            g = body.add_geom(name=f"grain{i}_{k}", type=GEOM.mjGEOM_MESH, meshname=name, **common)
            g.density = float(pop.density[i])


def set_released_in_spec(s: mujoco.MjSpec, indices: np.ndarray) -> None:
    """Mark grains as released in the spec (collisions on, gravity on), so a recompile keeps
    them live."""
    for i in indices:
        body = s.body(f"grain{int(i)}")
        body.gravcomp = 0.0
        for g in body.geoms:
            g.contype = 1
            g.conaffinity = 1


_GEOM_FIELDS = tuple(f for f in ("type", "size", "pos", "quat", "meshname", "friction", "condim", "solref", "solimp",
                                 "solmix", "margin", "gap", "priority", "mass", "density", "contype", "conaffinity",
                                 "rgba", "group") if hasattr(mujoco.MjsGeom, f))
"""The geom attributes :func:`cement_grains` copies when it re-creates a grain's geoms under
the container: those this MuJoCo's MjsGeom has (MuJoCo 4.1 removed the per-geom ``solmix``,
which the builder never sets; copying it raised AttributeError there)."""


def to_frame(qpos: np.ndarray, frame_pose: tuple[np.ndarray, np.ndarray] | None) -> np.ndarray:
    """(k, 7) poses ``qpos`` (world frame) expressed in a body's frame.

    Args:
        qpos: (k, 7) positions and quaternions (x, y, z, qw, qx, qy, qz), world frame.
        frame_pose: the body's world position (3,) and quaternion (4,); None: the world frame.
    """
    out = np.array(qpos, float).reshape(-1, 7)
    if frame_pose is None:
        return out
    cpos, cquat = (np.asarray(v, float) for v in frame_pose)
    inv = np.zeros(4)
    mujoco.mju_negQuat(inv, cquat)
    for q in out:
        local = np.zeros(3)
        mujoco.mju_rotVecQuat(local, q[:3] - cpos, inv)
        lq = np.zeros(4)
        mujoco.mju_mulQuat(lq, inv, q[3:7].copy())
        q[:3], q[3:7] = local, lq
    return out


def cement_grains(s: mujoco.MjSpec, indices: np.ndarray, qpos: np.ndarray,
                  container_pose: tuple[np.ndarray, np.ndarray] | None = None) -> None:
    """Turn grains into static geometry at their current poses.

    Without a shaker they are welded to the world. With one (a 'container' body), they are
    welded to the container, so they move with its walls while later layers are shaken.

    Args:
        s: the scene.
        indices: (k,) grain ids.
        qpos: (k, 7) their free-joint positions (x, y, z, qw, qx, qy, qz), world frame.
        container_pose: the container body's current world position (3,) and quaternion
            (4,); None: its rest pose (the world frame).
    """
    container = s.body("container")
    for i, q in zip(indices, qpos):
        name = f"grain{int(i)}"
        body = s.body(name)
        if container is None:
            s.delete(s.joint(name))
            body.pos = q[:3].tolist()
            body.quat = q[3:7].tolist()
            body.gravcomp = 0.0
            continue
        local = to_frame(np.asarray(q, float)[None, :], container_pose)[0]
        pos, quat = local[:3], local[3:7]
        geoms = [{f: getattr(g, f) for f in _GEOM_FIELDS} | {"name": g.name} for g in body.geoms]
        s.delete(body)
        new = container.add_body(name=name, pos=pos.tolist(), quat=quat.tolist())
        for attrs in geoms:
            g = new.add_geom(name=attrs.pop("name"))
            for f, v in attrs.items():
                setattr(g, f, v)


def remove_grains(s: mujoco.MjSpec, indices: np.ndarray) -> None:
    """Delete grains from the scene (they stay in the pack's output)."""
    for i in indices:
        s.delete(s.body(f"grain{int(i)}"))
