"""The compiled model holds only what a scene calls for (issue 6, part 3).

Assertions are on compiled MuJoCo models: the one a pack stores (``pack.model_xml``) or one
built with :mod:`particula_mj.scene.builder` directly. They are structural (counts of bodies,
joints, actuators, condim, weld groups, sleep flags): exact, so no tolerances, except where a
test says otherwise. What each saving is worth in time is measured in
``benchmarks/scene_cost.py``, never asserted here.
"""

import mujoco
import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.analysis.contacts import geometric_contacts
from particula_mj.pack import CONTAINER_ID
from particula_mj.scene import builder
from particula_mj.sim.cpu import Simulation
from particula_mj.plan.population import plan_population
from particula_mj.plan.presets import resolve_solver
from particula_mj.sim.protocol import build_pack, new_pack_scene, pour_layer

SLEEP = int(mujoco.mjtEnableBit.mjENBL_SLEEP)
SMALL_BOX = dict(size=(0.06, 0.06, 0.06), auto_size=False)
"""A fixed 6 cm box for scenes of a few grains (auto sizing would make it too narrow)."""


def spec_of(*groups, n=40, seed=1, protocol="loose", container=S.Container(size=(1.0, 1.0, 1.0)), layers=None,
            **kw):
    layers = layers or (S.Layer(groups=groups or (S.GrainGroup(),)),)
    return S.PackSpec(grain_count=n, seed=seed, protocol=protocol, container=container, layers=layers, **kw)


def scene(spec, released=True):
    """(MjSpec, Population, SolverOptions, SceneLayout) of ``spec`` with every grain added
    (and marked released when ``released``), as build_pack assembles it."""
    pop = plan_population(spec)
    opts, layout, mjs, _ = new_pack_scene(spec, pop)
    builder.add_grains(mjs, pop, np.arange(pop.n), opts, layout)
    if released:
        builder.set_released_in_spec(mjs, np.arange(pop.n))
    return mjs, pop, opts, layout


def body_id(m, name):
    return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)


def grain_geoms(m, i):
    b = body_id(m, f"grain{i}")
    return range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b])


@pytest.fixture(scope="module")
def cemented_pack():
    """A loose pack: a cemented base of 40 spheres under 40 live ones."""
    layers = (S.Layer(name="base", groups=(S.GrainGroup(),), cement=True),
              S.Layer(name="top", groups=(S.GrainGroup(),)))
    return build_pack(spec_of(n=80, seed=2, layers=layers))


# -- frictionless grains -------------------------------------------------------------------

def test_frictionless_grains_get_condim_1_and_frictional_ones_condim_3():
    groups = (S.GrainGroup(name="slick", friction=0.0), S.GrainGroup(name="rough", friction=0.5))
    mjs, pop, _, _ = scene(spec_of(*groups, n=20, container=S.Container(size=(1.0, 1.0, 1.0), friction=0.0)))
    m = mjs.compile()
    for i in range(pop.n):
        want = 1 if pop.friction[i] == 0 else 3
        assert all(m.geom_condim[g] == want for g in grain_geoms(m, i))
    walls = [g for g in range(m.ngeom) if m.geom(g).name.startswith("wall")]
    assert walls and all(m.geom_condim[g] == 1 for g in walls)
    # frictional walls get condim 3 (a frictionless grain touching them then has friction:
    # MuJoCo takes the larger condim of the two geoms)
    mjs2, _, _, _ = scene(spec_of(S.GrainGroup(friction=0.0), n=5, container=S.Container(**SMALL_BOX)))
    m2 = mjs2.compile()
    assert all(m2.geom_condim[g] == 3 for g in range(m2.ngeom) if m2.geom(g).name.startswith("wall"))


def test_a_frictionless_pack_solves_one_row_per_contact():
    """Two frictionless spheres stacked on a frictionless floor: every contact has dim 1 and
    one constraint row (a frictional pyramidal contact would have 4, elliptic 3)."""
    mjs, pop, _, _ = scene(spec_of(S.GrainGroup(friction=0.0), n=2, container=S.Container(friction=0.0, **SMALL_BOX)))
    m = mjs.compile()
    d = mujoco.MjData(m)
    r = float(pop.radius[0])
    for i, z in enumerate((r * 0.999, 3 * r * 0.999)):
        a = m.jnt_qposadr[m.joint(f"grain{i}").id]
        d.qpos[a:a + 7] = [0, 0, z, 1, 0, 0, 0]
    mujoco.mj_forward(m, d)
    assert d.ncon == 2
    assert all(d.contact[k].dim == 1 for k in range(d.ncon))
    assert d.nefc == 2


# -- no shaking, no lid --------------------------------------------------------------------

def test_no_shaking_means_a_static_container_and_only_the_grains_free_joints(cemented_pack):
    m = mujoco.MjModel.from_xml_string(cemented_pack.model_xml)
    live = int((~cemented_pack.cemented & cemented_pack.active).sum())
    assert body_id(m, "container") < 0
    assert m.nu == 0 and m.na == 0
    assert m.njnt == live and (m.jnt_type == mujoco.mjtJoint.mjJNT_FREE).all()
    assert m.nv == 6 * live
    walls = [g for g in range(m.ngeom) if m.geom(g).name.startswith("wall")]
    assert walls and all(m.geom_bodyid[g] == 0 for g in walls)  # world geometry


def test_no_lid_means_no_lid_body():
    box = S.Container(**SMALL_BOX)
    for spec in (spec_of(n=10, container=box), spec_of(n=10, protocol="dense", container=box)):
        m = scene(spec)[0].compile()
        assert body_id(m, "lid") < 0
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid") < 0
    m = scene(spec_of(n=10, container=box, lid=S.Lid(enabled=True)))[0].compile()
    assert body_id(m, "lid") >= 0 and m.nu == 1


# -- cemented layers -------------------------------------------------------------------------

def test_cemented_grains_are_static_geoms_welded_to_the_world(cemented_pack):
    m = mujoco.MjModel.from_xml_string(cemented_pack.model_xml)
    for i in np.flatnonzero(cemented_pack.cemented):
        b = body_id(m, f"grain{i}")
        assert m.body_jntnum[b] == 0 and m.body_dofnum[b] == 0
        assert m.body_weldid[b] == 0


def cement_a_row(mjs, n: int = 6) -> np.ndarray:
    """Cement grains 0..n-1 in a row 1 cm above the floor; returns their indices, (n,)."""
    idx = np.arange(n)
    q = np.zeros((n, 7))
    q[:, 0] = np.linspace(-0.02, 0.02, n)
    q[:, 2] = 0.01
    q[:, 3] = 1.0
    builder.cement_grains(mjs, idx, q)
    return idx


def test_cemented_grains_under_a_shaker_are_welded_to_the_container():
    mjs, pop, _, _ = scene(spec_of(n=12, protocol="dense", container=S.Container(**SMALL_BOX)))
    idx = cement_a_row(mjs)
    m = mjs.compile()
    container = body_id(m, "container")
    assert container > 0
    for i in idx:
        b = body_id(m, f"grain{i}")
        assert m.body_jntnum[b] == 0 and m.body_weldid[b] == m.body_weldid[container]
    assert all(m.body_jntnum[body_id(m, f"grain{i}")] == 1 for i in range(6, 12))


GEOM_ARRAYS = ("geom_type", "geom_size", "geom_dataid", "geom_friction", "geom_condim", "geom_solref", "geom_solimp",
               "geom_solmix", "geom_margin", "geom_gap", "geom_priority", "geom_contype", "geom_conaffinity",
               "geom_rgba", "geom_group")
"""Compiled geom arrays a cemented grain keeps (geom_solmix only where the MuJoCo has it: 4.1
removed it)."""


def test_cementing_under_a_shaker_keeps_every_geom_attribute():
    """Welding a grain to the shaken container re-creates its geoms in a new body: each keeps
    its shape, mesh, contact and solver parameters and mass, on every MuJoCo version (4.1
    removed MjsGeom.solmix, and copying it failed there)."""
    shape = S.GrainShape(kind="perlin", amplitude=0.3, unique_shapes=3)
    grains = S.GrainGroup(shape=shape, friction=0.7, size=S.SizeDistribution(kind="constant", diameter=0.008))
    mjs, pop, _, _ = scene(spec_of(grains, n=12, protocol="dense", container=S.Container(**SMALL_BOX)))
    before = mjs.compile()
    cement_a_row(mjs)
    after = mjs.compile()
    arrays = [a for a in GEOM_ARRAYS if hasattr(before, a)]
    assert len(arrays) >= len(GEOM_ARRAYS) - 1
    for i in range(12):
        g0, g1 = list(grain_geoms(before, i)), list(grain_geoms(after, i))
        assert len(g0) == len(g1) >= 1
        for a in arrays:
            np.testing.assert_array_equal(getattr(after, a)[g1], getattr(before, a)[g0], err_msg=f"grain {i}: {a}")
        assert after.body_mass[body_id(after, f"grain{i}")] == before.body_mass[body_id(before, f"grain{i}")]


def test_contacts_between_static_geoms_are_excluded(cemented_pack):
    """The cemented base is a touching pile (its grains touch each other and the walls,
    checked geometrically with a gap of 1 % of d), yet MuJoCo reports no contact among
    cemented grains or between them and the walls: all are welded to the world, and MuJoCo
    skips geom pairs of one weld group."""
    p = cemented_pack
    cem = p.cemented
    geo = geometric_contacts(p, tolerance=0.01 * float(p.scale.min()))
    pairs = geo.pairs
    both_cemented_geo = (pairs >= 0).all(1) & cem[np.maximum(pairs, 0)].all(1)
    assert both_cemented_geo.sum() > 10
    pc = p.contacts.pairs
    is_grain = pc >= 0
    cem_end = is_grain & cem[np.maximum(pc, 0)]
    assert not (cem_end.all(1)).any()                                 # cemented - cemented
    assert not (cem_end[:, 0] & (pc[:, 1] == CONTAINER_ID)).any()    # cemented - wall
    # live grains do rest on the cemented base
    assert (cem_end.any(1) & (is_grain & ~cem[np.maximum(pc, 0)]).any(1)).sum() > 0


# -- sleeping --------------------------------------------------------------------------------

def test_balanced_turns_sleeping_on(cemented_pack):
    m = mujoco.MjModel.from_xml_string(cemented_pack.model_xml)
    solver = cemented_pack.provenance["solver"]
    assert solver["sleep"] is True
    assert m.opt.enableflags & SLEEP
    assert m.opt.sleep_tolerance == pytest.approx(solver["sleep_tolerance"])
    off = resolve_solver(S.SolverSettings(sleep=False), 0.01)
    pop = plan_population(spec_of(n=5, container=S.Container(**SMALL_BOX)))
    mjs = builder.new_scene(pop, off, 9.81, None, None, builder.scene_layout(pop, 2.0, False))
    assert not mjs.compile().opt.enableflags & SLEEP


def test_settled_grains_fall_asleep():
    """A settled loose pour of 40 spheres: every grain's tree is asleep within 1 s simulated
    after the settle test passed (sleeping needs the speed below the sleep tolerance for a
    while; 1 s is ~500 steps)."""
    spec = spec_of(n=40)
    mjs, pop, opts, layout = scene(spec, released=False)
    mjs = builder.new_scene(pop, opts, spec.gravity, None, None, layout)
    sim = Simulation(pop, opts, mjs, layout)
    idx = np.arange(pop.n)
    sim.add_layer(idx)
    pour_layer(sim, idx, spec.layers[0], np.random.default_rng(0), spec.gravity, None)
    for _ in range(100):
        if sim.data.ntree_awake == 0:
            break
        sim.step(5)
    assert sim.data.ntree_awake == 0
    assert np.abs(sim.data.qvel).max() == 0.0  # asleep: exactly still


def test_gaps_and_support_of_grains_without_contact():
    """Three spheres placed clear of everything: ``Simulation.gaps`` is the exact distance to
    the nearest geom (floor or sphere; tolerance 1e-9 m), and ``check_pack`` counts as
    unsupported only the one farther than SUPPORT_GAP diameters from anything."""
    from particula_mj.sim.assemble import SUPPORT_GAP, assemble_pack, check_pack, provenance

    spec = spec_of(n=3, container=S.Container(**SMALL_BOX))
    mjs, pop, opts, layout = scene(spec)
    sim = Simulation.all_released(pop, opts, mjs, layout)
    r = float(pop.radius[0])
    assert np.allclose(pop.radius, r)
    tiny = 0.2 * SUPPORT_GAP * 2 * r          # inside the support gap
    z = [r + tiny, r + 0.1 * r, r + tiny]      # grain 1 hovers 0.1 r (50 support gaps) up
    x = [-0.01, 0.012, -0.01 + 2 * r + 2 * tiny]  # grain 2 beside grain 0, 2 tiny gaps away
    for i in range(3):                         # the box's inside: |x|, |y| < 0.03 m, floor at z = 0
        sim.data.qpos[sim._qidx[i]] = [x[i], 0.0, z[i], 1, 0, 0, 0]
    mujoco.mj_forward(sim.model, sim.data)
    assert sim.data.ncon == 0
    g = sim.gaps(np.arange(3), cap=0.2 * r)
    np.testing.assert_allclose(g, [tiny, 0.1 * r, tiny], atol=1e-9)
    assert sim.gaps(np.array([1]), cap=0.05 * r)[0] == pytest.approx(0.05 * r)   # capped
    pack = assemble_pack(spec, sim, provenance(spec, opts, "cpu"), None)
    checked = check_pack(pack, pop.radius, sim.gaps)
    assert checked["grains_without_contact"] == 3
    assert checked["unsupported_grains"] == 1
    assert check_pack(pack, pop.radius)["unsupported_grains"] == 3     # no gaps: every grain without contact


def test_impratio_reaches_the_compiled_scene_and_the_stored_model():
    """``solver.impratio`` is MuJoCo's friction-to-normal impedance ratio: the preset's (1) by
    default, the spec's when given, in the compiled scene, the provenance and the pack's model."""
    from particula_mj.sim.assemble import assemble_pack, provenance
    for value, expected in ((None, 1.0), (3.0, 3.0)):
        spec = spec_of(n=3, container=S.Container(**SMALL_BOX), solver=S.SolverSettings(impratio=value))
        mjs, pop, opts, layout = scene(spec)
        assert opts.impratio == expected
        sim = Simulation.all_released(pop, opts, mjs, layout)
        assert sim.model.opt.impratio == expected
        pack = assemble_pack(spec, sim, provenance(spec, opts, "cpu"), None)
        assert pack.provenance["solver"]["impratio"] == expected
        assert mujoco.MjModel.from_xml_string(pack.model_xml).opt.impratio == expected
