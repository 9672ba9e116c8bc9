"""The settled pack as a MuJoCo model: the scene as it ended, with its final state as keyframe 0.

A pack stores its MuJoCo model (``Pack.model_xml``) so that a user can re-open the pack in
MuJoCo and go on simulating it. During a run the scene's MjSpec describes grains as the
builder added them (parked outside the box, contacts off, gravity compensated) while the
compiled model and MjData hold what happened since (releases, the lid's press settings, every
pose). :func:`settled_model_xml` folds that back into a copy of the spec:

* every live grain is released in the spec (contacts on, no gravity compensation) and its
  body starts at its final pose, so even ``mj_resetData`` gives the settled pack;
* cemented grains are static geometry at their poses already; removed grains are gone;
* the joints and actuators the run changed at run time (the lid's height limit, its force
  actuator's gain and bias) get their final values;
* keyframe 0 (named ``settled``) holds the full final state: ``qpos`` (grains, container
  joints, lid), zero ``qvel``, the actuators' activations (the shaker servos' targets, so the
  container holds where it ended) and controls (the lid's final force; the shaker's target
  velocities set to zero).

:meth:`particula_mj.pack.Pack.to_mujoco` compiles it and resets to that keyframe.

**A state that stays at rest when re-opened.** A run ends when the grains are at rest by the
rest rule (:mod:`.rest`), and most grains are then asleep (MuJoCo island sleeping). A sleeping grain can
be out of balance: it fell asleep while creeping below the sleep tolerance. A re-opened
model starts with every grain awake and zero velocity, and such a grain moves on (measured:
1.3 % of its diameter in 25 ms, on an 80-grain Perlin pour). :func:`settle_for_reopening`
therefore replays what a re-opened model does: from the final poses, zero velocities and
every grain awake, it steps up to :data:`REOPEN_TIME` (the last round stops once every grain
sleeps again) and measures how far each grain moved. Where no grain moved more than
:data:`REOPEN_TOLERANCE` of its diameter, that starting state is the pack; otherwise the state
reached becomes the next start (at most :data:`REOPEN_ROUNDS` rounds, one for frictionless
shaken packs, :func:`reopen_rounds`; a pack that still fails is the state its last round
started from). Every round runs as the re-opened model would (sleeping on, the ``judge``
phase) and ends once every grain sleeps again. A round before the last whose grain has gone
beyond :data:`REOPEN_TOLERANCE` has failed, and what is left of it is a repair: its end is the
next round's start, and it only has to end at rest. A repair still going after
:data:`SLEEPING_REPAIR_TIME` goes on with sleeping off (``repair``) until the pack is at rest
by the settle rule (:mod:`.settle`: :data:`.settle.SETTLE_CHECKS` ticks in a row below the
settle speed), then with sleeping on again (``doze``) until every grain sleeps, within
:data:`REOPEN_TIME` in all; under a pressing lid it runs with sleeping off for the rest of the
second (such a pack never slept in it, and the second presses it closer to its load). With
sleeping on, every step at which some tree falls asleep solves the constraints twice
(:func:`.settle.set_sleep`), and in a thawed 5000-sphere pile a few of its ~5000 trees fall
asleep and are woken again all the time: the same repair (0.87 s simulated, ending at the same
tick either way) took 0.65x the wall time with sleeping off (benchmarks/RESULTS.md, "Twentieth
session"). Short repairs keep sleeping on: most end within a few ticks, with grains asleep
where they stopped, and with sleeping off from the start their ends were less balanced (a
120-sphere column of friction 0.3, 4 seeds: 3 packs with a grain out of balance by 0.5-0.9 of
its weight, against 1 with sleeping on; its repair ran 0.33 s instead of 0.02 s). A round
that passes runs exactly as before. The last round has no next
start, so it stops after the first tick (:func:`.settle.tick_steps`) at which some grain is
more than :data:`REOPEN_TOLERANCE` from its start: the round has failed, and the rest of its
second would only cost time (the grains of a frictionless dense pack never fall asleep again,
so both rounds used to run their full second). ``provenance['reopen']`` reports the last
round's worst displacement where it stopped and the simulated time it ran (``round_time``);
their ratio is the creep rate over those first ticks from rest. It also names the grain that
moved most (``worst_grain``), how far it moved vertically (``worst_dz_d``) and how many
contacts it had when the round began (``worst_contacts``): a grain that sinks by
~0.5 g t^2 is falling freely, unsupported, and a creeping one sinks far less.

Checking after every tick makes the last round stricter only in principle: it fails a pack in
which some grain is ever more than the tolerance from its start, where the full second judged
the end alone. A pack that passes is unchanged: its round runs the whole second (or until
every grain sleeps; a repair, until the settle rule says at rest) and the pack is the state
that round started from. A pack that fails is
the state its last round started from too (the end of the round before, velocities zero): the
state that ``max_displacement_d`` and ``round_time`` describe, so its re-opened model creeps
that far in that time. (The state reached when the last round stops is a few ticks after a
release from rest, mid-acceleration: for 120 spheres under a lid held at a height, the worst
grain's force excess was 0.204 of its weight there, against 0.064 at the round's start and
0.035 after the full second.)

Measured (mujoco 4.0.1, preset 'balanced' unless said; for the packs that fail, the full last
round was also run from the same state, and gave the same verdict):

* loose pours of 80 Perlin grains and 150 spheres pass in one round (worst grain 0.14 % and
  0.28 % of d); the default spec at 300 spheres, seed 0, too (0.38 %);
* the same at seed 1 fails: 1.04 % of d after 10 ms (the full round: 25 % of d, until every
  grain slept at 0.12 s);
* a pack pressed by a lid creeps (the press ends when every grain is slower than the settle
  speed, ~6 mm/s for 1 cm grains): 120 spheres under 2000 Pa stop after 20 ms at 0.71 % of d
  (the full second: 13 %), 50 spheres under 1e5 Pa after 30 ms at 0.51 % (22 %); their
  ``reopen.at_rest`` is False and the re-opened model creeps the same way;
* the 100-grain jammed frictionless pack of the rest-rule test (preset 'fast'): its worst grain
  crossed the tolerance at 12 ms, was back at 0.36 % of d later and ended the second at 0.91 %;
* the paper's frictionless dense pack (500 Perlin grains, amplitude 0.3, shaken), two seeds:
  0.86 and 0.84 % of d after 20 ms (the full second: 4.0 and 1.0 %), the replay's CPU time
  halved (26 -> 13 s). Over 16 seeds the last round ran 10-30 ms (the packs' simulated time
  0.97-0.99 s shorter), a pack's CPU time fell to 0.66x (0.74x in an earlier run of the same
  steps: a shared 2-core machine) and the interior porosity did not change (0.3193 +- 0.0036
  against 0.3193 +- 0.0037; the full round was not rerun for these);
* the first round of a frictionless shaken pack is no repair: on two seeds of the 500-grain
  paper pack every grain stayed awake for its whole second and the second round failed too, as
  on every such pack measured, so these packs run one round (:func:`reopen_rounds`): the
  2500-grain paper pack at amplitude 0.4 lost 1002 steps (51-65 s of wall) and its interior
  porosity moved by at most 1e-4 over 4 seeds. A pressed pack's first round is no repair either
  (8 packs of 300 grains under 1000 Pa: every grain awake for the whole second, every second
  round failed), but it presses the pack 1 s more, which brings its lid force closer to the
  target; pressed packs keep two rounds;
* the verdict rests on MuJoCo's sleeping at the preset's tolerance: the packs that pass do so
  because their grains fall asleep within a tick or two of being woken from rest. With the
  replay's sleep tolerance 10x smaller, 0 of 6 default 300-sphere pours passed (each second
  round failed after 30-70 ms at 0.52-0.71 % of d) where all 6 pass as is, and the 5000-sphere
  pour of seed 0 failed on another grain (benchmarks/RESULTS.md, "Eighteenth session"). A
  re-opened pack stepped with such a tolerance creeps that much (how far it goes on, and with
  sleeping off, was not measured).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..scene import builder
from .cpu import RELEASED, Simulation
from .settle import RestTest, set_sleep, tick_steps

KEYFRAME = "settled"
"""Name of keyframe 0 of a pack's model."""
REOPEN_TIME = 1.0
"""Simulated time a re-opened pack is replayed for, s."""
REOPEN_TOLERANCE = 0.005
"""Largest displacement in that time for the pack to count as at rest, in grain diameters."""
JUDGE, REPAIR, DOZE = "judge", "repair", "doze"
"""The phases of a replay round (see the module docstring)."""
SLEEPING_REPAIR_TIME = 0.1
"""Simulated s after which a failed round that is still going continues with sleeping off."""
REOPEN_ROUNDS = 2
"""Rounds of replaying before the run gives up (and reports the displacement), unless the
spec's ``solver.reopen_rounds`` or :func:`reopen_rounds` says otherwise."""


def reopen_rounds(spec) -> int:
    """Rounds of the replay for ``spec`` (a :class:`particula_mj.spec.PackSpec`):
    ``solver.reopen_rounds`` if given; else 1 for frictionless grains (every group's friction
    0) that are shaken without a lid (protocol 'dense'), else :data:`REOPEN_ROUNDS`.

    A first round that fails is a repair only if its grains fall asleep where they moved to.
    A frictionless shaken pack's grains never do: woken from rest they jitter in their cages
    for the whole second (all 500 awake, the fastest at 4-27 mm/s, on two seeds of the GPU
    study's 500-grain pack; all 400 on two seeds of Particula's Shake example made
    frictionless), and every second round of such packs measured failed (those four, 16 seeds
    at 500 grains, 3 log-normal 2500-grain packs), so their first round only cost
    time: ~1/6 of the 2500-grain paper pack's (benchmarks/RESULTS.md, "The re-open replay's
    rounds"). Pours, frictional dense packs and frictionless pours fall asleep within
    0.01-0.13 s of a first round, and 3 of 12 300-grain pours failed it and passed the second
    (one failed both). A pressed pack never sleeps either (it creeps under its lid, 0.1-0.4 d
    in the second) and never passed a second round, but its first round presses it 1 s more:
    with one round, 6 packs of 500 grains under 1000 Pa came out 0.0027 +- 0.0030 looser with a
    lid force 0.7 +- 0.3 % further below its target, at 0.85x the CPU time; they keep two
    (``reopen_rounds = 1`` is the faster choice there).
    """
    if spec.solver.reopen_rounds is not None:
        return spec.solver.reopen_rounds
    frictionless = all(g.friction == 0 for layer in spec.layers for g in layer.groups)
    return 1 if frictionless and spec.protocol == "dense" and not spec.uses_lid else REOPEN_ROUNDS


def _wake_all(m: mujoco.MjModel, d: mujoco.MjData) -> None:
    """Wake every tree (a forward pass with sleeping disabled)."""
    saved = m.opt.enableflags
    m.opt.enableflags = saved & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    mujoco.mj_forward(m, d)
    m.opt.enableflags = saved


def has_lid(m: mujoco.MjModel) -> bool:
    """Whether the scene has a lid (a repair under it runs to the end of its round)."""
    return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "lid") >= 0


def settle_for_reopening(sim: Simulation, rounds: int = REOPEN_ROUNDS) -> dict:
    """Bring the pack to a state that stays at rest when re-opened (see the module docstring),
    in at most ``rounds`` rounds (:func:`reopen_rounds`). A failed round before the last that
    is still going after :data:`SLEEPING_REPAIR_TIME` goes on as a repair with sleeping off
    until the settle rule says at rest (under a lid, :func:`has_lid`: for the rest of
    :data:`REOPEN_TIME`, as a pressed pack, which never sleeps, did).

    Leaves ``sim.data`` at that state (velocities zero) and returns diagnostics: 'rounds'
    (run), 'max_rounds' (``rounds``),
    'max_displacement_d' (the last round's worst grain displacement over its diameter, where
    that round stopped), 'at_rest' (that displacement within :data:`REOPEN_TOLERANCE`),
    'round_time' (simulated s the last round ran: :data:`REOPEN_TIME`, less where every grain
    slept or, in the last round, the tolerance was exceeded), 'time' (simulated s in all), and
    the last round's worst grain: 'worst_grain' (its index in the pack), 'worst_dz_d' (its
    vertical displacement over its diameter; about -0.5 g t^2 / d for a grain that falls
    freely) and 'worst_contacts' (its contacts at the round's start, distance <= 0).
    """
    m, d = sim.model, sim.data
    repair_until_rest = not has_lid(m)
    live = sim.live()
    out = {"rounds": 0, "max_rounds": rounds, "max_displacement_d": 0.0, "at_rest": True, "round_time": 0.0,
           "time": 0.0}
    if len(live) == 0:
        return out
    diameter = sim.pop.diameter[live]
    trees = m.body_treeid[sim.body[live]]
    nstep = tick_steps(sim.opts)
    t_start = d.time

    def displacements(p0: np.ndarray) -> np.ndarray:
        """(k, 3) each live grain's displacement from ``p0`` over its diameter."""
        return (sim.qpos(live)[:, :3] - p0) / diameter[:, None]

    def contacts_of(grain_bodies: np.ndarray) -> np.ndarray:
        """(k,) contacts at the current state that touch each body (distance <= 0)."""
        c = d.contact
        touching = c.dist <= 0.0
        bodies = np.concatenate([m.geom_bodyid[c.geom1[touching]], m.geom_bodyid[c.geom2[touching]]])
        return np.bincount(bodies, minlength=m.nbody)[grain_bodies]

    for k in range(rounds):
        last = k == rounds - 1
        start = (d.qpos.copy(), d.act.copy(), d.ctrl.copy())
        d.qvel[:] = 0.0
        d.qacc_warmstart[:] = 0.0
        _wake_all(m, d)
        p0 = sim.qpos(live)[:, :3].copy()
        contacts0 = contacts_of(sim.body[live])
        t0 = d.time
        phase, failed = JUDGE, False  # see the module docstring
        rest = RestTest(nstep * m.opt.timestep)
        while d.time - t0 < REOPEN_TIME - 0.5 * m.opt.timestep:
            sim.step(min(nstep, max(1, int(round((REOPEN_TIME - (d.time - t0)) / m.opt.timestep)))))
            if phase == REPAIR:
                if repair_until_rest and rest.update(sim)[0]:
                    phase = DOZE
                    set_sleep(sim, True)
                continue
            if not d.tree_awake[trees].any():
                break
            if not failed and np.linalg.norm(displacements(p0), axis=1).max() > REOPEN_TOLERANCE:
                if last:
                    break            # the verdict is known: the rest of the second is not used
                failed = True        # what is left of this round is a repair
            if failed and phase == JUDGE and d.time - t0 >= SLEEPING_REPAIR_TIME - 0.5 * m.opt.timestep:
                phase = REPAIR
                set_sleep(sim, False)
        set_sleep(sim, True)
        shift = displacements(p0)
        moved = np.linalg.norm(shift, axis=1)
        worst = int(np.argmax(moved))
        out.update(rounds=k + 1, max_displacement_d=float(moved[worst]), at_rest=bool(moved[worst] <= REOPEN_TOLERANCE),
                   round_time=float(d.time - t0), worst_grain=int(live[worst]), worst_dz_d=float(shift[worst, 2]),
                   worst_contacts=int(contacts0[worst]))
        if out["at_rest"] or last:   # the pack is the state the verdict was measured from
            d.qpos[:], d.act[:], d.ctrl[:] = start
            d.qvel[:] = 0.0
            d.qacc_warmstart[:] = 0.0
            break
    d.qvel[:] = 0.0
    _wake_all(m, d)
    out["time"] = float(d.time - t_start)
    return out


def settled_model_xml(sim: Simulation) -> str:
    """MJCF of the pack as it ended (see the module docstring).

    Args:
        sim: the simulation after its last phase.

    Returns:
        The model as MuJoCo XML, with keyframe 0 the settled state.
    """
    m, d = sim.model, sim.data
    s = sim.spec.copy()
    live = np.flatnonzero(sim.status == RELEASED)
    builder.set_released_in_spec(s, live)
    for i, q in zip(live, sim.qpos(live)):
        body = s.body(f"grain{int(i)}")
        body.pos = q[:3].tolist()
        body.quat = q[3:7].tolist()
    for j in s.joints:
        if j.name and not j.name.startswith("grain"):
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.name)
            j.limited = mujoco.mjtLimited.mjLIMITED_TRUE if m.jnt_limited[jid] else mujoco.mjtLimited.mjLIMITED_FALSE
            j.range = m.jnt_range[jid].tolist()
            j.solref_limit = m.jnt_solref[jid].tolist()
    ctrl = d.ctrl.copy()
    for a in s.actuators:
        aid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a.name)
        a.gainprm = m.actuator_gainprm[aid].tolist()
        a.biasprm = m.actuator_biasprm[aid].tolist()
        if a.name.startswith("act_container_"):
            ctrl[aid] = 0.0              # the shaker's target velocity: hold where it is
    s.add_key(name=KEYFRAME, qpos=d.qpos.tolist(), qvel=[0.0] * m.nv, act=d.act.tolist(), ctrl=ctrl.tolist())
    return s.to_xml()


__all__ = ["KEYFRAME", "REOPEN_TIME", "REOPEN_TOLERANCE", "has_lid", "settle_for_reopening", "settled_model_xml"]
