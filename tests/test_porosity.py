"""Porosity: lattices, analytic clipping, voxel vs mesh, wall effect, top surface, bad input."""

import dataclasses
import json
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from particula_mj.analysis import (LATTICES, Region, analyze, analyze_file, container_region, interior_region,
                                   lattice_pack, mesh_porosity, porosity_report, random_sphere_pack,
                                   sphere_pack, top_surface, voxel_porosity)
from particula_mj.analysis.porosity import sphere_volume_in_region
from particula_mj.grains.grain import ConvexPart, Grain


def cells_region(pack, kind, skip=1):
    """Box of whole unit cells, ``skip`` cells in from every face of the lattice box."""
    a = LATTICES[kind][0]
    L = pack.container.size[0]
    return Region.box((-L / 2 + skip * a, -L / 2 + skip * a, skip * a), (L / 2 - skip * a, L / 2 - skip * a, L - skip * a))


@pytest.fixture(scope="module")
def random_box():
    return random_sphere_pack(500, seed=1)


@pytest.mark.parametrize("kind", ["sc", "bcc", "fcc"])
def test_lattice_porosity(kind):
    pack = lattice_pack(kind, 4)
    exact = LATTICES[kind][2]
    region = cells_region(pack, kind)
    vox = voxel_porosity(pack, region, voxels_per_diameter=20, n_offsets=8, seed=1)
    assert abs(vox.porosity - exact) < 0.002
    # the 95 % half-width is honest (covers ~95 % of seeds; checked over 40) and small
    assert abs(vox.porosity - exact) <= 2 * vox.uncertainty < 0.003
    assert mesh_porosity(pack, region).porosity == pytest.approx(exact, abs=1e-9)
    # the whole lattice box is whole cells too
    assert mesh_porosity(pack, container_region(pack, pack.container.size[2])).porosity == pytest.approx(exact, abs=1e-9)


def test_published_lattice_values():
    assert [round(LATTICES[k][2], 4) for k in ("sc", "bcc", "fcc")] == [0.4764, 0.3198, 0.2595]


def test_sphere_clipping_is_exact():
    r = 1.0
    c = np.array([[0.3, 0.1, 0.2]])
    full = 4 / 3 * math.pi
    cap = lambda h: math.pi * h * h * (3 * r - h) / 3  # noqa: E731
    # one horizontal and one vertical plane
    assert sphere_volume_in_region(c, [r], Region.box((-5, -5, -5), (5, 5, 0.7)))[0] == pytest.approx(full - cap(0.5), rel=1e-9)
    assert sphere_volume_in_region(c, [r], Region.box((0.1, -5, -5), (5, 5, 5)))[0] == pytest.approx(full - cap(0.8), rel=1e-9)
    # inside, outside
    assert sphere_volume_in_region(c, [r], Region.box((-5, -5, -5), (5, 5, 5)))[0] == pytest.approx(full, rel=1e-12)
    assert sphere_volume_in_region(c, [r], Region.box((2, 2, 2), (5, 5, 5)))[0] == 0
    # a sphere split into 8 octants by three planes through its centre
    o = Region.box((0, 0, 0), (5, 5, 5))
    assert sphere_volume_in_region([[0, 0, 0]], [r], o)[0] == pytest.approx(full / 8, rel=1e-9)
    # cylinder: coaxial (sphere minus a napkin ring), and a sphere on the wall of a huge cylinder (half)
    napkin = 4 / 3 * math.pi * (1 - 0.36) ** 1.5
    assert sphere_volume_in_region([[0, 0, 0]], [r], Region.cylinder(0.6, -5, 5))[0] == pytest.approx(full - napkin, rel=1e-9)
    # (the curved wall takes the sagitta volume pi r^4 / (8 R) off the half sphere)
    R = 1000.0
    assert sphere_volume_in_region([[R, 0, 0]], [r], Region.cylinder(R, -5, 5))[0] == pytest.approx(
        full / 2 - math.pi / (8 * R), rel=1e-6)


def test_sphere_clipping_against_fine_grid():
    # a sphere through a box corner and a cylinder edge, checked by a 400^3-equivalent count
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1, 1, (2_000_000, 3))
    pts = pts[(pts**2).sum(axis=1) <= 1]
    vol = 4 / 3 * math.pi
    box = Region.box((-0.3, -0.5, -0.2), (0.4, 2, 2))
    mc = np.mean((pts[:, 0] >= -0.3) & (pts[:, 0] <= 0.4) & (pts[:, 1] >= -0.5) & (pts[:, 2] >= -0.2)) * vol
    assert sphere_volume_in_region([[0, 0, 0]], [1], box)[0] == pytest.approx(mc, abs=4 * vol / math.sqrt(len(pts)))
    cyl = Region.cylinder(0.8, -0.5, 2, centre=(0.6, 0))
    mc = np.mean(((pts[:, 0] - 0.6) ** 2 + pts[:, 1] ** 2 < 0.64) & (pts[:, 2] >= -0.5)) * vol
    assert sphere_volume_in_region([[0, 0, 0]], [1], cyl)[0] == pytest.approx(mc, abs=4 * vol / math.sqrt(len(pts)))


def test_voxel_agrees_with_mesh_estimate(random_box):
    pack = random_box
    regions = [container_region(pack), interior_region(pack, 2.0)]
    for vox, reg in zip(voxel_porosity(pack, regions, voxels_per_diameter=20), regions):
        mesh = mesh_porosity(pack, reg)
        assert abs(vox.porosity - mesh.porosity) <= vox.uncertainty
        assert vox.uncertainty < 0.005


def test_convex_grains_voxel_vs_mesh():
    # rotated polyhedral grains (no primitive): half-space rasterisation and hull clipping
    base = lattice_pack("fcc", 3)
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=1, radius=0.5)
    v = np.asarray(m.vertices) * [1.0, 0.8, 0.6]
    poly = Grain("mesh", v, np.asarray(m.faces), (ConvexPart(v, np.asarray(m.faces)),))
    q = Rotation.random(base.n, random_state=0).as_quat()[:, [3, 0, 1, 2]]
    pack = dataclasses.replace(base, shapes=(poly,), quaternion=q)
    L = base.container.size[0]
    for reg in (Region.box((-L / 2, -L / 2, 0.3), (L / 3, L / 2, L - 0.4)), Region.cylinder(L / 2.5, 0.5, L - 0.5)):
        vox = voxel_porosity(pack, reg, voxels_per_diameter=15, n_offsets=4)
        mesh = mesh_porosity(pack, reg)
        assert abs(vox.porosity - mesh.porosity) <= max(vox.uncertainty, 1e-3)


def test_wall_band_shows_wall_effect(random_box):
    pack = random_box
    top = top_surface(pack)
    bulk = container_region(pack, top)
    phis = []
    for band in (0.0, 1.0, 2.0):
        reg = interior_region(pack, band, top)
        phis.append(mesh_porosity(pack, reg).porosity)
    # more wall excluded -> lower porosity; the band itself is looser than the inside
    assert phis[0] > phis[1] > phis[2]
    inner = interior_region(pack, 2.0, top)
    pb, pi = mesh_porosity(pack, bulk), mesh_porosity(pack, inner)
    band_porosity = 1 - (pb.solid_volume - pi.solid_volume) / (pb.region_volume - pi.region_volume)
    assert band_porosity > pi.porosity + 0.03
    # porosity is ~1 right at the wall and falls within a diameter
    rep = porosity_report(pack, wall_band=2.0, voxels_per_diameter=10, n_offsets=2)
    wall = rep["wall"]
    assert wall["porosity"][0] > 0.8
    near = [p for p, dd in zip(wall["porosity"], wall["distance_d"]) if 0.4 < dd < 0.6]
    assert max(near) < 0.6


def test_top_surface_robust_to_stray_grains():
    pack = lattice_pack("sc", 4)
    top = top_surface(pack)
    L = pack.container.size[2]
    assert top == pytest.approx(L + 0.5, abs=0.05)  # a flat last layer (centres at L) ends at L + r
    extra = np.vstack([pack.position, [[0.0, 0.0, L + 3.0]]])
    stray = sphere_pack(extra, 1.0, "box", pack.container.size)
    assert top_surface(stray) == pytest.approx(top, abs=1e-9)
    assert (stray.position[:, 2] + 0.5).max() > top + 2.5  # while the highest grain top is far above


def test_report_profiles_and_rev_cylinder():
    pack = random_sphere_pack(400, container_kind="cylinder", seed=2)
    rep = porosity_report(pack, wall_band=2.0, voxels_per_diameter=10, n_offsets=2)
    assert set(rep) >= {"top", "bulk", "interior", "vertical", "wall", "radial", "rev"}
    assert rep["radial"]["porosity"][0] > 0.8  # at the wall (largest r is first)
    assert rep["radial"]["r"][0] == pytest.approx(pack.container.size[0] / 2, abs=0.1)
    vert = rep["vertical"]["porosity"]
    assert vert[0] > 0.8 and vert[-1] > 0.9  # floor and above the top
    rev = rep["rev"]["porosity"]
    assert len(rev) == 12
    assert abs(rev[-1] - rep["bulk"]["voxel"]["porosity"]) < 0.1
    json.dumps(rep, allow_nan=False)


def test_interior_band_too_wide():
    pack = lattice_pack("sc", 4)
    with pytest.raises(ValueError, match="wall_band"):
        interior_region(pack, 3.0)


def test_memory_cap_error():
    pack = lattice_pack("sc", 3)
    with pytest.raises(ValueError, match=r"40 voxels per mean diameter.*MiB.*max_bytes"):
        voxel_porosity(pack, container_region(pack), voxels_per_diameter=40, max_bytes=1e5)


def test_analyze_lattice_json():
    pack = lattice_pack("bcc", 5)
    res = analyze(pack, wall_band=1.0, voxels_per_diameter=10, n_offsets=2)
    json.dumps(res, allow_nan=False)
    assert res["coordination"]["mean"] == 8
    assert res["contacts_source"] == "geometric"
    assert res["porosity"]["interior"]["mesh"]["porosity"] < 0.34
    assert res["shapes"][0]["sphericity"]["mean"] == 1


def test_analyze_file_bad_input(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.h5"):
        analyze_file(tmp_path / "missing.h5")
    txt = tmp_path / "notes.h5"
    txt.write_text("not a pack")
    with pytest.raises(ValueError, match="not"):
        analyze_file(txt)
    h5py = pytest.importorskip("h5py")
    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as f:
        f["x"] = np.arange(3)
    with pytest.raises(ValueError, match="not a particula_mj pack"):
        analyze_file(other)


def test_analyze_file_round_trip(tmp_path):
    pack = lattice_pack("sc", 4)
    try:
        path = pack.save(tmp_path / "sc.h5")
    except ImportError:
        pytest.skip("HDF5 pack writer not available")
    res = analyze_file(path, store=True, wall_band=1.0, voxels_per_diameter=10, n_offsets=2)
    assert res["coordination"]["mean"] == 6
    assert res["file"].endswith("sc.h5")
    from particula_mj.pack import Pack

    assert Pack.load(path).analysis["coordination"]["mean"] == 6
