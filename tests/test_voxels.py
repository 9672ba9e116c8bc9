"""Voxel images: conventions, per-grain label counts, shapes, formats, memory cap, scale."""

import dataclasses
import json
import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from particula_mj.analysis import lattice_pack, mesh_porosity, random_sphere_pack
from particula_mj.analysis.porosity import Region
from particula_mj.analysis.raster import Grid, inside_points, pack_solids, rasterize
from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.io.voxels import PORE_CONVENTION, export_voxels, load_voxels, save_voxels, voxelize


@pytest.fixture(scope="module")
def pack():
    return random_sphere_pack(300, seed=4)


def test_pore_convention_and_porosity(pack):
    im = voxelize(pack, 20, offset="random", seed=0)
    assert im.pore.dtype == bool and "True" in PORE_CONVENTION
    # a grain centre is solid and labelled with its grain, a corner of the box is pore
    i = 7
    ijk = np.floor((pack.position[i] - im.origin) / im.voxel_size).astype(int)
    assert not im.pore[tuple(ijk)] and im.labels[tuple(ijk)] == i + 1
    assert (im.pore == (im.labels == 0)).all()
    box = Region.box(im.origin, np.asarray(im.origin) + np.asarray(im.shape) * im.voxel_size)
    assert im.porosity == pytest.approx(mesh_porosity(pack, box).porosity, abs=0.003)


def test_label_counts_match_grain_volumes(pack):
    # tolerance: each grain within 2 %, the total within 0.2 % at 20 voxels per diameter
    im = voxelize(pack, 20, offset="random", seed=1, region="grains")    # every grain whole
    counts = im.grain_voxel_counts(pack.n)
    rel = counts * im.voxel_size**3 / pack.volume - 1
    assert np.abs(rel).max() < 0.02
    assert abs(counts.sum() * im.voxel_size**3 / pack.volume.sum() - 1) < 0.002


def test_shapes_rasterise_to_their_volume():
    # rotated primitives and a two-part convex grain; column intervals agree with point tests
    from particula_mj.analysis.synthetic import unit_sphere

    import trimesh

    m = trimesh.creation.icosphere(subdivisions=1, radius=0.5)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    two = Grain("mesh", v, f, (ConvexPart(v * [1, 0.6, 0.5], f), ConvexPart(v * 0.5 + [0.6, 0, 0], f)))
    shapes = (unit_sphere(), Grain("ellipsoid", v, f, (), ("ellipsoid", (0.6, 0.4, 0.3))),
              Grain("box", v, f, (), ("box", (0.5, 0.3, 0.2))), Grain("cylinder", v, f, (), ("cylinder", (0.4, 0.5))), two)
    n = len(shapes)
    base = lattice_pack("sc", 1)
    pos = np.column_stack([np.arange(n) * 3.0 - 6, np.zeros(n), np.full(n, 2.0)])
    q = Rotation.random(n, random_state=2).as_quat()[:, [3, 0, 1, 2]]
    p = dataclasses.replace(base, shapes=shapes, shape_id=np.arange(n), scale=np.full(n, 2.0), position=pos,
                            quaternion=q, volume=np.ones(n), active=np.ones(n, bool), equivalent_diameter=np.full(n, 2.0))
    sol = pack_solids(p)
    grid = Grid.covering((-7.5, -1.5, 0.5), (7.5, 1.5, 3.5), 0.04, (0.3, 0.6, 0.1))
    lab = np.zeros(grid.shape, np.int32)
    rasterize(sol, grid, labels=lab)
    c = [grid.centres(k) for k in range(3)]
    for g in range(n):
        # point-test every voxel centre in the grain's bounding box plus a 3-voxel margin
        sel = [np.flatnonzero((c[k] >= sol.lower[g, k] - 0.12) & (c[k] <= sol.upper[g, k] + 0.12)) for k in range(3)]
        pts = np.stack(np.meshgrid(*[c[k][sel[k]] for k in range(3)], indexing="ij"), -1).reshape(-1, 3)
        inside = inside_points(sol, g, pts)
        assert (inside == (lab[np.ix_(*sel)].ravel() == g + 1)).all()
        assert (pts[inside] >= sol.lower[g] - 1e-9).all() and (pts[inside] <= sol.upper[g] + 1e-9).all()
        assert (lab == g + 1).sum() == inside.sum()
        vox = inside.sum() * grid.voxel_size**3
        rel = 0.01 if g < 4 else 0.03  # the two-part grain's parts overlap: union < sum
        assert vox == pytest.approx(sol.volume[g], rel=rel)


def test_formats_round_trip(tmp_path, pack):
    pytest.importorskip("tifffile")
    im = voxelize(pack, 8)
    for name in ("img.npy", "img.h5", "img.tif"):
        files = export_voxels(pack, tmp_path / name, 8)
        back = load_voxels(tmp_path / name)
        assert (back.pore == im.pore).all() and (back.labels == im.labels).all()
        assert back.voxel_size == pytest.approx(im.voxel_size)
        assert np.allclose(back.origin, im.origin)
        assert all(f.exists() for f in files)
    meta = json.loads((tmp_path / "img.tif.json").read_text())
    assert meta["voxel_size"] == pytest.approx(im.voxel_size) and meta["axes"] == "ZYX"
    assert "PoreSpy" in meta["pore_convention"]
    import tifffile

    stack = tifffile.imread(tmp_path / "img.tif")
    assert (stack[0] == im.pore[:, :, 0].T).all()  # page 0 = bottom slice, rows = y
    import h5py

    with h5py.File(tmp_path / "img.h5") as f:
        assert f["voxels"].attrs["voxel_size"] == pytest.approx(im.voxel_size)


def test_cylinder_outside_is_solid():
    p = random_sphere_pack(100, container_kind="cylinder", seed=0)
    im = voxelize(p, 6)
    x = im.origin[0] + (np.arange(im.shape[0]) + 0.5) * im.voxel_size
    corner = (0, 0, im.shape[2] // 2)
    assert not im.pore[corner] and im.labels[corner] == -1
    assert x[0] ** 2 * 2 > (p.container.size[0] / 2) ** 2


def test_memory_cap_and_bad_input(tmp_path, pack):
    with pytest.raises(ValueError, match=r"50 voxels per mean diameter.*MiB.*max_bytes = 1\.0 MiB"):
        voxelize(pack, 50, max_bytes=2**20)
    with pytest.raises(ValueError, match="either"):
        voxelize(pack, 10, voxel_size=0.1)
    with pytest.raises(ValueError, match="unknown voxel format"):
        export_voxels(pack, tmp_path / "img.png", 5)
    with pytest.raises(FileNotFoundError):
        load_voxels(tmp_path / "none.npy")
    im = voxelize(pack, 5, labels=False)
    save_voxels(im, tmp_path / "a.npy")
    (tmp_path / "a.npy.json").unlink()
    with pytest.raises(ValueError, match="sidecar"):
        load_voxels(tmp_path / "a.npy")


def test_thousands_of_grains_memory():
    # ~1100 spheres; peak traced memory stays near the output size (no per-grain full arrays)
    p = lattice_pack("fcc", 6)
    tracemalloc.start()
    im = voxelize(p, 10)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    out = im.pore.nbytes + im.labels.nbytes
    assert p.n > 1000 and peak < 1.5 * out + 8 * 2**20
    assert im.grain_voxel_counts(p.n).min() > 0.9 * np.pi / 6 * 10**3 / 8  # every grain drawn (corner ones: 1/8)


def test_random_offsets_are_unbiased(pack):
    box = Region.box((-2, -2, 1), (2, 2, 5))
    exact = mesh_porosity(pack, box).porosity
    phis = []
    for seed in range(6):
        im = voxelize(pack, 10, bounds=(box.lower, box.upper), offset="random", seed=seed, labels=False)
        phis.append(im.porosity)
    assert len(set(phis)) > 1
    assert np.mean(phis) == pytest.approx(exact, abs=3 * np.std(phis) / np.sqrt(6) + 2e-3)


# -- issue 14: what the image covers, the cylinder mask, the voxel size in the files ---------

def test_default_image_covers_the_pack_floor_to_top_surface(pack):
    from particula_mj.analysis.porosity import container_region, interior_region, top_surface

    im = voxelize(pack, 8)
    top = top_surface(pack)
    h = im.voxel_size
    assert im.meta["region"] == "pack" and im.mask is None
    assert im.origin[2] == pytest.approx(0.0, abs=h) and im.origin[2] + im.shape[2] * h == pytest.approx(top, abs=h)
    hx = pack.container.size[0] / 2
    assert im.origin[0] == pytest.approx(-hx, abs=h) and im.origin[0] + im.shape[0] * h == pytest.approx(hx, abs=h)
    # its porosity is the pack's (container below the top surface), not diluted by the air above
    assert im.porosity == pytest.approx(mesh_porosity(pack, container_region(pack, top)).porosity, abs=0.01)
    tall = voxelize(pack, 8, region="container")
    assert tall.shape[2] * h == pytest.approx(pack.container.size[2], abs=h)
    inner = voxelize(pack, 8, region="interior")
    reg = interior_region(pack)
    assert inner.origin[0] == pytest.approx(reg.lower[0], abs=h) and inner.meta["region_geometry"]["kind"] == "box"
    with pytest.raises(ValueError, match="region = 'top': must be one of"):
        voxelize(pack, 8, region="top")


@pytest.mark.parametrize("name", ["pack.npy", "pack.tif"])
def test_cylinder_export_round_trips_with_its_mask(tmp_path, name):
    """A cylinder image carries a mask of the inside; the plain-numpy porosity inside the mask
    (what PoreSpy users compute, ``pore[mask].mean()``) equals the sidecar's porosity."""
    p = random_sphere_pack(150, container_kind="cylinder", seed=0)
    files = export_voxels(p, tmp_path / name, 8)
    stem, suffix = name.split(".")
    expected = {f"{stem}.{suffix}", f"{stem}.labels.{suffix}", f"{stem}.mask.{suffix}"}
    assert {f.name for f in files} == expected | {f + ".json" for f in expected}   # one sidecar per file
    load = np.load if suffix == "npy" else (lambda f: __import__("tifffile").imread(f).transpose(2, 1, 0))
    pore = load(tmp_path / name).astype(bool)
    mask = load(tmp_path / f"{stem}.mask.{suffix}").astype(bool)
    side = json.loads((tmp_path / f"{name}.json").read_text())
    assert side["content"] == "pore" and side["files"]["mask"] == f"{stem}.mask.{suffix}"
    assert np.count_nonzero(pore & mask) / np.count_nonzero(mask) == pytest.approx(side["porosity"], abs=1e-12)
    assert not mask.all() and not pore[~mask].any()            # outside the wall: solid, masked out
    assert pore.mean() < side["porosity"]                      # unmasked, the wall reads as solid
    back = load_voxels(tmp_path / name)
    im = voxelize(p, 8)
    assert (back.pore == im.pore).all() and (back.mask == im.mask).all() and (back.labels == im.labels).all()
    assert back.porosity == pytest.approx(side["porosity"], abs=1e-12)
    assert (back.labels[~back.mask] == -1).all()


def test_tiff_carries_the_voxel_size(tmp_path, pack):
    tifffile = pytest.importorskip("tifffile")
    im = voxelize(pack, 8)
    export_voxels(pack, tmp_path / "v.tif", 8)
    um = im.voxel_size * 1e6
    with tifffile.TiffFile(tmp_path / "v.tif") as t:
        assert t.imagej_metadata["spacing"] == pytest.approx(um) and t.imagej_metadata["unit"] == "um"
        num, den = t.pages[0].tags["XResolution"].value
        assert den / num == pytest.approx(um, rel=1e-6)                  # micrometres per pixel
    with tifffile.TiffFile(tmp_path / "v.labels.tif") as t:
        num, den = t.pages[0].tags["XResolution"].value
        assert t.pages[0].tags["ResolutionUnit"].value == 3               # centimetre
        assert den / num == pytest.approx(im.voxel_size * 100, rel=1e-6)
    assert json.loads((tmp_path / "v.tif.json").read_text())["voxel_size"] == pytest.approx(im.voxel_size)


def test_cli_export_names_and_region(tmp_path):
    from particula_mj.cli import main

    pack = random_sphere_pack(120, seed=2)
    pack.save(tmp_path / "p.h5")
    assert main(["export", str(tmp_path / "p.h5"), "voxels", "--out", str(tmp_path / "pack.npy"), "--labels",
                 "--region", "container", "--voxels-per-diameter", "6", "--quiet"]) == 0
    names = sorted(f.name for f in tmp_path.iterdir() if f.name != "p.h5")
    assert names == ["pack.labels.npy", "pack.labels.npy.json", "pack.npy", "pack.npy.json"]
    assert json.loads((tmp_path / "pack.npy.json").read_text())["region"] == "container"
    assert json.loads((tmp_path / "pack.labels.npy.json").read_text())["content"] == "labels"
