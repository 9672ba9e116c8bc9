"""PoreSpy reads the exported voxel image as it is: its porosity agrees with ``analyze`` and
its SNOW2 pore network partitions the exported pore space.

The image comes from ``particula-mj export ... voxels`` of a synthetic random sphere pack
(40 spheres of 1 cm in a box, no simulation), at 16 voxels per diameter. The export covers the
container's footprint from the floor to the highest grain top (grid rounded outwards to whole
voxels), so the first comparison is made over exactly the region the image covers; the second
crops the image at ``analyze``'s top surface, the region of its bulk porosity.
"""

import numpy as np
import porespy  # test extras
import pytest

from particula_mj.analysis import analyze
from particula_mj.analysis.porosity import Region, mesh_porosity
from particula_mj.analysis.synthetic import random_sphere_pack
from particula_mj.cli import main
from particula_mj.io.voxels import load_voxels

VOXELS_PER_DIAMETER = 16
# voxel-centre sampling at 16 voxels per diameter: porosity within ~0.003 of the exact value
# (docs/references.md: bias < 0.001-0.01 at >= 8-10 voxels per diameter)
VOXEL_TOLERANCE = 0.005


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    folder = tmp_path_factory.mktemp("porespy")
    pack = random_sphere_pack(40, diameter=0.01, solid_fraction=0.35, seed=1)
    pack.save(folder / "pack.h5")
    assert main(["export", str(folder / "pack.h5"), "voxels", "--out", str(folder / "pack.npy"),
                 "--voxels-per-diameter", str(VOXELS_PER_DIAMETER), "--quiet"]) == 0
    image = np.load(folder / "pack.npy")  # as a PoreSpy user loads it: no particula_mj reader
    return pack, image, load_voxels(folder / "pack.npy")


def test_porespy_porosity_agrees_with_the_mesh_porosity(exported):
    pack, image, meta = exported
    assert image.dtype == bool and image.ndim == 3
    lower = np.asarray(meta.origin)
    upper = lower + np.array(image.shape) * meta.voxel_size
    exact = mesh_porosity(pack, Region.box(lower, upper)).porosity
    assert porespy.metrics.porosity(image) == pytest.approx(exact, abs=VOXEL_TOLERANCE)

    # against 'analyze' (bulk: container footprint, floor to the top surface): crop the image
    # at the top; the partial top slab and the sub-voxel margin outside the walls add ~0.003
    report = analyze(pack, voxels_per_diameter=VOXELS_PER_DIAMETER)["porosity"]
    assert meta.origin[2] == 0.0
    k = int(np.floor(report["top"] / meta.voxel_size - 0.5)) + 1  # voxel centres below the top
    assert porespy.metrics.porosity(image[:, :, :k]) == pytest.approx(report["bulk"]["mesh"]["porosity"], abs=0.01)


def test_snow2_network_partitions_the_exported_pore_space(exported):
    _, image, meta = exported
    h = meta.voxel_size
    net = porespy.networks.snow2(image, voxel_size=h, boundary_width=0).network
    # SNOW2 regions tile the pore phase: their volumes add up to the pore voxels' volume
    assert net["pore.region_volume"].sum() == pytest.approx(image.sum() * h ** 3, rel=1e-9)
    coords = net["pore.coords"] + np.asarray(meta.origin)  # back to the pack's frame, metres
    c = np.asarray(meta.origin) + np.array(image.shape) * h
    assert (coords >= np.asarray(meta.origin)).all() and (coords <= c).all()
    assert len(coords) >= 10 and len(net["throat.conns"]) >= len(coords)  # a connected network
