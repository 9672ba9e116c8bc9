"""A settled pack reports, stores and exports the solids MuJoCo simulated.

One loose pack of four shape kinds (Perlin grains, boxes, ellipsoids, the CoACD-split shell
mesh). Tolerances: 0.5 % between the table's volume and MuJoCo's compiled body mass /
density (the issue's); exported collided meshes overlap each other and the walls by no more
than the simulated maximum penetration + 1e-4 of the smallest diameter (float32 STL
vertices, ~1e-7 relative, and MuJoCo's convex-collision tolerance).
"""

import math

import mujoco
import numpy as np
import pytest
import trimesh

from particula_mj import spec as S
from particula_mj.grains import shapes
from particula_mj.grains.solid import collided_pieces
from particula_mj.io.meshes import export_meshes
from particula_mj.pack import Pack
from particula_mj.sim.protocol import build_pack

D = 0.01
TOL = 1e-4


@pytest.fixture(scope="module")
def pack():
    size = S.SizeDistribution(kind="constant", diameter=D)
    groups = (
        S.GrainGroup(name="perlin", shape=S.GrainShape(kind="perlin", amplitude=0.5, frequency=3.0, lacunarity=0.5),
                     size=size, proportion=0.55),
        S.GrainGroup(name="box", shape=S.GrainShape(kind="box", box_ratios=(1.0, 0.8, 0.6)), size=size,
                     proportion=0.15),
        S.GrainGroup(name="ellipsoid", shape=S.GrainShape(kind="ellipsoid", aspect_ratio=0.6), size=size,
                     proportion=0.2),
        S.GrainGroup(name="shell", shape=S.GrainShape(kind="mesh", mesh_path=str(shapes.example_mesh_path())),
                     size=size, proportion=0.1),
    )
    return build_pack(S.PackSpec(grain_count=90, seed=2, protocol="loose", layers=(S.Layer(groups=groups),)))


def _bodies(m, n):
    return np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{i}") for i in range(n)])


def test_table_volume_is_mujocos_body_mass_over_density(pack):
    m = mujoco.MjModel.from_xml_string(pack.model_xml)
    b = _bodies(m, pack.n)
    np.testing.assert_allclose(pack.volume, m.body_mass[b] / pack.density, rtol=0.005)
    np.testing.assert_allclose(pack.mass, m.body_mass[b], rtol=0.005)
    # volume sizing: every grain's collided volume is its target diameter's sphere
    np.testing.assert_allclose(pack.volume, math.pi * pack.scale ** 3 / 6, rtol=0.01)
    np.testing.assert_allclose(pack.equivalent_diameter, pack.scale, rtol=0.01)
    # the inertia is MuJoCo's (principal moments) and so are the principal axes' ellipsoids
    ours = np.sort(np.linalg.eigvalsh(pack.inertia), axis=1)
    np.testing.assert_allclose(ours, np.sort(m.body_inertia[b], axis=1), rtol=0.005)
    assert np.all(np.diff(pack.principal_axes, axis=1) <= 1e-15)
    # sphericity and area of the collided solid: a 32-vertex Perlin hull and a box are < 1
    assert np.all(pack.sphericity <= 1 + 1e-9) and np.all(pack.sphericity > 0.6)


def test_hdf5_records_units_frames_and_geometry(pack, tmp_path):
    import h5py

    path = pack.save(tmp_path / "p.h5")
    with h5py.File(path, "r") as f:
        g = f["grains"]
        assert g["quaternion"].attrs["order"] == "w x y z"
        assert g["position"].attrs["units"] == "m" and "collided" in g["position"].attrs["meaning"]
        for name in ("volume", "area", "sphericity", "equivalent_diameter", "mass", "inertia", "principal_axes"):
            assert g[name].attrs["geometry"].startswith("collided solid"), name
        assert g["inertia"].attrs["units"] == "kg m^2" and g["inertia"].shape == (pack.n, 3, 3)
        assert f["shapes/0/vertices"].attrs["geometry"].startswith("full-resolution surface")
        assert f["contacts/distance"].attrs["units"] == "m"
    back = Pack.load(path)
    np.testing.assert_array_equal(back.inertia, pack.inertia)
    np.testing.assert_array_equal(back.principal_axes, pack.principal_axes)


def _mesh_scene(pieces_per_grain):
    """A MuJoCo model of exported meshes: one free body per grain (its pieces as mesh geoms
    at their world coordinates), no gravity; only used to measure their overlaps."""
    s = mujoco.MjSpec()
    s.option.gravity = [0, 0, 0]
    for i, pieces in enumerate(pieces_per_grain):
        body = s.worldbody.add_body(name=f"g{i}")
        body.add_freejoint()
        for k, v in enumerate(pieces):
            s.add_mesh(name=f"m{i}_{k}", uservert=v.ravel().tolist())
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"m{i}_{k}", margin=0.0)
    m = s.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d


def test_exported_meshes_overlap_no_more_than_the_simulation(pack, tmp_path):
    files = export_meshes(pack, tmp_path / "grains" / "g.stl", per_grain=True)
    pieces = [[np.asarray(c.vertices, float) for c in trimesh.load(f, force="mesh").split(only_watertight=False)]
              for f in files]
    m, d = _mesh_scene(pieces)
    depth = -min(0.0, min((d.contact[k].dist for k in range(d.ncon)), default=0.0))
    simulated = pack.provenance["max_penetration"]
    d_min = float(pack.scale.min())
    print(f"exported overlap {depth / d_min:.5f} d, simulated max penetration {simulated / d_min:.5f} d, "
          f"{d.ncon} contacts")
    assert d.ncon > pack.n // 2                      # the grains do touch
    assert depth <= simulated + TOL * d_min
    # and no exported vertex pokes through the floor or the walls further than that
    v = np.vstack([p for grain in pieces for p in grain])
    c = pack.container
    assert v[:, 2].min() >= -(simulated + TOL * d_min)
    assert np.abs(v[:, 0]).max() <= c.size[0] / 2 + simulated + TOL * d_min
    assert np.abs(v[:, 1]).max() <= c.size[1] / 2 + simulated + TOL * d_min


def test_surface_export_is_available_and_named(pack, tmp_path):
    (coll,) = export_meshes(pack, tmp_path / "c.stl")
    (surf,) = export_meshes(pack, tmp_path / "s.stl", geometry="surface")
    a, b = trimesh.load(coll, force="mesh", process=False), trimesh.load(surf, force="mesh", process=False)
    sid = pack.shape_id
    collided = sum(sum(len(f) for _, f in collided_pieces(pack.shapes[k])) for k in sid)
    surface = sum(len(pack.shapes[k].faces) for k in sid)
    assert len(a.faces) == collided and len(b.faces) == surface and collided != surface
