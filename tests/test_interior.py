"""Interior porosity at every size: the default band adapts to the pack and is reported; where
no interior exists the outputs say why in words; sweeps label their +- and stay numeric."""

import math

import numpy as np
import pytest

from particula_mj.analysis import analyze, lattice_pack, random_sphere_pack
from particula_mj.analysis.porosity import (AUTO_BAND_SHARE, DEFAULT_WALL_BAND, MIN_WALL_BAND, auto_wall_band,
                                            interior_region, porosity_report, top_surface)
from particula_mj.sim.batch import SweepTable, _number


@pytest.fixture(scope="module")
def small_pack():
    """200 spheres in a box 5.5 diameters wide (~7.7 high)."""
    return random_sphere_pack(200, diameter=1.0, width=5.5, solid_fraction=0.45, seed=3)


def test_auto_band_is_a_quarter_of_the_smaller_extent_within_bounds(small_pack):
    top = top_surface(small_pack)
    width = min(small_pack.container.size[:2])
    expected = min(DEFAULT_WALL_BAND, max(MIN_WALL_BAND, AUTO_BAND_SHARE * min(width, top)))
    band = auto_wall_band(small_pack, top)
    assert band == pytest.approx(expected, rel=1e-12)
    assert MIN_WALL_BAND <= band < DEFAULT_WALL_BAND       # a 200-grain pack is too small for 4 d
    region = interior_region(small_pack, top=top)
    # the interior keeps half the smaller extent
    assert region.upper[0] - region.lower[0] == pytest.approx(width - 2 * band, rel=1e-12)
    assert region.volume > 0
    # a pack 17 diameters wide and high gets the full 4 diameters
    assert auto_wall_band(lattice_pack("sc", 17)) == DEFAULT_WALL_BAND


def test_a_200_grain_pack_reports_interior_porosity_and_its_band(small_pack):
    rep = porosity_report(small_pack, voxels_per_diameter=6, n_offsets=2)
    assert rep["interior"] is not None and "interior_error" not in rep
    assert rep["wall_band_rule"] == "automatic"
    assert rep["wall_band"] == pytest.approx(auto_wall_band(small_pack), rel=1e-12)
    phi = rep["interior"]["mesh"]["porosity"]
    assert 0.3 < phi < 0.6                                  # a random sphere packing's interior


def test_no_interior_says_why_in_words():
    tiny = random_sphere_pack(12, diameter=1.0, width=1.8, solid_fraction=0.3, seed=1)   # < 2 d wide
    with pytest.raises(ValueError, match=r"^no interior region: the pack is .* wide and .* high"):
        interior_region(tiny)
    out = analyze(tiny, voxels_per_diameter=4, n_offsets=2)["porosity"]
    assert out["interior"] is None
    assert out["interior_error"].startswith("no interior region") and "smallest automatic band" in out["interior_error"]
    with pytest.raises(ValueError, match=r"no interior region: wall_band = 3"):
        interior_region(tiny, wall_band=3.0)


def test_sweep_table_labels_its_ci_and_keeps_numbers():
    raw = {"porosity_bulk": np.array([[0.40, 0.42, 0.41], [0.38, 0.39, 0.40]]),
           "porosity_interior": np.array([[np.nan] * 3, [0.37, 0.38, 0.36]]),
           "coordination_mean": np.array([[5.0, 5.2, 5.1], [5.5, 5.4, 5.6]])}
    note = "no interior region: the pack is 3 mean diameters wide and 4 high ..."
    table = SweepTable("layers.0.groups.0.shape.amplitude", (_number("0.2"), _number("1")), raw,
                       np.zeros((2, 3), int), {"interior_notes": [note] * 3 + [""] * 3, "wall_bands": [1.0] * 6})
    text = table.format()
    assert "95 % CI half-width" in text.splitlines()[0]
    assert "n/a" in text and "nan" not in text and f"interior porosity n/a: {note}" in text
    rows = table.to_rows()
    assert rows[0]["value"] == 0.2 and isinstance(rows[1]["value"], int)
    assert math.isnan(rows[0]["porosity_interior_mean"]) and isinstance(rows[0]["porosity_interior_mean"], float)
    half = 4.302652729911275 * np.std([0.37, 0.38, 0.36], ddof=1) / math.sqrt(3)   # t(0.975, 2)
    assert rows[1]["porosity_interior_ci95"] == pytest.approx(half, rel=1e-9)
    assert _number('"perlin"') == '"perlin"' and _number("true") == "true"


def test_the_default_pack_reports_an_interior_porosity(tmp_path):
    """The built-in default pack (300 Perlin grains) has an interior value, at the key path
    the README's Python snippet prints, and the run summary names the band."""
    import particula_mj as pmj
    from particula_mj.commands import _describe

    pack = pmj.build_pack(pmj.default_spec())
    por = analyze(pack, voxels_per_diameter=8, n_offsets=2)["porosity"]
    phi = por["interior"]["mesh"]["porosity"]            # README: ["porosity"]["interior"]["mesh"]["porosity"]
    assert isinstance(phi, float) and 0.3 < phi < 0.6
    assert MIN_WALL_BAND <= por["wall_band"] < DEFAULT_WALL_BAND
    text = _describe(pack)
    assert "interior n/a" not in text and "wall band" in text
