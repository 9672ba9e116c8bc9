"""Analysis results as pandas tables, with units."""

import math

import numpy as np
import pytest

from particula_mj.analysis import analyze
from particula_mj.analysis.synthetic import lattice_pack
from particula_mj.analysis.tables import flatten, grain_table, to_dataframe, unit


@pytest.fixture(scope="module")
def lattice():
    pack = lattice_pack("sc", 4, diameter=0.01)
    return pack, analyze(pack, wall_band=1.0, voxels_per_diameter=8, n_offsets=2)


def test_summary_row_and_units(lattice):
    _, results = lattice
    df = to_dataframe(results)
    assert len(df) == 1
    row = df.iloc[0]
    assert row["porosity.bulk.mesh.porosity"] == results["porosity"]["bulk"]["mesh"]["porosity"]
    assert row["n_grains"] == results["n_grains"]
    assert set(df.columns) == set(flatten(results))
    units = df.attrs["units"]
    assert units["porosity.top"] == "m" and units["mean_diameter"] == "m" and units["porosity.voxel_size"] == "m"
    assert units["porosity.bulk.mesh.porosity"] == "-" and units["porosity.wall_band"] == "d"
    assert units["porosity.bulk.mesh.region_volume"] == "m^3" and units["coordination.n_grains"] == ""


def test_profiles_and_shapes(lattice):
    _, results = lattice
    vertical = to_dataframe(results, "vertical")
    assert list(vertical.columns) == ["z", "z_d", "porosity"]
    np.testing.assert_allclose(vertical["z_d"] * results["mean_diameter"], vertical["z"])
    assert vertical.attrs["units"] == {"z": "m", "z_d": "d", "porosity": "-"}
    coord = to_dataframe(results, "coordination")
    assert coord.attrs["units"] == {"z": "", "count": ""}
    assert coord["count"].sum() == results["coordination"]["n_grains"]
    shapes = to_dataframe(results, "shapes")
    assert shapes["group"].iloc[0] == "all" and shapes.attrs["units"]["equivalent_diameter.mean"] == "m"
    with pytest.raises(ValueError, match="radial"):
        to_dataframe(results, "radial")  # a box has no radial profile
    with pytest.raises(ValueError, match="must be"):
        to_dataframe(results, "nonsense")


def test_grain_table_of_a_lattice(lattice):
    pack, _ = lattice
    df = grain_table(pack)
    assert len(df) == pack.n == 125
    np.testing.assert_allclose(df["volume"], math.pi / 6 * 0.01 ** 3, rtol=1e-12)  # analytic sphere volumes
    # 5 x 5 x 5 simple cubic sites: the 27 inner ones touch 6 neighbours, corners 3
    assert (df["coordination"] == 6).sum() == 27 and (df["coordination"] == 3).sum() == 8
    assert df.attrs["units"]["x"] == "m" and df["group"].iloc[0] == pack.group_names[0]


def test_units_by_path():
    assert unit("forces.mean_force") == "N" and unit("forces.median") == "<f>"
    assert unit("shapes.mean_curvature.mean") == "1/m" and unit("shapes.mean_curvature_normalized.mean") == ""
    assert unit("container.size") == "m" and unit("container.width_over_diameter") == "d"


def test_analyze_text_output_has_units(lattice, tmp_path, capsys):
    from particula_mj.cli import main

    pack, _ = lattice
    pack.save(tmp_path / "lattice.h5")
    assert main(["analyze", str(tmp_path / "lattice.h5"), "--wall-band", "1", "--voxels-per-diameter", "8"]) == 0
    lines = [line.strip() for line in capsys.readouterr().out.splitlines()]
    assert "mean_diameter: 0.01 m" in lines
    assert any(line.startswith("top: ") and line.endswith(" m") for line in lines)
    assert "wall_band: 1 d" in lines and "voxels_per_diameter: 8 per d" in lines
    assert any(line.startswith("region_volume: ") and line.endswith(" m^3") for line in lines)
    assert not any("None" in line for line in lines)
