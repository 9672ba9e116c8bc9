"""Shape and size statistics of a pack, per grain group; confidence intervals of means.

Sizes are volume-equivalent diameters (``pack.equivalent_diameter``) and target diameters
(``pack.scale``). Percentiles d10 / d50 / d90 are given by number and by volume (mass, for
equal densities: the sieve convention). Sphericity is Wadell's (``pack.sphericity``). Mean
curvature is the area-weighted mean of the discrete vertex mean curvature of each distinct
unit shape's full-resolution mesh (:func:`particula_mj.grains.metrics.grain_metrics`),
scaled by 1/size for each grain: in 1/m, and normalised by the equivalent radius (1 for a
sphere).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np


class Interval(NamedTuple):
    """Mean of a sample with its confidence half-width (``mean +- half_width``)."""

    mean: float
    half_width: float
    std: float
    """Sample standard deviation (ddof 1)."""
    n: int
    """Finite values used."""


def t_half_width(std: float, n: int, level: float = 0.95) -> float:
    """Half-width of the two-sided Student-t confidence interval of a mean: ``t(1 - (1 - level)/2,
    n - 1) * std / sqrt(n)`` (NaN for n < 2)."""
    from scipy.stats import t

    if n < 2 or not math.isfinite(std):
        return math.nan
    return float(t.ppf(0.5 + level / 2, n - 1) * std / math.sqrt(n))


def mean_confidence_interval(values, level: float = 0.95) -> Interval:
    """Mean of the finite ``values`` (n,) and its Student-t confidence half-width at ``level``
    (independent samples of a normal distribution: the interval covers the true mean with
    probability ``level``; tested by coverage in tests/test_validation.py)."""
    x = np.asarray(values, float).ravel()
    x = x[np.isfinite(x)]
    n = len(x)
    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0)
    std = float(x.std(ddof=1)) if n > 1 else math.nan
    return Interval(float(x.mean()), t_half_width(std, n, level), std, n)


def weighted_percentiles(values, q=(10, 50, 90), weights=None) -> list[float]:
    """Percentiles of ``values`` (n,), optionally weighted (n,) (linear interpolation of the
    weighted empirical distribution at bin midpoints)."""
    v = np.asarray(values, float)
    if len(v) == 0:
        return [math.nan] * len(q)
    if weights is None:
        return [float(x) for x in np.percentile(v, q)]
    w = np.asarray(weights, float)
    order = np.argsort(v)
    v, w = v[order], w[order]
    cdf = (np.cumsum(w) - 0.5 * w) / w.sum()
    return [float(x) for x in np.interp(np.asarray(q) / 100.0, cdf, v)]


def _summary(x) -> dict:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return {"mean": math.nan, "std": math.nan, "min": math.nan, "max": math.nan}
    return {"mean": float(x.mean()), "std": float(x.std()), "min": float(x.min()), "max": float(x.max())}


def _size_stats(d, vol) -> dict:
    out = _summary(d)
    for tag, w in (("", None), ("_by_volume", vol)):
        p = weighted_percentiles(d, (10, 50, 90), w)
        out.update({f"d10{tag}": p[0], f"d50{tag}": p[1], f"d90{tag}": p[2]})
    out["uniformity"] = out["d90"] / out["d10"] if out["d10"] > 0 else math.nan
    return out


def _unit_curvatures(pack, shape_ids) -> dict[int, float]:
    """Area-weighted mean curvature of each unit shape (target diameter 1 m), 1/m."""
    try:
        from ..grains.metrics import grain_metrics
    except ImportError:
        return {}
    out = {}
    for k in shape_ids:
        try:
            out[int(k)] = float(grain_metrics(pack.shapes[int(k)]).mean_curvature)
        except Exception:  # a degenerate mesh must not break the whole report  # noqa: BLE001
            out[int(k)] = math.nan
    return out


def shape_statistics(pack, include_inactive: bool = False) -> list[dict]:
    """Statistics per grain group (and one entry 'all').

    Args:
        pack: the pack.
        include_inactive: include grains of disappeared layers.

    Returns:
        list of dicts: 'group' (name, or 'all'), 'n', 'kinds' (shape kinds present),
        'equivalent_diameter' and 'target_diameter' ({mean, std, min, max, d10, d50, d90,
        d10/50/90_by_volume, uniformity d90/d10}, m), 'sphericity' ({mean, std, min, max}),
        'mean_curvature' (1/m) and 'mean_curvature_normalized' ({mean, std, min, max}),
        'volume_fraction' (share of the grains' volume).
    """
    use = np.ones(pack.n, bool) if include_inactive else np.asarray(pack.active, bool)
    sid = np.asarray(pack.shape_id, int)
    curv_unit = _unit_curvatures(pack, np.unique(sid[use]))
    scale = np.asarray(pack.scale, float)
    deq = np.asarray(pack.equivalent_diameter, float)
    vol = np.asarray(pack.volume, float)
    h = np.array([curv_unit.get(int(k), math.nan) for k in sid]) / scale
    total = vol[use].sum()
    groups = [("all", use)]
    names = pack.group_names
    for g in np.unique(np.asarray(pack.group)[use]):
        name = names[g] if 0 <= g < len(names) else str(g)
        groups.append((name, use & (np.asarray(pack.group) == g)))
    out = []
    for name, m in groups:
        out.append({
            "group": name,
            "n": int(m.sum()),
            "kinds": sorted({pack.shapes[k].kind for k in np.unique(sid[m])}),
            "volume_fraction": float(vol[m].sum() / total) if total > 0 else math.nan,
            "equivalent_diameter": _size_stats(deq[m], vol[m]),
            "target_diameter": _size_stats(scale[m], vol[m]),
            "sphericity": _summary(np.asarray(pack.sphericity, float)[m]),
            "mean_curvature": _summary(h[m]),
            "mean_curvature_normalized": _summary(h[m] * deq[m] / 2),
        })
    return out


__all__ = ["Interval", "t_half_width", "mean_confidence_interval", "weighted_percentiles", "shape_statistics"]
