"""Grain-size distributions: sampling, exact CDFs and moments, Particula size tables, and
the rounding of proportions into grain counts.

Every function takes a :class:`~particula_mj.spec.SizeDistribution` and works in metres.
The kinds:

* ``constant``: every grain has ``diameter``.
* ``uniform``: D ~ U(``low``, ``high``).
* ``normal``: D ~ N(``mean``, ``std``) truncated to D > 0 (drawn by resampling).
* ``lognormal``: ln D ~ N(mu, sigma) with mu, sigma chosen so that the *diameter* has
  arithmetic mean ``mean`` and standard deviation ``std`` (:func:`lognormal_parameters`).
* ``phi``: Krumbein phi, phi ~ N(``phi_mean``, ``phi_std``) and D = 1 mm x 2^-phi.
* ``table``: a Particula PDF file of ``size,weight`` lines; D = size x ``multiplier`` +
  ``offset``. The listed sizes are **discrete values** drawn with probability proportional
  to their weight, as Particula samples them (its ``Distribution.GetValuefromCDF`` walks the
  cumulative weights and returns the first listed size whose cumulative weight reaches the
  uniform draw; the interpolating branch exists in its source but is never switched on).
  So ``Mono.txt`` (``0,0 / 1,1 / 2,0``) is exactly monodisperse and ``Uniform.txt`` is five
  equally likely sizes 0.6 ... 1.0, not a continuous uniform density.

``min_diameter`` / ``max_diameter`` truncate any kind: continuous kinds are renormalised on
the kept interval (drawn by resampling), discrete kinds keep the listed values inside
[min, max] and renormalise their weights.

A table file may carry a volume-weighted PDF (Particula's "Use Volume Proportion"): then
the number weights are weight / size^3 (:func:`number_weights_from_volume`). A
``SizeDistribution`` says so through an optional attribute ``table_weights`` = ``"volume"``
(not yet a field of the spec; absent means ``"number"``).

References:
    Krumbein, W. C. (1934), Size frequency distributions of sediments, J. Sediment. Petrol.
    Al Ibrahim, M. A., Kerimov, A., Mukerji, T., Mavko, G. (2019), Particula: A simulator
    tool for computational rock physics of granular media, Geophysics 84(3), F85-F95.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np
from scipy import special, stats

from ..spec import SizeDistribution, SpecError

MM = 1e-3
"""One millimetre in metres (the reference diameter of the phi scale)."""

_MIN_KEPT_MASS = 1e-9


# -- Particula size tables -------------------------------------------------------------------

def read_pdf_table(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a Particula size-PDF file.

    Each non-blank line is ``size,weight`` (two numbers separated by a comma; whitespace
    around them is ignored; two whitespace-separated numbers are accepted too). Blank lines
    and comment lines (starting with ``#``, or with ``-`` not followed by a number, as
    Particula skips) are skipped. Sizes are in the table's own unit (Particula: Unity units);
    weights need not be normalised.

    Args:
        path: the ``.txt`` file.

    Returns:
        ``(sizes, weights)``: two (m,) float arrays in file order, as written.

    Raises:
        SpecError: the file is missing or unreadable, a line is malformed (its number is
            given), a size or weight is negative or not finite, or all weights are zero.
    """
    path = Path(path)
    try:
        stat = path.stat()
    except OSError:
        raise SpecError("path", str(path), "size-PDF file not found") from None
    if not path.is_file():
        raise SpecError("path", str(path), "is not a file (a size-PDF table 'size,weight' per line)")
    sizes, weights = _read_table_cached(str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    return sizes.copy(), weights.copy()


@lru_cache(maxsize=64)
def _read_table_cached(path: str, _mtime_ns: int, _size: int) -> tuple[np.ndarray, np.ndarray]:
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError("path", path, f"cannot be read as text ({exc})") from None
    sizes: list[float] = []
    weights: list[float] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("-") and not (len(line) > 1 and (line[1].isdigit() or line[1] == ".")):
            continue
        parts = [p.strip() for p in line.split(",")] if "," in line else line.split()
        if len(parts) != 2:
            raise SpecError("path", path, f"line {lineno}: {raw.strip()!r} is not 'size,weight' "
                                          "(two numbers separated by a comma)")
        try:
            size, weight = float(parts[0]), float(parts[1])
        except ValueError:
            raise SpecError("path", path, f"line {lineno}: {raw.strip()!r} is not 'size,weight' "
                                          "(two numbers separated by a comma)") from None
        if not (math.isfinite(size) and math.isfinite(weight)):
            raise SpecError("path", path, f"line {lineno}: {raw.strip()!r}: size and weight must be finite")
        if size < 0:
            raise SpecError("path", path, f"line {lineno}: negative size {size:g} (sizes must be >= 0)")
        if weight < 0:
            raise SpecError("path", path, f"line {lineno}: negative weight {weight:g} (weights must be >= 0)")
        sizes.append(size)
        weights.append(weight)
    if not sizes:
        raise SpecError("path", path, "contains no 'size,weight' lines")
    w = np.asarray(weights, float)
    if not w.sum() > 0:
        raise SpecError("path", path, "all weights are zero (at least one size needs a weight > 0)")
    s = np.asarray(sizes, float)
    s.setflags(write=False)
    w.setflags(write=False)
    return s, w


def number_weights_from_volume(sizes: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Turn volume-fraction weights of a size table into number weights (w / size^3).

    Zero-size entries must have zero weight (they carry no volume).

    Args:
        sizes: (m,) sizes (any unit).
        weights: (m,) volume weights.

    Returns:
        (m,) number weights, normalised to sum 1.
    """
    sizes = np.asarray(sizes, float)
    weights = np.asarray(weights, float)
    if np.any((sizes <= 0) & (weights > 0)):
        raise SpecError("weights", weights.tolist(), "a size <= 0 cannot carry a volume weight > 0")
    out = np.zeros_like(weights)
    keep = weights > 0
    out[keep] = weights[keep] / sizes[keep] ** 3
    return out / out.sum()


def table_support(dist: SizeDistribution) -> tuple[np.ndarray, np.ndarray]:
    """The discrete diameters a ``table`` (or ``constant``) distribution takes.

    Applies ``multiplier`` and ``offset``, drops zero-weight entries, merges repeated
    sizes, truncates to [min_diameter, max_diameter] and normalises.

    Args:
        dist: a distribution of kind 'table' or 'constant'.

    Returns:
        ``(diameters, probabilities)``: (k,) ascending diameters, m, and (k,) probabilities
        summing to 1.
    """
    if dist.kind == "constant":
        values, probs = np.array([float(dist.diameter)]), np.array([1.0])
    elif dist.kind == "table":
        sizes, weights = read_pdf_table(dist.path)
        if getattr(dist, "table_weights", "number") == "volume":
            weights = number_weights_from_volume(sizes, weights)
        keep = weights > 0
        values = sizes[keep] * dist.multiplier + dist.offset
        probs = weights[keep]
        if np.any(values <= 0):
            bad = float(sizes[keep][values <= 0][0])
            raise SpecError("offset", dist.offset,
                            f"size {bad:g} of {dist.path} maps to diameter {bad * dist.multiplier + dist.offset:g} m; "
                            "every size with a weight > 0 must map to a diameter > 0")
        values, inverse = np.unique(values, return_inverse=True)
        probs = np.bincount(inverse, weights=probs, minlength=len(values))
    else:
        raise SpecError("kind", dist.kind, "table_support needs kind 'table' or 'constant'")
    lo, hi = _truncation(dist)
    inside = (values >= lo) & (values <= hi)
    if not inside.any():
        raise SpecError("min_diameter", dist.min_diameter,
                        f"truncation [{lo:g}, {hi:g}] m excludes every diameter of the distribution "
                        f"({values.min():g} ... {values.max():g} m)")
    values, probs = values[inside], probs[inside]
    return values, probs / probs.sum()


# -- continuous kinds ----------------------------------------------------------------------

def lognormal_parameters(mean: float, std: float) -> tuple[float, float]:
    """mu and sigma of ln D for a log-normal D with the given arithmetic mean and std.

    Args:
        mean: E[D] > 0.
        std: sqrt(Var[D]) >= 0.

    Returns:
        ``(mu, sigma)`` with sigma^2 = ln(1 + std^2 / mean^2), mu = ln(mean) - sigma^2 / 2.
    """
    if not (mean > 0 and std >= 0):
        raise SpecError("mean", mean, "log-normal needs mean > 0 and std >= 0")
    sigma2 = math.log1p((std / mean) ** 2)
    return math.log(mean) - sigma2 / 2, math.sqrt(sigma2)


def _truncation(dist: SizeDistribution) -> tuple[float, float]:
    lo = 0.0 if dist.min_diameter is None else float(dist.min_diameter)
    hi = math.inf if dist.max_diameter is None else float(dist.max_diameter)
    return lo, hi


def is_discrete(dist: SizeDistribution) -> bool:
    """True when the diameters take finitely many values (constant, table, zero spread)."""
    return (dist.kind in ("constant", "table")
            or (dist.kind in ("normal", "lognormal") and dist.std == 0)
            or (dist.kind == "phi" and dist.phi_std == 0))


def _degenerate_value(dist: SizeDistribution) -> float:
    if dist.kind in ("normal", "lognormal"):
        return float(dist.mean)
    if dist.kind == "phi":
        return MM * 2.0 ** (-dist.phi_mean)
    return float(dist.diameter)


def _discrete(dist: SizeDistribution) -> tuple[np.ndarray, np.ndarray]:
    if dist.kind == "table":
        return table_support(dist)
    value = _degenerate_value(dist)
    lo, hi = _truncation(dist)
    if not lo <= value <= hi:
        raise SpecError("min_diameter" if value < lo else "max_diameter",
                        dist.min_diameter if value < lo else dist.max_diameter,
                        f"truncation [{lo:g}, {hi:g}] m excludes the distribution's only diameter {value:g} m")
    return np.array([value]), np.array([1.0])


def _base(dist: SizeDistribution):
    """The untruncated continuous distribution of D (a frozen scipy distribution)."""
    if dist.kind == "uniform":
        return stats.uniform(loc=dist.low, scale=dist.high - dist.low)
    if dist.kind == "normal":
        return stats.norm(loc=dist.mean, scale=dist.std)
    if dist.kind == "lognormal":
        mu, sigma = lognormal_parameters(dist.mean, dist.std)
        return stats.lognorm(s=sigma, scale=math.exp(mu))
    if dist.kind == "phi":
        # D = 1 mm * 2^-phi  =>  ln D = ln(1 mm) - phi ln 2, normal in ln D
        return stats.lognorm(s=dist.phi_std * math.log(2.0), scale=MM * 2.0 ** (-dist.phi_mean))
    raise SpecError("kind", dist.kind, "not a continuous distribution kind")


def _kept_interval(dist: SizeDistribution) -> tuple[float, float, float, float]:
    """(lo, hi, F(lo), F(hi)) of the truncated support, D > 0 always."""
    base = _base(dist)
    lo, hi = _truncation(dist)
    f_lo, f_hi = float(base.cdf(lo)), float(base.cdf(hi))
    kept = f_hi - f_lo
    if not kept > _MIN_KEPT_MASS:
        raise SpecError("min_diameter" if dist.min_diameter is not None else "kind", dist.min_diameter,
                        f"the truncation to D in ({lo:g}, {hi:g}) m keeps a probability of only {kept:.3g} "
                        "of the distribution; widen it or move the distribution")
    return lo, hi, f_lo, f_hi


def _draw_base(dist: SizeDistribution, m: int, rng: np.random.Generator) -> np.ndarray:
    if dist.kind == "normal":
        return rng.normal(dist.mean, dist.std, m)
    if dist.kind == "lognormal":
        mu, sigma = lognormal_parameters(dist.mean, dist.std)
        return rng.lognormal(mu, sigma, m)
    if dist.kind == "phi":
        return MM * 2.0 ** (-rng.normal(dist.phi_mean, dist.phi_std, m))
    raise SpecError("kind", dist.kind, "not a resampled distribution kind")


# -- public API ----------------------------------------------------------------------------

def sample_diameters(dist: SizeDistribution, n: int, rng: np.random.Generator) -> np.ndarray:
    """Draw ``n`` target diameters.

    Every random choice comes from ``rng``; the same generator state gives the same sizes.

    Args:
        dist: the size distribution.
        n: number of grains (>= 0).
        rng: numpy random generator.

    Returns:
        (n,) float diameters, m, all > 0 and inside [min_diameter, max_diameter].

    Raises:
        SpecError: a table file problem, or a truncation that excludes (nearly) everything.
    """
    if not isinstance(n, (int, np.integer)) or n < 0:
        raise SpecError("n", n, "must be an integer >= 0")
    n = int(n)
    if is_discrete(dist):
        values, probs = _discrete(dist)
        if len(values) == 1:
            return np.full(n, values[0])
        return values[rng.choice(len(values), size=n, p=probs)]
    lo, hi, f_lo, f_hi = _kept_interval(dist)
    if dist.kind == "uniform":
        return rng.uniform(max(lo, dist.low), min(hi, dist.high), n)
    kept = f_hi - f_lo
    if kept < 0.05:
        # rejection would need > 20 draws a grain: inverse-transform the kept interval
        u = rng.random(n)
        return np.clip(_base(dist).ppf(f_lo + u * kept), max(lo, np.nextafter(0, 1)), hi)
    out = np.empty(n)
    filled = 0
    while filled < n:
        need = n - filled
        draw = _draw_base(dist, int(need / kept * 1.1) + 16, rng)
        draw = draw[(draw > lo) & (draw < hi) & (draw > 0)]
        take = min(need, len(draw))
        out[filled:filled + take] = draw[:take]
        filled += take
    return out


def cdf(dist: SizeDistribution, x: float | np.ndarray) -> np.ndarray:
    """Exact cumulative distribution function P(D <= x) of the (truncated) distribution.

    Args:
        dist: the size distribution.
        x: diameters, m (scalar or array).

    Returns:
        Array of the shape of ``x`` with values in [0, 1] (a step function for discrete
        kinds).
    """
    x = np.asarray(x, float)
    if is_discrete(dist):
        values, probs = _discrete(dist)
        cum = np.concatenate([[0.0], np.cumsum(probs)])
        cum[-1] = 1.0
        return cum[np.searchsorted(values, x, side="right")]
    lo, hi, f_lo, f_hi = _kept_interval(dist)
    base = _base(dist)
    return np.clip((base.cdf(np.clip(x, lo, hi)) - f_lo) / (f_hi - f_lo), 0.0, 1.0)


def ppf(dist: SizeDistribution, q: float | np.ndarray) -> np.ndarray:
    """Quantile function: the smallest diameter d with P(D <= d) >= q.

    For a table this is Particula's ``GetValuefromCDF`` (the first listed size whose
    cumulative weight reaches q); Particula's fining/coarsening-upward modes sweep q
    deterministically through (0, 1].

    Args:
        dist: the size distribution.
        q: probabilities in [0, 1].

    Returns:
        Diameters, m, of the shape of ``q``.
    """
    q = np.asarray(q, float)
    if np.any((q < 0) | (q > 1)) or np.any(~np.isfinite(q)):
        raise SpecError("q", q.tolist() if q.ndim else float(q), "probabilities must be in [0, 1]")
    if is_discrete(dist):
        values, probs = _discrete(dist)
        cum = np.cumsum(probs)
        cum[-1] = 1.0
        return values[np.minimum(np.searchsorted(cum, q, side="left"), len(values) - 1)]
    lo, hi, f_lo, f_hi = _kept_interval(dist)
    return np.clip(_base(dist).ppf(f_lo + q * (f_hi - f_lo)), lo, hi)


def moment(dist: SizeDistribution, k: float) -> float:
    """Raw moment E[D^k] of the (truncated) distribution, exact.

    Args:
        dist: the size distribution.
        k: order (e.g. 1 for the mean diameter, 3 for volumes).

    Returns:
        E[D^k] in m^k.
    """
    if is_discrete(dist):
        values, probs = _discrete(dist)
        return float(np.sum(probs * values ** k))
    lo, hi, f_lo, f_hi = _kept_interval(dist)
    if dist.kind == "uniform":
        a, b = max(lo, dist.low), min(hi, dist.high)
        if k == -1:
            return math.log(b / a) / (b - a)
        return (b ** (k + 1) - a ** (k + 1)) / ((k + 1) * (b - a))
    if dist.kind in ("lognormal", "phi"):
        if dist.kind == "lognormal":
            mu, sigma = lognormal_parameters(dist.mean, dist.std)
        else:
            mu, sigma = math.log(MM) - dist.phi_mean * math.log(2.0), dist.phi_std * math.log(2.0)
        # E[D^k 1{lo<D<hi}] = exp(k mu + k^2 sigma^2 / 2) [Phi(b - k sigma) - Phi(a - k sigma)]
        a = -math.inf if lo <= 0 else (math.log(lo) - mu) / sigma
        b = math.inf if math.isinf(hi) else (math.log(hi) - mu) / sigma
        part = special.ndtr(b - k * sigma) - special.ndtr(a - k * sigma)
        return float(math.exp(k * mu + (k * sigma) ** 2 / 2) * part / (f_hi - f_lo))
    # normal truncated to (lo, hi), lo >= 0
    a, b = (lo - dist.mean) / dist.std, (hi - dist.mean) / dist.std
    return float(stats.truncnorm(a, b, loc=dist.mean, scale=dist.std).moment(k))


def mean_diameter(dist: SizeDistribution) -> float:
    """E[D], m."""
    return moment(dist, 1)


def mean_volume(dist: SizeDistribution, volume_factor: float = math.pi / 6) -> float:
    """Expected grain volume, m^3: ``volume_factor`` x E[D^3].

    Args:
        dist: the size distribution.
        volume_factor: grain volume / D^3 of the unit shape; pi/6 (default) for spheres and
            for any shape sized by equal volume ('volume' sizing).
    """
    return float(volume_factor) * moment(dist, 3)


# -- proportions -----------------------------------------------------------------------------

def split_counts(total: int, proportions: Sequence[float] | np.ndarray) -> list[int]:
    """Split ``total`` items by ``proportions`` with largest-remainder rounding.

    Each part gets the floor of its quota ``total * p / sum(p)``; the items left over go to
    the largest fractional remainders (ties to the earlier part). The counts sum exactly to
    ``total`` and each differs from its quota by less than 1.

    Args:
        total: integer >= 0.
        proportions: (m,) weights >= 0, not all zero (need not sum to 1).

    Returns:
        m integer counts summing to ``total``.
    """
    if isinstance(total, bool) or not isinstance(total, (int, np.integer)) or total < 0:
        raise SpecError("total", total, "must be an integer >= 0")
    p = np.asarray(proportions, float).ravel()
    if p.size == 0:
        raise SpecError("proportions", [], "needs at least one proportion")
    if np.any(~np.isfinite(p)) or np.any(p < 0):
        raise SpecError("proportions", p.tolist(), "must be finite numbers >= 0")
    if not p.sum() > 0:
        raise SpecError("proportions", p.tolist(), "at least one proportion must be > 0")
    quota = int(total) * p / p.sum()
    counts = np.floor(quota).astype(np.int64)
    left = int(total) - int(counts.sum())
    if left > 0:  # 0 <= left < m, since sum(floor(quota)) <= sum(quota) = total
        order = np.argsort(-(quota - counts), kind="stable")
        counts[order[:left]] += 1
    return [int(c) for c in counts]


def number_fractions(volume_proportions: Sequence[float] | np.ndarray,
                     mean_volumes: Sequence[float] | np.ndarray) -> np.ndarray:
    """Turn proportions by volume into proportions by number: p_i / V_i, normalised.

    Args:
        volume_proportions: (m,) shares of the total grain volume, >= 0.
        mean_volumes: (m,) expected volume of one grain of each part, m^3, > 0
            (e.g. :func:`mean_volume`).

    Returns:
        (m,) number fractions summing to 1.
    """
    p = np.asarray(volume_proportions, float).ravel()
    v = np.asarray(mean_volumes, float).ravel()
    if p.shape != v.shape:
        raise SpecError("mean_volumes", v.tolist(), f"needs one volume per proportion ({p.size})")
    if np.any(~np.isfinite(v)) or np.any(v <= 0):
        raise SpecError("mean_volumes", v.tolist(), "must be finite volumes > 0 (m^3)")
    if np.any(~np.isfinite(p)) or np.any(p < 0) or not p.sum() > 0:
        raise SpecError("volume_proportions", p.tolist(), "must be numbers >= 0, not all zero")
    w = p / v
    return w / w.sum()


def counts_from_volume_proportions(total: int, volume_proportions: Sequence[float] | np.ndarray,
                                   mean_volumes: Sequence[float] | np.ndarray) -> list[int]:
    """Grain counts whose expected volumes follow ``volume_proportions``.

    Args:
        total: total number of grains.
        volume_proportions: (m,) shares of the total grain volume.
        mean_volumes: (m,) expected volume of one grain of each part, m^3.

    Returns:
        m counts summing to ``total`` (largest-remainder rounding of the number fractions).
    """
    return split_counts(total, number_fractions(volume_proportions, mean_volumes))


__all__ = [
    "MM", "read_pdf_table", "number_weights_from_volume", "table_support", "lognormal_parameters",
    "is_discrete", "sample_diameters", "cdf", "ppf", "moment", "mean_diameter", "mean_volume",
    "split_counts", "number_fractions", "counts_from_volume_proportions",
]
