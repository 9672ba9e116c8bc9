"""The whole pack protocol in one MJX batch: beds, actuated shaking, the lid, per-world rest.

:func:`plan_protocol_batch` builds, from the group's first spec, the scene the CPU protocol
builds (``new_pack_scene``: the container on its shaker joints with position servos, the lid
on its slide joint with its force actuator), every grain added and released, and stages each
world from its own spec's seed, bed after bed in one lattice column above the container
(bed 0 lowest). :func:`run_protocol` then runs each world through the spec's phases with its
own clock: pour bed by bed (a bed is released once the bed below is at rest), shake until the
interior solid fraction stops rising (the CPU's plateau rule and measure, on the batch's
poses) or ``shaking.duration``, home, settle, press with the lid, freeze. A finished world is
frozen (:mod:`.stepper`); the batch ends when every world is finished, failed or out of
time. :func:`finish_protocol_packs` turns the final poses into packs as the CPU protocol does
(contacts by a CPU ``mj_forward`` with the lid's force applied).

**Rest.** A world is at rest after :data:`REST_CHUNKS` chunk ends at which its fastest grain,
or else its fastest grain's mean speed (net displacement / time) over the chunk, or over the
last :data:`..settle.QUENCHED_WINDOW_SECONDS` once the phase is damped (below), is below
:data:`FREEZE_SPEED_FACTOR` x the settle speed: the rule of :mod:`..rest`, which backend
'cpu' applies at each settle tick. The mean speed recognises a jammed frictionless pack whose
grains jitter in place (solver noise, no net motion). A rest by the mean speed while a grain
moves faster than :data:`..settle.VIOLENT_RATTLE` settle speeds warns, and the world records
it (``worlds[w]['rattles']``).

**Quench.** As on the CPU (:func:`..settle.settle`), a rest phase (a bed's rest, the settling
after shaking) that has not ended ``solver.quench_after`` s after it began damps its world's
grains with the time constant ``quench_tau`` until the phase ends: every step each grain
velocity is multiplied by ``1 / (1 + dt / tau)``, what the CPU's implicit joint damping does to
a free grain. A bed's rest begins when its last grain has fallen (``Bed.fall_steps`` after its
last release); the world records when it was damped (``worlds[w]['quenched']``).

**Realizations share grains.** Every world of a batch has the grains (shapes and sizes) of
the batch's first spec (one model); worlds differ by staging, release order, shaking targets
and dynamics. Sample the shape and size distributions with several batches.

What a batch cannot do is refused by :func:`check_protocol_batchable` with a ValueError that
says why and suggests backend 'cpu'.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import mujoco
import numpy as np

from ..rest import MeanSpeedWindow, rest_speed
from .backend import WarpBudget, check_mjx_compatible
from .staging import WALL_CLEARANCE, GrainLayout, batch_key, grain_layout, stage_column
from .stepper import NOT_YET, ChunkInputs, Controls, ProtocolStepper

REST_CHUNKS = 2
"""Consecutive chunk ends below the freeze speed that count as at rest (as the MJX pour)."""
FREEZE_SPEED_FACTOR = 0.5
"""A world is at rest once its fastest grain is below this x the settle speed (see
``pour.FREEZE_SPEED_FACTOR`` for the measurement that chose it)."""

# phases of a world
POUR, SHAKE, HOME, SETTLE, PRESS, DONE, FAILED = range(7)
PHASE_NAMES = ("pour", "shake", "home", "settle", "press", "done", "failed")


@dataclass(frozen=True)
class Bed:
    """One bed of a staged batch: which grains, and when they fall once the bed starts.

    Attributes:
        grains: (m,) grain indices.
        offset: (B, m) int steps after the bed's start at which each grain is released.
        fall_steps: steps after the bed's last release for its column to land (1.2 x the
            column's height over the fall-speed cap).
        rest_time: the layer's shortest rest, s.
        shake_after: shake the bed once it is at rest (``layer.shake = 'after'``).
        name: the layer's name.
    """

    grains: np.ndarray
    offset: np.ndarray
    fall_steps: int
    rest_time: float
    shake_after: bool
    name: str


@dataclass
class ProtocolResult:
    """Outcome of :func:`run_protocol`.

    Attributes:
        qpos: (B, nq) final states (float64 copies).
        phase: (B,) final phase of each world (DONE, or FAILED / not finished).
        steps: batch steps taken; sim_time: simulated s.
        worlds: per world: phase start times (s), shaking history, stop reason, lid
            diagnostics, failure message; 'speed_trace': at each chunk end while the world
            runs, (simulated s, fastest grain m/s, fastest mean speed over the rest rule's
            window m/s) (the rest rule compares the lower of the two with the freeze speed).
        wall: seconds: 'first_chunk' (JIT and kernel builds included), 'run' (all chunks),
            'host' (the host's share: rest tests, plateau measure).
        diagnostics: peak contacts / rows, chunks.
        checkpoint: where a batch stopped by its wall-clock deadline stands (``run_protocol``'s
            ``resume``); None otherwise.
    """

    qpos: np.ndarray
    phase: np.ndarray
    steps: int
    sim_time: float
    worlds: list[dict]
    wall: dict[str, float]
    diagnostics: dict[str, Any] = field(default_factory=dict)
    checkpoint: dict | None = None

    @property
    def done(self) -> np.ndarray:
        return self.phase == DONE


def container_frame(qpos: np.ndarray, controls: Controls, layout: GrainLayout) -> np.ndarray:
    """(n, 3) grain centroids in the container's frame (floor centre at the origin) from one
    world's qpos (nq,): the container's slides translate it, its hinges rx then ry rotate it
    about its bottom centre (MuJoCo composes a body's joints in order)."""
    pos = qpos[layout.qposadr[:, None] + np.arange(3)]
    t = np.zeros(3)
    rot = np.eye(3)
    for kind, qa in zip(controls.shake_kind, controls.shake_qadr):
        v = float(qpos[qa])
        if kind in ("x", "y", "z"):
            t["xyz".index(kind)] = v
        else:
            c, s = math.cos(v), math.sin(v)
            r = np.array([[1, 0, 0], [0, c, -s], [0, s, c]]) if kind == "rx" else \
                np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
            rot = rot @ r
    return (pos - t) @ rot


def run_protocol(stepper: ProtocolStepper, plan, *, max_time: float | None = None, on_chunk=None,
                 deadline: float | None = None, resume: dict | None = None) -> ProtocolResult:
    """Run every world of ``plan`` through its spec's protocol (see the module docstring).

    Args:
        stepper: the device stepper (its segment length = one shaking step).
        plan: a batch plan with ``specs``, ``pop``, ``opts``, ``layout`` (scene layout),
            ``staged_qpos`` (B, nq), ``beds`` (list of :class:`Bed`), ``vcap`` (m/s),
            ``shakers`` (one random-target source per world or None), ``volumes`` (n,) m^3,
            ``column_top`` (m).
        max_time: simulated seconds before the batch stops (unfinished worlds stay in their
            phase); default: the sum of the phases' own caps.
        on_chunk: optional callable(step, stats, phase) after every chunk.
        deadline: ``time.time()`` at which the batch stops whatever its worlds' phases (a
            device call's wall-clock limit); unfinished worlds are reported as such and the
            result carries a ``checkpoint``.
        resume: a result's ``checkpoint`` (of the same plan, re-planned from the same specs):
            go on from there (the device state with the solver's warm start, every world's
            phase and clock, the shakers' random streams).

    Returns:
        The result; worlds that did not finish are reported, not raised.
    """
    from ..compaction import LID_FORCE_TOLERANCE, LID_GAP, LID_HOLD, LID_RAMP, _plateau
    from ..monitor import interior_solid_fraction
    from ..settle import QUENCHED_WINDOW_SECONDS, SETTLE_CHECKS, warn_if_violent_rattle

    spec = plan.specs[0]               # what every world shares: protocol, shaking, lid
    B = stepper.nworld
    dt = float(stepper.model.opt.timestep)
    ctl = stepper.controls
    lay = stepper.layout
    units = [plan.unit(w) for w in range(B)]      # a world's own grains, container and options
    settle_speed = np.array([u.opts.settle_speed for u in units])
    quench_steps = np.array([u.opts.quench_after / dt if math.isfinite(u.opts.quench_after) else NOT_YET
                             for u in units]).round().astype(np.int64)
    quench_factor = np.array([1.0 / (1.0 + dt / u.opts.quench_tau) if u.opts.quench_tau > 0 else 1.0 for u in units])
    v_freeze = FREEZE_SPEED_FACTOR * settle_speed
    max_layer_time = np.array([u.opts.max_layer_time for u in units])
    sh = spec.shaking
    d_mean = np.array([float(u.pop.diameter.mean()) for u in units])
    uses_shake = spec.protocol in ("dense", "compacted")
    uses_lid = spec.uses_lid
    force = np.array([spec.lid.pressure * u.layout.lid_area if uses_lid else 0.0 for u in units])
    kv_max = -float(stepper.model.actuator_biasprm[ctl.lid_act, 2]) if ctl.lid_act >= 0 else 0.0
    S = stepper.segments
    k = len(ctl.shake_act)
    perm = None
    if plan.shakers is not None and k:
        names = [j.removeprefix("container_") for j in plan.shakers[0].joints]
        perm = np.array([names.index(kind) for kind in ctl.shake_kind])
    if max_time is None:
        max_time = len(plan.beds) * max_layer_time.max() + (sh.duration + max_layer_time.max() if uses_shake else 0) \
            + (LID_RAMP + spec.lid.press_time if uses_lid else 0)
    max_steps = int(math.ceil(max_time / dt))

    tasks = []                                   # the spec's phases, in order
    for b, bd in enumerate(plan.beds):
        tasks.append(("pour", b))
        if bd.shake_after:
            tasks.append(("shake", b))
    if uses_shake:
        tasks.append(("shake", None))
    if uses_lid:
        tasks.append(("press", None))

    hold = np.array(plan.staged_qpos, float)
    release = np.full((B, lay.n), NOT_YET, np.int64)
    frozen = np.zeros(B, bool)
    phase = np.full(B, POUR)
    task = np.zeros(B, int)
    t_phase = np.zeros(B, np.int64)
    check_from = np.zeros(B, np.int64)
    calm = np.zeros(B, int)
    cur = np.zeros((B, k))
    lid_start = np.full(B, NOT_YET, np.int64)
    lid_force = np.zeros(B)
    quench_from = np.full(B, NOT_YET, np.int64)   # step from which the current rest phase is damped
    worlds: list[dict] = [{"events": [], "shakes": [], "quenched": [], "speed_trace": []} for _ in range(B)]
    history: list[tuple[list, list]] = [([], []) for _ in range(B)]
    speeds = np.full((B, 2), np.nan)          # fastest grain, fastest chunk-mean speed (m/s)

    def interior(w, qpos):
        pos = container_frame(qpos, ctl, lay)
        return interior_solid_fraction(units[w].pop.container, pos, units[w].volumes).solid_fraction

    def begin(w, now, qpos):
        """Start world w's current task (or finish the world after the last)."""
        if task[w] >= len(tasks):
            return finish(w, now, qpos, DONE)
        kind, b = tasks[task[w]]
        worlds[w]["events"].append((f"{kind} {plan.beds[b].name if b is not None else ''}".strip(), now * dt,
                                    *speeds[w]))
        t_phase[w], calm[w] = now, 0
        quench_from[w] = NOT_YET
        if kind == "pour":
            bd = plan.beds[b]
            release[w, bd.grains] = now + bd.offset[w]
            landed = now + int(bd.offset[w].max()) + bd.fall_steps
            check_from[w] = landed + int(round(bd.rest_time / dt))
            quench_from[w] = landed + quench_steps[w]
            phase[w] = POUR
        elif kind == "shake":
            phase[w] = SHAKE
            history[w] = ([0.0], [interior(w, qpos)])
        else:
            top = float(np.max(qpos[lay.qposadr + 2] + lay.rbound))
            hold[w, ctl.lid_qadr] = top + LID_GAP * d_mean[w] - units[w].layout.lid_park_height
            lid_start[w], lid_force[w] = now + 1, force[w]
            t_phase[w] = now + 1
            phase[w] = PRESS

    def next_task(w, now, qpos):
        task[w] += 1
        begin(w, now, qpos)

    def rested(w, now, qpos, label):
        """World w's rest phase is over; warn if it ended by the mean speed with a violent rattle."""
        if warn_if_violent_rattle(f"world {w}: {label}", speeds[w, 1], speeds[w, 0], settle_speed[w], stacklevel=4):
            worlds[w].setdefault("rattles", []).append((label, now * dt, *speeds[w]))
        next_task(w, now, qpos)

    def finish(w, now, qpos, how, message=None):
        phase[w] = how
        quench_from[w] = NOT_YET
        frozen[w] = True
        hold[w] = qpos
        worlds[w]["events"].append((PHASE_NAMES[how], now * dt, *speeds[w]))
        if message:
            worlds[w]["failure"] = message

    peaks = {"peak_nacon": 0, "peak_nefc": 0, "chunks": 0}
    # each world's grains' mean speed (..rest): over the last chunk, over the last
    # QUENCHED_WINDOW_SECONDS once its rest phase is damped (as backend 'cpu', ..settle)
    chunk_s = stepper.chunk_steps * dt
    grain_ids = np.arange(lay.n)
    windows = [MeanSpeedWindow(chunk_s) for _ in range(B)]
    # the per-world arrays a checkpoint holds (updated in place while the batch runs)
    state = {"hold": hold, "release": release, "frozen": frozen, "phase": phase, "task": task, "t_phase": t_phase,
             "check_from": check_from, "calm": calm, "cur": cur, "lid_start": lid_start, "lid_force": lid_force,
             "speeds": speeds, "quench_from": quench_from}
    if resume is None:
        for w in range(B):
            begin(w, 0, hold[w])
            windows[w].update(grain_ids, hold[w, lay.qposadr[:, None] + np.arange(3)], 0.0)
        stepper.start(hold)
    else:
        if resume["state"]["hold"].shape != hold.shape:
            raise ValueError(f"resume: a checkpoint of {resume['state']['hold'].shape[0]} worlds for a plan of {B}")
        for name, value in resume["state"].items():
            state[name][...] = value
        windows[:] = resume["windows"]
        worlds[:], history[:] = resume["worlds"], resume["history"]
        peaks.update(resume["peaks"])
        for sh_, st in zip(plan.shakers or [], resume["shaker_states"]):
            sh_.rng.bit_generator.state = st
        stepper.restore(resume["device"], resume["step"])
    wall = {"first_chunk": math.nan, "run": 0.0, "host": 0.0}
    t_run = time.perf_counter()
    stopped_by = f"batch cap {max_time:.3g} s"
    checkpoint = None
    while True:
        targets = np.repeat(cur[:, None, :], S + 1, axis=1)
        for w in np.flatnonzero(phase == SHAKE):
            for s in range(S):
                t = plan.shakers[w].random_target()
                targets[w, s + 1] = t[perm] if perm is not None else t
        homing = phase == HOME
        targets[homing, 1:] = 0.0
        quenched = stepper.step >= quench_from
        for w in np.flatnonzero(quenched):
            q = worlds[w].setdefault("quenched", [])
            if not q or q[-1][1] != quench_from[w]:
                q.append((PHASE_NAMES[phase[w]], int(quench_from[w]), stepper.step * dt))
        tc = time.perf_counter()
        stats = stepper.chunk(ChunkInputs(hold, np.minimum(release, NOT_YET).astype(np.int32), frozen, targets,
                                          np.minimum(lid_start, NOT_YET).astype(np.int32), lid_force,
                                          np.where(quenched, quench_factor, 1.0)), plan.vcap)
        if peaks["chunks"] == 0:
            wall["first_chunk"] = time.perf_counter() - tc
        peaks["chunks"] += 1
        peaks["peak_nacon"] = max(peaks["peak_nacon"], int(np.max(stats["peak_nacon"])))
        peaks["peak_nefc"] = max(peaks["peak_nefc"], int(np.max(stats["peak_nefc"])))
        th = time.perf_counter()
        cur[...] = targets[:, -1]
        now = stepper.step
        qpos = stats["qpos"]
        pos = qpos[:, lay.qposadr[:, None] + np.arange(3)]                       # (B, n, 3)
        # the rest rule (..rest): the fastest grain now, or its mean speed over the window if lower
        for w in range(B):
            windows[w].window = QUENCHED_WINDOW_SECONDS if quenched[w] else chunk_s
        grain_mean = np.array([windows[w].update(grain_ids, pos[w], now * dt) for w in range(B)])
        speed = rest_speed(stats["max_speed"], grain_mean)
        speeds[:] = np.stack([stats["max_speed"], grain_mean], 1)
        for w in range(B):
            p = phase[w]
            if p in (DONE, FAILED):
                continue
            worlds[w]["speed_trace"].append((now * dt, float(speeds[w, 0]), float(speeds[w, 1])))
            age = (now - t_phase[w]) * dt
            if p == POUR:
                if now >= check_from[w]:
                    calm[w] = calm[w] + 1 if speed[w] < v_freeze[w] else 0
                    if calm[w] >= REST_CHUNKS:
                        rested(w, now, qpos[w], f"layer '{plan.beds[tasks[task[w]][1]].name}'")
                        continue
                if age > max_layer_time[w]:
                    finish(w, now, qpos[w], FAILED,
                           f"layer '{plan.beds[tasks[task[w]][1]].name}': not at rest after {age:.2f} s simulated (fastest grain "
                           f"{speed[w]:.3g} m/s, freezing below {v_freeze[w]:.3g} m/s)")
            elif p == SHAKE:
                times, values = history[w]
                times.append(age)
                values.append(interior(w, qpos[w]))
                rise = _plateau(times, values, sh.plateau_window, sh.plateau_tolerance)
                plateau = rise is not None and rise < sh.plateau_tolerance
                if plateau or age >= sh.duration - 0.5 * dt:
                    worlds[w]["shakes"].append({"time": age, "reason": "plateau" if plateau else "duration",
                                                "last_rise": rise, "history": {"time": times, "solid_fraction": values}})
                    phase[w], t_phase[w] = HOME, now
            elif p == HOME:
                phase[w], t_phase[w], calm[w] = SETTLE, now, 0
                quench_from[w] = now + quench_steps[w]
            elif p == SETTLE:
                calm[w] = calm[w] + 1 if speed[w] < v_freeze[w] else 0
                if calm[w] >= REST_CHUNKS and age >= 0.1:
                    worlds[w]["shakes"][-1]["settle_time"] = age
                    rested(w, now, qpos[w], "settling after shaking")
                elif age > max_layer_time[w]:
                    finish(w, now, qpos[w], FAILED, f"settling after shaking: not at rest after {age:.2f} s simulated "
                           f"(fastest grain {speed[w]:.3g} m/s, freezing below {v_freeze[w]:.3g} m/s)")
            elif p == PRESS:
                f = age / LID_RAMP
                fade = max(stepper.lid_hold_damping, math.exp(-max(0.0, f - 1.0)))
                lid_still = abs(kv_max * fade * float(stats["lid_speed"][w])) < LID_FORCE_TOLERANCE * force[w]
                calm[w] = calm[w] + 1 if speed[w] < settle_speed[w] and lid_still else 0
                if calm[w] >= SETTLE_CHECKS and age >= LID_RAMP + LID_HOLD:
                    worlds[w]["lid"] = {"time": age, "at_rest": True}
                    next_task(w, now, qpos[w])
                elif age > LID_RAMP + spec.lid.press_time:
                    worlds[w]["lid"] = {"time": age, "at_rest": False, "lid_speed": float(stats["lid_speed"][w]),
                                        "max_grain_speed": float(speed[w])}
                    next_task(w, now, qpos[w])
        wall["host"] += time.perf_counter() - th
        if on_chunk is not None:
            on_chunk(now, stats, phase.copy())
        if np.isin(phase, (DONE, FAILED)).all() or now >= max_steps:
            break
        if deadline is not None and time.time() >= deadline:
            stopped_by = "the wall-clock deadline"
            checkpoint = copy.deepcopy({"step": now, "device": stepper.snapshot(), "worlds": worlds, "history": history,
                                        "peaks": peaks, "state": state, "windows": windows,
                                        "shaker_states": [x.rng.bit_generator.state for x in plan.shakers or []]})
            break
    wall["run"] = time.perf_counter() - t_run
    for w in range(B):
        if phase[w] not in (DONE, FAILED):
            worlds[w]["failure"] = (f"not finished after {now * dt:.2f} s simulated ({stopped_by}), "
                                    f"phase '{PHASE_NAMES[phase[w]]}'")
        worlds[w]["phase"] = PHASE_NAMES[phase[w]]
    return ProtocolResult(qpos, phase, now, now * dt, worlds, wall, peaks, checkpoint)



def _cpu_only(what: str) -> ValueError:
    return ValueError(f"backend 'mjx' cannot batch {what}; use backend 'cpu' (or 'dask') for such specs")


def check_protocol_batchable(spec) -> None:
    """Refuse what the batched protocol does not do.

    Batches: protocols 'loose', 'dense' and 'compacted', several beds, ``layer.shake`` 'none'
    or 'after', a lid in pressure mode, any size distribution and random shapes (one library
    per batch: every world uses the grains of the batch's first spec).

    Raises:
        ValueError: naming the field and suggesting backend 'cpu'.
    """
    for layer in spec.layers:
        if layer.shake in ("during", "both"):
            raise _cpu_only(f"layer '{layer.name}' with shake = '{layer.shake}' (shaking while grains are still "
                            "released; the batch shakes a bed only once it is at rest: use 'after')")
        if layer.cement or layer.disappear:
            raise _cpu_only(f"layer '{layer.name}' that {'cements' if layer.cement else 'disappears'} (that changes "
                            "the model's structure between beds, which every world of a batch shares)")
    if spec.uses_lid and spec.lid.mode != "pressure":
        raise _cpu_only(f"lid.mode = '{spec.lid.mode}' (the batched lid presses with a force: mode 'pressure')")


@dataclass
class ProtocolPlan:
    """Host-side state of one batched protocol (see :func:`plan_protocol_batch`).

    Attributes:
        specs: one a world. pop, opts, layout: population, solver options, scene layout (of
            the first spec). sim: CPU simulation of the same scene (packs' contacts).
        mjx_model: the model given to MJX (sleeping off; container sleep policy 'auto'; the
            lid actuator's largest damping).
        staged_qpos: (B, nq) staged poses. beds: :class:`~.mjx_protocol.Bed` per layer.
        vcap: fall-speed cap, m/s. shakers: per world a Shaker drawing its targets from its
            own spec's seed (None without shaking). volumes: (n,) collided volumes, m^3.
        column_top: z of the staged column's top, m.
        mjspec: the scene's ``mujoco.MjSpec`` (what :mod:`.units` merges shape libraries into).
    """

    specs: list
    pop: Any
    opts: Any
    layout: Any
    sim: Any
    mjx_model: mujoco.MjModel
    staged_qpos: np.ndarray
    beds: list
    vcap: float
    shakers: list | None
    volumes: np.ndarray
    column_top: float
    mjspec: Any = None

    @property
    def nworld(self) -> int:
        return len(self.specs)

    def unit(self, world: int) -> "ProtocolPlan":
        """The plan that holds world ``world``'s grains, container and options: this one
        (a merged batch, :class:`.units.MergedPlan`, answers with the world's own unit)."""
        return self

    @property
    def library_seed(self) -> int:
        """Seed of the spec whose grains (shapes and sizes) every world uses."""
        return int(self.specs[0].seed)


def plan_protocol_batch(specs, impl: str, map=map) -> ProtocolPlan:
    """Build the scene of a batch of specs that differ only by seed and stage every world
    (:func:`~.staging.stage_column`, bed after bed; ``map`` maps the worlds' staging, e.g. a
    process pool's).

    Raises:
        ValueError: a spec that does not batch, specs that differ by more than the seed, or
            a geom pair ``impl`` cannot collide.
    """
    from ...plan.population import plan_population
    from ...scene import builder
    from ..compaction import LID_SPEED
    from ..cpu import Simulation
    from ..monitor import collision_volumes
    from ..assemble import new_pack_scene
    from ...container import lattice_half_extent

    specs = list(specs)
    for s in specs:
        check_protocol_batchable(s)
    if len({batch_key(s) for s in specs}) != 1:
        raise ValueError("one MJX batch holds specs that differ only by their seed")
    spec = specs[0]
    pop = plan_population(spec)
    opts, layout, mjs, shaker = new_pack_scene(spec, pop)
    idx = np.arange(pop.n)
    builder.add_grains(mjs, pop, idx, opts, layout)
    builder.set_released_in_spec(mjs, idx)
    sim = Simulation.all_released(pop, opts, mjs, layout)  # the packs' contacts and poses
    if spec.uses_shaker:
        # MuJoCo Warp has no per-body sleep policy 'allowed' (and the batch does not sleep)
        mjs.body("container").sleep = mujoco.mjtSleepPolicy.mjSLEEP_AUTO
    model = mjs.compile()
    model.opt.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    if (np.asarray(model.geom_condim) == 1).all():
        # frictionless: one normal row a contact whatever the cone (impl='jax' has no elliptic condim 1)
        model.opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    if spec.uses_lid:
        a = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid")
        force = spec.lid.pressure * layout.lid_area
        model.actuator_biasprm[a, :3] = [0.0, 0.0, -force / (LID_SPEED * float(pop.diameter.mean()))]
    check_mjx_compatible(model, impl)
    lay = grain_layout(model)
    d_max = float(2 * pop.radius.max())
    half = lattice_half_extent(pop.container, WALL_CLEARANCE * d_max)
    drop = opts.drop_height * float(pop.diameter.mean())
    qpos = np.tile(np.asarray(model.qpos0, float), (len(specs), 1))
    beds, z = [], float(pop.container.size[2])
    vcap = math.inf
    for b, layer in enumerate(spec.layers):
        grains = np.flatnonzero(pop.layer == b)
        if len(grains) == 0:
            continue
        sub = replace(lay, body=lay.body[grains], qposadr=lay.qposadr[grains], dofadr=lay.dofadr[grains],
                      rbound=lay.rbound[grains])
        st = stage_column(model, [int(x.seed) for x in specs], half_extent=half, z_start=z, drop_height=drop,
                          stream=b, layout=sub, map=map)
        cols = sub.qposadr[:, None] + np.arange(7)
        qpos[:, cols] = st.qpos[:, cols]
        vcap = st.schedule.max_fall_speed
        fall = z / vcap  # the last grain's fall from the column's bottom to the floor, at most
        beds.append(Bed(grains, st.schedule.release_step.astype(np.int64),
                               int(math.ceil(1.2 * fall / opts.timestep)), float(layer.rest_time),
                               layer.shake == "after", layer.name))
        z = st.top
    if spec.uses_lid:
        lid = Controls.of(model)
        qpos[:, lid.lid_qadr] = z + 2 * d_max - layout.lid_park_height  # above the column until the press
    shakers = None
    if shaker is not None:
        shakers = [replace(shaker, rng=np.random.default_rng(np.random.SeedSequence([int(s.seed), 2])))
                   for s in specs]
    volumes = collision_volumes(pop.shapes, pop.shape_id, pop.diameter)
    return ProtocolPlan(specs, pop, opts, layout, sim, model, qpos, beds, vcap, shakers, volumes, z, mjs)


def new_stepper(plan, impl: str, chunk_time: float = 0.05, budget: WarpBudget | None = None):
    """The stepper for ``plan``: a segment is one shaking step (1 / shaking.frequency, in
    whole timesteps), a chunk about ``chunk_time`` s of whole segments.

    A :class:`ProtocolPlan` is stepped through MJX (:class:`~.stepper.ProtocolStepper`), or
    with impl='cpu' by MuJoCo's C library, world after world (:class:`.cpu_stepper.CpuProtocolStepper`,
    float64: the reference); a merged plan of several units (:class:`.units.MergedPlan`,
    impl='warp' only) by MuJoCo Warp directly with its per-world model arrays
    (:class:`.warp_stepper.WarpProtocolStepper`).
    """
    from ..compaction import LID_HOLD_DAMPING, LID_RAMP

    dt = plan.opts.timestep
    spec = plan.specs[0]
    seg = max(1, int(round(1.0 / spec.shaking.frequency / dt))) if spec.uses_shaker else \
        max(1, int(round(chunk_time / dt)))
    segments = max(1, int(round(chunk_time / (seg * dt))))
    kw = dict(segment_steps=seg, segments=segments, lid_ramp_steps=int(round(LID_RAMP / dt)),
              lid_hold_damping=LID_HOLD_DAMPING, budget=budget)
    if impl == "cpu":
        if hasattr(plan, "world_fields"):
            raise ValueError("impl = 'cpu': steps one unit's plan (a merged batch's per-world model arrays are "
                             "MuJoCo Warp's); plan each world alone (units.plan_own_worlds)")
        from .cpu_stepper import CpuProtocolStepper

        return CpuProtocolStepper(plan.mjx_model, plan.nworld, **kw)
    if hasattr(plan, "world_fields"):
        if impl != "warp":
            raise ValueError(f"impl = {impl!r}: a merged batch of several shape libraries runs on impl='warp' only "
                             "(MJX's JAX collision table is fixed when it traces)")
        from .warp_stepper import WarpProtocolStepper

        return WarpProtocolStepper(plan.mjx_model, plan.nworld, world_fields=plan.world_fields(), **kw)
    return ProtocolStepper(plan.mjx_model, plan.nworld, impl=impl, **kw)


def finish_protocol_packs(plan: ProtocolPlan, result: ProtocolResult, provenance: dict | None = None,
                          strict: bool = True) -> list:
    """One Pack per finished world (None for a world that failed), assembled and checked as
    the CPU protocol's: contacts by a CPU ``mj_forward`` (float64, every grain awake, the
    lid's force applied), the lid's final height and the vertical force on it.

    Args:
        strict: raise when a finished world's pack fails its checks; False: that world's
            pack is None and the reason goes to ``result.worlds[w]['failure']``.

    Raises:
        RunFailed: a grain of a finished world ended outside the container (``strict``).
    """
    from ...pack import LidState
    from ..assemble import assemble_pack, check_pack, provenance as base_provenance
    from ..compaction import lid_contacts, lid_height

    sim = plan.sim
    m = sim.model
    lid_act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid") if plan.specs[0].uses_lid else -1
    packs = []
    for w, spec in enumerate(plan.specs):
        if result.phase[w] != DONE:
            packs.append(None)
            continue
        sim.reset_state(result.qpos[w])
        lid = None
        if lid_act >= 0:
            force = spec.lid.pressure * plan.layout.lid_area
            sim.data.ctrl[lid_act] = -force
            f, _, _ = lid_contacts(sim)
            lid = LidState(height=lid_height(sim), force=f, target_force=force, area=plan.layout.lid_area)
        prov = base_provenance(spec, plan.opts, "mjx", world=w, batch_size=plan.nworld,
                               library_seed=plan.library_seed, phases=result.worlds[w], **(provenance or {}))
        pack = assemble_pack(spec, sim, prov, lid)
        try:
            prov.update(check_pack(pack, plan.pop.radius, sim.gaps))
        except RuntimeError as e:
            if strict:
                raise
            result.worlds[w]["failure"] = str(e)
            pack = None
        packs.append(pack)
    return packs
