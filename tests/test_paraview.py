"""ParaView files (.vtu / .vtk through meshio) with per-grain cell data, read back with meshio."""

import meshio
import numpy as np
import pytest

from particula_mj.analysis.synthetic import lattice_pack, sphere_pack
from particula_mj.cli import main


def _triangle_areas(points, triangles):
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


@pytest.mark.parametrize("suffix", [".vtu", ".vtk"])
def test_export_vtk_reads_back_with_per_grain_data(tmp_path, suffix, capsys):
    pack = lattice_pack("sc", 2, diameter=0.01)  # 3 x 3 x 3 touching spheres: coordination known exactly
    pack.save(tmp_path / "lattice.h5")
    out = tmp_path / f"lattice{suffix}"
    assert main(["export", str(tmp_path / "lattice.h5"), "mesh", "--out", str(out)]) == 0
    assert f"lattice_container{suffix}" in capsys.readouterr().out
    mesh = meshio.read(out)
    cells = dict(mesh.cell_data)
    assert set(cells) == {"grain_id", "layer", "group", "diameter", "equivalent_diameter", "sphericity", "coordination"}
    grain = cells["grain_id"][0]
    assert sorted(np.unique(grain)) == list(range(27))
    z = np.zeros(27, int)
    z[grain] = cells["coordination"][0]
    # simple cubic, 3 x 3 x 3: 8 corners with 3 neighbours, 12 edges 4, 6 faces 5, the centre 6
    assert sorted(np.bincount(z, minlength=7)[3:]) == sorted([8, 12, 6, 1])
    assert np.bincount(z)[6] == 1 and np.bincount(z)[3] == 8
    np.testing.assert_allclose(cells["diameter"][0], 0.01)
    np.testing.assert_allclose(cells["sphericity"][0], pack.sphericity[grain])
    # every grain's triangles enclose its sphere's surface (icosphere: within 1 %)
    areas = np.bincount(grain, weights=_triangle_areas(mesh.points, mesh.cells_dict["triangle"]))
    np.testing.assert_allclose(areas, np.pi * 0.01 ** 2, rtol=0.01)

    box = meshio.read(tmp_path / f"lattice_container{suffix}")
    part = box.cell_data["part"][0]
    assert set(np.unique(part)) == {0, 1}  # floor and walls; no lid on this pack
    size = pack.container.size
    np.testing.assert_allclose(box.points.max(axis=0) - box.points.min(axis=0), size, rtol=1e-12)
    tri_area = _triangle_areas(box.points, box.cells_dict["triangle"])
    assert tri_area[part == 0].sum() == pytest.approx(size[0] * size[1], rel=1e-12)
    assert tri_area[part == 1].sum() == pytest.approx(2 * (size[0] + size[1]) * size[2], rel=1e-12)


def test_cylinder_container_surface(tmp_path):
    from particula_mj.io.paraview import container_surface

    pack = sphere_pack([[0.0, 0.0, 0.005]], 0.01, container_kind="cylinder", container_size=(0.05, 0.05, 0.04))
    v, f, part = container_surface(pack, segments=256)
    area = _triangle_areas(v, f)
    r = 0.025
    assert area[part == 0].sum() == pytest.approx(np.pi * r * r, rel=1e-3)       # inscribed polygon
    assert area[part == 1].sum() == pytest.approx(2 * np.pi * r * 0.04, rel=1e-3)
    assert np.allclose(np.hypot(v[:, 0], v[:, 1])[v[:, 0] ** 2 + v[:, 1] ** 2 > 0], r)


def test_per_grain_vtk_is_refused(tmp_path, capsys):
    lattice_pack("sc", 1, diameter=0.01).save(tmp_path / "p.h5")
    assert main(["export", str(tmp_path / "p.h5"), "mesh", "--out", str(tmp_path / "g.vtu"), "--per-grain"]) == 2
    assert "--per-grain writes .stl/.ply/.obj" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.h5"]
