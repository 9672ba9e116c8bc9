"""Contacts: lattice coordination, MuJoCo path for polyhedra, walls, rattlers, forces, fabric."""

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from particula_mj.analysis import (LATTICES, coordination, fabric_tensor, force_statistics, geometric_contacts,
                                   interior_grains, lattice_pack, random_sphere_pack)
from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.pack import CONTAINER_ID, Contacts


@pytest.mark.parametrize("kind", ["sc", "bcc", "fcc"])
def test_lattice_coordination(kind):
    pack = lattice_pack(kind, 5)
    co = coordination(pack, geometric_contacts(pack, tolerance=1e-6))
    z = LATTICES[kind][3]
    assert co["n_grains"] > 10
    assert co["mean"] == z and co["std"] == 0
    assert co["distribution"]["count"][z] == co["n_grains"]
    assert co["n_rattlers"] == 0
    # the default (no stored contacts) falls back to geometric contacts
    assert coordination(pack)["source"] == "geometric"


def test_geometric_contacts_tolerance_and_normals():
    pack = lattice_pack("sc", 3)
    c = geometric_contacts(pack, tolerance=1e-9).between_grains()
    v = pack.position[c.pairs[:, 1]] - pack.position[c.pairs[:, 0]]
    assert np.allclose(c.normals, v)  # unit spacing: the normal is the centre offset
    assert np.allclose(c.distance, 0, atol=1e-12)
    assert np.isnan(c.normal_force).all()
    # a gap tolerance of sqrt(2) - 1 diameters adds the 12 face-diagonal neighbours
    wide = coordination(pack, geometric_contacts(pack, tolerance=np.sqrt(2) - 1 + 1e-9), exclude_band=0.3)
    assert wide["n_grains"] == 8 and wide["mean"] == 18


def test_polyhedral_grains_use_mujoco():
    # FCC of rotated polyhedral spheres (no primitive): contacts from MuJoCo's collision
    import trimesh

    base = lattice_pack("fcc", 4)
    m = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    poly = Grain("mesh", v, f, (ConvexPart(v, f),))
    q = Rotation.random(base.n, random_state=0).as_quat()[:, [3, 0, 1, 2]]
    pack = dataclasses.replace(base, shapes=(poly,), quaternion=q)
    con = geometric_contacts(pack, tolerance=0.02)
    gg = con.between_grains()
    assert len(gg) > 0 and (gg.distance <= 0.02).all()
    co = coordination(pack, con)
    assert co["n_grains"] > 5 and co["mean"] == 12


def test_wall_contacts_exclude_grains():
    pack = random_sphere_pack(300, seed=3)
    con = geometric_contacts(pack, tolerance=1e-3)
    walls = con.pairs[(con.pairs < 0).any(axis=1)]
    assert len(walls) > 50 and (walls[:, 1] == CONTAINER_ID).all()
    inner = interior_grains(pack, con, exclude_band=0.0, top=pack.container.size[2])
    assert not inner[walls[:, 0]].any()
    assert inner.sum() > 100


def test_rattlers_counted_separately():
    pack = random_sphere_pack(500, seed=1)  # solid fraction 0.5: far from jammed, many rattlers
    co = coordination(pack, geometric_contacts(pack, tolerance=1e-3))
    per = np.array(co["per_grain"])
    zi = per[per >= 0]
    assert co["n_rattlers"] == int((zi < 4).sum()) > 0
    assert co["mean_without_rattlers"] == pytest.approx(zi[zi >= 4].mean())
    assert co["mean_without_rattlers"] > co["mean"]
    assert sum(co["distribution"]["count"]) == co["n_grains"]


def test_stored_contacts_counted_per_pair():
    pack = lattice_pack("sc", 5)
    geo = geometric_contacts(pack, tolerance=1e-6)
    # duplicate every grain-grain contact point (as MuJoCo does for mesh pairs) and flip half
    gg = geo.between_grains()
    flipped = Contacts(gg.pairs[:, ::-1], gg.points, -gg.normals, np.ones(len(gg)), np.zeros(len(gg)), gg.distance)
    both = Contacts(*(np.concatenate([getattr(gg, k), getattr(flipped, k)]) for k in
                      ("pairs", "points", "normals", "normal_force", "tangential_force", "distance")))
    stored = dataclasses.replace(pack, contacts=both)
    co = coordination(stored)
    assert co["source"] == "pack" and co["mean"] == 6
    assert coordination(stored, max_gap=-1.0)["mean"] == 0


def test_force_statistics():
    rng = np.random.default_rng(0)
    n = 20000
    f = rng.exponential(2.0, n)
    pairs = np.column_stack([np.arange(n), np.arange(n) + 1])
    c = Contacts(pairs, np.zeros((n, 3)), np.tile([0, 0, 1.0], (n, 1)), f, np.zeros(n), np.zeros(n))
    pack = dataclasses.replace(lattice_pack("sc", 1), contacts=c)
    st = force_statistics(pack, per_pair=False)
    assert st["n"] == n
    assert st["mean_force"] == pytest.approx(2.0, rel=0.03)
    assert st["fraction_above_mean"] == pytest.approx(np.exp(-1), abs=0.01)
    assert st["tail_exponent"] == pytest.approx(1.0, abs=0.1)
    assert np.sum(np.array(st["pdf"]["density"]) * np.diff(st["pdf"]["f"])[0]) == pytest.approx(1, abs=0.02)
    assert force_statistics(lattice_pack("sc", 2))["n"] == 0  # no forces recorded


def test_fabric_tensor():
    pack = lattice_pack("fcc", 4)
    fab = fabric_tensor(pack)
    assert np.trace(fab["tensor"]) == pytest.approx(1)
    assert np.allclose(fab["eigenvalues"], 1 / 3, atol=0.02)  # cubic lattice: isotropic
    L = pack.container.size[0]
    centre = np.abs(pack.position - [0, 0, L / 2]).max(axis=1) <= 1.0  # a symmetric block of grains
    fab = fabric_tensor(pack, grains=centre)
    assert fab["anisotropy"] == pytest.approx(0, abs=1e-9) and fab["vertical"] == pytest.approx(1 / 3)
    # only vertical contacts: F = e_z e_z
    n = 10
    c = Contacts(np.column_stack([np.arange(n), np.arange(n) + 1]), np.zeros((n, 3)), np.tile([0, 0, -1.0], (n, 1)),
                 np.ones(n), np.zeros(n), np.zeros(n))
    fab = fabric_tensor(dataclasses.replace(pack, contacts=c), weight="force")
    assert fab["vertical"] == pytest.approx(1) and fab["anisotropy"] == pytest.approx(1)
    with pytest.raises(ValueError, match="weight"):
        fabric_tensor(pack, weight="area")
