"""The settle loop's quench: frictionless grains that never stop by themselves come to rest."""

import math

import numpy as np

import pytest

from particula_mj import spec as S
from particula_mj.errors import LayerNotSettled
from particula_mj.sim.protocol import build_pack


def sliding_spec(quench_after: float, n: int = 4) -> S.PackSpec:
    """A few frictionless near-spherical Perlin grains (amplitude 0, 32-vertex hulls) poured
    into a frictionless cylinder shaken during and after the pour: with no friction they
    slide and circle along the wall, with nothing but the walls' normal damping to stop them
    (the first bed of Particula's 'Shake' example with friction 0)."""
    shape = S.GrainShape(kind="perlin", amplitude=0.0, frequency=1.0, octaves=6, lacunarity=0.2, unique_shapes=4)
    group = S.GrainGroup(friction=0.0, shape=shape, size=S.SizeDistribution(kind="constant", diameter=0.0175))
    return S.PackSpec(grain_count=n, seed=0, layers=(S.Layer(groups=(group,), shake="both", rest_time=0.3),),
                      container=S.Container(kind="cylinder", size=(0.05, 0.05, 0.05), friction=0.0,
                                            auto_size=False),
                      shaking=S.Shaking(amplitude=0.01, duration=0.3, frequency=50.0),
                      solver=S.SolverSettings(max_layer_time=4.0, quench_after=quench_after, deposition_rate=100.0))


def test_frictionless_grains_come_to_rest_once_damped():
    pack = build_pack(sliding_spec(quench_after=2.0))
    prov = pack.provenance
    settle = prov["solver"]["settle_speed"]
    layer = prov["layers"][0]
    # the layer's rest phase needed the damping, and every rest phase ended below the settle speed
    assert layer["quenched_after"] == pytest.approx(2.0, abs=0.02)
    assert layer["max_speed"] < settle
    assert layer["shake"]["settle"]["max_speed"] < settle
    assert prov["solver"]["quench_tau"] == pytest.approx(2.0 * math.sqrt(pack.scale.min() / 9.81))


def test_without_damping_the_same_grains_fail_with_one_clear_line():
    with pytest.raises(LayerNotSettled) as err:
        build_pack(sliding_spec(quench_after=math.inf))
    msg = str(err.value)
    assert "\n" not in msg and "not at rest after" in msg and "settle speed" in msg


def test_damping_is_mass_over_tau_survives_a_recompile_and_is_removed():
    from particula_mj.plan.population import plan_population
    from particula_mj.sim.assemble import new_pack_scene
    from particula_mj.sim.cpu import Simulation

    spec = S.PackSpec(grain_count=60)
    pop = plan_population(spec)
    opts, layout, mjs, _ = new_pack_scene(spec, pop)
    sim = Simulation(pop, opts, mjs, layout)
    sim.add_layer(np.arange(30))
    sim.set_damping(0.1)
    b = sim.body[:30]
    expect = np.hstack([np.repeat(sim.model.body_mass[b][:, None], 3, axis=1), sim.model.body_inertia[b]]) / 0.1
    np.testing.assert_allclose(sim.model.dof_damping[sim._vidx[:30].ravel()], expect.ravel())
    sim.add_layer(np.arange(30, 60))  # a recompile: the damping reaches the new grains too
    assert np.all(sim.model.dof_damping[sim._vidx.ravel()] > 0)
    sim.set_damping(None)
    assert np.all(sim.model.dof_damping == 0)
