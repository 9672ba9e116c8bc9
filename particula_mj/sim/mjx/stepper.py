"""The device side of a batched protocol: B worlds stepped with per-world controls.

:class:`ProtocolStepper` extends :class:`~.backend.MjxBatch` (same checks, budgets, data and
overflow tests) with a chunk function whose inputs vary per world, and keeps the batch's
``mjx.Data`` on the device from chunk to chunk (actuator activations, warm starts). Every
step, per world:

* grains whose release step has not come, and every body of a *frozen* world, are held at a
  hold pose (qpos reset, qvel zeroed): the staged column, and finished worlds;
* released grains fall at most at ``vcap`` (the landing speed of the CPU pour);
* a world whose rest phase is *quenched* has its grains' velocities multiplied by a per-world
  factor every step (the CPU's quench, :meth:`..cpu.Simulation.set_damping`, a damping with
  time constant tau integrated implicitly: factor ``1 / (1 + dt / tau)``; 1 = none);
* the container's position servos (integrator actuators on its slide / hinge joints, as the
  CPU scene builder makes them) follow a per-world target ramped linearly over each shaking
  step: activation = the ramp's value, ctrl = its slope;
* the lid (a slide joint with a force actuator, as built for the CPU) is held above the
  column until its world presses; then ctrl = -pressure x area, ramped over ``lid_ramp``
  steps, plus a damping that fades as on the CPU: the model's actuator carries the largest
  damping (integrated implicitly), ctrl gives back the part that has faded.

Arrays only: numpy, mujoco and jax. Shapes: B worlds, n grains, k container servos, S shaking
segments a chunk.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from .backend import MjxBatch, WarpBudget, track_warp_budgets

NOT_YET = np.iinfo(np.int32).max // 2
"""A step index that is never reached (not released / not pressing)."""
STATE = ("qpos", "qvel", "act", "qacc_warmstart")
"""The Data arrays a checkpoint of either stepper holds."""


@dataclass(frozen=True)
class Controls:
    """Indices of the container servos and the lid in a compiled model.

    Attributes:
        shake_act: (k,) actuator ids of the container servos (k = 0 without a shaker).
        shake_actadr: (k,) their activation addresses.
        shake_qadr: (k,) qpos addresses of the container joints, in the same order.
        shake_kind: (k,) 'x', 'y', 'z', 'rx', 'ry'.
        lid_act: lid actuator id, -1 without a lid.
        lid_qadr, lid_vadr: the lid joint's qpos / dof address (-1 without).
    """

    shake_act: np.ndarray
    shake_actadr: np.ndarray
    shake_qadr: np.ndarray
    shake_kind: tuple[str, ...]
    lid_act: int = -1
    lid_qadr: int = -1
    lid_vadr: int = -1

    @staticmethod
    def of(model: mujoco.MjModel) -> "Controls":
        act, adr, qadr, kind = [], [], [], []
        for a in range(model.nu):
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a) or ""
            if name.startswith("act_container_"):
                j = int(model.actuator_trnid[a, 0])
                act.append(a)
                adr.append(int(model.actuator_actadr[a]))
                qadr.append(int(model.jnt_qposadr[j]))
                kind.append(name.removeprefix("act_container_"))
        lid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid")
        lq = lv = -1
        if lid >= 0:
            j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "lid")
            lq, lv = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
        return Controls(np.array(act, int), np.array(adr, int), np.array(qadr, int), tuple(kind), int(lid), lq, lv)


def set_protocol_fields(stepper, model: mujoco.MjModel, nworld: int, segment_steps: int, segments: int,
                        lid_ramp_steps: int, lid_hold_damping: float) -> None:
    """The attributes every host-driven protocol stepper (MuJoCo Warp's, the CPU's) has:
    model, nworld, segment_steps, segments, chunk_steps, lid_ramp_steps, lid_hold_damping,
    layout, controls, kv_max (the lid actuator's largest damping, 0 without a lid), step."""
    from .staging import grain_layout

    stepper.model = model
    stepper.nworld = int(nworld)
    stepper.segment_steps, stepper.segments = int(segment_steps), int(segments)
    stepper.chunk_steps = stepper.segment_steps * stepper.segments
    stepper.lid_ramp_steps, stepper.lid_hold_damping = int(max(1, lid_ramp_steps)), float(lid_hold_damping)
    stepper.layout = grain_layout(model)
    stepper.controls = c = Controls.of(model)
    stepper.kv_max = -float(model.actuator_biasprm[c.lid_act, 2]) if c.lid_act >= 0 else 0.0
    stepper.step = 0


@dataclass
class ChunkInputs:
    """Per-world inputs of one chunk (host numpy; B worlds, S shaking segments a chunk).

    Attributes:
        hold: (B, nq) pose of held grains and of frozen worlds.
        release: (B, n) int32 absolute step from which each grain moves.
        frozen: (B,) bool, world held entirely.
        targets: (B, S + 1, k) container servo targets; segment s ramps from targets[:, s]
            to targets[:, s + 1].
        lid_start: (B,) int32 absolute step the press began (NOT_YET: lid held).
        lid_force: (B,) N, downward force at the end of the ramp.
        damping: (B,) factor applied to every grain velocity each step (1: none; None: all 1).
    """

    hold: np.ndarray
    release: np.ndarray
    frozen: np.ndarray
    targets: np.ndarray
    lid_start: np.ndarray
    lid_force: np.ndarray
    damping: np.ndarray | None = None

    def damping_or_ones(self) -> np.ndarray:
        """(B,) the velocity factors (ones where none is given)."""
        if self.damping is None:
            return np.ones(len(self.frozen))
        return np.asarray(self.damping, float)


class ProtocolStepper(MjxBatch):
    """B worlds of one model, stepped in chunks of ``segments x segment_steps`` steps with
    the per-world controls of :class:`ChunkInputs`; the Data stays on the device.

    Args:
        model: compiled model (grains on free joints; container servos and lid optional),
            sleeping off.
        nworld: B.
        impl: 'warp' or 'jax'.
        segment_steps: steps of one shaking segment (one target ramp).
        segments: segments per chunk.
        lid_ramp_steps: steps over which the lid force rises.
        lid_hold_damping: fraction of the lid's damping kept once the force is applied.
        budget: impl='warp' budgets (default :func:`~.backend.warp_budget`).
        world_fields: per-world device-model arrays (see :class:`~.backend.MjxBatch`).
        model_argument: pass the device model to the jitted chunk as an argument (True) rather
            than closing over it, which would embed its arrays in the program as constants.
    """

    def __init__(self, model: mujoco.MjModel, nworld: int, *, impl: str = "warp", segment_steps: int = 50,
                 segments: int = 1, lid_ramp_steps: int = 200, lid_hold_damping: float = 0.1,
                 budget: WarpBudget | None = None, model_argument: bool = True, world_fields: dict | None = None):
        super().__init__(model, nworld, impl=impl, chunk_steps=int(segment_steps) * int(segments), budget=budget,
                         world_fields=world_fields)
        jax = self._jax
        self.segment_steps, self.segments = int(segment_steps), int(segments)
        self.controls = Controls.of(model)
        self.lid_ramp_steps, self.lid_hold_damping = int(max(1, lid_ramp_steps)), float(lid_hold_damping)
        self.model_argument = bool(model_argument)
        vm = jax.vmap(self._protocol_chunk, in_axes=(None, 0, 0, 0, 0, 0, 0, 0, 0, None, None))
        if self.model_argument:
            self._chunk = jax.jit(vm, donate_argnums=(1,))
        else:
            mx = self.mx
            self._chunk = jax.jit(lambda _, *a: vm(mx, *a), donate_argnums=(1,), static_argnums=(0,))
        self.data = None
        self.step = 0

    def _protocol_chunk(self, mx, d, hold, release, frozen, targets, lid_start, lid_force, damping, vcap, k0):
        jnp, lax = self._jax.numpy, self._jax.lax
        lay, c = self.layout, self.controls
        q_grain, v_grain = jnp.asarray(lay.q_grain), jnp.asarray(lay.v_grain)
        vz_idx = jnp.asarray(lay.dofadr + 2)
        grain_dof = jnp.asarray(lay.v_grain < lay.n)
        L, ramp, hold_damp = self.segment_steps, float(self.lid_ramp_steps), self.lid_hold_damping
        shake = len(c.shake_act) > 0
        lid = c.lid_act >= 0
        warp = self.impl == "warp"
        dt = float(self.model.opt.timestep)
        if lid:
            kv_max = -float(self.model.actuator_biasprm[c.lid_act, 2])

        def body(carry, j):
            d, peak_nefc, peak_nacon, iters = carry
            k = k0 + j
            if shake:
                s = j // L
                frac = (j - s * L).astype(d.qpos.dtype) / L
                a0, a1 = targets[s], targets[s + 1]
                act = d.act.at[c.shake_actadr].set(a0 + (a1 - a0) * frac)
                ctrl = d.ctrl.at[c.shake_act].set((a1 - a0) / (L * dt))
                d = d.replace(act=act, ctrl=ctrl)
            if lid:
                pressing = k >= lid_start
                f = (k - lid_start).astype(d.qpos.dtype) / ramp
                fade = jnp.maximum(hold_damp, jnp.exp(-jnp.maximum(0.0, f - 1.0)))
                v = d.qvel[c.lid_vadr]
                u = -lid_force * jnp.clip(f, 0.0, 1.0) + kv_max * (1.0 - fade) * v
                d = d.replace(ctrl=d.ctrl.at[c.lid_act].set(jnp.where(pressing, u, 0.0)))
            d = self._mjx.step(mx, d)
            released = (k + 1 >= release) & ~frozen                     # (n,)
            padded = jnp.concatenate([released, ~frozen[None]])        # non-grain entries: frozen only
            keep_q = padded[q_grain]
            keep_v = padded[v_grain]
            if lid:
                lid_free = (k + 1 > lid_start) & ~frozen
                keep_q = keep_q.at[c.lid_qadr].set(lid_free)
                keep_v = keep_v.at[c.lid_vadr].set(lid_free)
            qpos = jnp.where(keep_q, d.qpos, hold)
            qvel = jnp.where(keep_v, d.qvel, 0.0)
            qvel = jnp.where(grain_dof, qvel * damping, qvel)
            vz = qvel[vz_idx]
            qvel = qvel.at[vz_idx].set(jnp.where(released, jnp.maximum(vz, -vcap), vz))
            d = d.replace(qpos=qpos, qvel=qvel)
            if warp:
                peak_nefc, peak_nacon, iters = track_warp_budgets(d, peak_nefc, peak_nacon, iters)
            return (d, peak_nefc, peak_nacon, iters), None

        zero = jnp.zeros((), jnp.int32)
        (d, peak_nefc, peak_nacon, iters), _ = lax.scan(body, (d, zero, zero, zero),
                                                         jnp.arange(self.chunk_steps, dtype=jnp.int32))
        released = (k0 + self.chunk_steps >= release) & ~frozen
        v = d.qvel[lay.dofadr[:, None] + jnp.arange(3)]
        speed = jnp.where(released, jnp.linalg.norm(v, axis=1), 0.0)
        finite = jnp.all(jnp.isfinite(d.qpos)) & jnp.all(jnp.isfinite(d.qvel))
        lid_v = d.qvel[c.lid_vadr] if lid else jnp.zeros((), d.qvel.dtype)
        overflow = jnp.max(d._impl.overflow) if warp else zero
        stats = dict(max_speed=jnp.max(speed, initial=0.0), finite=finite, lid_speed=lid_v,
                     peak_nefc=peak_nefc, peak_nacon=peak_nacon, overflow=overflow, iterations=iters)
        return d, stats

    # -- host -----------------------------------------------------------------------------
    def start(self, qpos: np.ndarray) -> None:
        """Put B initial states (zero velocities) on the device; step counter 0."""
        self.data = self.init(qpos)
        self.step = 0

    def snapshot(self) -> dict[str, np.ndarray]:
        """The device state now, for a checkpoint: qpos, qvel, act and qacc_warmstart (B, ...)."""
        return {k: np.asarray(getattr(self.data, k)) for k in STATE}

    def restore(self, state: dict, step: int) -> None:
        """Set the state of :meth:`snapshot` and the step counter."""
        jnp = self._jax.numpy
        d = self.init(state["qpos"], state["qvel"])
        self.data = d.replace(act=jnp.asarray(state["act"], d.act.dtype),
                              qacc_warmstart=jnp.asarray(state["qacc_warmstart"], d.qacc_warmstart.dtype))
        self.step = int(step)

    def chunk(self, inp: ChunkInputs, vcap: float) -> dict:
        """Advance every world one chunk.

        Returns:
            The chunk's stats as numpy ('max_speed' (B,) of released grains, 'lid_speed' (B,),
            peaks, flags) and 'qpos' (B, nq) after it.

        Raises:
            BudgetOverflow, SimulationDiverged: as :class:`~.backend.MjxBatch`.
        """
        jnp = self._jax.numpy
        dtype = self.data.qpos.dtype
        k = len(self.controls.shake_act)
        targets = np.asarray(inp.targets, float).reshape(self.nworld, self.segments + 1, k)
        args = (jnp.asarray(inp.hold, dtype), jnp.asarray(inp.release, jnp.int32), jnp.asarray(inp.frozen, bool),
                jnp.asarray(targets, dtype), jnp.asarray(inp.lid_start, jnp.int32), jnp.asarray(inp.lid_force, dtype),
                jnp.asarray(inp.damping_or_ones(), dtype), jnp.asarray(vcap, dtype), jnp.asarray(self.step, jnp.int32))
        self.data, stats = self._chunk(self.mx if self.model_argument else None, self.data, *args)
        stats = self._jax.tree.map(np.asarray, stats)
        self.step += self.chunk_steps
        self._check(stats, self.step)
        stats["qpos"] = np.asarray(self.data.qpos, float)
        return stats
