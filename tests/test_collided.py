"""One grain geometry: the solid MuJoCo collides is the solid the package sizes and reports.

Tolerances: the issue's 1 % on the collided volume of a volume-sized grain and 0.5 % between
our volume and MuJoCo's compiled body mass / density (both are exact polyhedron integrals,
so they agree to ~1e-8; the tolerances are the issue's, not widened).
"""

import math

import mujoco
import numpy as np
import pytest

from particula_mj.grains import grain_metrics, shapes
from particula_mj.grains.hull import cap_hull
from particula_mj.grains.solid import collided_pieces, collided_solid, volume
from particula_mj.spec import GrainShape

D = 0.01
DENSITY = 2650.0
PAPER_NOISE = dict(frequency=3.0, octaves=3, lacunarity=0.5, persistence=0.5)


def _shapes():
    out = [GrainShape(kind="sphere"), GrainShape(kind="ellipsoid", aspect_ratio=0.5),
           GrainShape(kind="box", box_ratios=(1.0, 2.0, 0.7)), GrainShape(kind="cylinder", height_ratio=0.6),
           GrainShape(kind="deformed_cube", amplitude=0.3),
           GrainShape(kind="mesh", mesh_path=str(shapes.example_mesh_path()))]
    for amp in (0.0, 0.2, 0.5, 1.0):
        for cap in (16, 32, 64):
            out.append(GrainShape(kind="perlin", amplitude=amp, max_hull_vertices=cap, **PAPER_NOISE))
    return out


def _id(shape):
    return f"{shape.kind}-{shape.amplitude}-{shape.max_hull_vertices}"


@pytest.mark.parametrize("shape", _shapes(), ids=_id)
def test_volume_sizing_gives_the_collided_solid_the_target_volume(shape):
    g = shapes.make_grain(shape, D, seed=4)
    target = math.pi * D ** 3 / 6
    assert collided_solid(g).volume == pytest.approx(target, rel=0.01)
    assert grain_metrics(g).volume == pytest.approx(target, rel=0.01)
    assert grain_metrics(g).equivalent_diameter == pytest.approx(D, rel=0.01)
    if g.primitive is None:       # the polyhedra MuJoCo gets: their volumes sum to the target
        parts = sum(volume(p.vertices, p.faces) for p in g.parts)
        assert parts == pytest.approx(target, rel=0.01)
        np.testing.assert_allclose(collided_solid(g).centroid, 0.0, atol=1e-9 * D)


def _mujoco_body(grain):
    """Compile one grain the way the scene builder adds it: a free body whose geoms are
    MuJoCo meshes given only the part vertices (MuJoCo builds their hull) or the primitive."""
    s = mujoco.MjSpec()
    body = s.worldbody.add_body(name="grain")
    body.add_freejoint()
    if grain.primitive is not None:
        kind, size = grain.primitive
        gtype = {"sphere": mujoco.mjtGeom.mjGEOM_SPHERE, "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
                 "box": mujoco.mjtGeom.mjGEOM_BOX, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER}[kind]
        body.add_geom(type=gtype, size=list(size) + [0.0] * (3 - len(size))).density = DENSITY
    for k, part in enumerate(grain.parts if grain.primitive is None else ()):
        s.add_mesh(name=f"part{k}", uservert=part.vertices.ravel().tolist())
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"part{k}").density = DENSITY
    m = s.compile()
    return m, 1


@pytest.mark.parametrize("shape", _shapes(), ids=_id)
def test_mujoco_compiles_the_same_solid(shape):
    """MuJoCo's own hull of the vertices we pass is the solid we measure: body mass /
    density within 0.5 % of our volume, its centre of mass at the grain origin, its
    principal inertia equal to ours."""
    g = shapes.make_grain(shape, D, seed=4)
    m, b = _mujoco_body(g)
    solid = collided_solid(g)
    assert m.body_mass[b] / DENSITY == pytest.approx(solid.volume, rel=0.005)
    np.testing.assert_allclose(m.body_ipos[b], 0.0, atol=1e-6 * D)
    ours = np.sort(np.linalg.eigvalsh(solid.inertia * DENSITY))
    np.testing.assert_allclose(np.sort(m.body_inertia[b]), ours, rtol=0.005)


def test_surface_metrics_are_kept_apart():
    """The full-resolution surface keeps its own measures (the paper's Figs. 3-4 study); at
    amplitude 0 it is the icosphere (sphericity 0.999) while the 32-vertex hull is coarser."""
    g = shapes.make_grain(GrainShape(kind="perlin", amplitude=0.0, **PAPER_NOISE), D, seed=1)
    m = grain_metrics(g)
    assert m.surface_sphericity == pytest.approx(0.999, abs=1e-3)
    assert m.sphericity < m.surface_sphericity - 0.01
    # the surface is scaled with the hull, so it holds more than the target volume
    assert m.surface_volume > m.volume


def test_volume_maximising_cap_beats_the_old_greedy_on_a_sphere():
    """A 32-vertex selection from a level-4 icosphere keeps >= 0.825 of its volume (the
    farthest-outside-point insertion this replaced kept 0.818 of a level-3 one) and more
    vertices keep more."""
    v, _ = shapes.icosphere(4)
    from scipy.spatial import ConvexHull

    full = ConvexHull(v).volume
    fractions = [ConvexHull(cap_hull(v, k)).volume / full for k in (16, 32, 64, 128)]
    assert fractions == sorted(fractions)
    assert fractions[1] >= 0.825


def test_collided_pieces_are_closed_and_hold_the_volume():
    for shape in _shapes()[:6]:
        g = shapes.make_grain(shape, D, seed=2)
        pieces = collided_pieces(g)
        vol = sum(volume(v, f) for v, f in pieces)
        # a primitive's pieces are its inscribed tessellation: a little smaller
        rel = 0.04 if g.primitive is not None and g.primitive[0] != "box" else 1e-9
        assert vol == pytest.approx(collided_solid(g).volume, rel=rel)
        assert vol <= collided_solid(g).volume * (1 + 1e-9)


def test_union_area_drops_the_faces_parts_share():
    """Two unit cubes side by side: the union is a 2 x 1 x 1 box, area 10 (the parts' sum is 12)."""
    from particula_mj.grains.grain import ConvexPart, Grain
    from particula_mj.grains.hull import convex_hull
    from particula_mj.grains.solid import union_area

    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    parts = [ConvexPart(*convex_hull(corners)), ConvexPart(*convex_hull(corners + [1, 0, 0]))]
    assert union_area(parts) == pytest.approx(10.0, rel=1e-12)
    g = Grain("mesh", *convex_hull(np.vstack([corners, corners + [1, 0, 0]])), tuple(parts))
    solid = collided_solid(g)
    assert solid.area == pytest.approx(10.0, rel=1e-12) and solid.volume == pytest.approx(2.0, rel=1e-12)
    np.testing.assert_allclose(solid.centroid, [1.0, 0.5, 0.5], atol=1e-12)
    np.testing.assert_allclose(solid.principal_extents, [2.0, 1.0, 1.0], atol=1e-12)
