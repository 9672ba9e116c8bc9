"""MjData stepping for one pack on the CPU.

:class:`Simulation` owns the MjSpec, the compiled model and its data, and knows which grain
is where in them. It steps in chunks (``mj_step(..., nstep)``), checks health after each
chunk (NaN/Inf, MuJoCo warnings) and records the wall time spent inside MuJoCo, so the
protocol above it only speaks of grains, not of qpos addresses.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import container
from ..errors import SimulationDiverged
from ..pack import CONTAINER_ID, LID_ID, Contacts
from ..scene import builder
from ..plan.population import Population
from ..plan.presets import SolverOptions

PENDING, PARKED, RELEASED, CEMENTED, REMOVED, FROZEN = range(6)
STATIC = (CEMENTED, FROZEN)
"""Statuses of grains that are static geometry in the scene (no joint)."""
_WARNINGS = ("mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL",
             "mjWARN_BADQPOS", "mjWARN_BADQVEL", "mjWARN_BADQACC", "mjWARN_BADCTRL")


@dataclass
class StepTimer:
    """Steps taken and wall time spent inside MuJoCo, s."""

    mujoco_s: float = 0.0
    steps: int = 0


def body_gaps(m: mujoco.MjModel, d: mujoco.MjData, bodies: np.ndarray, cap: float) -> tuple[np.ndarray, np.ndarray]:
    """Smallest distance from each body's geoms to any geom of another body, at ``d``'s poses.

    ``mj_geomDistance`` on the pairs whose bounding spheres come within ``cap`` (planes: always).

    Returns:
        (k,) distances, m (``cap`` where nothing is within ``cap``; negative: overlap), and
        (k,) the nearest geom's id (-1 where none is within ``cap``).
    """
    mujoco.mj_kinematics(m, d)
    plane = m.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
    gap = np.full(len(bodies), float(cap))
    nearest = np.full(len(bodies), -1)
    for k, b in enumerate(bodies):
        for g in range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]):
            reach = np.linalg.norm(d.geom_xpos - d.geom_xpos[g], axis=1) - m.geom_rbound - m.geom_rbound[g]
            for h in np.flatnonzero(((reach < cap) | plane) & (m.geom_bodyid != b)):
                dist = mujoco.mj_geomDistance(m, d, g, int(h), cap, None)
                if dist < gap[k]:
                    gap[k], nearest[k] = dist, h
    return gap, nearest


def _copy_state(m0: mujoco.MjModel, d0: mujoco.MjData, m1: mujoco.MjModel, d1: mujoco.MjData) -> None:
    """Copy time, the container's and lid's joint states and the actuators' controls and
    activations from one compiled scene to another, by name (grains: see
    :meth:`Simulation.rebuild`)."""
    d1.time = d0.time
    for j in range(m1.njnt):
        name = mujoco.mj_id2name(m1, mujoco.mjtObj.mjOBJ_JOINT, j)
        if name is None or name.startswith("grain"):
            continue
        j0 = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j0 < 0 or m1.jnt_type[j] != m0.jnt_type[j0] or m1.jnt_type[j] in _MULTI_DOF:
            continue
        d1.qpos[m1.jnt_qposadr[j]] = d0.qpos[m0.jnt_qposadr[j0]]
        d1.qvel[m1.jnt_dofadr[j]] = d0.qvel[m0.jnt_dofadr[j0]]
        d1.qacc_warmstart[m1.jnt_dofadr[j]] = d0.qacc_warmstart[m0.jnt_dofadr[j0]]
    for a in range(m1.nu):
        a0 = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_ACTUATOR, mujoco.mj_id2name(m1, mujoco.mjtObj.mjOBJ_ACTUATOR, a))
        if a0 < 0:
            continue
        d1.ctrl[a] = d0.ctrl[a0]
        n = m1.actuator_actnum[a]
        if n and n == m0.actuator_actnum[a0]:
            d1.act[m1.actuator_actadr[a]:m1.actuator_actadr[a] + n] = d0.act[m0.actuator_actadr[a0]:m0.actuator_actadr[a0] + n]


_MULTI_DOF = (int(mujoco.mjtJoint.mjJNT_FREE), int(mujoco.mjtJoint.mjJNT_BALL))


class Simulation:
    """One pack's MuJoCo state.

    Args:
        pop: the grain population.
        opts: resolved solver options.
        spec: the scene (container, optional shaker/lid), grains added later.
        layout: scene layout.
    """

    def __init__(self, pop: Population, opts: SolverOptions, spec: mujoco.MjSpec, layout: builder.SceneLayout):
        self.pop = pop
        self.opts = opts
        self.spec = spec
        self.layout = layout
        self.status = np.full(pop.n, PENDING, dtype=np.int8)
        self.final_pose = np.zeros((pop.n, 7))
        self.final_pose[:, 3] = 1.0
        self.static_pose = self.final_pose.copy()  # static grains' poses in their parent body's frame
        self.timer = StepTimer()
        self.warnings: dict[str, int] = {}
        self.damping_tau: float | None = None  # see set_damping
        self.empty_scene = spec.copy()  # the scene before any grain: what rebuild() starts from
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self._attach_threads()
        self._index()

    # -- structure ------------------------------------------------------------------------
    @classmethod
    def all_released(cls, pop: Population, opts: SolverOptions, spec: mujoco.MjSpec,
                     layout: builder.SceneLayout) -> "Simulation":
        """A simulation of a scene whose grains are all in ``spec`` already, released (the
        scene of an MJX batch: its packs' poses and contacts)."""
        sim = cls(pop, opts, spec, layout)
        sim.status[:] = RELEASED
        sim._index()
        return sim

    def _index(self) -> None:
        m = self.model
        n = self.pop.n
        self.body = np.full(n, -1)
        self.qadr = np.full(n, -1)
        self.vadr = np.full(n, -1)
        for i in np.flatnonzero(self.status != PENDING):
            if self.status[i] == REMOVED:
                continue
            b = m.body(f"grain{i}").id
            self.body[i] = b
            if self.status[i] not in STATIC:
                j = m.body_jntadr[b]
                self.qadr[i] = m.jnt_qposadr[j]
                self.vadr[i] = m.jnt_dofadr[j]
        self.body_to_grain = np.full(m.nbody, CONTAINER_ID)
        live = self.body >= 0
        self.body_to_grain[self.body[live]] = np.flatnonzero(live)
        lid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "lid")
        if lid >= 0:
            self.body_to_grain[lid] = LID_ID
        self._qidx = (self.qadr[:, None] + np.arange(7)[None, :])
        self._vidx = (self.vadr[:, None] + np.arange(6)[None, :])
        self._apply_damping()

    def set_damping(self, tau: float | None) -> None:
        """Damp every released grain's motion with time constant ``tau`` s (linear dofs
        mass / tau, angular dofs principal inertia / tau, as joint damping, which MuJoCo
        integrates implicitly), or remove that damping (None). It survives recompiles."""
        self.damping_tau = tau
        self._apply_damping()

    def _apply_damping(self) -> None:
        m = self.model
        grains = np.flatnonzero(self.vadr >= 0)
        if len(grains) == 0:
            return
        if self.damping_tau is None:
            m.dof_damping[self._vidx[grains].ravel()] = 0.0
            return
        b = self.body[grains]
        per_dof = np.hstack([np.repeat(m.body_mass[b][:, None], 3, axis=1), m.body_inertia[b]]) / self.damping_tau
        m.dof_damping[self._vidx[grains].ravel()] = per_dof.ravel()

    def _attach_threads(self) -> None:
        """Give new MjData a thread pool of ``opts.threads`` workers (more than one)."""
        if self.opts.threads > 1:
            mujoco.mju_threadpool(self.data, self.opts.threads)

    def recompile(self) -> None:
        """Recompile after a structural edit of ``self.spec``, keeping the state."""
        self.model, self.data = self.spec.recompile(self.model, self.data)
        self._attach_threads()
        self._index()

    def rebuild(self) -> None:
        """Build the scene anew from the grains' statuses and compile it, keeping the state:
        parked and released grains on free joints, cemented and frozen grains as static
        geometry at :attr:`static_pose`. Costs O(n) (MjSpec.delete costs O(n) per element,
        so deleting k joints from a big scene costs O(k n)); used by :meth:`freeze` and
        :meth:`thaw`."""
        old_model, old_data, old_qidx, old_vidx = self.model, self.data, self._qidx, self._vidx
        moving = np.flatnonzero((self.status == PARKED) | (self.status == RELEASED))
        static = np.flatnonzero(np.isin(self.status, STATIC))
        s = self.empty_scene.copy()
        builder.add_grains(s, self.pop, moving, self.opts, self.layout)
        builder.set_released_in_spec(s, np.flatnonzero(self.status == RELEASED))
        builder.add_grains(s, self.pop, static, self.opts, self.layout, static_poses=self.static_pose[static])
        self.spec, self.model = s, s.compile()
        self.data = mujoco.MjData(self.model)
        self._attach_threads()
        self._index()
        _copy_state(old_model, old_data, self.model, self.data)
        keep = moving[old_qidx[moving, 0] >= 0]
        for name, old, new in (("qpos", old_qidx, self._qidx), ("qvel", old_vidx, self._vidx),
                               ("qacc_warmstart", old_vidx, self._vidx)):
            getattr(self.data, name)[new[keep].ravel()] = getattr(old_data, name)[old[keep].ravel()]
        thawed = moving[old_qidx[moving, 0] < 0]
        self.data.qpos[self._qidx[thawed].ravel()] = self.final_pose[thawed].ravel()
        mujoco.mj_forward(self.model, self.data)

    def _frame_pose(self) -> tuple[np.ndarray, np.ndarray] | None:
        """World pose of the 'container' body (static grains are welded to it), or None."""
        cb = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, "container")
        if cb < 0:
            return None
        mujoco.mj_kinematics(self.model, self.data)
        return self.data.xpos[cb].copy(), self.data.xquat[cb].copy()

    def freeze(self, indices: np.ndarray) -> None:
        """Make released grains static geometry at their current poses (burial freezing,
        :mod:`.burial`); :meth:`thaw` makes them live again."""
        q = self.qpos(indices)
        self.final_pose[indices] = q
        self.static_pose[indices] = builder.to_frame(q, self._frame_pose())
        self.status[indices] = FROZEN
        self.rebuild()

    def thaw(self) -> None:
        """Release every frozen grain at its frozen pose, at rest (nothing to do when none is
        frozen)."""
        frozen = np.flatnonzero(self.status == FROZEN)
        if len(frozen):
            self.status[frozen] = RELEASED
            self.rebuild()

    def add_layer(self, indices: np.ndarray) -> None:
        """Add grains (parked) to the scene and recompile."""
        live = np.flatnonzero(self.status == RELEASED)
        builder.set_released_in_spec(self.spec, live)
        builder.add_grains(self.spec, self.pop, indices, self.opts, self.layout)
        self.status[indices] = PARKED
        self.recompile()

    def cement(self, indices: np.ndarray) -> None:
        """Make grains static at their current poses (frozen grains already are)."""
        frozen = indices[self.status[indices] == FROZEN]
        indices = indices[self.status[indices] != FROZEN]
        self.status[frozen] = CEMENTED
        if len(indices) == 0:
            return
        q = self.qpos(indices)
        builder.set_released_in_spec(self.spec, np.flatnonzero(self.status == RELEASED))
        pose = self._frame_pose()  # shaker: cemented grains are welded to the container, in its frame
        builder.cement_grains(self.spec, indices, q, pose)
        self.final_pose[indices] = q
        self.static_pose[indices] = builder.to_frame(q, pose)
        self.status[indices] = CEMENTED
        self.recompile()

    def remove(self, indices: np.ndarray) -> None:
        """Remove grains from the simulation; their last poses are kept for the output."""
        live = indices[self.status[indices] == RELEASED]
        self.final_pose[live] = self.qpos(live)
        builder.set_released_in_spec(self.spec, np.flatnonzero(self.status == RELEASED))
        builder.remove_grains(self.spec, indices)
        self.status[indices] = REMOVED
        self.recompile()

    # -- state ----------------------------------------------------------------------------
    def qpos(self, indices: np.ndarray) -> np.ndarray:
        """(k, 7) free-joint positions of live grains."""
        return self.data.qpos[self._qidx[indices]].reshape(-1, 7)

    def qvel(self, indices: np.ndarray) -> np.ndarray:
        """(k, 6) free-joint velocities (linear world frame, angular local)."""
        return self.data.qvel[self._vidx[indices]].reshape(-1, 6)

    def poses(self) -> np.ndarray:
        """(n, 7) pose of every grain (live from MjData, others as last recorded)."""
        out = self.final_pose.copy()
        live = np.flatnonzero((self.status == RELEASED) | (self.status == PARKED))
        out[live] = self.qpos(live)
        return out

    def reset_state(self, qpos: np.ndarray) -> None:
        """Reset MjData to the model's defaults, then set ``qpos`` (nq,) and zero velocities."""
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = qpos
        self.data.qvel[:] = 0.0

    def release(self, indices: np.ndarray, pos: np.ndarray, quat: np.ndarray, vel: np.ndarray) -> None:
        """Release parked grains at ``pos`` (k, 3) with orientation ``quat`` (k, 4) and
        linear velocity ``vel`` (k, 3)."""
        m, d = self.model, self.data
        for i, p, q, v in zip(indices, pos, quat, vel):
            b = self.body[i]
            m.body_gravcomp[b] = 0.0
            m.body_contype[b] = 1
            m.body_conaffinity[b] = 1
            g0, ng = m.body_geomadr[b], m.body_geomnum[b]
            m.geom_contype[g0:g0 + ng] = 1
            m.geom_conaffinity[g0:g0 + ng] = 1
            a, va = self.qadr[i], self.vadr[i]
            d.qpos[a:a + 3] = p
            d.qpos[a + 3:a + 7] = q
            d.qvel[va:va + 6] = 0.0
            d.qvel[va:va + 3] = v
        self.status[indices] = RELEASED

    def live(self) -> np.ndarray:
        """Ids of released, moving (not cemented/frozen/removed) grains."""
        return np.flatnonzero(self.status == RELEASED)

    def gaps(self, indices: np.ndarray, cap: float) -> np.ndarray:
        """(k,) smallest distance from each grain to any geom of another body (the container,
        the lid, other grains), m, at the current poses (:func:`body_gaps`)."""
        return body_gaps(self.model, self.data, self.body[indices], cap)[0]

    def speeds(self, indices: np.ndarray) -> np.ndarray:
        """(k,) linear speeds, m/s."""
        return np.linalg.norm(self.qvel(indices)[:, :3], axis=1)

    def kinetic_energy(self) -> float:
        """Kinetic energy of the released grains (translational + rotational), J."""
        live = self.live()
        if len(live) == 0:
            return 0.0
        v = self.qvel(live)
        m = self.model
        mass = m.body_mass[self.body[live]]
        inertia = m.body_inertia[self.body[live]]
        # angular velocity of a free joint is in the body frame; body_inertia is in the
        # inertial frame, close enough for a rest criterion (exact for primitives)
        return float(0.5 * (mass * (v[:, :3] ** 2).sum(1)).sum() + 0.5 * (inertia * v[:, 3:] ** 2).sum())

    # -- stepping -------------------------------------------------------------------------
    def step(self, nstep: int) -> None:
        """Advance ``nstep`` timesteps, then check health."""
        t0 = time.perf_counter()
        mujoco.mj_step(self.model, self.data, nstep=nstep)
        self.timer.mujoco_s += time.perf_counter() - t0
        self.timer.steps += nstep
        self.check_health()

    def escaped(self) -> np.ndarray:
        """Ids of live grains whose centroid left the container (through a wall or the floor)."""
        live = self.live()
        if len(live) == 0:
            return live
        p = self.qpos(live)[:, :3]
        c = self.pop.container
        t = c.wall_thickness
        return live[container.escaped(c, p, t, -t)]

    def check_health(self) -> None:
        """Raise SimulationDiverged naming the step and the grain on NaN/Inf, bad qacc, or a
        grain that left the container."""
        d = self.data
        gone = self.escaped()
        if len(gone):
            i = int(gone[0])
            raise SimulationDiverged(
                f"grain {i} (diameter {self.pop.diameter[i]:.4g} m) left the container at step {self.timer.steps} "
                f"(t = {d.time:.4f} s, position {np.round(self.qpos([i])[0, :3], 4).tolist()} m): try a smaller "
                f"timestep (--set solver.timestep={self.opts.timestep / 2:.3g}) or a wider container")
        for w in _WARNINGS:
            k = int(getattr(mujoco.mjtWarning, w))
            count = int(d.warning[k].number)
            if count:
                self.warnings[w] = count
        bad = not (np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all())
        if bad or self.warnings.get("mjWARN_BADQACC"):
            live = np.flatnonzero(self.qadr >= 0)
            vel = np.nan_to_num(np.abs(self.qvel(live)), nan=np.inf).max(axis=1) if len(live) else np.zeros(0)
            culprit = int(live[np.argmax(vel)]) if len(live) else -1
            pop = self.pop
            where = (f"grain {culprit} (layer {pop.layer[culprit]}, group '{pop.group_names[pop.group[culprit]]}',"
                     f" diameter {pop.diameter[culprit]:.4g} m)") if culprit >= 0 else "the container"
            raise SimulationDiverged(
                f"simulation diverged at step {self.timer.steps} (t = {d.time:.4f} s) at {where}: "
                f"try a smaller timestep (--set solver.timestep={self.opts.timestep / 2:.3g}), more solver "
                f"iterations (--set solver.iterations={2 * self.opts.iterations}) or preset 'accurate'")

    # -- contacts -------------------------------------------------------------------------
    def contacts(self) -> Contacts:
        """Contacts with every grain awake (sleeping trees have none in MjData)."""
        m, d = self.model, self.data
        saved = m.opt.enableflags
        m.opt.enableflags = saved & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
        mujoco.mj_forward(m, d)
        m.opt.enableflags = saved
        n = d.ncon
        pairs = np.zeros((n, 2), int)
        points = np.zeros((n, 3))
        normals = np.zeros((n, 3))
        fn = np.zeros(n)
        ft = np.zeros(n)
        dist = np.zeros(n)
        f6 = np.zeros(6)
        for k in range(n):
            c = d.contact[k]
            pairs[k] = self.body_to_grain[m.geom_bodyid[c.geom[0]]], self.body_to_grain[m.geom_bodyid[c.geom[1]]]
            points[k] = c.pos
            normals[k] = c.frame[:3]
            dist[k] = c.dist
            mujoco.mj_contactForce(m, d, k, f6)
            fn[k] = f6[0]
            ft[k] = np.hypot(f6[1], f6[2])
        keep = ~((pairs[:, 0] < 0) & (pairs[:, 1] < 0))
        # put the grain first when a grain touches a wall or the lid
        swap = (pairs[:, 0] < 0) & (pairs[:, 1] >= 0)
        pairs[swap] = pairs[swap][:, ::-1]
        normals[swap] *= -1
        return Contacts(pairs[keep], points[keep], normals[keep], fn[keep], ft[keep], dist[keep])
