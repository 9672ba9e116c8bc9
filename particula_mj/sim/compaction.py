"""Dense packs: container shaking until the interior stops densifying, and a lid that presses.

Protocols (``PackSpec.protocol``), each a named sequence of phases run by
:func:`particula_mj.sim.protocol.build_pack`:

=============  =====================================  =========================================
protocol       phases                                 tuned by
=============  =====================================  =========================================
``loose``      pour every layer, rest                 ``layers[*].rest_time``, ``solver``
``dense``      pour, shake until plateau, rest        ``shaking.*`` (amplitude, rotation,
                                                      frequency, duration, plateau_window,
                                                      plateau_tolerance)
``compacted``  pour, shake until plateau, press       ``shaking.*`` and ``lid.*`` (mode,
               with the lid, rest                     pressure or height, mass, press_time)
=============  =====================================  =========================================

Per-layer shaking (``layers[k].shake`` = 'during', 'after', 'both') works under any protocol;
'during' shakes while the layer's grains are still waiting to be released, 'after' shakes the
settled layer until plateau. Cemented layers are welded to the container, so they move with
it while later layers are shaken.

**Shaking** (:class:`Shaker`) drives the container body through its joints (slides x, y, z
and hinges about x, y through the floor's centre) with position servos, never by teleporting
it (a mocap container gave 24 mm penetrations: the solver saw no wall velocity). Every
``1 / frequency`` s a new random target is drawn: translational, each of x, y, z uniform in
``[-p, p]`` with ``p = amplitude x`` the container's width; rotational, a rotation about a
uniformly random horizontal axis through the bottom centre by an angle uniform in
``[0, rotation]``. The servos' activations integrate their ctrl (the target's velocity), so
MuJoCo ramps each target linearly from the last one over the shaking step and the walls
always have a velocity. Gains come from each container joint's inertia (container plus the
grains it carries, from the compiled mass matrix) and the timestep: natural frequency
``omega = OMEGA_DT / timestep`` (``omega dt`` small enough for the explicit spring term,
several times the shaking frequency at the default timesteps), critically damped (the damping
term is integrated implicitly by ``implicitfast``).

Sleeping: MuJoCo never lets an actuated tree sleep by default, and such a container would
keep every grain touching it awake, so the builder allows the container to sleep with the
resting pack. A sleeping container ignores its servos (measured: not even their activations
integrate), so sleeping is switched off while shaking and back on afterwards (see
:func:`_set_sleep`); the pack falls asleep again by MuJoCo's own test.

**Plateau.** Every shaking step the interior solid fraction is estimated
(:func:`particula_mj.sim.monitor.interior_solid_fraction`: equivalent spheres, analytic slab
clipping, a region two mean diameters away from walls, floor and top surface). Shaking stops
when the mean over the last ``plateau_window`` s exceeds the mean over the window before by
less than ``plateau_tolerance``, or after ``duration`` s. The container then ramps back to its
rest pose over one shaking step and the pack settles (:func:`.settle.run_until_rest`).

**Lid** (:func:`press`). The lid's weight is gravity-compensated, so its actuator alone sets
the force on the pack (``lid.mass`` only sets its inertia). It is moved, while touching
nothing, to ``LID_GAP`` mean diameters above the highest grain, then

* pressure mode: its actuator becomes a force motor pushing down with ``pressure x area``
  (``area`` the lid's own, slightly smaller than the container's cross-section), ramped from
  zero over ``LID_RAMP`` s, with a damping term that caps the lid's approach speed at
  ``LID_SPEED`` mean diameters per second; once the force is fully applied the damping fades
  (time constant ``LID_RAMP``) to ``LID_HOLD_DAMPING`` of that. By default the lid has the
  mass of a dead weight of ``pressure x area`` (``scene.builder.lid_mass``): a light lid
  under a large force slams into the pack, and MuJoCo scales contact softness with the
  compiled masses (``invweight0``; an armature set at run time does not change it), so a
  light lid also sinks deeper into the grains. Damping makes no force at rest, so the
  settled force is exact, and the lid only counts as still when its damping force is below
  ``LID_FORCE_TOLERANCE`` of the target;
* height mode: the same motor, with ``pressure x area`` as the largest force, and the lid
  joint's lower limit at ``lid.height`` (a constraint as stiff as a contact, so no servo to
  tune): the lid stops at that height, the pack feeling whatever force holds it there, or,
  if the pack cannot be pushed that far with that force, higher (then
  ``diagnostics['height_reached']`` is false) instead of being crushed.

It is held until every grain is slower than the settle speed and the lid is still (at least
``LID_HOLD`` s after the ramp, at most ``lid.press_time`` s, then a warning); sleeping is off
meanwhile. The final height of its lower face and the vertical contact force the pack exerts
on it (sum of the lid contacts' normal forces times their normal's vertical component) go
into :class:`~particula_mj.pack.LidState`; the deepest lid contact during the whole press and
the number of grains above the lid go into the diagnostics.
"""

from __future__ import annotations

import math
import warnings
import weakref
from dataclasses import dataclass, field

import mujoco
import numpy as np

from .. import container
from ..pack import LID_ID, LidState
from ..scene import builder
from ..spec import Lid, Shaking
from .cpu import CEMENTED, PARKED, RELEASED, Simulation
from .monitor import collision_volumes, interior_solid_fraction
from ..plan.population import Population
from ..plan.presets import SolverOptions
from .settle import report, run_until_rest, settle

OMEGA_DT = 0.8
"""Container servo natural frequency x timestep (explicit spring term: keep well below 2)."""
SERVO_DAMPING = 1.0
"""Container servo damping ratio (critical)."""
TARGET_MARGIN = 1.5
"""Servo activation range as a multiple of the largest random target."""
LID_RAMP = 0.2
"""Time over which the lid's force (pressure mode) rises from zero, s."""
LID_SPEED = 2.0
"""Largest lid speed while it closes on the pack, mean diameters per second."""
LID_HOLD = 0.3
"""Shortest hold after the lid reached its full force or height, s."""
LID_GAP = 0.1
"""Gap left between the highest grain top and the lid when it is brought down, mean diameters."""
LID_HOLD_DAMPING = 0.1
"""Lid damping once its force is fully applied (reached with a decay time LID_RAMP), as a
fraction of the approach damping."""
LID_FORCE_TOLERANCE = 0.005
"""The lid counts as still when its damping force is below this fraction of its target force
(0.002 was not reached within 2 s on 500 frictional spheres at 1 kPa: the loaded pack creeps
at ~0.6 mm/s, MuJoCo's friction being soft)."""
LID_HEIGHT_TOLERANCE = 0.01
"""Height mode: the lid counts as at its height within this many mean diameters."""

PROTOCOLS = {
    "loose": ("pour", "rest"),
    "dense": ("pour", "shake", "rest"),
    "compacted": ("pour", "shake", "press", "rest"),
}
"""Phases of each protocol (see the module docstring)."""


def servo_gains(inertia: float, timestep: float, omega_dt: float = OMEGA_DT,
                damping: float = SERVO_DAMPING) -> tuple[float, float]:
    """Stiffness and damping of a position servo on a joint of effective inertia ``inertia``.

    Args:
        inertia: kg (slide) or kg m^2 (hinge).
        timestep: s.
        omega_dt: natural frequency x timestep.
        damping: damping ratio.

    Returns:
        (kp, kv): N/m and N s/m (or per radian).
    """
    omega = omega_dt / timestep
    return inertia * omega ** 2, 2.0 * damping * inertia * omega


def _set_sleep(sim: Simulation, on: bool) -> None:
    """Switch MuJoCo's island sleeping on (when the solver options allow it) or off.

    Measured on mujoco 4.0.1: a container asleep with its pack does not move when its
    servo targets change (the island stays asleep), so shaking runs with sleeping off;
    switching the flag off wakes every tree, and once it is back on, trees fall asleep
    again by MuJoCo's own test (a shaken 300-grain pack was asleep 0.1 s after shaking).
    A recompile (a new layer) restores the flag from the spec.
    """
    flag = int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    m = sim.model
    if on and sim.opts.sleep:
        m.opt.enableflags |= flag
    else:
        m.opt.enableflags &= ~flag


@dataclass
class Shaker:
    """Random targets for the container's servos.

    Create with :meth:`attach` (before the scene is compiled), then :meth:`bind` to the
    simulation. Coordinates are container joint values: metres for x, y, z, radians for the
    hinges rx, ry.

    Attributes:
        shaking: the spec's shaking settings.
        joints: container joint names, in actuator order.
        displacement: largest translational target per axis, m.
        period: shaking step (time between random targets), s.
        gains: joint name -> (kp, kv).
        rng: the random stream of the targets.
    """

    shaking: Shaking
    joints: tuple[str, ...]
    displacement: float
    period: float
    gains: dict[str, tuple[float, float]]
    rng: np.random.Generator
    sim: Simulation | None = None
    segment_end: float = -math.inf
    homing: bool = False
    shaking_now: bool = False
    max_tracking: float = 0.0
    _act: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    _qadr: np.ndarray = field(default_factory=lambda: np.zeros(0, int))

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def attach(cls, mjs: mujoco.MjSpec, shaking: Shaking, pop: Population, opts: SolverOptions,
               seed: int = 0) -> "Shaker":
        """Add the container servos to the scene ``mjs`` (built with a shaker) and return the
        shaker driving them.

        Args:
            mjs: the scene, before grains are added (a 'container' body with joints).
            shaking: the spec's shaking settings.
            pop: the population (its total mass loads the servos).
            opts: solver options (the timestep sets the gains).
            seed: the spec's seed; the targets are drawn from SeedSequence([seed, 2]).
        """
        joints = tuple(j.name for j in mjs.joints if j.name.startswith("container_"))
        if not joints:
            raise ValueError("the scene has no container joints: build it with shaking (builder.new_scene)")
        c = pop.container
        width = min(c.size[0], c.size[1])
        displacement = shaking.amplitude * width
        m = mjs.compile()
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, full)
        grain_mass = float((pop.density * pop.volume).sum())
        gains, limits = {}, {}
        for name in joints:
            j = m.joint(name)
            v = int(j.dofadr[0])
            inertia = full[v, v]
            if name in ("container_rx", "container_ry"):
                inertia += grain_mass * (c.size[2] / 2) ** 2  # grains carried, lever ~ half height
                limits[name] = TARGET_MARGIN * max(shaking.rotation, 1e-9)
            else:
                inertia += grain_mass
                limits[name] = TARGET_MARGIN * max(displacement, 1e-9)
            gains[name] = servo_gains(inertia, opts.timestep)
        builder.add_shaker_actuators(mjs, {k: g[0] for k, g in gains.items()},
                                     {k: g[1] for k, g in gains.items()}, limits)
        period = 1.0 / shaking.frequency
        omega = OMEGA_DT / opts.timestep
        if omega < 1.5 * (2 * math.pi * shaking.frequency):
            warnings.warn(f"shaking.frequency = {shaking.frequency} Hz is close to the container servo's natural "
                          f"frequency ({omega / 2 / math.pi:.3g} Hz at timestep {opts.timestep:.3g} s): the walls "
                          f"will follow the targets only partly; lower the frequency or the timestep", stacklevel=2)
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), 2]))
        return cls(shaking, joints, displacement, period, gains, rng)

    def bind(self, sim: Simulation) -> None:
        """Attach to the simulation (after every recompile the ids are looked up again)."""
        self.sim = sim

    def _ids(self, sim: Simulation) -> None:
        m = sim.model
        self._act = np.array([m.actuator(f"act_{j}").id for j in self.joints])
        self._qadr = np.array([m.jnt_qposadr[m.joint(j).id] for j in self.joints])

    # -- targets --------------------------------------------------------------------------
    def random_target(self) -> np.ndarray:
        """A random target for every container joint (see the module docstring)."""
        out = np.zeros(len(self.joints))
        s = self.shaking
        angle = s.rotation * self.rng.random()
        axis = 2 * math.pi * self.rng.random()
        for k, name in enumerate(self.joints):
            if name == "container_rx":
                out[k] = angle * math.cos(axis)
            elif name == "container_ry":
                out[k] = angle * math.sin(axis)
            else:
                out[k] = self.displacement * (2 * self.rng.random() - 1)
        return out

    def target(self, sim: Simulation) -> np.ndarray:
        """Current servo targets (activations)."""
        self._ids(sim)
        return sim.data.act[sim.model.actuator_actadr[self._act]].copy()

    def _ramp_to(self, sim: Simulation, goal: np.ndarray, duration: float) -> None:
        self._ids(sim)
        m, d = sim.model, sim.data
        adr = m.actuator_actadr[self._act]
        d.ctrl[self._act] = (goal - d.act[adr]) / duration
        self.segment_end = d.time + duration
        scale = np.array([self.shaking.rotation if j.endswith(("rx", "ry")) else self.displacement
                          for j in self.joints])
        on = scale > 0
        if self.shaking_now and on.any():
            err = np.abs(d.qpos[self._qadr] - d.act[adr])[on] / scale[on]
            self.max_tracking = max(self.max_tracking, float(err.max()))

    def start_step(self, sim: Simulation, duration: float | None = None) -> None:
        """Begin one shaking step: ramp the targets to a new random target over ``duration``
        (default: one period)."""
        self.shaking_now = True
        self.homing = False
        _set_sleep(sim, False)
        self._ramp_to(sim, self.random_target(), self.period if duration is None else duration)

    def start_home(self, sim: Simulation, duration: float | None = None) -> None:
        """Ramp the targets back to the rest pose over ``duration`` (default: one period)."""
        self.homing = True
        self._ramp_to(sim, np.zeros(len(self.joints)), self.period if duration is None else duration)

    def hold_home(self, sim: Simulation) -> None:
        """Targets exactly at rest, no motion; sleeping back on."""
        self._ids(sim)
        m, d = sim.model, sim.data
        d.ctrl[self._act] = 0.0
        d.act[m.actuator_actadr[self._act]] = 0.0
        self.homing = False
        self.shaking_now = False
        self.segment_end = -math.inf
        _set_sleep(sim, True)

    def tick(self, sim: Simulation) -> None:
        """Hook called before every pouring tick (layers with shake 'during'/'both'):
        shake while any grain of the layer waits to be released, then return to rest."""
        now = sim.data.time
        eps = 0.5 * sim.opts.timestep
        if (sim.status == PARKED).any():
            _set_sleep(sim, False)  # a recompile (new layer) restores the spec's flags
            if now >= self.segment_end - eps:
                self.start_step(sim)
        elif self.shaking_now or self.homing:
            if not self.homing:
                self.start_home(sim)
            elif now >= self.segment_end - eps:
                self.hold_home(sim)

    def container_pose(self, sim: Simulation) -> tuple[np.ndarray, np.ndarray]:
        """World position (3,) and rotation matrix (3, 3) of the container body (from the
        current qpos)."""
        m, d = sim.model, sim.data
        b = m.body("container").id
        mujoco.mj_kinematics(m, d)
        return d.xpos[b].copy(), d.xmat[b].reshape(3, 3).copy()


# -- measurements ---------------------------------------------------------------------------

def _grains_in_container_frame(sim: Simulation, shaker: Shaker | None) -> tuple[np.ndarray, np.ndarray]:
    """(positions (k, 3) in the container frame, ids) of every active grain, live and
    cemented (a cemented grain's recorded pose is its pose with the container at rest)."""
    ids = np.flatnonzero((sim.status == RELEASED) | (sim.status == CEMENTED))
    pos = sim.poses()[ids, :3]
    live = sim.status[ids] == RELEASED
    if shaker is not None and live.any():
        x, rot = shaker.container_pose(sim)
        pos[live] = (pos[live] - x) @ rot
    return pos, ids


_VOLUMES: "weakref.WeakKeyDictionary[Population, np.ndarray]" = weakref.WeakKeyDictionary()
"""Collided volumes per population; weak keys: an entry lives only as long as its population."""


def _collided_volumes(pop: Population) -> np.ndarray:
    """(n,) volumes of the solids MuJoCo collides (:func:`.monitor.collision_volumes`), cached
    per population."""
    v = _VOLUMES.get(pop)
    if v is None:
        v = _VOLUMES[pop] = collision_volumes(pop.shapes, pop.shape_id, pop.diameter)
    return v


def interior(sim: Simulation, shaker: Shaker | None = None):
    """Interior solid fraction of the current state (:mod:`.monitor`)."""
    pos, ids = _grains_in_container_frame(sim, shaker)
    return interior_solid_fraction(sim.pop.container, pos, _collided_volumes(sim.pop)[ids])


def escaped(sim: Simulation, shaker: Shaker | None = None) -> int:
    """Number of live grains whose centroid is outside the (moving) container's walls or
    above its walls' top."""
    live = sim.live()
    if len(live) == 0:
        return 0
    pos = sim.qpos(live)[:, :3]
    if shaker is not None:
        x, rot = shaker.container_pose(sim)
        pos = (pos - x) @ rot
    r = sim.pop.radius[live]
    return int(container.escaped(sim.pop.container, pos, 1e-6, -0.5 * r - 1e-6, sim.layout.wall_height).sum())


# -- shaking --------------------------------------------------------------------------------

def _plateau(times: list[float], values: list[float], window: float, tolerance: float) -> float | None:
    """Rise of the mean over the last window relative to the window before, or None while
    less than two windows have been sampled."""
    t = np.asarray(times)
    v = np.asarray(values)
    now = t[-1]
    if now - t[0] < 2 * window - 1e-9:
        return None
    last = v[t > now - window]
    prev = v[(t > now - 2 * window) & (t <= now - window)]
    if len(last) == 0 or len(prev) == 0:
        return None
    return float(last.mean() - prev.mean())


def shake_until_plateau(sim: Simulation, shaker: Shaker, shaking: Shaking, progress=None) -> dict:
    """Shake the container until the interior solid fraction stops rising (or for
    ``shaking.duration`` s), bring it back to rest and let the pack settle.

    Args:
        sim: the simulation (bound to ``shaker``).
        shaker: the container's shaker.
        shaking: settings (period, duration, plateau window and tolerance).
        progress: optional progress bar (:class:`.settle.Progress`).

    Returns:
        diagnostics: shaking time (s), stop reason ('plateau' or 'duration'), interior solid
        fraction before and after (at rest), the sampled history, the last measured rise,
        the most grains outside the container at any check, the deepest contact at the end
        of any shaking step (m), the worst servo tracking error (fraction of the amplitude)
        and the settle diagnostics.
    """
    opts = sim.opts
    steps = max(1, int(round(shaker.period / opts.timestep)))
    period = steps * opts.timestep
    before = interior(sim, shaker).solid_fraction
    t0 = sim.data.time
    times, values = [0.0], [before]
    reason, rise, worst_escape = "duration", None, 0
    shaker.max_tracking = 0.0
    deepest = 0.0
    while sim.data.time - t0 < shaking.duration - 0.5 * opts.timestep:
        shaker.start_step(sim, period)
        sim.step(steps)
        worst_escape = max(worst_escape, escaped(sim, shaker))
        n = sim.data.ncon
        if n:
            deepest = max(deepest, float(-sim.data.contact.dist[:n].min()))
        times.append(sim.data.time - t0)
        values.append(interior(sim, shaker).solid_fraction)
        report(sim, progress, f"shaking phi={values[-1]:.4f}")
        rise = _plateau(times, values, shaking.plateau_window, shaking.plateau_tolerance)
        if rise is not None and rise < shaking.plateau_tolerance:
            reason = "plateau"
            break
    shaken = sim.data.time - t0
    shaker.start_home(sim, period)
    sim.step(steps)
    worst_escape = max(worst_escape, escaped(sim, shaker))
    shaker.hold_home(sim)
    settle = run_until_rest(sim, 0.1, opts.max_layer_time, "settling after shaking", progress)
    after = interior(sim, shaker)
    return {
        "time": shaken, "reason": reason, "solid_fraction_before": before,
        "solid_fraction_after": after.solid_fraction, "last_rise": rise,
        "history": {"time": times, "solid_fraction": values}, "escaped": worst_escape,
        "max_penetration": deepest,
        "max_tracking_error": shaker.max_tracking, "settle": settle,
    }


# -- the lid --------------------------------------------------------------------------------

@dataclass
class _LidHandles:
    joint: int
    qadr: int
    vadr: int
    actuator: int
    body: int
    park: float
    mass: float


def _lid_handles(sim: Simulation) -> _LidHandles:
    m = sim.model
    j = m.joint("lid").id
    b = m.body("lid").id
    return _LidHandles(j, int(m.jnt_qposadr[j]), int(m.jnt_dofadr[j]), m.actuator("lid").id, b,
                       sim.layout.lid_park_height, float(m.body_subtreemass[b]))


def lid_height(sim: Simulation) -> float:
    """z of the lid's lower face, m."""
    h = _lid_handles(sim)
    return h.park + float(sim.data.qpos[h.qadr])


def lid_contacts(sim: Simulation):
    """(vertical force on the lid N, deepest lid penetration m, number of lid contacts)."""
    c = sim.contacts()
    on = (c.pairs == LID_ID).any(axis=1)
    if not on.any():
        return 0.0, 0.0, 0
    force = float((c.normal_force[on] * np.abs(c.normals[on, 2])).sum())
    pen = float(max(0.0, -c.distance[on].min()))
    return force, pen, int(on.sum())


def _highest_top(sim: Simulation) -> float:
    ids = np.flatnonzero((sim.status == RELEASED) | (sim.status == CEMENTED))
    if len(ids) == 0:
        return 0.0
    z = sim.poses()[ids, 2] + sim.pop.radius[ids]
    return float(z.max())


def _lid_penetration(sim: Simulation, geom: int) -> float:
    """Deepest penetration of the lid's current contacts in MjData, m (0 without any)."""
    d = sim.data
    n = d.ncon
    if n == 0:
        return 0.0
    g = d.contact.geom[:n]
    on = (g == geom).any(axis=1)
    return float(max(0.0, -d.contact.dist[:n][on].min())) if on.any() else 0.0


def press(sim: Simulation, lid: Lid, progress=None) -> tuple[LidState, dict]:
    """Bring the lid down onto the pack and press (force or height) until the pack and the
    lid are at rest (see the module docstring).

    Args:
        sim: the simulation (scene built with a lid).
        lid: the spec's lid settings.
        progress: optional progress bar.

    Returns:
        (final lid state, diagnostics: press time (s), whether it ended at rest, deepest lid
        penetration during the press and at the end (m), number of lid contacts, grains whose
        centroid is above the lid's lower face, lid speed at the end (m/s)).
    """
    m, d, opts = sim.model, sim.data, sim.opts
    h = _lid_handles(sim)
    geom = int(m.body_geomadr[h.body])
    area = sim.layout.lid_area
    d_mean = float(sim.pop.diameter.mean())
    speed = LID_SPEED * d_mean
    force = lid.pressure * area  # pressure mode: the target; height mode: the cap
    # bring the lid (touching nothing) to just above the highest grain (or to the height)
    start = _highest_top(sim) + LID_GAP * d_mean
    if lid.mode == "height":
        start = max(start, float(lid.height))
        # the height is the lid joint's lower limit, as stiff as a contact
        m.jnt_limited[h.joint] = 1
        m.jnt_range[h.joint] = [float(lid.height) - h.park, 1.0]
        m.jnt_solref[h.joint] = [opts.solref_timeconst, 1.0]
    d.qpos[h.qadr] = start - h.park
    d.qvel[h.vadr] = 0.0
    t0 = d.time
    a = h.actuator
    kv = force / speed
    m.actuator_gainprm[a, :3] = [1.0, 0.0, 0.0]
    m.actuator_biasprm[a, :3] = [0.0, 0.0, -kv]
    ramp_time = LID_RAMP
    target = force if lid.mode == "pressure" else math.nan

    def tick(now: float) -> None:
        f = (now - t0) / LID_RAMP
        d.ctrl[a] = -force * min(1.0, f)
        # resting on the pack: the damping fades, so that creep costs little force
        m.actuator_biasprm[a, 2] = -kv * max(LID_HOLD_DAMPING, math.exp(-max(0.0, f - 1.0)))

    def lid_still() -> bool:
        return abs(m.actuator_biasprm[a, 2] * d.qvel[h.vadr]) < LID_FORCE_TOLERANCE * force

    mujoco.mj_forward(m, d)
    min_time, max_time = ramp_time + LID_HOLD, ramp_time + lid.press_time
    worst = 0.0

    def record_penetration(_sim: Simulation) -> None:
        nonlocal worst
        worst = max(worst, _lid_penetration(sim, geom))

    _set_sleep(sim, False)
    try:
        out = settle(sim, min_time, max_time, "pressing with the lid", progress, lambda _sim: tick(d.time),
                     record_penetration, lid_still)
    finally:
        _set_sleep(sim, True)
    at_rest, vmax = out.at_rest, out.max_speed
    if not at_rest:
        warnings.warn(f"pressing with the lid: not at rest after {out.time:.2f} s simulated (fastest grain "
                      f"{vmax:.3g} m/s, lid {abs(d.qvel[h.vadr]):.3g} m/s); raise lid.press_time", stacklevel=2)
    force, pen, n = lid_contacts(sim)
    height = lid_height(sim)
    ids = np.flatnonzero((sim.status == RELEASED) | (sim.status == CEMENTED))
    above = int((sim.poses()[ids, 2] > height).sum())
    state = LidState(height=height, force=force, target_force=target, area=area)
    reached = lid.mode == "height" and abs(height - float(lid.height)) < LID_HEIGHT_TOLERANCE * d_mean
    diag = {"mode": lid.mode, "time": d.time - t0, "at_rest": at_rest, "height_reached": bool(reached),
            "max_penetration": max(worst, pen),
            "final_penetration": pen, "contacts": n, "grains_above_lid": above,
            "lid_speed": float(abs(d.qvel[h.vadr])), "max_grain_speed": vmax}
    return state, diag


__all__ = ["PROTOCOLS", "Shaker", "servo_gains", "shake_until_plateau", "press", "interior", "escaped",
           "lid_height", "lid_contacts"]
