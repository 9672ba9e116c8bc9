"""The batched protocol stepped by MuJoCo Warp directly, with per-world model arrays.

MJX hands MuJoCo Warp one ``geom_dataid`` for every world (``mjx.step`` expands it to a
single row), so through MJX all worlds of a batch collide the same meshes. MuJoCo Warp
itself reads it, like masses, inertias and geom frames, as ``field[world]``. This stepper
drives MuJoCo Warp (the copy MJX ships, ``mujoco.mjx.third_party.mujoco_warp``) without JAX:
the model's per-world arrays come from :meth:`.units.MergedPlan.world_fields`, and the
per-step controls of :class:`.stepper.ProtocolStepper` (hold and release, the fall-speed cap,
the container servos' ramps, the lid's force and fading damping) are small Warp kernels
launched around ``mujoco_warp.step``. On a CUDA device a chunk of steps is captured once as a
CUDA graph and replayed; its inputs live in fixed device arrays that are refilled every
chunk. There is no XLA program, so nothing is compiled per model but Warp's kernels (cached
on disk per machine).

Same interface as :class:`.stepper.ProtocolStepper` (``start``, ``chunk``, ``step``,
``controls``, ``layout``, ``budget``), so :func:`.protocol.run_protocol` drives either.
Float32. Shapes: B worlds, n grains, k container servos, S shaking segments a chunk.
"""

# no `from __future__ import annotations`: Warp reads the kernels' annotations as objects

import functools

import mujoco
import numpy as np

from .backend import WarpBudget, check_chunk_stats, warp_budget, _OVERFLOW_ITERATIONS
from .checks import check_mjx_compatible
from .stepper import STATE, ChunkInputs, set_protocol_fields

LID_OWNER, OTHER_OWNER = -2, -1
"""Owner codes of qpos/dof entries that belong to no grain: the lid's joint, anything else
(the container's joints)."""


@functools.cache
def _kernels():
    """The control kernels (built on first use: Warp is imported only here)."""
    import warp as wp

    @wp.kernel
    def controls(j: int, k0: wp.array(dtype=int), seg: int, dt: float, nshake: int,
                 targets: wp.array3d(dtype=float), actadr: wp.array(dtype=int), actid: wp.array(dtype=int),
                 lid_act: int, lid_vadr: int, lid_start: wp.array(dtype=int), lid_force: wp.array(dtype=float),
                 kv_max: float, hold_damp: float, ramp: float,
                 act: wp.array2d(dtype=float), ctrl: wp.array2d(dtype=float), qvel: wp.array2d(dtype=float)):
        w = wp.tid()
        if nshake > 0:
            s = j // seg
            frac = float(j - s * seg) / float(seg)
            for c in range(nshake):
                a0 = targets[w, s, c]
                a1 = targets[w, s + 1, c]
                act[w, actadr[c]] = a0 + (a1 - a0) * frac
                ctrl[w, actid[c]] = (a1 - a0) / (float(seg) * dt)
        if lid_act >= 0:
            k = k0[0] + j
            u = float(0.0)
            if k >= lid_start[w]:
                f = float(k - lid_start[w]) / ramp
                fade = wp.max(hold_damp, wp.exp(-wp.max(0.0, f - 1.0)))
                u = -lid_force[w] * wp.clamp(f, 0.0, 1.0) + kv_max * (1.0 - fade) * qvel[w, lid_vadr]
            ctrl[w, lid_act] = u

    @wp.func
    def keeps(w: int, k1: int, owner: int, release: wp.array2d(dtype=int), frozen: wp.array(dtype=int),
              lid_start: wp.array(dtype=int)) -> bool:
        if frozen[w] != 0:
            return False
        if owner >= 0:
            return k1 >= release[w, owner]
        if owner == -2:
            return k1 > lid_start[w]
        return True

    @wp.kernel
    def hold_qpos(j: int, k0: wp.array(dtype=int), owner: wp.array(dtype=int), release: wp.array2d(dtype=int),
                  frozen: wp.array(dtype=int), lid_start: wp.array(dtype=int), hold: wp.array2d(dtype=float),
                  qpos: wp.array2d(dtype=float)):
        w, i = wp.tid()
        if not keeps(w, k0[0] + j + 1, owner[i], release, frozen, lid_start):
            qpos[w, i] = hold[w, i]

    @wp.kernel
    def hold_qvel(j: int, k0: wp.array(dtype=int), owner: wp.array(dtype=int), is_vz: wp.array(dtype=int),
                  release: wp.array2d(dtype=int), frozen: wp.array(dtype=int), lid_start: wp.array(dtype=int),
                  vcap: wp.array(dtype=float), damping: wp.array(dtype=float), qvel: wp.array2d(dtype=float)):
        w, i = wp.tid()
        if not keeps(w, k0[0] + j + 1, owner[i], release, frozen, lid_start):
            qvel[w, i] = 0.0
        elif owner[i] >= 0:
            v = qvel[w, i] * damping[w]
            if is_vz[i] != 0:
                v = wp.max(v, -vcap[w])
            qvel[w, i] = v

    @wp.kernel
    def track(nefc: wp.array(dtype=int), nacon: wp.array(dtype=int), overflow: wp.array(dtype=int),
              iter_bits: int, peak_nefc: wp.array(dtype=int), peak_nacon: wp.array(dtype=int),
              iters: wp.array(dtype=int)):
        w = wp.tid()
        peak_nefc[w] = wp.max(peak_nefc[w], nefc[w])
        iters[w] = iters[w] | (overflow[w] & iter_bits)
        if w == 0:
            peak_nacon[0] = wp.max(peak_nacon[0], nacon[0])

    return controls, hold_qpos, hold_qvel, track


class WarpProtocolStepper:
    """B worlds of one model (with per-world arrays) stepped by MuJoCo Warp in chunks of
    ``segments x segment_steps`` steps with the per-world controls of
    :class:`~.stepper.ChunkInputs`; the state stays on the device.

    Args:
        model: compiled host model (grains on free joints; container servos and lid
            optional), sleeping off; a merged model holds every unit's meshes.
        nworld: B.
        segment_steps, segments, lid_ramp_steps, lid_hold_damping: as
            :class:`~.stepper.ProtocolStepper`.
        budget: contact / row budgets (default :func:`~.backend.warp_budget`).
        world_fields: {MuJoCo Warp Model field name: (B, ...) array}, e.g. ``geom_dataid``.
        device: Warp device ('cuda:0', 'cpu'; default Warp's default device).
        graph: capture a chunk as a CUDA graph (CUDA devices only).
    """

    impl = "warp"

    def __init__(self, model: mujoco.MjModel, nworld: int, *, segment_steps: int = 50, segments: int = 1,
                 lid_ramp_steps: int = 200, lid_hold_damping: float = 0.1, budget: WarpBudget | None = None,
                 world_fields: dict | None = None, device: str | None = None, graph: bool = True):
        import warp as wp
        from mujoco.mjx.third_party import mujoco_warp as mjw

        check_mjx_compatible(model, "warp")
        self._wp, self._mjw = wp, mjw
        set_protocol_fields(self, model, nworld, segment_steps, segments, lid_ramp_steps, lid_hold_damping)
        self.budget = budget or warp_budget(model, nworld, layout=self.layout)
        self.device = wp.get_device(device)
        B, n, lay, c = self.nworld, self.layout.n, self.layout, self.controls
        with wp.ScopedDevice(self.device):
            self.m = mjw.put_model(model)
            self.m.opt.warn_overflow = int(self.m.opt.warn_overflow) & ~_OVERFLOW_ITERATIONS
            for name, value in (world_fields or {}).items():
                old = getattr(self.m, name)
                target = (B, *old.shape[1:], *getattr(old.dtype, "_shape_", ()))
                value = np.asarray(value)
                if value.shape[0] != B or value.size != int(np.prod(target)):
                    raise ValueError(f"world_fields['{name}']: shape {value.shape}, must hold B = {B} worlds of "
                                     f"{target[1:]}")
                setattr(self.m, name, wp.array(value.reshape(target), dtype=old.dtype))
            self.d = mjw.make_data(model, nworld=B, naconmax=self.budget.naconmax, njmax=self.budget.njmax,
                                   naccdmax=self.budget.naccdmax)
            q_owner = np.where(lay.q_grain < n, lay.q_grain, OTHER_OWNER).astype(np.int32)
            v_owner = np.where(lay.v_grain < n, lay.v_grain, OTHER_OWNER).astype(np.int32)
            if c.lid_act >= 0:
                q_owner[c.lid_qadr], v_owner[c.lid_vadr] = LID_OWNER, LID_OWNER
            is_vz = np.zeros(model.nv, np.int32)
            is_vz[lay.dofadr + 2] = 1
            k = len(c.shake_act)
            z = lambda shape, dtype: wp.zeros(shape, dtype=dtype)  # noqa: E731
            self._in = {"k0": z(1, int), "hold": z((B, model.nq), float), "release": z((B, n), int),
                        "frozen": z(B, int), "targets": z((B, self.segments + 1, max(k, 1)), float),
                        "lid_start": z(B, int), "lid_force": z(B, float), "vcap": z(B, float), "damping": z(B, float),
                        "peak_nefc": z(B, int), "peak_nacon": z(1, int), "iters": z(B, int)}
            self._const = {"q_owner": wp.array(q_owner, dtype=int), "v_owner": wp.array(v_owner, dtype=int),
                           "is_vz": wp.array(is_vz, dtype=int),
                           "actadr": wp.array(np.asarray(c.shake_actadr, np.int32).reshape(-1) if k else [0], dtype=int),
                           "actid": wp.array(np.asarray(c.shake_act, np.int32).reshape(-1) if k else [0], dtype=int)}
        self.use_graph = bool(graph) and self.device.is_cuda
        self._graph = None

    # -- device side --------------------------------------------------------------------------
    def _steps(self) -> None:
        wp, mjw, m, d = self._wp, self._mjw, self.m, self.d
        controls, hold_qpos, hold_qvel, track = _kernels()
        i, k, c = self._in, self._const, self.controls
        B = self.nworld
        dt = float(self.model.opt.timestep)
        for j in range(self.chunk_steps):
            wp.launch(controls, dim=B, inputs=[j, i["k0"], self.segment_steps, dt, len(c.shake_act), i["targets"],
                                               k["actadr"], k["actid"], int(c.lid_act), int(c.lid_vadr),
                                               i["lid_start"], i["lid_force"], self.kv_max, self.lid_hold_damping,
                                               float(self.lid_ramp_steps), d.act, d.ctrl, d.qvel])
            mjw.step(m, d)
            wp.launch(hold_qpos, dim=(B, self.model.nq), inputs=[j, i["k0"], k["q_owner"], i["release"], i["frozen"],
                                                                 i["lid_start"], i["hold"], d.qpos])
            wp.launch(hold_qvel, dim=(B, self.model.nv), inputs=[j, i["k0"], k["v_owner"], k["is_vz"], i["release"],
                                                                 i["frozen"], i["lid_start"], i["vcap"], i["damping"],
                                                                 d.qvel])
            wp.launch(track, dim=B, inputs=[d.nefc, d.nacon, d.overflow, _OVERFLOW_ITERATIONS, i["peak_nefc"],
                                            i["peak_nacon"], i["iters"]])

    # -- host side ----------------------------------------------------------------------------
    def start(self, qpos: np.ndarray) -> None:
        """Set B initial states (zero velocities, zero activations); step counter 0."""
        qpos = np.asarray(qpos, np.float32)
        if qpos.shape != (self.nworld, self.model.nq):
            raise ValueError(f"qpos shape {qpos.shape}: must be (B, nq) = ({self.nworld}, {self.model.nq})")
        self.d.qpos.assign(qpos)
        self.d.qvel.zero_()
        if self.model.na:
            self.d.act.zero_()
        self.step = 0

    def snapshot(self) -> dict[str, np.ndarray]:
        """The device state now, for a checkpoint: qpos (B, nq), qvel (B, nv), act (B, na) and
        the solver's warm start qacc_warmstart (B, nv)."""
        return {k: getattr(self.d, k).numpy().copy() for k in STATE}

    def restore(self, state: dict, step: int) -> None:
        """Set the state of :meth:`snapshot` and the step counter."""
        for k in STATE:
            getattr(self.d, k).assign(np.asarray(state[k], np.float32))
        self.step = int(step)

    def chunk(self, inp: ChunkInputs, vcap) -> dict:
        """Advance every world one chunk; returns the stats of
        :meth:`.stepper.ProtocolStepper.chunk` ('max_speed' (B,), 'lid_speed' (B,), peaks,
        flags, 'qpos' (B, nq)).

        Raises:
            BudgetOverflow, SimulationDiverged: as :class:`~.backend.MjxBatch`.
        """
        wp, i = self._wp, self._in
        B, k = self.nworld, len(self.controls.shake_act)
        i["k0"].assign(np.array([self.step], np.int32))
        i["hold"].assign(np.asarray(inp.hold, np.float32))
        i["release"].assign(np.asarray(inp.release, np.int32))
        i["frozen"].assign(np.asarray(inp.frozen, np.int32))
        if k:
            i["targets"].assign(np.asarray(inp.targets, np.float32).reshape(B, self.segments + 1, k))
        i["lid_start"].assign(np.asarray(inp.lid_start, np.int32))
        i["lid_force"].assign(np.asarray(inp.lid_force, np.float32))
        i["vcap"].assign(np.broadcast_to(np.asarray(vcap, np.float32), (B,)).copy())
        i["damping"].assign(inp.damping_or_ones().astype(np.float32))
        for name in ("peak_nefc", "peak_nacon", "iters"):
            i[name].zero_()
        with wp.ScopedDevice(self.device):
            if self.use_graph:
                if self._graph is None:
                    with wp.ScopedCapture() as cap:
                        self._steps()
                    self._graph = cap.graph
                wp.capture_launch(self._graph)
            else:
                self._steps()
            wp.synchronize_device(self.device)
        qpos, qvel = self.d.qpos.numpy().astype(float), self.d.qvel.numpy().astype(float)
        self.step += self.chunk_steps
        lay = self.layout
        released = (self.step >= np.asarray(inp.release)) & ~np.asarray(inp.frozen, bool)[:, None]
        v = np.linalg.norm(qvel[:, lay.dofadr[:, None] + np.arange(3)], axis=2)
        c = self.controls
        stats = {"max_speed": np.where(released, v, 0.0).max(axis=1, initial=0.0),
                 "finite": np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1),
                 "lid_speed": qvel[:, c.lid_vadr] if c.lid_act >= 0 else np.zeros(B),
                 "peak_nefc": i["peak_nefc"].numpy(), "peak_nacon": i["peak_nacon"].numpy(),
                 "overflow": self.d.overflow.numpy(), "iterations": i["iters"].numpy()}
        check_chunk_stats(stats, self.step, "warp", self.budget)
        stats["qpos"] = qpos
        return stats


__all__ = ["WarpProtocolStepper"]
