"""The batched protocol stepped by MuJoCo's C library (float64) instead of a GPU.

:class:`CpuProtocolStepper` has the interface of :class:`~.stepper.ProtocolStepper` and
:class:`~.warp_stepper.WarpProtocolStepper` (``start``, ``chunk``, ``snapshot``, ``restore``)
and does per step, per world, what their kernels do: the container servos follow the
chunk's target ramps, the lid's force ramps in, ``mj_step``, then held grains (not yet
released, or a frozen world) are put back at their hold pose with zero velocity, released
grains' velocities are multiplied by the world's damping factor and their downward speed is
capped at ``vcap``. The model is the batch's own (``plan.mjx_model``: sleeping off), so
:func:`~.protocol.run_protocol` with this stepper runs the batch's protocol (its ballistic
columns, its rest rule, its shaking) with backend 'cpu''s numerics (float64 MuJoCo, its
collision code): the reference that tells what of a GPU pack is the protocol's and what the
device's arithmetic. One world after another, so B worlds cost B CPU packs' steps.

Shapes: B worlds, n grains, k container servos, S shaking segments a chunk.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .backend import check_chunk_stats
from .stepper import STATE, ChunkInputs, set_protocol_fields


class CpuProtocolStepper:
    """B worlds of one model, each its own ``MjData``, stepped by ``mujoco.mj_step`` in chunks
    of ``segments x segment_steps`` steps with the per-world controls of
    :class:`~.stepper.ChunkInputs`.

    Args:
        model: compiled model (grains on free joints; container servos and lid optional),
            sleeping off (as :func:`~.protocol.plan_protocol_batch` makes it).
        nworld: B.
        segment_steps, segments, lid_ramp_steps, lid_hold_damping: as
            :class:`~.stepper.ProtocolStepper`.
        budget: unused (MuJoCo's C library sizes its own arena); accepted so that
            :func:`~.protocol.new_stepper` passes every stepper the same settings.
    """

    impl = "cpu"
    budget = None

    def __init__(self, model: mujoco.MjModel, nworld: int, *, segment_steps: int = 50, segments: int = 1,
                 lid_ramp_steps: int = 200, lid_hold_damping: float = 0.1, budget=None):
        if nworld < 1:
            raise ValueError(f"nworld = {nworld!r}: must be >= 1")
        if model.opt.enableflags & int(mujoco.mjtEnableBit.mjENBL_SLEEP):
            raise ValueError("model: sleeping is on; the batch's protocol steps every world awake "
                             "(use plan.mjx_model, which has it off)")
        set_protocol_fields(self, model, nworld, segment_steps, segments, lid_ramp_steps, lid_hold_damping)
        self.data = [mujoco.MjData(model) for _ in range(self.nworld)]
        lay, c = self.layout, self.controls
        self._q_owner = np.where(lay.q_grain < lay.n, lay.q_grain, -1)      # grain of each qpos entry, -1: none
        self._v_owner = np.where(lay.v_grain < lay.n, lay.v_grain, -1)
        self._q_lid = np.zeros(model.nq, bool)
        self._v_lid = np.zeros(model.nv, bool)
        if c.lid_act >= 0:
            self._q_lid[c.lid_qadr] = self._v_lid[c.lid_vadr] = True
            self._q_owner[c.lid_qadr] = self._v_owner[c.lid_vadr] = -1
        self._vz = lay.dofadr + 2

    def start(self, qpos: np.ndarray) -> None:
        """Set B initial states (zero velocities, activations and warm starts); step counter 0."""
        qpos = np.asarray(qpos, float)
        if qpos.shape != (self.nworld, self.model.nq):
            raise ValueError(f"qpos shape {qpos.shape}: must be (B, nq) = ({self.nworld}, {self.model.nq})")
        for d, q in zip(self.data, qpos):
            mujoco.mj_resetData(self.model, d)
            d.qpos[:] = q
        self.step = 0

    def snapshot(self) -> dict[str, np.ndarray]:
        """The state now, for a checkpoint: qpos (B, nq), qvel (B, nv), act (B, na), qacc_warmstart (B, nv)."""
        return {k: np.stack([getattr(d, k).copy() for d in self.data]) for k in STATE}

    def restore(self, state: dict, step: int) -> None:
        """Set the state of :meth:`snapshot` and the step counter."""
        for w, d in enumerate(self.data):
            for k in STATE:
                getattr(d, k)[:] = state[k][w]
        self.step = int(step)

    def _keeps(self, k1: int, release: np.ndarray, lid_start: int, owner: np.ndarray, lid: np.ndarray) -> np.ndarray:
        """Which entries (of qpos or qvel, by ``owner``) of a world that is not frozen move
        freely after step ``k1``."""
        keep = np.ones(len(owner), bool)
        grain = owner >= 0
        keep[grain] = k1 >= release[owner[grain]]
        keep[lid] = k1 > lid_start
        return keep

    def chunk(self, inp: ChunkInputs, vcap) -> dict:
        """Advance every world one chunk; returns the stats of
        :meth:`.stepper.ProtocolStepper.chunk` ('max_speed' (B,), 'lid_speed' (B,), peaks,
        flags, 'qpos' (B, nq)).

        Raises:
            SimulationDiverged: a world's state is no longer finite.
        """
        m, c, lay = self.model, self.controls, self.layout
        B, k, L = self.nworld, len(c.shake_act), self.segment_steps
        dt = float(m.opt.timestep)
        targets = np.asarray(inp.targets, float).reshape(B, self.segments + 1, k)
        damping = inp.damping_or_ones()
        vcaps = np.broadcast_to(np.asarray(vcap, float), (B,))
        peak_nefc, peak_ncon = np.zeros(B, int), 0
        for w, d in enumerate(self.data):
            release, frozen = np.asarray(inp.release[w]), bool(inp.frozen[w])
            lid_start, hold = int(inp.lid_start[w]), np.asarray(inp.hold[w], float)
            if frozen:         # every entry is put back each step: the state is the hold pose at rest
                d.qpos[:], d.qvel[:] = hold, 0.0
                continue
            for j in range(self.chunk_steps):
                step = self.step + j
                if k:
                    s = j // L
                    frac = (j - s * L) / L
                    a0, a1 = targets[w, s], targets[w, s + 1]
                    d.act[c.shake_actadr] = a0 + (a1 - a0) * frac
                    d.ctrl[c.shake_act] = (a1 - a0) / (L * dt)
                if c.lid_act >= 0:
                    u = 0.0
                    if step >= lid_start:
                        f = (step - lid_start) / self.lid_ramp_steps
                        fade = max(self.lid_hold_damping, math.exp(-max(0.0, f - 1.0)))
                        u = -float(inp.lid_force[w]) * min(max(f, 0.0), 1.0) + self.kv_max * (1.0 - fade) * d.qvel[c.lid_vadr]
                    d.ctrl[c.lid_act] = u
                mujoco.mj_step(m, d)
                peak_nefc[w] = max(peak_nefc[w], d.nefc)
                peak_ncon = max(peak_ncon, d.ncon)
                keep_q = self._keeps(step + 1, release, lid_start, self._q_owner, self._q_lid)
                keep_v = self._keeps(step + 1, release, lid_start, self._v_owner, self._v_lid)
                d.qpos[~keep_q] = hold[~keep_q]
                grain_v = keep_v & (self._v_owner >= 0)
                d.qvel[~keep_v] = 0.0
                d.qvel[grain_v] *= damping[w]
                vz = self._vz[grain_v[self._vz]]
                d.qvel[vz] = np.maximum(d.qvel[vz], -vcaps[w])
        self.step += self.chunk_steps
        qpos = np.stack([d.qpos.copy() for d in self.data])
        qvel = np.stack([d.qvel.copy() for d in self.data])
        released = (self.step >= np.asarray(inp.release)) & ~np.asarray(inp.frozen, bool)[:, None]
        v = np.linalg.norm(qvel[:, lay.dofadr[:, None] + np.arange(3)], axis=2)
        stats = {"max_speed": np.where(released, v, 0.0).max(axis=1, initial=0.0),
                 "finite": np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1),
                 "lid_speed": qvel[:, c.lid_vadr] if c.lid_act >= 0 else np.zeros(B),
                 "peak_nefc": peak_nefc, "peak_nacon": np.array([peak_ncon]),
                 "overflow": np.zeros(B, int), "iterations": np.zeros(B, int)}
        check_chunk_stats(stats, self.step, self.impl, None)
        stats["qpos"] = qpos
        return stats


__all__ = ["CpuProtocolStepper"]
