"""The stored MJCF is the settled pack: keyframe 0 re-opens it, and it stays at rest.

Tolerances: the issue's "stepping it 1 s moves no grain more than 1 % of its diameter"; the
keyframe's poses equal the pack's to 1e-6 of the largest coordinate (MJCF writes 6
significant digits; ``to_mujoco`` then sets the float64 poses exactly); the lid where it
ended to 1e-5 of a diameter (6 digits of its ~0.1 m joint position).
"""

import mujoco
import numpy as np
import pytest

from checks import grain_positions, grain_qpos_adr, stepped_shift
from particula_mj import spec as S
from particula_mj.pack import Pack
from particula_mj.sim import protocol, settled_model
from particula_mj.sim.protocol import build_pack
from particula_mj.sim.cpu import Simulation
from particula_mj.sim.settle import SETTLE_CHECKS, TICK_SECONDS
from particula_mj.sim.settled_model import (KEYFRAME, REOPEN_ROUNDS, REOPEN_TIME, REOPEN_TOLERANCE,
                                            SLEEPING_REPAIR_TIME)

D = 0.01


def _spec(kind, n, protocol="loose", **kw):
    shape = S.GrainShape(kind=kind, amplitude=0.3)
    group = S.GrainGroup(shape=shape, size=S.SizeDistribution(kind="constant", diameter=D))
    return S.PackSpec(grain_count=n, seed=3, protocol=protocol, layers=(S.Layer(groups=(group,)),), **kw)


@pytest.fixture(scope="module")
def perlin_run():
    """The 80-grain Perlin pack and the grains' poses (k, 7) when its re-open replay began."""
    replay = protocol.settle_for_reopening
    entry = {}

    def recording(sim, rounds):
        entry["qpos"] = sim.qpos(sim.live()).copy()
        return replay(sim, rounds)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(protocol, "settle_for_reopening", recording)
        pack = build_pack(_spec("perlin", 80))
    return pack, entry["qpos"]


@pytest.fixture(scope="module")
def perlin_pack(perlin_run):
    return perlin_run[0]


@pytest.fixture(scope="module")
def lid_run():
    """The 120-sphere pack pressed at 2000 Pa and MjData.qpos at each wake-up of its re-open
    replay (the start of each round, then the end)."""
    wake = settled_model._wake_all
    states = []

    def recording(m, d):
        states.append(d.qpos.copy())
        wake(m, d)

    lid = S.Lid(enabled=True, pressure=2000.0)
    spec = _spec("sphere", 120, protocol="compacted", lid=lid, container=S.Container(size=(1.0, 1.0, 1.0)))
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(settled_model, "_wake_all", recording)
        pack = build_pack(spec)
    return pack, states


@pytest.fixture(scope="module")
def lid_pack(lid_run):
    return lid_run[0]


def _check_reopens_at_rest(pack):
    m, d = pack.to_mujoco()
    assert m.nkey == 1 and mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_KEY, 0) == KEYFRAME
    bodies, adr = grain_qpos_adr(m, pack.n)
    # the keyframe is the pack: final poses (w x y z), no parking, no gravity compensation, contacts on
    np.testing.assert_allclose(grain_positions(d, adr), pack.position, atol=1e-12)
    raw = mujoco.MjData(m)               # the keyframe alone: MJCF's 6 significant digits
    mujoco.mj_resetDataKeyframe(m, raw, 0)
    np.testing.assert_allclose(grain_positions(raw, adr), pack.position, atol=1e-6 * np.abs(pack.position).max())
    quat = d.qpos[adr[:, None] + 3 + np.arange(4)]
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", quat, pack.quaternion)), 1.0, atol=1e-9)
    assert np.all(m.body_gravcomp[bodies] == 0)
    geoms = np.concatenate([np.arange(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]) for b in bodies])
    assert np.all(m.geom_contype[geoms] == 1) and np.all(m.geom_conaffinity[geoms] == 1)
    assert np.all(d.qvel == 0)
    # and it stays at rest: 1 s of simulation moves no grain more than 1 % of its diameter
    moved = np.linalg.norm(stepped_shift(m, d, adr, pack.scale, 1.0), axis=1)
    assert moved.max() < 0.01, moved.max()
    return m, d


def test_perlin_pack_reopens_settled(perlin_pack, tmp_path):
    _check_reopens_at_rest(perlin_pack)
    reopen = perlin_pack.provenance["reopen"]
    assert reopen["at_rest"] and reopen["max_displacement_d"] <= REOPEN_TOLERANCE
    # the stored file re-opens the same way
    perlin_pack.save(tmp_path / "p.h5")
    _check_reopens_at_rest(Pack.load(tmp_path / "p.h5"))


def test_a_passing_replay_keeps_the_state_it_started_from(perlin_run):
    """A pack at rest by the replay is the state the passing round started from, bit for bit
    (a passing round is never cut short: it runs REOPEN_TIME, until every grain sleeps or, a
    repair, until the settle rule says at rest)."""
    pack, entry = perlin_run
    reopen = pack.provenance["reopen"]
    assert reopen["at_rest"] and reopen["rounds"] == 1      # measured: passes in round 1
    assert 0.0 < reopen["round_time"] <= REOPEN_TIME
    np.testing.assert_array_equal(pack.position, entry[:, :3])
    np.testing.assert_array_equal(pack.quaternion, entry[:, 3:])


def test_sphere_pack_reopens_settled():
    _check_reopens_at_rest(build_pack(_spec("sphere", 150)))


def test_pressed_pack_keeps_its_lid_where_it_ended(lid_pack):
    """The lid (and its press) is in the model where it ended. Whether the pressed pack stays
    at rest is reported, not asserted: it creeps (see sim.settled_model), and the report must
    say so truthfully."""
    m, d = lid_pack.to_mujoco()
    lid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "lid")
    geom = m.body_geomadr[lid]
    lower_face = d.geom_xpos[geom][2] - m.geom_size[geom][2]
    assert lower_face == pytest.approx(lid_pack.lid.height, abs=1e-5 * D)   # MJCF: 6 digits of ~0.1 m
    act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid")
    assert d.ctrl[act] < 0            # still pressing down
    reopen = lid_pack.provenance["reopen"]
    _, adr = grain_qpos_adr(m, lid_pack.n)
    moved = float(np.linalg.norm(stepped_shift(m, d, adr, lid_pack.scale, 1.0), axis=1).max())
    assert reopen["at_rest"] == (reopen["max_displacement_d"] <= REOPEN_TOLERANCE)
    assert (moved < 0.01) or not reopen["at_rest"]


def test_a_failed_replay_stops_once_its_verdict_is_known(lid_run):
    """The pressed pack creeps, so its replay fails. Its first round runs the full
    REOPEN_TIME (its end is the last round's start); the last round stops at the first tick
    after which a grain has moved more than REOPEN_TOLERANCE (measured: 20 ms) rather than
    stepping the rest of the second, and reports how far and how long it ran. The pack is
    the state that round started from (its grains were moved by the first round)."""
    pack, states = lid_run
    reopen = pack.provenance["reopen"]
    assert reopen["rounds"] == REOPEN_ROUNDS and not reopen["at_rest"]
    assert reopen["max_displacement_d"] > REOPEN_TOLERANCE
    assert 0.0 < reopen["round_time"] < 0.5 * REOPEN_TIME
    timestep = pack.provenance["solver"]["timestep"]
    assert reopen["time"] - reopen["round_time"] == pytest.approx(REOPEN_TIME, abs=timestep)
    assert len(states) == REOPEN_ROUNDS + 1                       # each round's start, then the end
    np.testing.assert_array_equal(states[-1], states[REOPEN_ROUNDS - 1])
    assert not np.array_equal(states[-1], states[0])


def test_a_long_repair_runs_with_sleeping_off_until_the_pack_is_at_rest(monkeypatch):
    """A round before the last that fails is a repair: for SLEEPING_REPAIR_TIME it runs with
    sleeping on, as the re-opened model would, then with sleeping off until the settle rule
    says at rest (SETTLE_CHECKS ticks in a row), then with sleeping on until every grain
    sleeps, well before REOPEN_TIME; the last round runs with sleeping on throughout. The
    300-sphere pour of benchmarks/pour.py (friction 0.5, walls too), seed 3, fails its first
    round (measured: its repair took 0.14 s and the second round passed)."""
    group = S.GrainGroup(shape=S.GrainShape(kind="sphere"), size=S.SizeDistribution(kind="constant", diameter=D),
                         friction=0.5)
    spec = S.PackSpec(grain_count=300, seed=3, layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.0), friction=0.5),
                      solver=S.SolverSettings(threads=1))
    flags: list[list[bool]] = []
    replaying = []
    step, wake, replay = Simulation.step, settled_model._wake_all, protocol.settle_for_reopening

    def recording_step(self, nstep):
        if replaying:
            flags[-1].append(bool(self.model.opt.enableflags & int(mujoco.mjtEnableBit.mjENBL_SLEEP)))
        return step(self, nstep)

    def recording_wake(m, d):
        flags.append([])                 # a round starts (and, last, the replay ends)
        wake(m, d)

    def recording_replay(sim, rounds):
        replaying.append(True)
        return replay(sim, rounds)

    monkeypatch.setattr(Simulation, "step", recording_step)
    monkeypatch.setattr(settled_model, "_wake_all", recording_wake)
    monkeypatch.setattr(protocol, "settle_for_reopening", recording_replay)
    pack = build_pack(spec)
    reopen = pack.provenance["reopen"]
    assert reopen["rounds"] == 2 and reopen["at_rest"]
    repair, last, after = flags
    timestep = pack.provenance["solver"]["timestep"]
    tick = max(1, round(TICK_SECONDS / timestep)) * timestep
    on = round(SLEEPING_REPAIR_TIME / tick)
    assert repair[:on] == [True] * on                     # the first 0.1 s: as re-opened
    off = repair[on:].index(True) if True in repair[on:] else len(repair) - on
    assert off >= SETTLE_CHECKS and not any(repair[on:on + off])
    assert repair[on + off:] and all(repair[on + off:])  # dozing: sleeping on again
    assert last and all(last) and not after
    assert len(repair) * tick == pytest.approx(reopen["time"] - reopen["round_time"], abs=0.5 * timestep)
    assert len(repair) * tick < 0.5 * REOPEN_TIME


def test_the_stored_model_creeps_as_reported(lid_pack):
    """Re-opened and stepped the last round's time, the failed pack's model moves its worst
    grain the reported displacement. Tolerance 5 % of it (measured: 0.04 %; the MJCF's
    parameters have 6 significant digits)."""
    reopen = lid_pack.provenance["reopen"]
    m, d = lid_pack.to_mujoco()
    _, adr = grain_qpos_adr(m, lid_pack.n)
    moved = float(np.linalg.norm(stepped_shift(m, d, adr, lid_pack.scale, reopen["round_time"]), axis=1).max())
    assert moved == pytest.approx(reopen["max_displacement_d"], rel=0.05)


def test_a_pack_without_a_model_says_so():
    from particula_mj.analysis import random_sphere_pack

    with pytest.raises(ValueError, match="model_xml"):
        random_sphere_pack(20, seed=1, solid_fraction=0.3).to_mujoco()


def test_the_reported_worst_grain_is_the_one_the_reopened_model_moves_most(lid_pack):
    """provenance['reopen'] names the last round's worst grain, its vertical displacement and
    its contacts at the round's start: in the re-opened model, stepped the round's time, that
    grain moves the most, by the reported vertical amount (5 % of the displacement: the MJCF's
    6 significant digits), and touches as many geoms at the start (+-1: a contact at distance
    ~0 may flip with the rounding)."""
    reopen = lid_pack.provenance["reopen"]
    m, d = lid_pack.to_mujoco()
    bodies, adr = grain_qpos_adr(m, lid_pack.n)
    mujoco.mj_forward(m, d)
    touching = d.contact.dist <= 0.0
    ends = np.concatenate([m.geom_bodyid[d.contact.geom1[touching]], m.geom_bodyid[d.contact.geom2[touching]]])
    contacts = int((ends == bodies[reopen["worst_grain"]]).sum())
    shift = stepped_shift(m, d, adr, lid_pack.scale, reopen["round_time"])
    assert int(np.argmax(np.linalg.norm(shift, axis=1))) == reopen["worst_grain"]
    assert shift[reopen["worst_grain"], 2] == pytest.approx(reopen["worst_dz_d"], abs=0.05 * reopen["max_displacement_d"])
    assert abs(contacts - reopen["worst_contacts"]) <= 1 and reopen["worst_contacts"] >= 1


@pytest.mark.parametrize("friction, protocol, lid, given, rounds", [
    (0.0, "dense", False, None, 1),          # frictionless and shaken: its grains never sleep again
    (0.0, "compacted", False, None, REOPEN_ROUNDS),   # pressed ('compacted' implies the lid): the
    (0.0, "dense", True, None, REOPEN_ROUNDS),        # first round presses it further
    (0.5, "compacted", False, None, REOPEN_ROUNDS),
    (0.0, "loose", False, None, REOPEN_ROUNDS),
    (0.5, "dense", False, None, REOPEN_ROUNDS),
    (0.0, "dense", False, 2, 2),             # the spec's own choice wins
    (0.5, "loose", False, 3, 3),
])
def test_replay_rounds_follow_friction_protocol_and_lid(friction, protocol, lid, given, rounds):
    spec = _spec("sphere", 10, protocol, lid=S.Lid(enabled=lid))
    layer = spec.layers[0]
    spec = S.replace(spec, layers=(S.replace(layer, groups=(S.replace(layer.groups[0], friction=friction),)),),
                     solver=S.replace(spec.solver, reopen_rounds=given))
    assert settled_model.reopen_rounds(spec) == rounds


def test_one_frictional_group_keeps_two_rounds():
    """Frictionless means every group: one group with friction keeps the repair round."""
    spec = _spec("sphere", 10, "dense")
    g = spec.layers[0].groups[0]
    groups = (S.replace(g, friction=0.0), S.replace(g, name="rough", friction=0.3))
    spec = S.replace(spec, layers=(S.replace(spec.layers[0], groups=groups),))
    assert settled_model.reopen_rounds(spec) == REOPEN_ROUNDS


def test_particulas_shake_example_keeps_two_rounds_unless_frictionless():
    """Particula's Shake example is a dense (shaken) pack with friction 0.6: two rounds; made
    frictionless, as issue 16 runs it, one."""
    from particula_mj.io.particula import read_parameters
    from particula_mj.examples import examples_dir

    spec = read_parameters(examples_dir() / "Parameters_05_Shake.txt")
    assert spec.protocol == "dense" and settled_model.reopen_rounds(spec) == REOPEN_ROUNDS
    layers = tuple(S.replace(layer, groups=tuple(S.replace(g, friction=0.0) for g in layer.groups))
                   for layer in spec.layers)
    assert settled_model.reopen_rounds(S.replace(spec, layers=layers)) == 1
