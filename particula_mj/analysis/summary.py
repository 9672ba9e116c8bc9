"""One pack's figures that realizations and sweeps aggregate: :class:`Summary`, :func:`summarize`."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .contacts import coordination
from .porosity import auto_wall_band, container_region, interior_region, mesh_porosity, top_surface


@dataclass(frozen=True)
class Summary:
    """The figures of one pack that sweeps aggregate.

    Attributes:
        seed: the realization's seed.
        n_grains: grains in the pack.
        porosity_bulk: whole container up to the top surface (mesh estimate).
        porosity_interior: interior region (NaN when the pack is too small for the band).
        coordination_mean: mean coordination number of interior grains.
        max_penetration_over_d: deepest contact / smallest diameter.
        wall_time: s to build the pack.
        path: where the pack was written, or ''.
        wall_band: interior band used, mean diameters.
        interior_note: why ``porosity_interior`` is NaN ('' when it is not).
    """

    seed: int
    n_grains: int
    porosity_bulk: float
    porosity_interior: float
    coordination_mean: float
    max_penetration_over_d: float
    wall_time: float
    path: str = ""
    wall_band: float = math.nan
    interior_note: str = ""


def summarize(pack, wall_time: float, wall_band: float | None = None, path: str = "") -> Summary:
    """Porosity (bulk, interior), coordination and penetration of one pack.

    ``wall_band`` (mean diameters; None: adapted to the pack, :func:`.porosity.auto_wall_band`)
    bounds the interior porosity region; coordination counts grains farther than
    min(band, 1) diameters from walls and top. The interior porosity is NaN, with the reason
    in ``interior_note``, where the pack has no such interior."""
    top = top_surface(pack)
    bulk = mesh_porosity(pack, container_region(pack, top)).porosity
    band = auto_wall_band(pack, top) if wall_band is None else float(wall_band)
    note = ""
    try:
        interior = mesh_porosity(pack, interior_region(pack, wall_band, top)).porosity
    except ValueError as exc:
        interior, note = math.nan, str(exc)
    coord = coordination(pack, exclude_band=min(band, 1.0), top=top)["mean"]
    pen = pack.provenance.get("max_penetration", math.nan) / float(pack.scale.min())
    return Summary(int(pack.spec.seed), int(pack.n), float(bulk), float(interior), float(coord), float(pen),
                   float(wall_time), path, band, note)


__all__ = ["Summary", "summarize"]
