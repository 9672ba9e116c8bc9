"""MJX backend: compatibility checks, footprints, staging, and MJX vs CPU MuJoCo.

CPU only, small: one impl='jax' JIT compile (~20-30 s on a 2-core machine). The Warp tests
need CUDA and are skipped elsewhere, visibly.
"""

import math

import mujoco
import numpy as np
import pytest

from particula_mj.sim import mjx as mb

RADII = [0.010, 0.009, 0.011]


def _cpu_reference(model, qpos0, schedule, world, nsteps, record_every):
    """CPU MuJoCo (float64) with the same hold/release/fall-speed rules as the MJX chunk."""
    lay = mb.grain_layout(model)
    d = mujoco.MjData(model)
    d.qpos[:] = qpos0[world]
    rel = schedule.release_step[world]
    out = []
    for k in range(1, nsteps + 1):
        mujoco.mj_step(model, d)
        for g in range(lay.n):
            qa, va = lay.qposadr[g], lay.dofadr[g]
            if k < rel[g]:
                d.qpos[qa:qa + 7] = qpos0[world, qa:qa + 7]
                d.qvel[va:va + 6] = 0
            else:
                d.qvel[va + 2] = max(d.qvel[va + 2], -schedule.max_fall_speed)
        if k % record_every == 0:
            out.append(d.qpos.copy())
    return np.array(out)


# --- checks without JIT -------------------------------------------------------------------

@pytest.mark.parametrize("walls", ["plane", "box"])
def test_candidate_pairs_match_mjx(walls):
    from mujoco.mjx._src import collision_driver
    m = mb.toy_sphere_box([0.01] * 5, walls=walls, extra_grain_type="ellipsoid")
    ours = set(zip(*map(np.ndarray.tolist, mb.candidate_pairs(m))))
    theirs = {(g1, g2) for g1, g2, _ in collision_driver.geom_pairs(m)}
    assert ours == theirs


@pytest.mark.parametrize("odd", ["ellipsoid", "cylinder"])
def test_jax_refuses_unsupported_pair_and_names_it(odd):
    m = mb.toy_sphere_box([0.01] * 3, walls="box", extra_grain_type=odd)
    with pytest.raises(ValueError, match=rf"\({odd}, box\)") as exc:
        mb.check_mjx_compatible(m, "jax")
    assert "'odd'" in str(exc.value) and "impl='warp'" in str(exc.value)
    mb.check_mjx_compatible(m, "warp")  # Warp collides every pair
    # with plane walls the same grain is fine for impl='jax' (plane-ellipsoid/cylinder exist)
    mb.check_mjx_compatible(mb.toy_sphere_box([0.01] * 3, walls="plane", extra_grain_type=odd), "jax")


def test_refuses_bad_impl_and_options():
    m = mb.toy_sphere_box([0.01] * 2)
    with pytest.raises(ValueError, match="impl = 'torch'"):
        mb.check_mjx_compatible(m, "torch")
    m.opt.solver = mujoco.mjtSolver.mjSOL_PGS
    with pytest.raises(ValueError, match="PGS"):
        mb.check_mjx_compatible(m, "jax")
    m.opt.solver = mujoco.mjtSolver.mjSOL_CG
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
    with pytest.raises(ValueError, match="Newton"):
        mb.check_mjx_compatible(m, "warp")


def test_jax_footprint_matches_mjx_and_refuses_large_scenes():
    from mujoco.mjx._src import collision_driver
    m = mb.toy_sphere_box([0.005] * 100, (0.05, 0.05))
    fp = mb.estimate_jax_footprint(m)
    assert fp.pairs == 100 * 99 // 2 + 5 * 100  # every sphere pair and sphere-wall pair
    assert fp.ncon == collision_driver.make_condim(m).size
    assert fp.nefc == 4 * fp.ncon  # condim 3, pyramidal: 4 rows a contact
    assert mb.check_jax_fits(m, 8, memory_bytes=80 * 2**30) == fp
    big = mb.toy_sphere_box([0.005] * 1000, (0.1, 0.1))
    with pytest.raises(ValueError, match="not even one world fits"):
        mb.check_jax_fits(big, 1, memory_bytes=80 * 2**30)
    with pytest.raises(ValueError, match=r"at most \d+ world"):
        mb.check_jax_fits(m, 10_000, memory_bytes=80 * 2**30)


def test_warp_budget_scales_with_grains_and_worlds():
    m = mb.toy_sphere_box([0.005] * 100, (0.05, 0.05))
    b1, b8 = mb.warp_budget(m, 1), mb.warp_budget(m, 8)
    assert b8.naconmax == 8 * b1.naconmax
    assert b1.naconmax >= 6 * 100 and b1.njmax == 4 * b1.naconmax
    assert b8.njmax == b1.njmax  # njmax is per world


def test_stage_pour_cells_do_not_overlap_and_release_bottom_first():
    radii = np.linspace(0.004, 0.006, 40)
    m = mb.toy_sphere_box(radii, (0.03, 0.03))
    lay = mb.grain_layout(m)
    st = mb.stage_pour(m, seed=3, nworld=3, half_extent=(0.028, 0.028), z_start=0.05, drop_height=0.02,
                       order="fining_upward")
    pos, quat = mb.grain_poses(st.qpos, lay)
    assert np.allclose(np.linalg.norm(quat, axis=-1), 1)
    for w in range(3):
        p = pos[w]
        dist = np.linalg.norm(p[:, None] - p[None], axis=-1) + np.eye(len(p))
        assert (dist >= lay.rbound[:, None] + lay.rbound[None] - 1e-12).all()
        assert (np.abs(p[:, :2]) + lay.rbound[:, None] <= 0.028 + 1e-12).all()
        assert (p[:, 2] - lay.rbound >= 0.05 - 1e-12).all()
        rel = st.schedule.release_step[w]
        assert (np.diff(rel[np.argsort(p[:, 2])]) >= 0).all()  # lower grains go first
        # fining upward: the largest grains sit in the lowest layer
        order = np.argsort(p[:, 2])
        assert lay.rbound[order[:10]].mean() > lay.rbound[order[-10:]].mean()
    assert not np.allclose(pos[0], pos[1])  # worlds differ
    assert math.isclose(st.schedule.max_fall_speed, math.sqrt(2 * 9.81 * 0.02))


def test_mesh_grains_are_bounded_by_their_farthest_vertex_and_staged_without_contact():
    """MuJoCo's geom_rbound of a mesh is its bounding box's corner; the layout uses the
    farthest vertex (a 1.6x smaller cell made Perlin staging columns 4x taller)."""
    rng = np.random.default_rng(0)
    meshes = []
    for _ in range(3):
        v = rng.normal(size=(24, 3))
        v *= (0.005 * (1 + 0.3 * rng.random(24)) / np.linalg.norm(v, axis=1))[:, None]
        meshes.append(v - v.mean(0))
    m = mb.toy_sphere_box([0.0065] * 30, (0.03, 0.03), meshes=meshes)
    lay = mb.grain_layout(m)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    for i, b in enumerate(lay.body):
        g = int(np.flatnonzero(m.geom_bodyid == b)[0])
        k = int(m.geom_dataid[g])
        verts = m.mesh_vert[m.mesh_vertadr[k]:m.mesh_vertadr[k] + m.mesh_vertnum[k]]
        world = verts @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g]       # vertices in the world
        assert math.isclose(lay.rbound[i], np.linalg.norm(world - d.xpos[b], axis=1).max(), rel_tol=1e-9)
        assert lay.rbound[i] < 0.8 * m.geom_rbound[g]
    st = mb.stage_pour(m, seed=1, nworld=2, half_extent=(0.028, 0.028), z_start=0.05)
    for w in range(2):
        d.qpos[:] = st.qpos[w]
        mujoco.mj_forward(m, d)
        grain_geoms = set(np.flatnonzero(np.isin(m.geom_bodyid, lay.body)).tolist())
        touching = [(c.geom1, c.geom2) for c in d.contact[:d.ncon]
                    if c.geom1 in grain_geoms and c.geom2 in grain_geoms and c.dist < 0]
        assert touching == []                  # no staged grains overlap, whatever their turn


def test_stage_pour_same_seed_same_worlds_whatever_the_batch():
    m = mb.toy_sphere_box([0.005] * 12, (0.02, 0.02))
    kw = dict(half_extent=(0.018, 0.018), z_start=0.03)
    a = mb.stage_pour(m, 7, 4, **kw)
    b = mb.stage_pour(m, 7, 2, first_world=2, **kw)
    assert np.array_equal(a.qpos[2:], b.qpos)
    assert not np.array_equal(mb.stage_pour(m, 8, 4, **kw).qpos, a.qpos)


# --- impl='jax' against CPU MuJoCo (one JIT compile) ---------------------------------------

@pytest.fixture(scope="module")
def jax_run():
    m = mb.toy_sphere_box(RADII, (0.025, 0.025), timestep=0.002)
    st = mb.stage_pour(m, seed=1, nworld=2, half_extent=(0.024, 0.024), z_start=0.004, drop_height=0.02)
    rel = st.schedule.release_step.copy()
    rel[:, 2] = 40  # hold grain 2 for 40 steps
    sched = mb.ReleaseSchedule(rel, st.schedule.max_fall_speed)
    batch = mb.MjxBatch(m, 2, impl="jax", chunk_steps=10)
    res = batch.run(st.qpos, st.qvel, sched, nsteps=100, keep_trajectory=True)
    return m, st, sched, res


def test_jax_matches_cpu_mujoco_for_the_first_steps(jax_run):
    """Grain centres agree with CPU MuJoCo to 1e-6 m in free fall and to 5e-5 m (0.5% of a
    radius) through the first landing, over 100 steps of 2 ms (MJX float32 vs MuJoCo float64)."""
    m, st, sched, res = jax_run
    lay = mb.grain_layout(m)
    for w in range(2):
        ref = _cpu_reference(m, st.qpos, sched, w, 100, 10)
        pos_mjx, _ = mb.grain_poses(res.trajectory[:, w], lay)
        pos_cpu, _ = mb.grain_poses(ref, lay)
        err = np.abs(pos_mjx - pos_cpu).max(axis=(1, 2))
        assert err[0] < 1e-6, err
        assert err.max() < 5e-5, err


def test_jax_run_holds_releases_and_caps(jax_run):
    m, st, sched, res = jax_run
    lay = mb.grain_layout(m)
    qa = lay.qposadr[2]
    # held grain 2 sat exactly at its staged pose until step 40, then fell
    assert np.array_equal(res.trajectory[:3, :, qa:qa + 7].astype(np.float32),
                          np.broadcast_to(st.qpos[:, qa:qa + 7].astype(np.float32), (3, 2, 7)))
    assert (res.trajectory[-1, :, qa + 2] < st.qpos[:, qa + 2]).all()
    assert (np.array(res.diagnostics["max_speed"]) <= sched.max_fall_speed * 1.001 + 0.05).all()
    assert res.steps == 100 and math.isclose(res.sim_time, 0.2)
    assert np.isfinite(res.qpos).all() and res.qpos.shape == (2, m.nq)
    pos, _ = mb.grain_poses(res.qpos, lay)
    assert (pos[..., 2] > 0).all()


# --- impl='warp' (CUDA) ----------------------------------------------------------------------

def _need_cuda():
    try:
        import jax
        if not any(d.platform == "gpu" for d in jax.devices()):
            raise RuntimeError
        import warp  # noqa: F401
    except Exception:
        pytest.skip("needs CUDA (MuJoCo Warp)")


@pytest.mark.gpu
def test_warp_matches_cpu_mujoco_and_checks_budgets():
    _need_cuda()
    m = mb.toy_sphere_box(RADII, (0.025, 0.025), timestep=0.002)
    st = mb.stage_pour(m, seed=1, nworld=4, half_extent=(0.024, 0.024), z_start=0.004, drop_height=0.02)
    res = mb.MjxBatch(m, 4, impl="warp", chunk_steps=10).run(
        st.qpos, st.qvel, st.schedule, nsteps=100, keep_trajectory=True)
    lay = mb.grain_layout(m)
    ref = _cpu_reference(m, st.qpos, st.schedule, 0, 100, 10)
    err = np.abs(mb.grain_poses(res.trajectory[:, 0], lay)[0] - mb.grain_poses(ref, lay)[0]).max()
    assert err < 5e-5
    tight = mb.MjxBatch(m, 4, impl="warp", chunk_steps=10, budget=mb.WarpBudget(naconmax=2, njmax=64))
    with pytest.raises(mb.BudgetOverflow, match="naconmax"):
        tight.run(st.qpos, st.qvel, st.schedule, nsteps=100)
