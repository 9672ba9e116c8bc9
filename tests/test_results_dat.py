"""Particula Results.dat export on a small hand-made Pack."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from particula_mj.io import _atomic
from particula_mj.io import particula as R
from particula_mj.pack import ContainerGeometry, Contacts, Pack
from particula_mj.spec import PackSpec


def _pack() -> Pack:
    """Two layers: layer 0 with groups 0 and 1, layer 1 with group 2; grains interleaved."""
    layer = np.array([0, 0, 0, 1, 1, 1])
    group = np.array([0, 1, 0, 2, 2, 2])
    n = len(layer)
    rng = np.random.default_rng(0)
    quat = Rotation.random(n, random_state=1).as_quat()[:, [3, 0, 1, 2]]
    scale = np.array([0.01, 0.02, 0.01, 0.015, 0.015, 0.015])
    volume = math.pi / 6 * scale ** 3
    return Pack(
        spec=PackSpec(), shapes=(), shape_id=np.zeros(n, int), scale=scale,
        position=rng.random((n, 3)) * 0.05, quaternion=quat, layer=layer, group=group,
        group_names=("a/g0", "a/g1", "b/g0"), density=np.full(n, 2650.0), volume=volume,
        area=math.pi * scale ** 2, sphericity=np.ones(n), equivalent_diameter=scale.copy(),
        mass=2650.0 * volume, active=np.array([1, 1, 1, 1, 1, 0], bool), cemented=np.zeros(n, bool),
        contacts=Contacts.empty(), container=ContainerGeometry("box", (0.05, 0.05, 0.1), 0.01, 0.5))


def test_columns_rows_and_names(tmp_path):
    pack = _pack()
    out = R.write_results_dat(pack, tmp_path / "Results.dat")
    lines = out.read_text().splitlines()
    assert lines[0] == ("Name PositionX PositionY PositionZ RotationEu1 RotationEu2 RotationEu3 "
                        "ScaleX ScaleY ScaleZ Mass Density Volume SurfaceArea")
    assert len(lines) == 1 + pack.n
    assert all(len(ln.split()) == 14 for ln in lines)
    names = [ln.split()[0] for ln in lines[1:]]
    # bed, then group in bed, then release order (Particula's order and identifiers)
    assert names == ["B1-G1-I1", "B1-G1-I2", "B1-G2-I1", "B2-G1-I1", "B2-G1-I2", "B2-G1-I3"]
    cols = R.read_results_dat(out)
    order = [0, 2, 1, 3, 4, 5]
    assert np.allclose(np.c_[cols["PositionX"], cols["PositionY"], cols["PositionZ"]], pack.position[order])
    assert np.allclose(cols["ScaleX"], pack.scale[order]) and np.allclose(cols["ScaleZ"], pack.scale[order])
    assert np.allclose(cols["Volume"], pack.volume[order]) and np.allclose(cols["Mass"], pack.mass[order])
    assert np.allclose(cols["Density"], 2650) and np.allclose(cols["SurfaceArea"], pack.area[order])
    q = R.quaternion_from_particula_euler(np.c_[cols["RotationEu1"], cols["RotationEu2"], cols["RotationEu3"]])
    assert np.allclose(np.abs(np.sum(q * pack.quaternion[order], axis=1)), 1, atol=1e-7)


def test_length_unit_and_extended(tmp_path):
    pack = _pack()
    out = R.write_results_dat(pack, tmp_path / "Results.dat", length_unit=0.01, extended=True)
    cols = R.read_results_dat(out)
    assert list(cols)[14:] == list(R.EXTENDED_COLUMNS)
    assert cols["ScaleX"][0] == pytest.approx(1.0)  # 1 cm grain = 1 Particula unit
    assert cols["Volume"][0] == pytest.approx(math.pi / 6)
    assert cols["Mass"][0] == pytest.approx(2650 * math.pi / 6)  # Density x Volume, as Particula writes
    assert cols["Active"].tolist() == [1, 1, 1, 1, 1, 0]
    with pytest.raises(ValueError, match="length_unit"):
        R.write_results_dat(pack, tmp_path / "x.dat", length_unit=0)


def test_euler_convention():
    # a turn of +30 deg about our vertical (counter-clockwise seen from above) is Unity's -30 deg about y
    q = Rotation.from_euler("z", 30, degrees=True).as_quat()[[3, 0, 1, 2]]
    assert R.particula_euler(q)[0] == pytest.approx([0, 0, 330])
    # about our x (Unity x, handedness flipped by the y/z swap)
    q = Rotation.from_euler("x", 20, degrees=True).as_quat()[[3, 0, 1, 2]]
    assert R.particula_euler(q)[0] == pytest.approx([340, 0, 0])
    # about our y = Unity z
    q = Rotation.from_euler("y", 10, degrees=True).as_quat()[[3, 0, 1, 2]]
    assert R.particula_euler(q)[0] == pytest.approx([0, 350, 0])
    qs = Rotation.random(50, random_state=3).as_quat()[:, [3, 0, 1, 2]]
    back = R.quaternion_from_particula_euler(R.particula_euler(qs))
    assert np.allclose(np.abs(np.sum(back * qs, axis=1)), 1, atol=1e-9)


def test_atomic_write_keeps_old_file_on_failure(tmp_path, monkeypatch):
    pack = _pack()
    target = tmp_path / "Results.dat"
    target.write_text("old contents\n")
    real_replace = _atomic.os.replace

    def boom(*args, **kwargs):
        raise KeyboardInterrupt("interrupted")

    monkeypatch.setattr(_atomic.os, "replace", boom)
    with pytest.raises(KeyboardInterrupt):
        R.write_results_dat(pack, target)
    assert target.read_text() == "old contents\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Results.dat"]  # no temporary left behind
    monkeypatch.setattr(_atomic.os, "replace", real_replace)
    R.write_results_dat(pack, target)
    assert target.read_text().startswith("Name ")


def test_interrupted_while_writing_leaves_no_file(tmp_path, monkeypatch):
    pack = _pack()
    calls = {"n": 0}
    real_fsync = _atomic.os.fsync

    def fail(fd):
        calls["n"] += 1
        raise OSError("disk full")

    monkeypatch.setattr(_atomic.os, "fsync", fail)
    with pytest.raises(OSError):
        R.write_results_dat(pack, tmp_path / "Results.dat")
    assert calls["n"] == 1 and list(tmp_path.iterdir()) == []
    monkeypatch.setattr(_atomic.os, "fsync", real_fsync)


def test_bad_pack_is_refused(tmp_path):
    pack = _pack()
    pack.position[2, 1] = np.nan
    with pytest.raises(ValueError, match="grain 2 is not finite"):
        R.write_results_dat(pack, tmp_path / "Results.dat")
    assert not (tmp_path / "Results.dat").exists()
