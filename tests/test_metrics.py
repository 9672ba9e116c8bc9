"""Shape metrics against exact and published values (docs/references.md)."""

import dataclasses
import json
import math

import numpy as np
import pytest
import trimesh

from particula_mj.grains import metrics, shapes
from particula_mj.grains.grain import Grain
from particula_mj.grains.hull import convex_hull
from particula_mj.spec import GrainShape


def _mesh_sphericity(g):
    return metrics.sphericity(metrics.volume(g.vertices, g.faces), metrics.surface_area(g.vertices, g.faces))


# -- volume and area -----------------------------------------------------------------------

def test_sphere_volume_and_area_converge():
    r = 0.7
    vol_err, area_err = [], []
    for s in range(1, 6):
        v, f = shapes.icosphere(s)
        v = v * r
        vol_err.append(metrics.volume(v, f) / (4 / 3 * math.pi * r**3) - 1)
        area_err.append(metrics.surface_area(v, f) / (4 * math.pi * r**2) - 1)
    assert all(e < 0 for e in vol_err + area_err)                 # inscribed polyhedra
    assert np.all(np.diff(np.abs(vol_err)) < 0) and np.all(np.diff(np.abs(area_err)) < 0)
    # each subdivision cuts the error ~4x (second order in the edge length)
    assert np.all(np.array(vol_err[1:]) / np.array(vol_err[:-1]) < 0.3)
    # docs/references.md: -3.4 % / -0.86 % / -0.22 % for 320 / 1280 / 5120 faces (levels 2, 3, 4)
    np.testing.assert_allclose(np.array(vol_err[1:4]) * 100, [-3.4, -0.86, -0.22], atol=0.02)
    assert abs(vol_err[-1]) < 6e-4 and abs(area_err[-1]) < 3e-4


def test_box_exact():
    b = shapes.box((1.0, 2.0, 3.0))
    assert metrics.volume(b.vertices, b.faces) == pytest.approx(6.0, rel=1e-14)
    assert metrics.surface_area(b.vertices, b.faces) == pytest.approx(22.0, rel=1e-14)
    shifted = b.vertices + [5.0, -2.0, 1.0]
    np.testing.assert_allclose(metrics.centroid(shifted, b.faces), [5.0, -2.0, 1.0], atol=1e-13)


# -- sphericity ----------------------------------------------------------------------------

def test_sphericity_reference_values():
    # docs/references.md: sphere 1, cube 0.806, cylinder h = d 0.874, octahedron 0.846
    assert _mesh_sphericity(shapes.cube()) == pytest.approx(0.806, abs=0.005)
    assert _mesh_sphericity(shapes.cylinder(1.0, segments=64)) == pytest.approx(0.874, abs=0.005)
    oct_v, oct_f = convex_hull(np.vstack([np.eye(3), -np.eye(3)]))
    assert len(oct_f) == 8
    octa = metrics.sphericity(metrics.volume(oct_v, oct_f), metrics.surface_area(oct_v, oct_f))
    assert octa == pytest.approx(0.846, abs=0.005)
    assert _mesh_sphericity(shapes.sphere(1.0, 5)) == pytest.approx(1.0, abs=1e-3)
    # closed forms: the cube mesh is exact, (pi/6)^(1/3); the true cylinder (h = d = 1) from V and A
    assert _mesh_sphericity(shapes.cube()) == pytest.approx((math.pi / 6) ** (1 / 3), rel=1e-12)
    cyl_exact = metrics.sphericity(2 * math.pi * 0.5**2 * 0.5, 2 * math.pi * 0.25 + 2 * math.pi * 0.5)
    assert cyl_exact == pytest.approx(0.8736, abs=1e-4)


def test_primitive_metrics_are_analytic():
    m = metrics.grain_metrics(shapes.sphere(0.02, 2))
    assert m.analytic and m.sphericity == pytest.approx(1.0, abs=1e-12)
    assert m.volume == pytest.approx(4 / 3 * math.pi * 0.01**3, rel=1e-12)
    assert m.surface_volume == pytest.approx(m.volume * (1 - 0.0338), rel=1e-3)
    assert m.equivalent_diameter == pytest.approx(0.02, rel=1e-12)
    np.testing.assert_allclose(m.principal_axes, 0.02, rtol=1e-12)
    cyl = metrics.grain_metrics(shapes.cylinder(1.0, 64))
    assert cyl.sphericity == pytest.approx(0.8736, abs=1e-4)
    assert metrics.grain_metrics(shapes.cube()).sphericity == pytest.approx(0.806, abs=0.0005)
    # ellipsoid area through Carlson's R_G matches a fine mesh
    e = shapes.ellipsoid((1.0, 2.0, 3.0), subdivisions=5)
    assert metrics.grain_metrics(e).area == pytest.approx(metrics.surface_area(e.vertices, e.faces), rel=1e-3)


def test_sphericity_falls_with_perlin_amplitude():
    """The paper's Figure 4 trend: mean Wadell sphericity of the full-resolution surface over
    10 seeds per amplitude falls
    monotonically as the Perlin amplitude rises (paper settings: frequency 3, octaves 3,
    lacunarity 0.5, persistence 0.5)."""
    means = []
    for amp in (0.0, 0.2, 0.4, 0.6, 0.8, 1.0):
        sph = [metrics.grain_metrics(shapes.perlin_grain(amp, 3.0, 3, 0.5, 0.5, 3, seed)).surface_sphericity
               for seed in range(10)]
        means.append(np.mean(sph))
    assert means[0] == pytest.approx(0.999, abs=1e-3)        # the 1280-face icosphere
    assert np.all(np.diff(means) < 0), means
    assert 0.90 < means[-1] < 0.97


# -- curvature -----------------------------------------------------------------------------

@pytest.mark.parametrize("r", [0.004, 1.0, 30.0])
def test_sphere_mean_curvature_is_inverse_radius(r):
    v, f = shapes.icosphere(3)
    h, area = metrics.mean_curvature(v * r, f)
    # per vertex within 0.01 % (vertices on the sphere; level 3)
    np.testing.assert_allclose(h * r, 1.0, rtol=1e-4)
    assert area.sum() == pytest.approx(metrics.surface_area(v * r, f), rel=1e-12)


def test_mean_curvature_signs_on_the_shell():
    """Convex outer surface H = +1/R, concave inner surface H = -1/r (within 1 %)."""
    m = trimesh.load(shapes.example_mesh_path(), force="mesh")
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    h, _ = metrics.mean_curvature(v, f)
    rad = np.linalg.norm(v, axis=1)
    polar = np.degrees(np.arccos(np.clip(v[:, 2] / rad, -1, 1)))
    outer = (np.abs(rad - 1.0) < 1e-5) & (polar < 90)
    inner = (np.abs(rad - 0.6) < 1e-5) & (polar < 90)
    assert outer.sum() > 50 and inner.sum() > 50
    np.testing.assert_allclose(h[outer], 1.0, rtol=0.01)
    np.testing.assert_allclose(h[inner], -1 / 0.6, rtol=0.01)


def test_mixed_areas_handle_obtuse_triangles():
    """The long thin side triangles of a cylinder are obtuse; areas still sum to the area."""
    c = shapes.cylinder(0.2, segments=48)
    _, area = metrics.mean_curvature(c.vertices, c.faces)
    assert np.all(area > 0)
    assert area.sum() == pytest.approx(metrics.surface_area(c.vertices, c.faces), rel=1e-12)


# -- inertia and principal axes -------------------------------------------------------------

def test_box_inertia_exact():
    b = shapes.box((1.0, 2.0, 3.0))
    inertia = metrics.inertia_tensor(b.vertices, b.faces)
    mass = 6.0
    expected = mass / 12 * np.diag([2**2 + 3**2, 1 + 3**2, 1 + 2**2])
    np.testing.assert_allclose(inertia, expected, rtol=1e-12, atol=1e-12)
    lengths, extents, dirs = metrics.principal_axes(b.vertices, b.faces)
    np.testing.assert_allclose(extents, [3.0, 2.0, 1.0], rtol=1e-12)
    # equal-moment ellipsoid of a box of side s: 2 sqrt(5/12) s
    np.testing.assert_allclose(lengths, 2 * np.sqrt(5 / 12) * np.array([3.0, 2.0, 1.0]), rtol=1e-12)
    np.testing.assert_allclose(np.abs(dirs), np.eye(3)[::-1], atol=1e-12)


def test_inertia_matches_trimesh_and_is_translation_invariant():
    g = shapes.perlin_grain(0.5, seed=2)
    m = trimesh.Trimesh(g.vertices, g.faces, process=False)
    np.testing.assert_allclose(metrics.inertia_tensor(g.vertices, g.faces), m.moment_inertia, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(metrics.inertia_tensor(g.vertices + 3.0, g.faces), m.moment_inertia, rtol=1e-9, atol=1e-12)


def test_ellipsoid_principal_axes():
    e = shapes.ellipsoid((0.5, 1.0, 2.0), subdivisions=5)
    lengths, extents, _ = metrics.principal_axes(e.vertices, e.faces)
    np.testing.assert_allclose(lengths, [4.0, 2.0, 1.0], rtol=1e-3)
    np.testing.assert_allclose(extents, [4.0, 2.0, 1.0], rtol=1e-3)
    gm = metrics.grain_metrics(e)
    np.testing.assert_allclose(gm.principal_axes, [4.0, 2.0, 1.0], rtol=1e-12)
    np.testing.assert_allclose(np.diag(gm.inertia), metrics.inertia_tensor(e.vertices, e.faces).diagonal(), rtol=3e-3)


# -- GrainMetrics --------------------------------------------------------------------------

def test_grain_metrics_fields_and_dict():
    g = shapes.perlin_grain(0.3, seed=1).scaled(0.005)
    m = metrics.grain_metrics(g)
    assert not m.analytic and m.volume == pytest.approx(metrics.volume(g.parts[0].vertices, g.parts[0].faces), rel=1e-12)
    assert m.area == pytest.approx(metrics.surface_area(g.parts[0].vertices, g.parts[0].faces), rel=1e-12)
    assert m.surface_volume == pytest.approx(metrics.volume(g.vertices, g.faces), rel=1e-12)
    assert m.equivalent_diameter == pytest.approx((6 * m.volume / math.pi) ** (1 / 3))
    assert m.mean_curvature_normalized == pytest.approx(m.mean_curvature * m.surface_equivalent_diameter / 2)
    assert sum(m.curvature_histogram) == m.n_vertices == len(g.vertices)
    assert len(m.curvature_bin_edges) == len(m.curvature_histogram) + 1
    assert 0.8 < m.volume / m.surface_volume <= 1.0    # the capped hull lies inside the surface
    assert m.convexity == pytest.approx(1.0)
    d = m.to_dict()
    for key in ("volume", "area", "sphericity", "mean_curvature", "equivalent_diameter", "principal_axes",
                "inertia", "curvature_histogram"):
        assert key in d
    assert "vertex_curvature" not in d and len(m.to_dict(per_vertex=True)["vertex_curvature"]) == m.n_vertices
    json.dumps(m.to_dict(per_vertex=True))
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.volume = 1.0


def test_convexity_of_the_shell():
    m = trimesh.load(shapes.example_mesh_path(), force="mesh")
    g = Grain(kind="mesh", vertices=np.asarray(m.vertices), faces=np.asarray(m.faces), parts=())
    gm = metrics.grain_metrics(g)
    assert gm.convexity == pytest.approx(m.volume / m.convex_hull.volume, rel=1e-9)
    assert gm.convexity < 0.8 and gm.mean_curvature < gm.equivalent_diameter ** -1 * 2


@pytest.mark.parametrize("kind, ratios", [("box", (1.0, 1.0, 1.0)), ("box", (1.0, 2.0, 3.0)),
                                          ("deformed_cube", (1.0, 1.0, 1.0))])
def test_flat_faced_grains_have_a_curvature_histogram(kind, ratios):
    # flat faces give vertex curvatures equal up to rounding; numpy refused to bin them
    g = shapes.make_grain(GrainShape(kind=kind, box_ratios=ratios), 0.01, seed=3)
    m = metrics.grain_metrics(g)
    assert sum(m.curvature_histogram) == m.n_vertices
    edges = np.asarray(m.curvature_bin_edges)
    assert np.all(np.diff(edges) > 0)
    assert edges[0] <= np.min(m.vertex_curvature) and np.max(m.vertex_curvature) <= edges[-1]
    if kind == "box":  # volume sizing: the box holds the volume of the 1 cm sphere exactly
        assert m.volume == pytest.approx(math.pi / 6 * 0.01 ** 3, rel=1e-9)
