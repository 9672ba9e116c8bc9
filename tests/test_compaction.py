"""Dense packs (issue 4): shaking until plateau, the lid, protocols; compiled models hold only
what a scene asks for (issue 6, part 3).

Physics fixtures: 700 monodisperse 1 cm spheres in an auto-sized box of proportions 1:1:1.5,
about 8.6 diameters wide with a pile about 9 diameters high, so the interior region of
:mod:`particula_mj.sim.monitor` (2 diameters away from walls, floor and top surface) holds
about 200 grains. Porosities are interior porosities from that module (volume-equivalent
spheres, analytic slab clipping; exact for spheres up to edge effects, checked against a
simple-cubic lattice below).
"""

import math

import mujoco
import numpy as np
import pytest
from scipy.spatial import ConvexHull

from particula_mj import spec as S
from particula_mj.pack import ContainerGeometry
from particula_mj.scene import builder
from particula_mj.sim import compaction
from particula_mj.sim.cpu import Simulation
from particula_mj.sim.monitor import interior_solid_fraction, pack_interior
from particula_mj.plan.population import plan_population
from particula_mj.plan.presets import resolve_solver
from particula_mj.sim.protocol import build_pack, new_pack_scene, pour_layer

from checks import assert_balanced, assert_contained

N = 700
BOX = S.Container(size=(1.0, 1.0, 1.5))


def sphere_spec(n=N, friction=0.5, protocol="loose", seed=0, container=BOX, **kw):
    group = S.GrainGroup(friction=friction)
    return S.PackSpec(grain_count=n, seed=seed, protocol=protocol, container=container,
                      layers=(S.Layer(groups=(group,)),), **kw)


def shake_diag(pack):
    return [layer["protocol_shake"] for layer in pack.provenance["layers"] if "protocol_shake" in layer][0]


@pytest.fixture(scope="module")
def loose():
    return build_pack(sphere_spec())


@pytest.fixture(scope="module")
def dense():
    return build_pack(sphere_spec(protocol="dense"))


@pytest.fixture(scope="module")
def frictionless_dense():
    walls = S.Container(size=BOX.size, friction=0.0)
    return build_pack(sphere_spec(friction=0.0, protocol="dense", container=walls))


@pytest.fixture(scope="module")
def compacted():
    lid = S.Lid(enabled=True, pressure=2000.0)
    return build_pack(sphere_spec(n=250, protocol="compacted", lid=lid, container=S.Container(size=(1.0, 1.0, 1.0))))


# -- the interior estimate ---------------------------------------------------------------

def test_interior_estimate_is_exact_on_a_simple_cubic_lattice():
    d, n = 0.01, 12
    g = np.stack(np.meshgrid(*[np.arange(n) * d + d / 2] * 3, indexing="ij"), -1).reshape(-1, 3)
    g[:, :2] -= n * d / 2
    c = ContainerGeometry("box", (n * d, n * d, 0.3), 0.02, 0.5)
    out = interior_solid_fraction(c, g, np.full(len(g), math.pi / 6 * d ** 3))
    assert out.solid_fraction == pytest.approx(math.pi / 6, rel=1e-9)
    assert out.top == pytest.approx(n * d)


def test_interior_counts_the_solid_mujoco_collides():
    from particula_mj.grains.shapes import make_grain
    from particula_mj.sim.monitor import collision_volumes

    sphere = make_grain(S.GrainShape(kind="sphere"), 1.0, 0)
    perlin = make_grain(S.GrainShape(kind="perlin", amplitude=0.2, max_hull_vertices=32), 1.0, 0)
    v = collision_volumes((sphere, perlin), np.array([0, 1]), np.array([0.01, 0.02]))
    assert v[0] == pytest.approx(math.pi / 6 * 0.01 ** 3)
    hulls = sum(ConvexHull(p.vertices).volume for p in perlin.parts)
    assert v[1] == pytest.approx(hulls * 0.02 ** 3)


# -- protocols ---------------------------------------------------------------------------

def test_dense_is_denser_than_loose_for_the_same_seed_and_grains(loose, dense):
    np.testing.assert_array_equal(loose.scale, dense.scale)
    phi_loose = pack_interior(loose).solid_fraction
    phi_dense = pack_interior(dense).solid_fraction
    print(f"interior solid fraction: loose {phi_loose:.4f}, dense {phi_dense:.4f}")
    assert phi_dense > phi_loose
    # and within the dense run, shaking raised the poured pack's solid fraction
    diag = shake_diag(dense)
    assert diag["solid_fraction_after"] > diag["solid_fraction_before"] + 0.005


def test_frictional_loose_pour_is_in_the_poured_range(loose):
    """Poured frictional spheres (friction 0.5): porosity 0.38-0.42 (many DEM studies and
    experiments; docs/references.md, docs/validation.md), the published range as it is. The interior here holds
    ~200 grains; its seed-to-seed scatter was measured at 0.006 (3 seeds), which this one-seed
    test does not widen the range for: benchmarks/validation.py gives the mean with its CI."""
    porosity = pack_interior(loose).porosity
    print(f"loose frictional interior porosity {porosity:.4f}")
    assert 0.38 <= porosity <= 0.42


def test_frictionless_dense_is_near_random_close_packing(frictionless_dense):
    """Random close packing of equal hard spheres: solid fraction 0.634-0.645, porosity
    0.355-0.366 (Scott & Kilgour 1969; Song, Wang & Makse 2008; docs/references.md, docs/validation.md), the
    published range as it is. Two known biases push ours lower (docs/validation.md):
    MuJoCo's soft contacts let spheres overlap (mean overlap asserted below 0.6 % of d, which
    compresses the pack by ~3 x overlap / d), and frictionless spheres settling on a flat
    floor order mildly into layers. Measured 0.3489 (mean overlap 0.09 % of d) with the
    'balanced' preset: outside the range; the range itself is asserted, unwidened, by the
    strict xfail test below."""
    p = frictionless_dense
    c = p.contacts.between_grains()
    assert -c.distance.mean() < 0.006 * p.scale.min()
    assert_balanced(p)
    porosity = pack_interior(p).porosity
    print(f"frictionless dense porosity {porosity:.4f}, mean overlap {-c.distance.mean() / p.scale.min():.4f} d")
    diag = shake_diag(p)
    assert diag["reason"] == "plateau"  # frictionless spheres are dense already: no rise


@pytest.mark.xfail(strict=True, reason="known miss, kept on the published range: measured interior porosity 0.3489 "
                   "below random close packing 0.355-0.366 (ordering near the flat floor and walls reaches into the "
                   "2-diameter band; docs/validation.md). strict: passing would fail and ask to drop this mark")
def test_frictionless_dense_porosity_is_in_the_published_rcp_range(frictionless_dense):
    """Random close packing of equal hard spheres: porosity 0.355-0.366 (Scott & Kilgour 1969;
    Song, Wang & Makse 2008), the published range as it is."""
    assert 0.355 <= pack_interior(frictionless_dense).porosity <= 0.366


def test_no_grain_leaves_the_container_while_shaking(dense, frictionless_dense):
    for p in (dense, frictionless_dense):
        diag = shake_diag(p)
        assert diag["escaped"] == 0
        assert diag["max_tracking_error"] < 0.5  # the walls follow the targets
        # the solver sees the walls move: transient contacts while shaking stay shallow
        # (measured 3.1 % of d at most; a teleported container gave 2.4 d, docs/references.md)
        assert diag["max_penetration"] < 0.05 * p.scale.min()
        assert_contained(p)
        assert p.provenance["unsupported_grains"] <= 0.02 * p.n  # rattlers, not escapees


def test_protocol_presets_are_documented():
    assert set(compaction.PROTOCOLS) == set(S.PROTOCOLS)
    for name in S.PROTOCOLS:
        assert f"``{name}``" in compaction.__doc__


# -- the lid -----------------------------------------------------------------------------

def test_lid_settles_at_pressure_times_area(compacted):
    lid = compacted.lid
    print(f"lid force {lid.force:.4f} N, target {lid.target_force:.4f} N")
    assert lid.target_force == pytest.approx(2000.0 * lid.area)
    assert lid.force == pytest.approx(lid.target_force, rel=0.05)
    press = [layer["press"] for layer in compacted.provenance["layers"] if "press" in layer][0]
    assert press["at_rest"]


def test_lid_never_passes_through_grains(compacted):
    """Deepest lid contact over the whole press below 3 % of d (grain-grain contacts at
    this load overlap ~1 %); no grain centroid above the lid's lower face."""
    press = [layer["press"] for layer in compacted.provenance["layers"] if "press" in layer][0]
    d = compacted.scale.min()
    assert press["max_penetration"] < 0.03 * d
    assert press["grains_above_lid"] == 0
    tops = compacted.position[:, 2] + compacted.bounding_radius()
    assert tops.max() < compacted.lid.height + 0.03 * d


def _height_mode(height):
    spec = sphere_spec(n=120, protocol="compacted", container=S.Container(size=(1.0, 1.0, 1.0)),
                       lid=S.Lid(enabled=True, mode="height", height=height, pressure=500.0),
                       shaking=S.Shaking(duration=0.5, plateau_window=0.25))
    p = build_pack(spec)
    press = [layer["press"] for layer in p.provenance["layers"] if "press" in layer][0]
    print(f"height {height}: {press}, lid at {p.lid.height:.5f} m with {p.lid.force:.4f} N "
          f"(cap {500.0 * p.lid.area:.4f} N)")
    return p, press


def test_lid_height_mode_stops_at_the_height():
    """A height the pack can be pushed to: 120 spheres in a 5.5 cm box reach 4.79 cm once
    shaken (seed 0, pours with sleeping off) and the capped force pushes them to ~4.24 cm
    (the test below), so the lid is asked for 4.40 cm. It must press on grains (contacts
    that penetrate, at the end of the press; the pack's final lid force, after the re-opened
    model's replay, may relax to 0) with at most the capped force, and stop at the height.

    Once the lid stops at its height the pile under it goes on settling (under the capped
    force it creeps ~1 mm/s; at 4.60 cm the lid's force fell from 1.4 N to 0 within ~0.3 s
    of the lid stopping), so the height is one the lid reaches late in the press, while it
    still holds the pile: at 4.60 cm it got there after 0.34 s and the pile had left it by
    the end (0 contacts); at 4.40 cm after 0.83 s, 6 contacts at the end (seeds 1 and 2: 4
    each)."""
    p, press = _height_mode(0.044)
    assert press["contacts"] > 0 and press["max_penetration"] > 0  # the lid pressed on the pile
    assert press["height_reached"]
    assert p.lid.height == pytest.approx(0.044, abs=0.0002)
    assert p.lid.force <= 500.0 * p.lid.area * 1.01
    assert math.isnan(p.lid.target_force)
    assert press["max_penetration"] < 0.03 * p.scale.min()
    assert_balanced(p)


def test_lid_height_mode_holds_where_the_force_cap_is_reached():
    """A height the pack cannot be pushed to (3 cm, the pile is ~4.24 cm once pressed): the lid
    stops higher, holding the capped force pressure x area."""
    p, press = _height_mode(0.03)
    assert not press["height_reached"]
    assert p.lid.height > 0.03 + p.scale.min()
    assert p.lid.force == pytest.approx(500.0 * p.lid.area, rel=0.05)
    assert press["max_penetration"] < 0.03 * p.scale.min()


# -- shaking with sleeping and cementing ---------------------------------------------------

def test_shaking_wakes_a_sleeping_pack_and_lets_it_sleep_again():
    spec = sphere_spec(n=120, protocol="dense", container=S.Container(size=(1.0, 1.0, 1.0)))
    pop = plan_population(spec)
    opts = resolve_solver(spec.solver, float(pop.diameter.min()), spec.gravity)
    layout = builder.scene_layout(pop, opts.drop_height, False)
    mjs = builder.new_scene(pop, opts, spec.gravity, spec.shaking, None, layout)
    shaker = compaction.Shaker.attach(mjs, spec.shaking, pop, opts, spec.seed)
    sim = Simulation(pop, opts, mjs, layout)
    shaker.bind(sim)
    idx = np.arange(pop.n)
    sim.add_layer(idx)
    pour_layer(sim, idx, spec.layers[0], np.random.default_rng(0), spec.gravity, None)
    for _ in range(50):
        if sim.data.ntree_awake == 0:
            break
        sim.step(5)
    assert sim.data.ntree_awake == 0  # the resting pack and its container sleep
    before = sim.qpos(idx)[:, :3].copy()
    steps = int(round(shaker.period / opts.timestep))
    for _ in range(4):
        shaker.start_step(sim)
        sim.step(steps)
    assert sim.data.ntree_awake == sim.model.ntree
    assert np.abs(sim.qpos(idx)[:, :3] - before).max() > 0.2 * shaker.displacement
    shaker.start_home(sim)
    sim.step(steps)
    shaker.hold_home(sim)
    for _ in range(100):
        sim.step(5)
        if sim.data.ntree_awake == 0:
            break
    assert sim.data.ntree_awake == 0


def test_cemented_layer_moves_with_the_shaken_container():
    group = S.GrainGroup(friction=0.5)
    spec = S.PackSpec(grain_count=160, seed=2, container=S.Container(size=(1.0, 1.0, 1.0)),
                      shaking=S.Shaking(rotational=True, rotation=0.01, amplitude=0.01, duration=1.0),
                      layers=(S.Layer(name="base", groups=(group,), cement=True),
                              S.Layer(name="top", groups=(group,), shake="both")))
    p = build_pack(spec)
    m = mujoco.MjModel.from_xml_string(p.model_xml)
    container = m.body("container").id
    cemented = np.flatnonzero(p.cemented)
    assert len(cemented) == 80
    assert all(m.body_parentid[m.body(f"grain{i}").id] == container for i in cemented)
    assert all(m.body_jntnum[m.body(f"grain{i}").id] == 0 for i in cemented)
    assert p.provenance["layers"][1]["shake"]["escaped"] == 0
    # live grains rest on the cemented ones without sinking into them
    c = p.contacts
    across = np.isin(c.pairs[:, 0], cemented) ^ np.isin(c.pairs[:, 1], cemented)
    assert across.sum() > 20
    assert c.distance[across].min() > -0.03 * p.scale.min()


# -- compiled models hold only what the scene asks for (issue 6, part 3) ------------------------

def _scene(spec, with_grains=True):
    pop = plan_population(spec)
    opts, layout, mjs, _ = new_pack_scene(spec, pop)
    if with_grains:
        builder.add_grains(mjs, pop, np.arange(pop.n), opts, layout)
    return mjs.compile(), pop


def _body_id(m, name):
    return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)


def test_loose_scene_has_a_static_container_and_no_lid():
    m, pop = _scene(sphere_spec(n=30))
    assert _body_id(m, "container") < 0 and _body_id(m, "lid") < 0
    assert m.nu == 0
    assert m.njnt == pop.n
    assert (m.jnt_type == mujoco.mjtJoint.mjJNT_FREE).all()
    # a built loose pack: the same, in the model it stores
    p = build_pack(sphere_spec(n=30))
    stored = mujoco.MjModel.from_xml_string(p.model_xml)
    assert stored.nu == 0 and _body_id(stored, "container") < 0 and _body_id(stored, "lid") < 0
    assert (stored.jnt_type == mujoco.mjtJoint.mjJNT_FREE).all()


@pytest.mark.parametrize("rotational", [False, True])
def test_shaking_scene_has_container_joints_and_servos(rotational):
    spec = sphere_spec(n=30, protocol="dense", shaking=S.Shaking(rotational=rotational))
    m, pop = _scene(spec)
    assert _body_id(m, "container") >= 0 and _body_id(m, "lid") < 0
    names = ["container_x", "container_y", "container_z"] + (["container_rx", "container_ry"] if rotational else [])
    joints = [m.joint(i).name for i in range(m.njnt) if not m.joint(i).name.startswith("grain")]
    assert joints == names
    assert m.nu == len(names)
    for name in names:
        a = m.actuator(f"act_{name}")
        assert m.actuator_trnid[a.id, 0] == m.joint(name).id
        assert m.actuator_dyntype[a.id] == mujoco.mjtDyn.mjDYN_INTEGRATOR
        assert m.actuator_gainprm[a.id, 0] > 0
    assert m.njnt == pop.n + len(names)


def test_lid_scene_has_one_lid_body_and_actuator():
    spec = sphere_spec(n=30, protocol="compacted")
    m, _ = _scene(spec)
    assert _body_id(m, "lid") >= 0
    assert m.actuator("lid").id >= 0
    assert m.nu == 4  # three container servos and the lid
    lid_only = sphere_spec(n=30, lid=S.Lid(enabled=True))
    m2, _ = _scene(lid_only)
    assert _body_id(m2, "lid") >= 0 and _body_id(m2, "container") < 0 and m2.nu == 1


# -- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("data, field", [
    ({"lid": {"enabled": True, "pressure": -5.0}}, "lid.pressure"),
    ({"protocol": "dense", "shaking": {"amplitude": 2.0}}, "shaking.amplitude"),
    ({"protocol": "dense", "shaking": {"rotation": 1.0, "rotational": True}}, "shaking.rotation"),
    ({"lid": {"enabled": True}, "container": {"open_top": False}}, "lid.enabled"),
    ({"protocol": "compacted", "container": {"open_top": False}}, "lid.enabled"),
    ({"protocol": "dense", "shaking": {"translational": False, "rotational": False}}, "shaking.translational"),
    ({"protocol": "compacted", "lid": {"mode": "height"}}, "lid.height"),
    ({"shaking": {"frequency": 0.0}}, "shaking.frequency"),
])
def test_bad_input_names_the_field(data, field):
    with pytest.raises(S.SpecError) as err:
        S.from_dict(data)
    assert err.value.field == field
    assert field in str(err.value)
