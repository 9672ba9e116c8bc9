"""Several shape libraries in one MuJoCo Warp batch (sim/mjx/units.py, sim/mjx/warp_stepper.py).

The merge itself (one host model with every unit's meshes, refusals) needs only MuJoCo. The
stepping tests need ``warp-lang`` (MuJoCo Warp's kernels also run on a CPU, slowly) and are
skipped where it is not installed (the CI machine); they compare exactly: a world of a
merged batch must follow the same trajectory as in its own unit's batch, and the direct
MuJoCo Warp stepper the same as MJX's.
"""

import importlib.util
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from dense_study import paper_spec  # noqa: E402

from particula_mj.sim.batch import realization_specs  # noqa: E402
from particula_mj.sim.mjx.protocol import new_stepper, plan_protocol_batch, run_protocol  # noqa: E402
from particula_mj.sim.mjx.staging import grain_layout  # noqa: E402
from particula_mj.sim.mjx.units import PREFIX, merge_plans, mesh_map, plan_own_worlds, shared_timestep  # noqa: E402

needs_warp = pytest.mark.skipif(importlib.util.find_spec("warp") is None,
                                reason="needs warp-lang (MuJoCo Warp's CPU kernels)")
N = 20


@pytest.fixture(scope="module")
def plans():
    return [plan_protocol_batch(realization_specs(paper_spec("monodisperse", a, N, preset="fast"), 2), "jax")
            for a in (0.2, 0.6)]


def test_merged_model_holds_every_units_meshes_in_their_own_frames(plans):
    merged = merge_plans(plans)
    assert merged.nworld == 4 and merged.unit_of.tolist() == [0, 0, 1, 1]
    m = merged.mjx_model
    assert m.nmesh == sum(p.mjx_model.nmesh for p in plans)
    assert np.array_equal(merged.staged_qpos, np.concatenate([p.staged_qpos for p in plans]))
    for k, p in enumerate(plans):
        ids = mesh_map(m, p.mjx_model, k)
        for g in np.flatnonzero(ids >= 0):
            own = int(p.mjx_model.geom_dataid[g])
            a, n = int(p.mjx_model.mesh_vertadr[own]), int(p.mjx_model.mesh_vertnum[own])
            b, n2 = int(m.mesh_vertadr[ids[g]]), int(m.mesh_vertnum[ids[g]])
            # the same vertices compiled the same way: the unit's geom frame fits the merged mesh
            assert n == n2
            np.testing.assert_array_equal(p.mjx_model.mesh_vert[a:a + n], m.mesh_vert[b:b + n])
    name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_MESH, int(m.nmesh) - 1)
    assert name.startswith(PREFIX.format(1))


def test_units_that_cannot_share_a_batch_are_refused(plans):
    mono, lognormal = (plan_protocol_batch(realization_specs(paper_spec(kind, 0.2, 80, preset="fast"), 1), "jax")
                       for kind in ("monodisperse", "lognormal"))
    with pytest.raises(ValueError, match="timestep"):        # the preset's dt follows the smallest grain
        merge_plans([mono, lognormal])
    with pytest.raises(ValueError, match="by more than the grains"):  # 20 grains against 80
        merge_plans([plans[0], mono])
    compacted = plan_protocol_batch(realization_specs(
        paper_spec("monodisperse", 0.2, N, preset="fast", protocol="compacted"), 2), "jax")
    with pytest.raises(ValueError, match="differs from unit 0's by more than the grains"):
        merge_plans([plans[0], compacted])
    with pytest.raises(ValueError, match="impl='warp' only"):
        new_stepper(merge_plans(plans), "jax")


@pytest.fixture(scope="module")
def own_lognormal():
    """Two log-normal realizations, each planned alone (its own drawn sizes), one timestep."""
    specs = realization_specs(paper_spec("lognormal", 0.2, N, preset="fast"), 2)
    return specs, plan_own_worlds(specs, "jax", threads=2)


def test_worlds_planned_in_threads_are_the_worlds_planned_one_after_another(own_lognormal):
    specs, plans = own_lognormal
    serial = [plan_protocol_batch([s], "jax") for s in shared_timestep(specs)]
    for a, b in zip(plans, serial):
        np.testing.assert_array_equal(a.staged_qpos, b.staged_qpos)
        np.testing.assert_array_equal(a.pop.diameter, b.pop.diameter)
        for field in ("body_mass", "body_inertia", "geom_size", "mesh_vert", "geom_dataid"):
            np.testing.assert_array_equal(getattr(a.mjx_model, field), getattr(b.mjx_model, field))
        assert (a.vcap, a.opts.timestep) == (b.vcap, b.opts.timestep)
    assert not np.array_equal(plans[0].pop.diameter, plans[1].pop.diameter)   # two draws: the check can fail
    with pytest.raises(ValueError, match="threads: 0; must be an integer >= 1"):
        plan_own_worlds(specs, "jax", threads=0)


def test_worlds_with_their_own_sizes_share_one_timestep_and_keep_their_own_fall_speed_cap(own_lognormal):
    specs, plans = own_lognormal
    with pytest.raises(ValueError, match="timestep"):     # each draw's smallest grain sets its preset dt
        merge_plans([plan_protocol_batch([s], "jax") for s in specs])
    own_dt = [plan_protocol_batch([s], "jax").opts.timestep for s in specs]
    assert own_dt[0] != own_dt[1]
    assert [p.opts.timestep for p in plans] == [min(own_dt)] * 2
    assert [p.specs[0].seed for p in plans] == [s.seed for s in specs]
    merged = merge_plans(plans)
    assert plans[0].vcap != plans[1].vcap                  # drop heights are in each draw's mean diameter
    np.testing.assert_array_equal(merged.vcap, [p.vcap for p in plans])
    mono = realization_specs(paper_spec("monodisperse", 0.2, N, preset="fast"), 2)
    assert shared_timestep(mono) == list(mono)            # equal sizes: nothing to change


def merged_and_alone(plans, T):
    """Grain poses (B, n, 7) after ``T`` s of the merged batch of ``plans`` and of each plan
    alone (concatenated), on the direct MuJoCo Warp stepper, after checking that grains fell."""
    merged = merge_plans(plans)
    res = run_protocol(new_stepper(merged, "warp"), merged, max_time=T)
    alone = []
    for p in plans:
        one = merge_plans([p])
        alone.append(run_protocol(new_stepper(one, "warp"), one, max_time=T).qpos)
    cols = grain_layout(merged.mjx_model).qposadr[:, None] + np.arange(7)
    assert np.abs(res.qpos[:, cols] - merged.staged_qpos[:, cols]).max() > 0.01   # the grains did fall
    return res.qpos[:, cols], np.concatenate(alone)[:, cols], cols


@needs_warp
def test_a_merged_world_follows_its_own_units_trajectory(plans):
    """Bit-identical on MuJoCo Warp's CPU kernels: merged batch vs each unit alone vs MJX."""
    T = 0.2
    together, alone, cols = merged_and_alone(plans, T)
    np.testing.assert_array_equal(together, alone)
    alone = np.split(alone, len(plans))
    units_differ = np.abs(alone[0] - alone[1]).max()
    assert units_differ > 1e-3                             # so the comparison can fail
    mjx = run_protocol(new_stepper(plans[0], "warp"), plans[0], max_time=T).qpos
    np.testing.assert_array_equal(mjx[:, cols], alone[0])


@needs_warp
def test_a_world_with_its_own_sizes_follows_its_own_batch(own_lognormal):
    """Bit-identical on MuJoCo Warp's CPU kernels: a log-normal world in a batch of worlds
    with other sizes, containers and fall-speed caps follows its own one-world batch."""
    together, alone, _ = merged_and_alone(own_lognormal[1], 0.2)
    np.testing.assert_array_equal(together, alone)


@needs_warp
def test_per_world_fields_are_what_mujoco_warps_put_model_makes_of_each_unit(plans):
    """The fast comparison (MjModel attributes) against the oracle: MuJoCo Warp's own
    put_model of every unit, every array field compared."""
    import dataclasses

    import warp as wp
    from mujoco.mjx.third_party import mujoco_warp as mjw

    merged = merge_plans(plans)
    fields = merged.world_fields()
    with wp.ScopedDevice("cpu"):
        base = mjw.put_model(merged.mjx_model)
        units = [mjw.put_model(p.mjx_model) for p in plans]
    for f in dataclasses.fields(base):
        ref = getattr(base, f.name)
        if not isinstance(ref, wp.array) or f.name == "geom_dataid":
            continue
        vals = [getattr(u, f.name).numpy() for u in units]
        if any(v.shape != ref.numpy().shape for v in vals) or all(np.array_equal(v, vals[0]) for v in vals):
            continue                             # mesh storage, or the same in every unit
        if f.name in ("dof_length",):            # read only by sleeping (units.NOT_PER_WORLD)
            continue
        assert f.name in fields, f"{f.name} differs between units but is not per world"
        for w, k in enumerate(merged.unit_of):
            mine = fields[f.name][w].astype(vals[k].dtype).reshape(vals[k].shape[1:])  # as the stepper stores it
            np.testing.assert_array_equal(mine, vals[k][0])


@needs_warp
def test_a_batch_stopped_by_its_deadline_resumes_where_it_stood(plans):
    """A checkpoint taken at the wall-clock deadline, resumed on a fresh stepper of a fresh
    plan of the same specs, continues the run exactly (Warp's CPU kernels)."""
    T = 0.2
    whole = merge_plans(plans)
    ref = run_protocol(new_stepper(whole, "warp"), whole, max_time=T)
    first = merge_plans(plans)
    stopped = run_protocol(new_stepper(first, "warp"), first, max_time=T, deadline=0.0)  # stops after one chunk
    assert stopped.checkpoint is not None and 0 < stopped.steps < ref.steps
    assert all("wall-clock deadline" in w["failure"] for w in stopped.worlds)
    again = merge_plans([plan_protocol_batch(p.specs, "jax") for p in plans])
    resumed = run_protocol(new_stepper(again, "warp"), again, max_time=T, resume=stopped.checkpoint)
    assert resumed.steps == ref.steps and resumed.checkpoint is None
    assert [w.get("failure") for w in resumed.worlds] == [w.get("failure") for w in ref.worlds]
    np.testing.assert_array_equal(resumed.qpos, ref.qpos)


@needs_warp
def test_both_warp_steppers_damp_a_quenched_world_alike(plans):
    """One chunk of free fall with world 0 quenched (factor 0.5): the direct MuJoCo Warp
    stepper and MJX's give bit-identical velocities, and the quenched world is slower."""
    from particula_mj.sim.mjx.stepper import NOT_YET, ChunkInputs

    p = plans[0]
    out = []
    for stepper in (new_stepper(p, "warp"), new_stepper(merge_plans([p]), "warp")):
        stepper.start(p.staged_qpos)
        n, k = stepper.layout.n, len(stepper.controls.shake_act)
        stepper.chunk(ChunkInputs(p.staged_qpos, np.zeros((2, n), np.int32), np.zeros(2, bool),
                                  np.zeros((2, stepper.segments + 1, k)), np.full(2, NOT_YET, np.int32), np.zeros(2),
                                  np.array([0.5, 1.0])), p.vcap)
        out.append(stepper.snapshot()["qvel"])
    assert type(new_stepper(merge_plans([p]), "warp")).__name__ == "WarpProtocolStepper"
    np.testing.assert_array_equal(out[0], out[1])
    vz = out[0][:, grain_layout(p.mjx_model).dofadr + 2]
    assert (np.abs(vz[0]) < 0.6 * np.abs(vz[1])).all()


@needs_warp
def test_the_direct_stepper_presses_the_lid_at_its_pressure():
    """A whole compacted protocol (pour, shake, settle, press) of two merged units on the
    direct MuJoCo Warp stepper: every world finishes, and each pack's lid force is within 2 %
    of pressure x area (the issue's tolerance), as on MJX's stepper."""
    from particula_mj import spec as S
    from particula_mj.sim.mjx.protocol import DONE, finish_protocol_packs

    def spec(a):  # quenched from 0.05 s into each rest phase, so the run exercises the damping too
        s = paper_spec("monodisperse", a, N, preset="fast", protocol="compacted", shape="sphere")
        return S.replace(s, solver=S.replace(s.solver, quench_after=0.05))

    plans = [plan_protocol_batch(realization_specs(spec(a), 1), "jax") for a in (0.0, 0.0)]
    merged = merge_plans(plans)
    res = run_protocol(new_stepper(merged, "warp"), merged)
    assert (res.phase == DONE).all(), [w.get("failure") for w in res.worlds]
    for w in res.worlds:  # damped in the bed's rest and in the settling after shaking, never pressing
        assert {q[0] for q in w["quenched"]} == {"pour", "settle"}, w["quenched"]
    for plan, r in merged.unit_results(res):
        for pack in finish_protocol_packs(plan, r):
            assert abs(pack.lid.force / pack.lid.target_force - 1.0) < 0.02
            assert [e[0] for e in r.worlds[0]["events"]][-2:] == ["press", "done"]
