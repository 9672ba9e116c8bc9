"""The rest rule both backends share (sim/rest.py): the fastest grain, or its mean speed over a
check (backend 'cpu': over 0.2 s once a phase is damped), and a jammed frictionless pack that
it lets come to rest."""

import warnings
from types import SimpleNamespace

import numpy as np
import pytest

from checks import assert_contained, grain_qpos_adr, stepped_shift
from particula_mj import spec as S
from particula_mj.sim import settle as settle_mod
from particula_mj.sim import settled_model
from particula_mj.sim.protocol import build_pack
from particula_mj.sim.rest import MeanSpeedWindow, mean_speed, mean_speed_of, rest_speed


def test_mean_speed_is_the_fastest_net_displacement_over_the_interval():
    start = np.zeros((2, 3, 3))
    end = start.copy()
    end[0, 1] = [0.003, 0.004, 0.0]       # 5 mm
    end[1, 2] = [0.0, 0.0, -0.001]        # 1 mm
    np.testing.assert_allclose(mean_speed(start, end, 0.05), [0.1, 0.02])
    assert mean_speed(np.zeros((0, 3)), np.zeros((0, 3)), 0.01) == 0.0


def test_rest_speed_takes_the_lower_of_the_instant_and_the_mean():
    # a grain jittering in place (fast now, no net motion) and one sliding steadily
    np.testing.assert_allclose(rest_speed([0.02, 0.02], [0.001, 0.02]), [0.001, 0.02])
    assert rest_speed(0.004, np.inf) == 0.004


def test_mean_speed_of_a_changing_grain_set():
    before = np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]])
    ids0 = np.array([2, 5, 7])
    # grain 5 was frozen since: it drops out; grain 7 moved 2 mm in 0.01 s
    now = before[[0, 2]] + [[0.0, 0.0, 0.0], [0.0, 0.002, 0.0]]
    assert mean_speed_of(ids0, before, np.array([2, 7]), now, 0.01) == pytest.approx(0.2)
    # grain 9 was released since: it has no mean speed yet, nor has a zero interval
    assert mean_speed_of(ids0, before, np.array([2, 9]), now, 0.01) == np.inf
    assert mean_speed_of(ids0[:0], before[:0], np.array([2]), now[:1], 0.01) == np.inf
    assert mean_speed_of(ids0, before, ids0, before, 0.0) == np.inf


def jitter_and_slide(k: int, slide_speed: float) -> np.ndarray:
    """(2, 3) positions at check k (0.01 s apart): grain 0 jumps 0.3 mm back and forth at
    every check (0.03 m/s over one check, no net motion), grain 1 slides steadily."""
    return np.array([[0.0003 * (k % 2), 0.0, 0.0], [slide_speed * 0.01 * k, 0.0, 0.0]])


def test_mean_speed_window_sees_through_jitter_but_not_through_sliding():
    ids = np.array([3, 8])
    one_check, long = MeanSpeedWindow(0.01), MeanSpeedWindow(0.2)
    a = [one_check.update(ids, jitter_and_slide(k, 0.001), 0.01 * k) for k in range(40)]
    b = [long.update(ids, jitter_and_slide(k, 0.001), 0.01 * k) for k in range(40)]
    assert a[0] == b[0] == np.inf
    np.testing.assert_allclose(a[1:], 0.03)                  # over one check the jitter shows
    np.testing.assert_allclose(b[1], 0.03)                   # a young window is a short one
    np.testing.assert_allclose(b[20:], 0.001)                # over 0.2 s only the slide is left
    assert max(b[2:20]) <= 0.03 / 2 + 1e-12                  # the interval grows check by check
    # a steady slide is as fast over any window as at any instant
    fast = MeanSpeedWindow(0.2)
    c = [fast.update(ids, jitter_and_slide(k, 0.02), 0.01 * k) for k in range(40)]
    np.testing.assert_allclose(c[20:], 0.02)


class ScriptedPack:
    """A stand-in for :class:`particula_mj.sim.cpu.Simulation` whose two grains follow
    :func:`jitter_and_slide` (instant speeds 0.05 m/s each), for the settle loop alone."""

    def __init__(self, slide_speed: float, instant_speed: float = 0.05):
        self.opts = SimpleNamespace(timestep=0.001, settle_speed=0.005, quench_tau=0.03)
        self.data = SimpleNamespace(time=0.0)
        self.slide_speed, self.instant_speed, self.k, self.damping = slide_speed, instant_speed, 0, []

    def step(self, nstep):
        self.data.time += nstep * self.opts.timestep
        self.k += 1

    def live(self):
        return np.array([0, 1])

    def qpos(self, ids):
        return np.hstack([jitter_and_slide(self.k, self.slide_speed), np.zeros((2, 4))])[ids]

    def speeds(self, ids):
        return np.full(len(ids), self.instant_speed)

    def set_damping(self, tau):
        self.damping.append(tau)

    def kinetic_energy(self):
        return 0.0


@pytest.mark.parametrize("slide_speed", [0.001, 0.02])
def test_settle_loop_widens_the_mean_speed_interval_only_once_damped(slide_speed):
    """Undamped, the jittering grain keeps the pack from rest (its mean speed over a tick is
    6x the settle speed 0.005 m/s); damped from 1 s, the 0.2 s interval lets it rest, unless a
    grain slides steadily faster than the settle speed (0.02 m/s), which never rests."""
    undamped = settle_mod.settle(ScriptedPack(slide_speed), 0.0, 2.0, "test")
    assert not undamped.at_rest
    pack = ScriptedPack(slide_speed)
    damped = settle_mod.settle(pack, 0.0, 3.0, "test", quench_after=1.0)
    assert damped.quenched_after == pytest.approx(1.0, abs=0.011) and pack.damping == [0.03, None]
    if slide_speed < pack.opts.settle_speed:
        # at rest once the interval reaches 0.005 m/s x t > 0.0003 m (0.06 s after the quench)
        # and three checks in a row are calm
        assert damped.at_rest and 1.05 < damped.time < 1.0 + settle_mod.QUENCHED_WINDOW_SECONDS
        assert damped.mean_speed < pack.opts.settle_speed < damped.max_speed
    else:
        assert not damped.at_rest and damped.mean_speed == pytest.approx(slide_speed, rel=0.02)


def jammed_spec() -> S.PackSpec:
    """100 frictionless Perlin grains (amplitude 0.3, the paper's shape settings) in a
    frictionless auto-sized box, shaken dense, preset 'fast': at its timestep the solver keeps
    the jammed pile's grains jittering faster than the settle speed."""
    shape = S.GrainShape(kind="perlin", amplitude=0.3, frequency=3.0, octaves=3, lacunarity=0.5, persistence=0.5,
                         subdivisions=3, unique_shapes=32)
    group = S.GrainGroup(shape=shape, size=S.SizeDistribution(kind="constant", diameter=0.01), density=2650.0,
                         friction=0.0, restitution=0.1)
    return S.PackSpec(grain_count=100, seed=0, protocol="dense", layers=(S.Layer(groups=(group,), rest_time=0.1),),
                      shaking=S.Shaking(translational=True, rotational=True, amplitude=0.0002, rotation=0.0002),
                      solver=S.SolverSettings(preset="fast", max_layer_time=10.0, threads=1),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.0), auto_size=True, friction=0.0))


def reopened_drift(pack, seconds: float) -> float:
    """Largest grain displacement, in diameters, over ``seconds`` of the pack's stored model
    stepped from its keyframe with every grain awake."""
    m, d = pack.to_mujoco()
    settled_model._wake_all(m, d)
    _, adr = grain_qpos_adr(m, pack.n)
    return float(np.linalg.norm(stepped_shift(m, d, adr, pack.scale, seconds), axis=1).max())


def test_a_jammed_frictionless_pack_comes_to_rest_in_balance():
    """Seeds 0-3 of the jammed pile. Which of them ends its pour's rest with a grain still
    jittering faster than the settle speed depends on the rounding of a chaotic pour (seed 0
    did on the machine the test was written on, seed 2 on another x86-64 machine), so the rule
    is asked to have been used (fastest grain above the settle speed, grains' mean speed below
    it) on at least one seed, and every seed must give a jammed pack."""
    jittered = 0
    for seed in range(4):
        pack = build_pack(jammed_spec().with_value("seed", seed))
        prov = pack.provenance
        settle = prov["solver"]["settle_speed"]
        layer, shaken = prov["layers"][0], prov["layers"][1]["protocol_shake"]["settle"]
        # the pour's rest: some grain may still jitter faster than the settle speed, but no
        # grain gets anywhere
        jittered += layer["max_speed"] > settle > layer["mean_speed"]
        assert min(layer["max_speed"], layer["mean_speed"]) < settle, seed
        assert layer["quenched_after"] is None and shaken["quenched_after"] is None
        assert min(shaken["max_speed"], shaken["mean_speed"]) < settle
        # what the rule calls at rest is a jammed pack: every grain inside, and it stays put
        # when re-opened (all grains awake, from rest): at most 5 % of a diameter in 1 s,
        # where grains moving at the settle speed (0.94 diameters a second) would go ~20x
        # further. (Its own replay is one round, stopped once a grain is 0.5 % of d away:
        # frictionless and shaken, see settled_model.reopen_rounds.)
        assert_contained(pack)
        assert prov["reopen"]["max_rounds"] == 1 and prov["reopen"]["rounds"] == 1
        assert reopened_drift(pack, 1.0) < 0.05, seed
    assert jittered >= 1


def test_a_violent_rattler_at_rest_by_its_mean_speed_warns():
    """A damped phase that rests by the mean speed while a grain moves at 40 settle speeds
    (over VIOLENT_RATTLE = 20) warns; at 10 (the test above) it does not."""
    violent = ScriptedPack(0.001, instant_speed=0.2)
    violent.opts.quench_after = 1.0
    with pytest.warns(UserWarning, match="40x the settle speed"):
        out = settle_mod.run_until_rest(violent, 0.0, 3.0, "test")
    assert out["max_speed"] == 0.2
    quiet = ScriptedPack(0.001)
    quiet.opts.quench_after = 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        settle_mod.run_until_rest(quiet, 0.0, 3.0, "test")
