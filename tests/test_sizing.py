"""The three sizing modes do what they say."""

import math

import numpy as np
import pytest
import trimesh

from particula_mj.grains import metrics, shapes
from particula_mj.grains.hull import hull_planes
from particula_mj.grains.sizing import scale_factor, size_grain, size_measures
from particula_mj.spec import GrainShape, SpecError

D = 0.0123


def _mesh_grains():
    return [
        shapes.perlin_grain(0.6, frequency=3, octaves=3, lacunarity=0.5, seed=3),
        shapes.perlin_grain(0.2, seed=8),
        shapes.deformed_cube(0.3, seed=1),
    ]


def _primitives():
    return [shapes.sphere(), shapes.ellipsoid((1.0, 0.5, 2.0)), shapes.box((1.0, 2.0, 0.7)),
            shapes.cylinder(0.6), shapes.cylinder(2.5)]


@pytest.mark.parametrize("grain", _mesh_grains() + _primitives(), ids=lambda g: g.kind)
def test_volume_mode(grain):
    g = size_grain(grain, D, "volume")
    target = math.pi * D**3 / 6
    if grain.primitive is None:       # the collided solid (the capped hull) has the target volume
        assert metrics.volume(g.parts[0].vertices, g.parts[0].faces) == pytest.approx(target, rel=1e-9)
    assert size_measures(g).volume == pytest.approx(target, rel=1e-9)
    assert metrics.grain_metrics(g).volume == pytest.approx(target, rel=1e-9)
    assert g.params["diameter"] == D and g.params["sizing"] == "volume"


@pytest.mark.parametrize("grain", _mesh_grains() + _primitives(), ids=lambda g: g.kind)
def test_inside_sphere_mode(grain):
    g = size_grain(grain, D, "inside_sphere")
    # the collided solid touches the sphere and stays inside it
    outer = size_measures(g).circumradius
    assert outer == pytest.approx(D / 2, rel=1e-12)
    if grain.primitive is None:
        r = np.linalg.norm(np.vstack([p.vertices for p in g.parts]), axis=1)
        assert r.max() == pytest.approx(D / 2, rel=1e-12) and np.all(r <= D / 2 * (1 + 1e-12))
    else:
        assert np.all(np.linalg.norm(g.vertices, axis=1) <= D / 2 * (1 + 1e-12))   # mesh inscribed


@pytest.mark.parametrize("grain", _mesh_grains() + _primitives(), ids=lambda g: g.kind)
def test_contains_sphere_mode(grain):
    g = size_grain(grain, D, "contains_sphere")
    assert np.all(np.linalg.norm(g.vertices, axis=1) >= D / 2 * (1 - 1e-12))
    if grain.primitive is None:
        _, offsets = hull_planes(g.parts[0].vertices)       # the collided solid
        distances = -offsets
        assert distances.min() == pytest.approx(D / 2, rel=1e-12)   # the sphere touches a face
        assert np.all(distances >= D / 2 * (1 - 1e-12))             # and is inside every face plane
    else:
        assert size_measures(g).inradius == pytest.approx(D / 2, rel=1e-12)


def test_sphere_has_radius_half_d_in_every_mode():
    for mode in ("volume", "inside_sphere", "contains_sphere"):
        g = shapes.make_grain(GrainShape(kind="sphere", sizing=mode), D, 0)
        assert g.primitive[0] == "sphere" and g.primitive[1][0] == pytest.approx(D / 2, rel=1e-14)


def test_primitive_sizes_follow_the_mode():
    cube = shapes.cube()
    assert size_grain(cube, 1.0, "inside_sphere").primitive[1] == pytest.approx((1 / math.sqrt(3) / 2,) * 3)
    assert size_grain(cube, 1.0, "contains_sphere").primitive[1] == pytest.approx((0.5,) * 3)
    r, hh = size_grain(shapes.cylinder(1.0), 1.0, "volume").primitive[1]
    assert 2 * math.pi * r**2 * hh == pytest.approx(math.pi / 6, rel=1e-12)


def test_mode_ordering_for_a_non_spherical_grain():
    g = shapes.perlin_grain(0.5, seed=2)
    f_in = scale_factor(g, D, "inside_sphere")
    f_vol = scale_factor(g, D, "volume")
    f_out = scale_factor(g, D, "contains_sphere")
    assert f_in < f_vol < f_out


def test_make_grain_applies_sizing_and_scales_parts():
    shape = GrainShape(kind="perlin", amplitude=0.4, sizing="inside_sphere", max_hull_vertices=24)
    raw = shapes.perlin_grain(0.4, 1.0, 3, 2.0, 0.5, 3, 5, 24)
    g = shapes.make_grain(shape, D, 5)
    f = g.params["scale"]
    np.testing.assert_allclose(g.vertices, raw.vertices * f, rtol=1e-14)
    np.testing.assert_allclose(g.parts[0].vertices, raw.parts[0].vertices * f, rtol=1e-14)
    assert np.linalg.norm(g.parts[0].vertices, axis=1).max() == pytest.approx(D / 2, rel=1e-12)
    assert not g.vertices.flags.writeable and not g.parts[0].vertices.flags.writeable


def test_mesh_grain_sizing(tmp_path):
    path = tmp_path / "rock.obj"
    trimesh.creation.icosphere(2).apply_scale([1.0, 1.3, 0.8]).export(path)
    for mode in ("volume", "inside_sphere", "contains_sphere"):
        g = shapes.make_grain(GrainShape(kind="mesh", mesh_path=str(path), sizing=mode), D, 0)
        m = size_measures(g)
        value = {"volume": (6 * m.volume / math.pi) ** (1 / 3), "inside_sphere": 2 * m.circumradius,
                 "contains_sphere": 2 * m.inradius}[mode]
        assert value == pytest.approx(D, rel=1e-9)


@pytest.mark.parametrize("diameter", [0.0, -1.0, float("nan"), float("inf"), "1"])
def test_bad_diameter(diameter):
    with pytest.raises(SpecError, match="^diameter"):
        size_grain(shapes.sphere(), diameter)


def test_bad_mode():
    with pytest.raises(SpecError, match=r"sizing = 'by_area': must be one of 'volume'"):
        size_grain(shapes.sphere(), 0.01, "by_area")
