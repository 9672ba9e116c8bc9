"""The whole protocol batched (sim/mjx/protocol.py, stepper.py): impl='jax' on the CPU, tiny.

One batch (one JIT compile, ~1 min on 2 cores) runs two worlds of a 'compacted' spec with two
beds, the first shaken after it is deposited: staged beds, per-world shaking, the lid, rest
and freezing. The same code on MuJoCo Warp (impl='warp') is checked on the device
(benchmarks/gpu/dense_check.py); the `gpu` test below runs it where CUDA is present.
"""

import math
import warnings

import mujoco
import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.sim.batch import realization_specs
from particula_mj.sim.mjx import protocol as mproto
from particula_mj.sim.mjx.staging import grain_layout


def spheres_spec(**kw):
    grains = S.GrainGroup(friction=0.3, restitution=0.1)  # frictionless spheres slide on a flat floor for ever
    base = dict(name="tiny", grain_count=8, seed=5, protocol="compacted",
                layers=(S.Layer(name="a", proportion=0.5, groups=(grains,), rest_time=0.05, shake="after"),
                        S.Layer(name="b", proportion=0.5, groups=(grains,), rest_time=0.05)),
                shaking=S.Shaking(translational=True, rotational=True, amplitude=0.002, rotation=0.002,
                                  duration=0.4, plateau_window=0.1),
                lid=S.Lid(pressure=1000.0, press_time=1.0),
                container=S.Container(size=(0.04, 0.04, 0.03), auto_size=False, friction=0.3),
                solver=S.SolverSettings(timestep=0.002, max_layer_time=3.0, settle_speed=0.02))  # 8 spheres roll
    base.update(kw)
    return S.PackSpec(**base)


@pytest.fixture(scope="module")
def batch():
    specs = realization_specs(spheres_spec(), 2)
    plan = mproto.plan_protocol_batch(specs, "jax")
    stepper = mproto.new_stepper(plan, "jax")
    res = mproto.run_protocol(stepper, plan)
    packs = mproto.finish_protocol_packs(plan, res)
    return plan, stepper, res, packs


def test_every_world_runs_the_spec_phases_in_order(batch):
    plan, _, res, packs = batch
    assert res.done.all()
    for w in res.worlds:
        names = [e[0] for e in w["events"]]
        assert names == ["pour a", "shake a", "pour b", "shake", "press", "done"], names
        times = [e[1] for e in w["events"]]
        assert times == sorted(times)
        for shake in w["shakes"]:
            assert shake["reason"] in ("plateau", "duration")
            assert shake["time"] <= plan.specs[0].shaking.duration + 0.06
            assert shake["settle_time"] >= 0.1
        assert w["lid"]["at_rest"]
    # bed b is staged in its own column above bed a's, and released only once bed a rested
    lay = grain_layout(plan.mjx_model)
    z = plan.staged_qpos[:, lay.qposadr + 2]
    layer = plan.pop.layer
    assert (z[:, layer == 1].min(axis=1) > z[:, layer == 0].max(axis=1)).all()
    assert (plan.beds[1].offset >= 0).all() and [b.name for b in plan.beds] == ["a", "b"]


def test_packs_are_inside_supported_and_pressed_at_the_lid_force(batch):
    plan, _, res, packs = batch
    for p in packs:
        hx, hy = p.container.size[0] / 2, p.container.size[1] / 2
        r = p.bounding_radius()
        assert (np.abs(p.position[:, 0]) + r <= hx + 2e-4).all()
        assert (np.abs(p.position[:, 1]) + r <= hy + 2e-4).all()
        assert (p.position[:, 2] - r >= -2e-4).all()
        assert p.provenance["unsupported_grains"] == 0
        assert p.provenance["max_penetration"] < 0.05 * p.scale.min()
        # the lid presses with pressure x area (within 2 %), on top of the grains
        target = plan.specs[0].lid.pressure * plan.layout.lid_area
        assert p.lid.target_force == pytest.approx(target)
        assert abs(p.lid.force - target) <= 0.02 * target
        assert p.lid.height >= (p.position[:, 2] + r).max() - 0.05 * p.scale.min()
    assert not np.allclose(packs[0].position, packs[1].position)


def test_each_world_shakes_with_the_cpu_shakers_stream_from_its_own_seed(batch):
    from particula_mj.plan.population import plan_population
    from particula_mj.sim.assemble import new_pack_scene

    plan = batch[0]
    fresh = mproto.plan_protocol_batch(plan.specs, "jax")
    for w, spec in enumerate(plan.specs):
        _, _, _, cpu_shaker = new_pack_scene(spec, plan_population(spec))  # the CPU protocol's shaker
        first = [cpu_shaker.random_target() for _ in range(3)]
        assert np.allclose(first, [fresh.shakers[w].random_target() for _ in range(3)])
    assert not np.allclose(fresh.shakers[0].random_target(), fresh.shakers[1].random_target())


def test_container_frame_matches_mujoco_kinematics():
    spec = spheres_spec()
    plan = mproto.plan_protocol_batch([spec], "jax")
    m = plan.mjx_model
    d = mujoco.MjData(m)
    ctl = mproto.Controls.of(m)
    lay = grain_layout(m)
    assert sorted(ctl.shake_kind) == ["rx", "ry", "x", "y", "z"]
    rng = np.random.default_rng(0)
    d.qpos[:] = plan.staged_qpos[0]
    d.qpos[ctl.shake_qadr] = rng.uniform(-0.2, 0.2, len(ctl.shake_qadr))
    mujoco.mj_kinematics(m, d)
    b = m.body("container").id
    want = (d.xpos[lay.body] - d.xpos[b]) @ d.xmat[b].reshape(3, 3)
    assert np.allclose(mproto.container_frame(d.qpos, ctl, lay), want, atol=1e-12)


@pytest.fixture(scope="module")
def loose_stepper():
    """A 2-world loose plan and an MJX stepper of 5-step chunks (one JIT compile)."""
    spec = spheres_spec(protocol="loose", layers=(S.Layer(rest_time=0.05),), lid=S.Lid())
    plan = mproto.plan_protocol_batch(realization_specs(spec, 2), "jax")
    return plan, mproto.ProtocolStepper(plan.mjx_model, 2, impl="jax", segment_steps=5)


def test_frozen_worlds_and_held_grains_do_not_move(loose_stepper):
    """One chunk with world 0 frozen and world 1's grains not yet released: nothing moves."""
    plan, st = loose_stepper
    st.start(plan.staged_qpos)
    n = st.layout.n
    inp = mproto.ChunkInputs(plan.staged_qpos, np.full((2, n), 10**6, np.int32), np.array([True, False]),
                             np.zeros((2, 2, 0)), np.full(2, 10**6, np.int32), np.zeros(2))
    out = st.chunk(inp, plan.vcap)
    assert np.allclose(out["qpos"], plan.staged_qpos, atol=1e-6)
    assert out["max_speed"].max() == 0.0


def test_a_quenched_world_is_damped_every_step(loose_stepper):
    """Grains released into free fall (the staged column: no contacts) for one chunk of K
    steps, world 0 quenched with factor f, world 1 not: after each step the velocity is
    (v + g dt) f, so vz = -g dt (f + f^2 + ... + f^K) exactly (float32: rtol 1e-5), against
    -g dt K (capped at the fall-speed cap) undamped."""
    plan, st = loose_stepper
    st.start(plan.staged_qpos)
    n, f = st.layout.n, 0.5
    inp = mproto.ChunkInputs(plan.staged_qpos, np.zeros((2, n), np.int32), np.array([False, False]),
                             np.zeros((2, 2, 0)), np.full(2, 10**6, np.int32), np.zeros(2), np.array([f, 1.0]))
    st.chunk(inp, plan.vcap)
    vz = st.snapshot()["qvel"][:, st.layout.dofadr + 2]
    g, dt, K = -float(plan.mjx_model.opt.gravity[2]), float(plan.mjx_model.opt.timestep), st.chunk_steps
    np.testing.assert_allclose(vz[0], -g * dt * sum(f ** i for i in range(1, K + 1)), rtol=1e-5)
    np.testing.assert_allclose(vz[1], max(-g * dt * K, -plan.vcap), rtol=1e-5)
    assert abs(vz[0, 0]) < 0.6 * abs(vz[1, 0])         # the two differ: the check can fail


@pytest.mark.parametrize("change, match", [
    (dict(layers=(S.Layer(cement=True),)), "cements"),
    (dict(layers=(S.Layer(shake="both"),)), "shake = 'both'"),
    (dict(lid=S.Lid(mode="height", height=0.02)), "lid.mode = 'height'"),
])
def test_what_does_not_batch_is_refused_with_a_reason(change, match):
    with pytest.raises(ValueError, match=f"{match}.*backend 'cpu'"):
        mproto.plan_protocol_batch([spheres_spec(**change)], "jax")


@pytest.mark.gpu
def test_warp_runs_the_compacted_protocol_on_a_gpu():
    jax = pytest.importorskip("jax")
    pytest.importorskip("warp")
    if jax.devices()[0].platform != "gpu":
        pytest.skip("needs CUDA (MuJoCo Warp)")
    specs = realization_specs(spheres_spec(), 4)
    plan = mproto.plan_protocol_batch(specs, "warp")
    res = mproto.run_protocol(mproto.new_stepper(plan, "warp"), plan)
    assert res.done.all()
    target = specs[0].lid.pressure * plan.layout.lid_area
    for p in mproto.finish_protocol_packs(plan, res):
        assert abs(p.lid.force - target) <= 0.02 * target and math.isfinite(p.lid.height)


class ScriptedStepper:
    """A stand-in for the device stepper: released grains stay where they are staged, except
    grain 0 of world w, which moves by ``motion(w, k)`` (m, along x) at chunk end k; every
    released world reports a fastest grain of ``fastest[w]`` m/s. It lets the batched rest
    rule be tested exactly, without a simulation."""

    def __init__(self, plan, motion, fastest, chunk_steps=10):
        self.model = plan.mjx_model
        self.nworld = len(plan.specs)
        self.controls = mproto.Controls.of(self.model)
        self.layout = grain_layout(self.model)
        self.segments, self.chunk_steps, self.lid_hold_damping = 1, chunk_steps, 0.0
        self.motion, self.fastest = motion, np.asarray(fastest, float)

    def start(self, qpos):
        self.base, self.step = np.array(qpos, float), 0

    def snapshot(self):
        return {"base": self.base.copy()}

    def restore(self, state, step):
        self.base, self.step = state["base"].copy(), step

    def chunk(self, inp, vcap):
        self.step += self.chunk_steps
        k = self.step // self.chunk_steps
        qpos = self.base.copy()
        x0 = self.layout.qposadr[0]
        for w in range(self.nworld):
            qpos[w, x0] += self.motion(w, k)
        released = (np.asarray(inp.release) <= self.step).any(axis=1) & ~np.asarray(inp.frozen)
        zero = np.zeros(self.nworld)
        return {"qpos": qpos, "max_speed": np.where(released, self.fastest, 0.0), "lid_speed": zero,
                "peak_nacon": zero, "peak_nefc": zero}


def scripted_plan(worlds):
    """A loose 8-sphere plan; settle speed 0.02 m/s (the batch freezes below 0.01), damped
    0.2 s into a bed's rest, at most 1.5 s a phase."""
    spec = spheres_spec(protocol="loose", layers=(S.Layer(rest_time=0.05),), lid=S.Lid(),
                        solver=S.SolverSettings(timestep=0.002, max_layer_time=1.5, settle_speed=0.02,
                                                quench_after=0.2))
    return mproto.plan_protocol_batch(realization_specs(spec, worlds), "jax")


JITTER = 5e-4     # m: +-0.5 mm every 0.02 s chunk, a chunk-mean speed of 0.05 m/s (5x the freeze speed)


def jitter_or_slide(w, k):
    """World 0's grain jitters in place; world 1's slides at 0.04 m/s (4x the freeze speed)."""
    return JITTER * (-1) ** k if w == 0 else 0.04 * 0.02 * k


def test_a_damped_world_rests_when_its_grains_only_jitter_and_not_when_one_slides():
    """Before the quench the chunk-mean speed of the jittering grain (0.05 m/s) keeps world 0
    from resting; once damped, its mean speed over 0.2 s is ~0 and it rests within the window
    plus REST_CHUNKS chunks. World 1's sliding grain is as fast on average over any window:
    it never rests and fails at max_layer_time."""
    plan = scripted_plan(2)
    st = ScriptedStepper(plan, jitter_or_slide, fastest=[0.06, 0.06])
    res = mproto.run_protocol(st, plan, max_time=3.0)
    jitter, slide = res.worlds
    assert res.phase[0] == mproto.DONE and res.phase[1] == mproto.FAILED
    damped_at = jitter["quenched"][0][1] * plan.mjx_model.opt.timestep
    rested_at = jitter["events"][-1][1]
    assert damped_at < rested_at <= damped_at + 0.2 + (mproto.REST_CHUNKS + 1) * 0.02 + 1e-9
    assert "not at rest after" in slide["failure"]
    assert "rattles" not in jitter


def test_a_resumed_batch_keeps_each_worlds_mean_speed_window():
    """Stopped after every chunk (a deadline already past) and resumed from the checkpoint,
    the batch ends exactly as uninterrupted: the windows travel in the checkpoint."""
    plan = scripted_plan(2)
    whole = mproto.run_protocol(ScriptedStepper(plan, jitter_or_slide, [0.06, 0.06]), plan, max_time=3.0)
    st = ScriptedStepper(plan, jitter_or_slide, [0.06, 0.06])
    res = mproto.run_protocol(st, plan, max_time=3.0, deadline=0.0)
    calls = 1
    while res.checkpoint is not None:
        res = mproto.run_protocol(st, plan, max_time=3.0, deadline=0.0, resume=res.checkpoint)
        calls += 1
    assert calls > 20
    np.testing.assert_equal([w["events"] for w in res.worlds], [w["events"] for w in whole.worlds])  # nan == nan
    assert list(res.phase) == list(whole.phase)


def test_a_rest_by_the_mean_speed_with_a_violent_rattle_warns():
    """The jittering world rests as above; with its fastest grain at 0.5 m/s (25 settle speeds,
    over VIOLENT_RATTLE = 20) it warns and records the rattle; at 0.3 m/s (15) it does not."""
    from particula_mj.sim.settle import VIOLENT_RATTLE

    assert 0.3 < VIOLENT_RATTLE * 0.02 < 0.5
    plan = scripted_plan(1)
    with pytest.warns(UserWarning, match="world 0: layer .*0.5 m/s in place"):
        res = mproto.run_protocol(ScriptedStepper(plan, jitter_or_slide, [0.5]), plan)
    assert res.phase[0] == mproto.DONE and res.worlds[0]["rattles"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = mproto.run_protocol(ScriptedStepper(plan, jitter_or_slide, [0.3]), plan)
    assert res.phase[0] == mproto.DONE and "rattles" not in res.worlds[0]
