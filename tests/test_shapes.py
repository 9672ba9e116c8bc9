"""Grain shapes: closed outward meshes framed at the centroid, primitives, seeded Perlin
grains, deformed cubes, user meshes (convex and CoACD-split), hull caps, bad input."""

import dataclasses

import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull

from particula_mj.grains import metrics, shapes
from particula_mj.grains.grain import Grain
from particula_mj.grains.hull import cap_hull, convex_hull
from particula_mj.grains.solid import collided_solid
from particula_mj.grains.noise import fbm
from particula_mj.spec import GrainShape, SpecError

# Fast CoACD settings for the example shell (coarse search; the default is finer).
FAST_COACD = {"threshold": 0.05, "preprocess_mode": "off", "resolution": 500, "mcts_nodes": 10,
              "mcts_max_depth": 2, "mcts_iterations": 30, "seed": 0}


@pytest.fixture(scope="session")
def shell_grain() -> Grain:
    return shapes.mesh_grain(shapes.example_mesh_path(), max_hull_vertices=32, coacd_options=FAST_COACD)


def _all_grains():
    return [
        shapes.sphere(0.02, 2), shapes.ellipsoid((1.0, 2.0, 0.5)), shapes.ellipsoid(aspect_ratio=0.2),
        shapes.box((1.0, 2.0, 3.0)), shapes.cube(0.5), shapes.cylinder(2.0, 24),
        shapes.perlin_grain(0.5, frequency=3, octaves=3, lacunarity=0.5, seed=4),
        shapes.deformed_cube(0.4, seed=2),
    ]


def _check_closed_outward(v, f):
    m = trimesh.Trimesh(v, f, process=False)
    assert m.is_watertight and m.is_winding_consistent
    assert metrics.volume(v, f) > 0


@pytest.mark.parametrize("grain", _all_grains(), ids=lambda g: g.kind)
def test_every_grain_closed_centred_and_capped(grain):
    _check_closed_outward(grain.vertices, grain.faces)
    scale = np.abs(grain.vertices).max()
    # the origin is the centroid of the collided solid (the capped hull MuJoCo collides)
    np.testing.assert_allclose(collided_solid(grain).centroid, 0.0, atol=1e-12 * scale)
    assert len(grain.parts) == 1
    part = grain.parts[0]
    _check_closed_outward(part.vertices, part.faces)
    assert len(part.vertices) <= 32
    # the capped part is made of mesh vertices, so it lies inside the full-resolution hull
    full = ConvexHull(grain.vertices)
    inside = (part.vertices @ full.equations[:, :3].T + full.equations[:, 3]).max(axis=1)
    assert inside.max() <= 1e-9 * scale
    assert not grain.vertices.flags.writeable and not part.vertices.flags.writeable


def test_icosphere_counts_and_radius():
    for s in range(5):
        v, f = shapes.icosphere(s)
        assert len(f) == 20 * 4**s and len(v) == 10 * 4**s + 2
        np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, atol=1e-14)
        _check_closed_outward(v, f)


def test_primitives():
    s = shapes.sphere(0.02)
    assert s.primitive == ("sphere", (0.01,))
    np.testing.assert_allclose(np.linalg.norm(s.vertices, axis=1), 0.01, rtol=1e-14)
    e = shapes.ellipsoid((1.0, 2.0, 3.0), subdivisions=2)
    assert e.primitive == ("ellipsoid", (1.0, 2.0, 3.0))
    np.testing.assert_allclose(((e.vertices / [1.0, 2.0, 3.0]) ** 2).sum(axis=1), 1.0, atol=1e-12)
    assert shapes.ellipsoid(aspect_ratio=5.0).primitive == ("ellipsoid", (1.0, 1.0, 5.0))
    b = shapes.box((1.0, 2.0, 3.0))
    assert b.primitive == ("box", (0.5, 1.0, 1.5)) and len(b.vertices) == 8
    assert metrics.volume(b.vertices, b.faces) == pytest.approx(6.0, rel=1e-14)
    assert shapes.cube(2.0).primitive == ("box", (1.0, 1.0, 1.0))
    c = shapes.cylinder(height_ratio=2.0, segments=16, diameter=1.0)
    assert c.primitive == ("cylinder", (0.5, 1.0))
    assert np.ptp(c.vertices[:, 2]) == pytest.approx(2.0)


def test_perlin_amplitude_zero_is_the_icosphere():
    g = shapes.perlin_grain(0.0, subdivisions=3, seed=1)
    assert len(g.vertices) == 642
    surface_centre = metrics.centroid(g.vertices, g.faces)
    np.testing.assert_allclose(np.linalg.norm(g.vertices - surface_centre, axis=1), 1.0, atol=1e-12)
    assert g.primitive is None and g.kind == "perlin"


def test_perlin_seeding():
    kw = dict(amplitude=0.4, frequency=2.0, octaves=3)
    a, b, c = shapes.perlin_grain(seed=3, **kw), shapes.perlin_grain(seed=3, **kw), shapes.perlin_grain(seed=4, **kw)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.faces, b.faces)
    np.testing.assert_array_equal(a.parts[0].vertices, b.parts[0].vertices)
    assert a.vertices.shape != c.vertices.shape or not np.allclose(a.vertices, c.vertices)
    assert metrics.volume(a.vertices, a.faces) != pytest.approx(metrics.volume(c.vertices, c.faces), rel=1e-6)
    assert a.params["seed"] == 3 and a.params["amplitude"] == 0.4


def test_perlin_grain_is_the_hull_of_radially_displaced_icosphere():
    amp, seed = 0.3, 0
    g = shapes.perlin_grain(amp, frequency=2.0, octaves=2, seed=seed)
    v, _ = shapes.icosphere(3)
    moved = v * (1 + amp * fbm(v, 2, 2.0, 2.0, 0.5, seed))[:, None]
    hv, hf = convex_hull(moved)
    expected = hv - metrics.centroid(hv, hf)
    key = lambda a: np.round(a, 12)[np.lexsort(np.round(a, 12).T)]   # noqa: E731
    np.testing.assert_allclose(key(g.vertices - metrics.centroid(g.vertices, g.faces)), key(expected), atol=1e-12)
    r = np.linalg.norm(moved, axis=1)
    assert np.ptp(r) > 0.1 and r.max() <= 1 + amp * 1.5 and r.min() >= 1 - amp * 1.5


def test_deformed_cube():
    cube = shapes.deformed_cube(0.0, seed=0)
    assert len(cube.vertices) == 8
    np.testing.assert_allclose(np.abs(cube.vertices), 1.0, atol=1e-12)
    d1, d2 = shapes.deformed_cube(0.3, seed=1), shapes.deformed_cube(0.3, seed=2)
    assert len(d1.vertices) > 8
    assert not np.allclose(metrics.volume(d1.vertices, d1.faces), metrics.volume(d2.vertices, d2.faces))
    assert len(shapes.cube_surface_points(4)) == 6 * 16 + 2


@pytest.mark.parametrize("cap", [4, 8, 16, 32, 64])
def test_hull_cap_respected(cap):
    g = shapes.perlin_grain(0.3, subdivisions=4, seed=5, max_hull_vertices=cap)
    assert len(g.vertices) > 64
    assert len(g.parts[0].vertices) <= cap
    full = metrics.volume(g.vertices, g.faces)
    part = metrics.volume(g.parts[0].vertices, g.parts[0].faces)
    assert part <= full * (1 + 1e-12)
    if cap >= 32:
        assert part > 0.85 * full      # an inscribed 32-vertex hull of a near-sphere keeps ~0.82-0.9


def test_cap_hull_volume_on_sphere():
    """Greedy insertion keeps ~82 % of a sphere with 32 vertices (regular 42-vertex
    icosphere: 87 %) and more as the cap grows."""
    v, _ = shapes.icosphere(4)
    full = ConvexHull(v).volume
    fractions = [ConvexHull(cap_hull(v, k)).volume / full for k in (16, 32, 64, 128)]
    assert fractions == sorted(fractions)
    assert fractions[1] > 0.80 and fractions[3] > 0.94


def test_cap_hull_keeps_small_hulls_and_extremes():
    pts = np.random.default_rng(0).normal(size=(500, 3))
    hull_n = len(ConvexHull(pts).vertices)
    assert len(cap_hull(pts, 1000)) == hull_n
    capped = cap_hull(pts, 12)
    assert len(capped) <= 12
    far = pts[np.argmax(np.linalg.norm(pts - pts.mean(0), axis=1))]
    assert np.any(np.all(capped == far, axis=1))
    v, f = convex_hull(capped)
    _check_closed_outward(v, f)


def test_make_grain_dispatch_and_params():
    for kind in ("sphere", "ellipsoid", "box", "cylinder", "perlin", "deformed_cube"):
        g = shapes.make_grain(GrainShape(kind=kind, amplitude=0.2), 0.01, seed=3)
        assert g.kind == kind
        assert g.params["diameter"] == 0.01 and g.params["sizing"] == "volume" and g.params["seed"] == 3
        assert len(g.parts) == 1
    g = shapes.make_grain(GrainShape(kind="ellipsoid", aspect_ratio=0.5, max_hull_vertices=16), 0.02, 0)
    a, b, c = g.primitive[1]
    assert a == pytest.approx(b) and c == pytest.approx(0.5 * a)
    assert len(g.parts[0].vertices) <= 16


def test_make_grain_same_seed_same_grain():
    shape = GrainShape(kind="perlin", amplitude=0.5, frequency=3.0, lacunarity=0.5)
    a, b = shapes.make_grain(shape, 0.004, 8), shapes.make_grain(shape, 0.004, 8)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    c = shapes.make_grain(shape, 0.004, 9)
    assert a.vertices.shape != c.vertices.shape or not np.allclose(a.vertices, c.vertices)


# -- user meshes ---------------------------------------------------------------------------

def test_example_mesh_is_non_convex_and_small():
    path = shapes.example_mesh_path()
    assert path.is_file() and path.stat().st_size < 300_000
    m = trimesh.load(path, force="mesh")
    assert m.is_watertight
    assert m.convex_hull.volume > 1.2 * m.volume


def test_convex_mesh_is_one_part(tmp_path):
    path = tmp_path / "cube.stl"
    trimesh.creation.box(extents=(1.0, 2.0, 3.0)).export(path)
    g = shapes.mesh_grain(path)
    assert g.kind == "mesh" and g.primitive is None and len(g.parts) == 1 and g.params["convex"]
    assert metrics.volume(g.vertices, g.faces) == pytest.approx(6.0, rel=1e-9)
    assert metrics.volume(g.parts[0].vertices, g.parts[0].faces) == pytest.approx(6.0, rel=1e-9)


def test_mesh_grain_is_cached(tmp_path):
    path = tmp_path / "ico.ply"
    trimesh.creation.icosphere(2).export(path)
    assert shapes.mesh_grain(path) is shapes.mesh_grain(path)


def _union_volume(parts, lo, hi, n=64):
    """Volume of the union of convex parts by a voxel-centre inside test on their planes."""
    axes = [np.linspace(lo[k], hi[k], n + 1) for k in range(3)]
    centres = [(a[1:] + a[:-1]) / 2 for a in axes]
    pts = np.stack(np.meshgrid(*centres, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = np.zeros(len(pts), dtype=bool)
    for p in parts:
        eq = ConvexHull(p.vertices).equations
        near = np.flatnonzero(np.all((pts >= p.vertices.min(axis=0)) & (pts <= p.vertices.max(axis=0)), axis=1))
        inside[near[(pts[near] @ eq[:, :3].T + eq[:, 3]).max(axis=1) <= 0]] = True
    return inside.sum() * np.prod((hi - lo) / n)


def test_shell_coacd_parts_union_volume(shell_grain):
    g = shell_grain
    assert len(g.parts) > 4
    assert all(len(p.vertices) <= 32 for p in g.parts)
    for p in g.parts:
        _check_closed_outward(p.vertices, p.faces)
    vol = metrics.volume(g.vertices, g.faces)
    np.testing.assert_allclose(collided_solid(g).centroid, 0.0, atol=1e-12)
    lo, hi = g.vertices.min(axis=0), g.vertices.max(axis=0)
    union = _union_volume(g.parts, lo, hi)
    # (the 64^3 voxel estimate is within 0.05 % on this mesh's convex hull; measured +3.3 %)
    hull_vol = ConvexHull(g.vertices).volume
    assert union == pytest.approx(vol, rel=0.05)
    assert union < 0.8 * hull_vol          # the decomposition keeps the cavity


def test_shell_through_make_grain_sizes_all_parts(shell_grain, monkeypatch):
    monkeypatch.setattr(shapes, "mesh_grain", lambda path, hv: shell_grain)
    g = shapes.make_grain(GrainShape(kind="mesh", mesh_path="shell.obj"), 0.01, 0)
    f = g.params["scale"]
    assert len(g.parts) == len(shell_grain.parts)
    np.testing.assert_allclose(g.parts[0].vertices, shell_grain.parts[0].vertices * f)
    # the collided solid (the sum of the parts, as MuJoCo sums their masses) has the target volume
    parts_volume = sum(metrics.volume(p.vertices, p.faces) for p in g.parts)
    assert collided_solid(g).volume == pytest.approx(parts_volume, rel=1e-12)
    assert parts_volume == pytest.approx(np.pi * 0.01**3 / 6, rel=1e-9)


def test_missing_mesh_file(tmp_path):
    missing = tmp_path / "nope.stl"
    with pytest.raises(FileNotFoundError, match="nope.stl"):
        shapes.mesh_grain(missing)
    with pytest.raises(FileNotFoundError, match="mesh_path"):
        shapes.make_grain(GrainShape(kind="mesh", mesh_path=str(missing)), 0.01, 0)


def test_non_watertight_mesh(tmp_path):
    box = trimesh.creation.box()
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-2], process=False)
    path = tmp_path / "open.stl"
    open_box.export(path)
    with pytest.raises(ValueError, match=r"open\.stl.*not watertight"):
        shapes.mesh_grain(path)


def test_unsupported_mesh_format(tmp_path):
    path = tmp_path / "grain.xyz"
    path.write_text("1 2 3\n")
    with pytest.raises(ValueError, match="unsupported format"):
        shapes.mesh_grain(path)


# -- bad input -----------------------------------------------------------------------------

@pytest.mark.parametrize("call, name", [
    (lambda: shapes.perlin_grain(amplitude=-0.1), "amplitude"),
    (lambda: shapes.deformed_cube(amplitude=-1.0), "amplitude"),
    (lambda: shapes.perlin_grain(frequency=0.0), "frequency"),
    (lambda: shapes.perlin_grain(octaves=0), "octaves"),
    (lambda: shapes.perlin_grain(seed=-1), "seed"),
    (lambda: shapes.sphere(diameter=-1.0), "diameter"),
    (lambda: shapes.sphere(diameter=float("nan")), "diameter"),
    (lambda: shapes.sphere(subdivisions=9), "subdivisions"),
    (lambda: shapes.ellipsoid(aspect_ratio=0.0), "aspect_ratio"),
    (lambda: shapes.ellipsoid(aspect_ratio=-2.0), "aspect_ratio"),
    (lambda: shapes.ellipsoid(semi_axes=(1.0, -1.0, 1.0)), "semi_axes"),
    (lambda: shapes.box((1.0, 0.0, 1.0)), "ratios"),
    (lambda: shapes.cube(-1.0), "side"),
    (lambda: shapes.cylinder(height_ratio=0.0), "height_ratio"),
    (lambda: shapes.cylinder(segments=2), "segments"),
    (lambda: shapes.sphere(max_hull_vertices=3), "max_hull_vertices"),
    (lambda: shapes.make_grain(GrainShape(), -0.01, 0), "diameter"),
    (lambda: shapes.make_grain(GrainShape(), 0.01, -3), "seed"),
    (lambda: shapes.make_grain("sphere", 0.01, 0), "shape"),
])
def test_bad_input_names_parameter(call, name):
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value).startswith(name)
    assert "must" in str(info.value)


def test_unknown_kind():
    with pytest.raises(SpecError, match="kind = 'blob'"):
        GrainShape(kind="blob")
    shape = GrainShape()
    object.__setattr__(shape, "kind", "blob")       # bypass the spec's own check
    with pytest.raises(ValueError, match=r"kind = 'blob': must be one of .*'perlin'"):
        shapes.make_grain(shape, 0.01, 0)


def test_grain_is_frozen():
    g = shapes.sphere()
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.kind = "box"
    with pytest.raises(ValueError):
        g.vertices[0, 0] = 1.0
