"""Size distributions: sampling against exact CDFs, moments, Particula tables, proportions."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from particula_mj.grains import distributions as D
from particula_mj.spec import SizeDistribution, SpecError
from particula_mj.examples import examples_dir

EXAMPLES = examples_dir()  # Particula's example files, shipped in particula_mj/assets/particula
PDFS = EXAMPLES / "PDFs"
N = 4000

CONTINUOUS = {
    "uniform": SizeDistribution(kind="uniform", low=0.004, high=0.012),
    "uniform_truncated": SizeDistribution(kind="uniform", low=0.004, high=0.012, min_diameter=0.005,
                                          max_diameter=0.009),
    "normal": SizeDistribution(kind="normal", mean=0.01, std=0.002),
    "normal_cut_at_zero": SizeDistribution(kind="normal", mean=0.002, std=0.004),
    "normal_far_tail": SizeDistribution(kind="normal", mean=0.01, std=0.001, min_diameter=0.0125),
    "lognormal": SizeDistribution(kind="lognormal", mean=0.01, std=0.005),
    "lognormal_truncated": SizeDistribution(kind="lognormal", mean=0.01, std=0.005, min_diameter=0.006,
                                            max_diameter=0.02),
    "phi": SizeDistribution(kind="phi", phi_mean=1.0, phi_std=0.5),
    "phi_truncated": SizeDistribution(kind="phi", phi_mean=-2.0, phi_std=1.0, max_diameter=0.006),
}


@pytest.mark.parametrize("name", sorted(CONTINUOUS))
def test_ks_against_exact_cdf(name):
    dist = CONTINUOUS[name]
    x = D.sample_diameters(dist, N, np.random.default_rng(12345))
    assert x.shape == (N,) and np.all(x > 0)
    result = stats.kstest(x, lambda v: D.cdf(dist, v))
    assert result.pvalue > 0.01, (name, result)


@pytest.mark.parametrize("name", sorted(CONTINUOUS))
def test_truncation_respected_and_moments_exact(name):
    dist = CONTINUOUS[name]
    x = D.sample_diameters(dist, 20000, np.random.default_rng(7))
    if dist.min_diameter is not None:
        assert x.min() >= dist.min_diameter
    if dist.max_diameter is not None:
        assert x.max() <= dist.max_diameter
    for k in (1, 3):
        mc = np.mean(x ** k)
        se = np.std(x ** k) / math.sqrt(len(x))
        assert abs(mc - D.moment(dist, k)) < 5 * se + 1e-12 * abs(mc), (name, k)


def test_lognormal_recovers_arithmetic_mean_and_std():
    dist = SizeDistribution(kind="lognormal", mean=0.01, std=0.004)
    x = D.sample_diameters(dist, 40000, np.random.default_rng(3))
    assert x.mean() == pytest.approx(0.01, rel=0.01)
    assert x.std() == pytest.approx(0.004, rel=0.03)
    mu, sigma = D.lognormal_parameters(0.01, 0.004)
    assert math.exp(mu + sigma ** 2 / 2) == pytest.approx(0.01)
    assert D.moment(dist, 2) - D.moment(dist, 1) ** 2 == pytest.approx(0.004 ** 2)


def test_phi_scale_definition():
    dist = SizeDistribution(kind="phi", phi_mean=2.0, phi_std=0.0)
    assert np.all(D.sample_diameters(dist, 5, np.random.default_rng(0)) == pytest.approx(0.25e-3))
    dist = SizeDistribution(kind="phi", phi_mean=0.0, phi_std=1.0)
    assert D.ppf(dist, 0.5) == pytest.approx(1e-3)  # median phi 0 -> 1 mm
    assert D.cdf(dist, 0.5e-3) == pytest.approx(1 - stats.norm.cdf(1.0))  # D <= 0.5 mm <=> phi >= 1


def test_constant_and_zero_spread():
    rng = np.random.default_rng(0)
    assert np.all(D.sample_diameters(SizeDistribution(kind="constant", diameter=0.02), 10, rng) == 0.02)
    assert np.all(D.sample_diameters(SizeDistribution(kind="normal", mean=0.02, std=0.0), 10, rng) == 0.02)
    assert D.cdf(SizeDistribution(kind="constant", diameter=0.02), [0.019, 0.02, 0.03]).tolist() == [0, 1, 1]
    assert D.sample_diameters(SizeDistribution(), 0, rng).shape == (0,)


def test_same_seed_same_sizes():
    dist = CONTINUOUS["lognormal"]
    a = D.sample_diameters(dist, 100, np.random.default_rng(5))
    b = D.sample_diameters(dist, 100, np.random.default_rng(5))
    assert np.array_equal(a, b)


def test_truncation_excluding_everything_is_an_error():
    with pytest.raises(SpecError, match="keeps a probability"):
        D.sample_diameters(SizeDistribution(kind="normal", mean=0.01, std=0.001, min_diameter=0.05), 3,
                           np.random.default_rng(0))
    with pytest.raises(SpecError, match="excludes"):
        D.sample_diameters(SizeDistribution(kind="constant", diameter=0.01, max_diameter=0.005), 3,
                           np.random.default_rng(0))


# -- Particula tables ----------------------------------------------------------------------------

def _table(name: str, **kw) -> SizeDistribution:
    return SizeDistribution(kind="table", path=str(PDFS / f"{name}.txt"), **kw)


def test_mono_table_is_monodisperse():
    x = D.sample_diameters(_table("Mono", multiplier=0.01), 500, np.random.default_rng(0))
    assert np.all(x == pytest.approx(0.01))


@pytest.mark.parametrize("name", ["Uniform", "Poly", "PDFLogNorm_mean_1_std_0.5"])
def test_table_frequencies_match_the_table(name):
    dist = _table(name, multiplier=0.01, offset=0.001)
    sizes, weights = D.read_pdf_table(PDFS / f"{name}.txt")
    x = D.sample_diameters(dist, N, np.random.default_rng(99))
    values, probs = D.table_support(dist)
    # every drawn diameter is a listed size x multiplier + offset with a weight > 0
    listed = sizes[weights > 0] * 0.01 + 0.001
    assert np.all(np.isin(np.round(x, 12), np.round(listed, 12)))
    counts = np.array([(np.isclose(x, v)).sum() for v in values])
    assert counts.sum() == N
    expected = probs * N
    big = expected >= 5  # chi-square on the well-populated cells, the rest pooled
    obs = np.append(counts[big], counts[~big].sum())
    exp = np.append(expected[big], expected[~big].sum())
    if exp[-1] == 0:
        obs, exp = obs[:-1], exp[:-1]
    assert stats.chisquare(obs, exp).pvalue > 0.01
    # the exact CDF is the cumulative table
    assert np.allclose(D.cdf(dist, values), np.cumsum(probs))
    assert D.moment(dist, 3) == pytest.approx(np.sum(probs * values ** 3))


def test_uniform_table_is_five_discrete_sizes():
    values, probs = D.table_support(_table("Uniform"))
    assert values.tolist() == pytest.approx([0.6, 0.7, 0.8, 0.9, 1.0])
    assert probs.tolist() == pytest.approx([0.2] * 5)


def test_table_ppf_follows_particula_cumulative_walk():
    dist = _table("Poly")  # 0.5: .4, 0.7: .2, 1.0: .3, 1.2: .1
    assert D.ppf(dist, [0.0, 0.39, 0.41, 0.61, 0.95, 1.0]).tolist() == pytest.approx([0.5, 0.5, 0.7, 1.0, 1.2, 1.2])


def test_table_truncation_and_offset():
    dist = _table("Poly", min_diameter=0.6, max_diameter=1.1)
    values, probs = D.table_support(dist)
    assert values.tolist() == pytest.approx([0.7, 1.0])
    assert probs.tolist() == pytest.approx([0.4, 0.6])
    with pytest.raises(SpecError, match="offset"):
        D.table_support(_table("Poly", offset=-0.6))


def test_read_pdf_table_blank_lines_and_errors(tmp_path):
    sizes, weights = D.read_pdf_table(PDFS / "Mono.txt")  # has a blank line
    assert sizes.tolist() == [0, 1, 2] and weights.tolist() == [0, 1, 0]
    with pytest.raises(SpecError, match="not found"):
        D.read_pdf_table(tmp_path / "missing.txt")
    bad = tmp_path / "bad.txt"
    bad.write_text("0.1,0\n0.2;0.5\n")
    with pytest.raises(SpecError, match="line 2"):
        D.read_pdf_table(bad)
    bad.write_text("0.1,1\n\n0.2,abc\n")
    with pytest.raises(SpecError, match="line 3"):
        D.read_pdf_table(bad)
    bad.write_text("0.1,1\n0.2,-0.5\n")
    with pytest.raises(SpecError, match="line 2: negative weight"):
        D.read_pdf_table(bad)
    bad.write_text("0.1,0\n0.2,0\n")
    with pytest.raises(SpecError, match="all weights are zero"):
        D.read_pdf_table(bad)
    ok = tmp_path / "ok.txt"
    ok.write_text("# comment\n--- header\n0.5, 1\r\n\n1.0 , 3\n")
    sizes, weights = D.read_pdf_table(ok)
    assert sizes.tolist() == [0.5, 1.0] and weights.tolist() == [1, 3]


def test_volume_weighted_table():
    w = D.number_weights_from_volume(np.array([0.0, 1.0, 2.0]), np.array([0.0, 0.5, 0.5]))
    assert w.tolist() == pytest.approx([0, 8 / 9, 1 / 9])
    dist = _table("Poly")
    object.__setattr__(dist, "table_weights", "volume")  # the attribute a future spec field would carry
    values, probs = D.table_support(dist)
    raw = np.array([0.4, 0.2, 0.3, 0.1]) / values ** 3
    assert probs == pytest.approx(raw / raw.sum())


# -- proportions --------------------------------------------------------------------------------

def test_split_counts_sums_exactly_and_stays_within_one():
    rng = np.random.default_rng(0)
    for _ in range(300):
        m = int(rng.integers(1, 8))
        p = rng.random(m) * (rng.random(m) > 0.2) + 1e-9
        total = int(rng.integers(0, 5000))
        counts = D.split_counts(total, p)
        assert sum(counts) == total and all(isinstance(c, int) for c in counts)
        quota = total * p / p.sum()
        assert np.all(np.abs(np.array(counts) - quota) < 1)


def test_split_counts_examples_and_errors():
    assert D.split_counts(200, [0.01, 0.99]) == [2, 198]
    assert D.split_counts(10, [1, 1, 1]) == [4, 3, 3]  # ties go to the earlier part
    assert D.split_counts(7, [0.5, 0.5]) == [4, 3]
    assert D.split_counts(0, [0.3, 0.7]) == [0, 0]
    with pytest.raises(SpecError):
        D.split_counts(10, [0, 0])
    with pytest.raises(SpecError):
        D.split_counts(10, [0.5, -0.1])
    with pytest.raises(SpecError):
        D.split_counts(-1, [1])


def test_volume_proportions_to_counts():
    # equal volume shares, grains of volume 1 and 8: eight times as many small grains
    assert D.number_fractions([0.5, 0.5], [1.0, 8.0]) == pytest.approx([8 / 9, 1 / 9])
    assert D.counts_from_volume_proportions(900, [0.5, 0.5], [1.0, 8.0]) == [800, 100]
    v_small = D.mean_volume(SizeDistribution(kind="constant", diameter=0.01))
    assert v_small == pytest.approx(math.pi / 6 * 1e-6)
    with pytest.raises(SpecError):
        D.number_fractions([1.0], [0.0])
