"""The batched protocol on MuJoCo's C library (sim/mjx/cpu_stepper.py): the float64 reference
for the device steppers. Its per-step rules (hold, release, fall-speed cap, frozen worlds) are
checked exactly here; its trajectory against MuJoCo Warp's over a free fall where warp-lang is
installed (not on the CI machine)."""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from dense_study import paper_spec  # noqa: E402

from particula_mj.sim.batch import realization_specs  # noqa: E402
from particula_mj.sim.mjx.protocol import DONE, FREEZE_SPEED_FACTOR, REST_CHUNKS, finish_protocol_packs, new_stepper, plan_protocol_batch, run_protocol  # noqa: E402
from particula_mj.sim.mjx.staging import grain_layout  # noqa: E402
from particula_mj.sim.mjx.stepper import NOT_YET, ChunkInputs  # noqa: E402
from particula_mj.sim.mjx.units import merge_plans  # noqa: E402

needs_warp = pytest.mark.skipif(importlib.util.find_spec("warp") is None,
                                reason="needs warp-lang (MuJoCo Warp's CPU kernels)")


@pytest.fixture(scope="module")
def plan():
    return plan_protocol_batch(realization_specs(paper_spec("monodisperse", 0.2, 40, preset="fast"), 2), "jax")


def test_held_grains_stay_released_grains_fall_at_the_cap_and_a_frozen_world_does_not_move(plan):
    stepper = new_stepper(plan, "cpu")
    lay = grain_layout(plan.mjx_model)
    hold = np.array(plan.staged_qpos, float)
    stepper.start(hold)
    release = np.full((2, lay.n), NOT_YET, np.int64)
    release[1, ::2] = 0                                   # world 1: every other grain moves from step 0
    vcap = 0.05                                           # m/s; free fall passes it within 6 ms
    inp = ChunkInputs(hold, release, np.array([True, False]), np.zeros((2, stepper.segments + 1, len(stepper.controls.shake_act))),
                      np.full(2, NOT_YET), np.zeros(2))
    stats = stepper.chunk(inp, vcap)
    q = stats["qpos"]
    cols = lay.qposadr[:, None] + np.arange(7)
    np.testing.assert_array_equal(q[0], hold[0])                        # the frozen world
    np.testing.assert_array_equal(q[1, cols[1::2]], hold[1, cols[1::2]])  # world 1's held grains
    moved = hold[1, cols[::2, 2]] - q[1, cols[::2, 2]]
    assert (moved > 0).all()                                            # released grains fell
    vz = stepper.data[1].qvel[lay.dofadr[::2] + 2]
    assert (vz >= -vcap - 1e-12).all()            # never faster down than the cap (free fall: 0.34 m/s by now)
    assert np.isclose(vz, -vcap, rtol=0, atol=1e-12).sum() >= len(vz) // 2   # most still falling at it
    assert stats["max_speed"][0] == 0 and stats["max_speed"][1] > 0          # (others landed on held grains)


def test_the_whole_protocol_ends_at_rest_with_packs_that_pass_their_checks(plan):
    res = run_protocol(new_stepper(plan, "cpu"), plan)
    assert (res.phase == DONE).all()
    packs = finish_protocol_packs(plan, res, strict=True)
    assert all(p.provenance["unsupported_grains"] == 0 for p in packs)
    z = np.array([p.position[:, 2] for p in packs])
    assert z.max() < plan.column_top                  # the column fell into a pack
    # the speed trace holds what the rest rule saw: its last REST_CHUNKS entries (the
    # settling's last chunks) below the freeze speed, faster earlier (falling grains), every chunk once
    chunk_s = plan.opts.timestep * new_stepper(plan, "cpu").chunk_steps
    for w, world in enumerate(res.worlds):
        t, fastest, mean = np.array(world["speed_trace"]).T
        v_freeze = FREEZE_SPEED_FACTOR * plan.unit(w).opts.settle_speed
        rule = np.minimum(fastest, mean)
        assert np.isclose(t[-1], next(e[1] for e in world["events"] if e[0] == "done"), rtol=0, atol=1e-12)
        assert (rule[-REST_CHUNKS:] < v_freeze).all() and rule.max() > 10 * v_freeze
        assert np.allclose(np.diff(t), chunk_s, rtol=1e-9, atol=0)


def test_a_merged_batch_is_refused(plan):
    with pytest.raises(ValueError, match="impl = 'cpu': steps one unit's plan"):
        new_stepper(merge_plans([plan]), "cpu")


@needs_warp
def test_the_cpu_stepper_follows_mujoco_warp_over_a_free_fall():
    plan = plan_protocol_batch(realization_specs(paper_spec("monodisperse", 0.2, 40, preset="fast"), 2), "warp")
    cols = grain_layout(plan.mjx_model).qposadr[:, None] + np.arange(3)
    T = 0.05                                          # the column's first grains fall, none lands
    ref = run_protocol(new_stepper(plan, "warp"), plan, max_time=T).qpos[:, cols]
    cpu = run_protocol(new_stepper(plan, "cpu"), plan, max_time=T).qpos[:, cols]
    assert np.abs(cpu - plan.staged_qpos[:, cols]).max() > 1e-3           # grains did move
    np.testing.assert_allclose(cpu, ref, rtol=0, atol=1e-6)               # float32 against float64
