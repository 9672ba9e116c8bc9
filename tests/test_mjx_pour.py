"""backend='mjx' from PackSpecs (sim/mjx/pour.py): impl='jax' on the CPU with a tiny scene.

One JIT compile of a 7-sphere scene (~30-40 s on a 2-core machine). The Warp path needs CUDA;
its check against the CPU pour runs on the device (benchmarks/realizations.py --mjx-check).
"""

import math

import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.sim.mjx import pour as mp
from particula_mj.sim.batch import realization_specs, run_specs

from checks import assert_contained


def tiny_spec(**kw):
    base = dict(name="tiny", grain_count=7, seed=5, layers=(S.Layer(rest_time=0.05),),
                container=S.Container(size=(0.04, 0.04, 0.03), auto_size=False),
                solver=S.SolverSettings(max_layer_time=3.0))
    base.update(kw)
    return S.PackSpec(**base)


def test_mjx_jax_pour_gives_finite_summaries_and_grains_inside(tmp_path):
    specs = realization_specs(tiny_spec(), 2)
    out = run_specs(specs, backend="mjx", out_dir=str(tmp_path), wall_band=0.5)
    assert [s.seed for s in out] == [s.seed for s in specs]
    from particula_mj.pack import Pack

    packs = [Pack.load(s.path) for s in out]
    for s, p in zip(out, packs):
        assert s.n_grains == 7
        assert math.isfinite(s.porosity_bulk) and 0.2 < s.porosity_bulk < 0.95
        assert math.isfinite(s.max_penetration_over_d) and s.max_penetration_over_d < 0.05
        assert p.provenance["backend"] == "mjx" and p.provenance["mjx"]["impl"] == "jax"
        assert_contained(p)  # collided solids inside the simulated walls, below their top
        assert len(p.contacts) > 0  # resting grains touch the floor and each other
    # the two worlds were staged from their own seeds: different packs
    assert not np.allclose(packs[0].position, packs[1].position)


@pytest.mark.parametrize("change, match", [
    (dict(layers=(S.Layer(cement=True),)), "cements.*backend 'cpu'"),
    (dict(layers=(S.Layer(disappear=True),)), "disappears.*backend 'cpu'"),
    (dict(layers=(S.Layer(shake="during"),)), "shake = 'during'.*use 'after'"),
    (dict(protocol="compacted", lid=S.Lid(mode="height", height=0.01)), "lid.mode = 'height'.*backend 'cpu'"),
])
def test_unbatchable_specs_are_refused_with_a_reason(change, match):
    with pytest.raises(ValueError, match=match):
        mp.run_specs_mjx([tiny_spec(**change)], impl="jax")


def test_plain_pour_planner_refuses_protocols_it_does_not_stage():
    with pytest.raises(ValueError, match="plan_protocol_batch"):
        mp.plan_batch([tiny_spec(protocol="dense")], "jax")


def test_perlin_worlds_of_one_batch_share_the_first_specs_shape_library():
    perlin = S.GrainGroup(shape=S.GrainShape(kind="perlin", amplitude=0.3, unique_shapes=3))
    specs = realization_specs(tiny_spec(layers=(S.Layer(groups=(perlin,), rest_time=0.05),)), 2)
    plan = mp.plan_batch(specs, "jax")
    assert plan.shape_library_seed == specs[0].seed
    assert plan.mjx_model.nmesh >= 3  # the library's hulls are the model's meshes
    # the worlds are staged from their own seeds
    assert not np.allclose(plan.staged.qpos[0], plan.staged.qpos[1])
    spheres = mp.plan_batch(realization_specs(tiny_spec(), 2), "jax")
    assert spheres.shape_library_seed is None


def test_specs_group_by_everything_but_the_seed():
    a = realization_specs(tiny_spec(), 3)
    b = realization_specs(tiny_spec(grain_count=6), 2)
    assert mp.group_specs([a[0], b[0], a[1], b[1], a[2]]) == [[0, 2, 4], [1, 3]]
    with pytest.raises(ValueError, match="differ only by their seed"):
        mp.plan_batch([a[0], b[0]], "jax")
