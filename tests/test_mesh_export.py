"""Mesh export: whole pack in one STL/PLY/OBJ, one file per grain, collision geometry."""

import numpy as np
import pytest
import trimesh

from particula_mj.analysis import random_sphere_pack
from particula_mj.io.meshes import export_meshes, pack_mesh_arrays


@pytest.fixture(scope="module")
def pack():
    return random_sphere_pack(40, seed=5, solid_fraction=0.3)


def unit_volume(pack):
    s = pack.shapes[0]
    return trimesh.Trimesh(s.vertices, s.faces, process=False).volume


@pytest.mark.parametrize("fmt", ["stl", "ply", "obj"])
def test_whole_pack_one_file(tmp_path, pack, fmt):
    (path,) = export_meshes(pack, tmp_path / f"pack.{fmt}")
    mesh = trimesh.load(path, force="mesh")
    s = pack.shapes[0]
    assert len(mesh.faces) == pack.n * len(s.faces)
    # volume of the closed components adds up; their centroids are the grain positions
    assert mesh.volume == pytest.approx(pack.n * unit_volume(pack) * pack.scale[0] ** 3, rel=1e-6)
    parts = mesh.split(only_watertight=False)
    assert len(parts) == pack.n
    cents = np.array(sorted(map(tuple, np.round([p.center_mass for p in parts], 6))))
    assert np.allclose(cents, np.array(sorted(map(tuple, np.round(pack.position, 6)))), atol=1e-5)


def test_one_file_per_grain(tmp_path, pack):
    files = export_meshes(pack, tmp_path / "grains" / "g.stl", per_grain=True)
    assert len(files) == pack.n and files[3].name == "g_00003.stl"
    m = trimesh.load(files[3])
    assert np.allclose(m.center_mass, pack.position[3], atol=1e-6)
    # a directory target
    files = export_meshes(pack, tmp_path / "dir", per_grain=True, fmt="ply")
    assert files[0] == tmp_path / "dir" / "grain_00000.ply"


def test_collision_geometry_and_inactive(tmp_path, pack):
    v, f, owner = pack_mesh_arrays(pack, geometry="collision")
    parts = pack.shapes[0].parts
    assert len(f) == pack.n * sum(len(p.faces) for p in parts)
    assert set(owner) == set(range(pack.n))
    import dataclasses

    half = dataclasses.replace(pack, active=np.arange(pack.n) % 2 == 0)
    _, f2, owner2 = pack_mesh_arrays(half)
    assert set(owner2) == set(range(0, pack.n, 2))
    assert len(pack_mesh_arrays(half, include_inactive=True)[1]) == pack.n * len(pack.shapes[0].faces)


def test_bad_format(tmp_path, pack):
    with pytest.raises(ValueError, match="mesh format"):
        export_meshes(pack, tmp_path / "pack.vtk")
    with pytest.raises(ValueError, match="geometry"):
        export_meshes(pack, tmp_path / "pack.stl", geometry="hull")
