"""Analysis results as tables (pandas) and with their units.

:func:`~particula_mj.analysis.analyze` returns a nested plain dict. Here:

* :func:`unit` names the unit of any entry by its dotted path (``porosity.top`` -> ``m``);
* :func:`flatten` turns the scalars of the dict into ``{dotted path: value}``;
* :func:`to_dataframe` gives a pandas DataFrame: the scalars as one row (``table='summary'``),
  a profile (``'vertical'``, ``'wall'``, ``'radial'``, ``'rev'``), the coordination
  distribution (``'coordination'``) or the shape statistics per group (``'shapes'``); the
  units are in ``DataFrame.attrs['units']``;
* :func:`grain_table` is the per-grain table of a pack (one row per grain).

pandas is imported only when a DataFrame is asked for (``pip install particula-mj[tables]``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

_LENGTH = {"mean_diameter", "top", "voxel_size", "radius", "z", "distance", "r", "size", "lower", "upper", "centre",
           "z_range", "equivalent_diameter", "target_diameter", "diameter", "position"}
_VOLUME = {"solid_volume", "region_volume", "volume", "overlap_volume"}
_DIAMETERS = {"top_d", "z_d", "distance_d", "r_d", "size_d", "wall_band", "exclude_band", "width_over_diameter"}
_FRACTIONS = {"porosity", "uncertainty", "samples", "rattler_fraction", "fraction_above_mean", "volume_fraction",
              "sphericity", "anisotropy", "vertical"}


def unit(path: str) -> str:
    """Unit of the entry at dotted ``path`` of an :func:`analyze` result ('' for counts, names
    and dimensionless numbers; 'd' for mean grain diameters; '<f>' for the mean contact force)."""
    keys = path.split(".")
    last = keys[-1]
    if "mean_curvature" in keys:
        return "" if "mean_curvature_normalized" in keys else "1/m"
    if keys[0] == "coordination":
        return "d" if last == "exclude_band" else "-" if last == "rattler_fraction" else ""
    if keys[0] == "forces":
        return "N" if last == "mean_force" else "<f>" if last in ("std", "median", "max", "f") else ""
    if last in _DIAMETERS or last.endswith("_d"):
        return "d"
    if last in _VOLUME:
        return "m^3"
    if last in _LENGTH or any(k in ("equivalent_diameter", "target_diameter") for k in keys):
        return "" if last in ("uniformity", "n") else "m"
    if last in _FRACTIONS:
        return "-"
    if last == "voxels_per_diameter":
        return "per d"
    return ""


def flatten(results: dict, prefix: str = "") -> dict[str, Any]:
    """The scalar entries (numbers, strings, None) of a nested dict as ``{dotted path: value}``;
    lists are left out (see :func:`to_dataframe` for the profiles)."""
    out: dict[str, Any] = {}
    for key, value in results.items():
        path = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, path + "."))
        elif not isinstance(value, (list, tuple)):
            out[path] = value
    return out


PROFILES = {"vertical": "porosity.vertical", "wall": "porosity.wall", "radial": "porosity.radial",
            "rev": "porosity.rev", "coordination": "coordination.distribution"}


def _get(results: dict, path: str) -> Any:
    node: Any = results
    for key in path.split("."):
        node = node.get(key) if isinstance(node, dict) else None
    return node


def to_dataframe(results: dict, table: str = "summary"):
    """An :func:`analyze` result as a pandas DataFrame.

    Args:
        results: the dict from :func:`~particula_mj.analysis.analyze` or ``analyze_file``.
        table: 'summary' (one row of every scalar, columns are dotted paths), a profile
            ('vertical', 'wall', 'radial', 'rev'), 'coordination' (z, count) or 'shapes'
            (one row per group, flattened statistics).

    Returns:
        The DataFrame; ``df.attrs['units']`` maps each column to its unit (see :func:`unit`).
    """
    import pandas as pd

    if table == "summary":
        row = flatten(results)
        df = pd.DataFrame([row])
        df.attrs["units"] = {c: unit(c) for c in df.columns}
        return df
    if table == "shapes":
        rows = [flatten(g) for g in results.get("shapes", [])]
        df = pd.DataFrame(rows)
        df.attrs["units"] = {c: unit(f"shapes.{c}") for c in df.columns}
        return df
    if table not in PROFILES:
        raise ValueError(f"table = {table!r}: must be 'summary', 'shapes' or one of {', '.join(PROFILES)}")
    data = _get(results, PROFILES[table])
    if data is None:
        raise ValueError(f"table = {table!r}: these results have no {PROFILES[table]} (e.g. 'radial' needs a cylinder)")
    columns = {k: v for k, v in data.items() if isinstance(v, list) and (not v or not isinstance(v[0], list))}
    n = max((len(v) for v in columns.values()), default=0)
    df = pd.DataFrame({k: v for k, v in columns.items() if len(v) == n})
    df.attrs["units"] = {c: unit(f"{PROFILES[table]}.{c}") for c in df.columns}
    return df


def grain_table(pack, coordination: bool = True):
    """One row per grain: id, layer, group name, diameter [m], equivalent_diameter [m],
    volume [m^3], mass [kg], sphericity, x, y, z [m], active, cemented and (optionally) the
    number of grain neighbours in contact."""
    import pandas as pd

    names = np.asarray(pack.group_names, dtype=object)
    pos = np.asarray(pack.position, float)
    cols = {
        "grain_id": np.arange(pack.n), "layer": np.asarray(pack.layer), "group": names[np.asarray(pack.group)],
        "diameter": np.asarray(pack.scale, float), "equivalent_diameter": np.asarray(pack.equivalent_diameter, float),
        "volume": np.asarray(pack.volume, float), "mass": np.asarray(pack.mass, float),
        "sphericity": np.asarray(pack.sphericity, float), "x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2],
        "active": np.asarray(pack.active, bool), "cemented": np.asarray(pack.cemented, bool),
    }
    if coordination:
        from .contacts import contact_counts

        cols["coordination"] = contact_counts(pack)
    df = pd.DataFrame(cols)
    df.attrs["units"] = {c: {"diameter": "m", "equivalent_diameter": "m", "volume": "m^3", "mass": "kg", "x": "m",
                             "y": "m", "z": "m"}.get(c, "") for c in df.columns}
    return df


__all__ = ["unit", "flatten", "to_dataframe", "grain_table", "PROFILES"]
