"""Analysis of a built pack: porosity, coordination, forces, fabric, shape statistics.

:func:`analyze` gathers everything into one plain, JSON-serialisable dict;
:func:`analyze_file` does the same for a pack file (``particula-mj analyze pack.h5``).
The modules can be used one by one: :mod:`.porosity`, :mod:`.contacts`, :mod:`.stats`;
:mod:`.raster` is the geometry core shared with the voxel export, and :mod:`.synthetic`
builds sphere packs in code (lattices, random packings).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .contacts import (DEFAULT_EXCLUDE_BAND, coordination, fabric_tensor, force_statistics, geometric_contacts,
                       interior_grains)
from .porosity import (DEFAULT_MAX_BYTES, DEFAULT_OFFSETS, DEFAULT_VOXELS_PER_DIAMETER, DEFAULT_WALL_BAND,
                       MIN_WALL_BAND, PorosityResult, Region, auto_wall_band, container_region, interior_region,
                       mean_diameter, mesh_porosity, porosity_report, top_surface, voxel_porosity)
from .stats import shape_statistics
from .synthetic import LATTICES, lattice_pack, random_sphere_pack, sphere_pack


def _plain(obj):
    """Make ``obj`` JSON-ready: numpy scalars/arrays to Python, NaN/inf to None."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def analyze(pack, wall_band: float | None = None,
            voxels_per_diameter: float = DEFAULT_VOXELS_PER_DIAMETER, n_offsets: int = DEFAULT_OFFSETS,
            exclude_band: float = DEFAULT_EXCLUDE_BAND, contact_tolerance: float | None = None,
            seed: int = 0, max_bytes: float = DEFAULT_MAX_BYTES, per_grain: bool = False) -> dict:
    """Analyse a pack.

    Args:
        pack: a :class:`~particula_mj.pack.Pack`.
        wall_band: band excluded from the interior porosity region next to walls, floor and
            top surface, in mean diameters; None (default): adapted to the pack, 1-4
            diameters (:func:`~.porosity.auto_wall_band`; the band used is reported as
            ``porosity.wall_band``).
        voxels_per_diameter: voxel resolution of the porosity estimates.
        n_offsets: random voxel-grid offsets (the uncertainty comes from their scatter).
        exclude_band: band excluded from coordination statistics, mean diameters.
        contact_tolerance: gap for :func:`geometric_contacts` when the pack has no stored
            grain-grain contacts, m (default 1e-3 mean diameters).
        seed: seed of the voxel offsets.
        max_bytes: memory cap of one voxel grid, bytes.
        per_grain: keep the per-grain coordination list.

    Returns:
        Plain dict (JSON-serialisable; NaN written as None): 'n_grains', 'container'
        (kind, size, width_over_diameter = D/d), 'porosity' (see
        :func:`~.porosity.porosity_report`), 'coordination', 'forces', 'fabric', 'shapes'.
    """
    d = mean_diameter(pack)
    c = pack.container
    contacts = pack.contacts
    source = "pack"
    if len(contacts.between_grains()) == 0:
        contacts, source = geometric_contacts(pack, contact_tolerance), "geometric"
    por = porosity_report(pack, wall_band, voxels_per_diameter, n_offsets, seed, max_bytes=max_bytes)
    coord = coordination(pack, contacts, exclude_band, top=por["top"])
    coord["source"] = source
    if not per_grain:
        coord.pop("per_grain")
    inner = interior_grains(pack, contacts, exclude_band, por["top"])
    result = {
        "n_grains": int(pack.n),
        "n_active": int(np.asarray(pack.active, bool).sum()),
        "mean_diameter": d,
        "container": {"kind": c.kind, "size": list(c.size),
                      "width_over_diameter": min(c.size[:2]) / d},
        "porosity": por,
        "coordination": coord,
        "forces": force_statistics(pack, contacts),
        "fabric": {"all": fabric_tensor(pack, contacts), "interior": fabric_tensor(pack, contacts, inner)},
        "shapes": shape_statistics(pack),
        "contacts_source": source,
    }
    return _plain(result)


def analyze_file(path: str | Path, store: bool = False, **kwargs) -> dict:
    """:func:`analyze` the pack stored in an HDF5 file.

    Args:
        path: pack file written by :meth:`~particula_mj.pack.Pack.save`.
        store: also write the results into the file (its ``/analysis`` group, replacing
            earlier results; read back as ``Pack.load(path).analysis``).
        **kwargs: passed to :func:`analyze`.

    Raises:
        FileNotFoundError: no such file.
        ValueError: the file is not a particula_mj pack (``NotAPackError``), or a bad
            argument (e.g. a resolution above the memory cap).
    """
    from ..pack import Pack

    result = analyze(Pack.load(path), **kwargs)
    result["file"] = str(path)
    if store:
        from ..io.hdf5 import store_analysis

        store_analysis(path, result)
    return result


__all__ = [
    "analyze", "analyze_file", "Region", "PorosityResult", "mean_diameter", "top_surface", "container_region",
    "interior_region", "mesh_porosity", "voxel_porosity", "porosity_report", "geometric_contacts", "coordination",
    "interior_grains", "force_statistics", "fabric_tensor", "shape_statistics", "lattice_pack",
    "random_sphere_pack", "sphere_pack", "LATTICES", "DEFAULT_WALL_BAND", "MIN_WALL_BAND", "auto_wall_band", "DEFAULT_VOXELS_PER_DIAMETER",
    "DEFAULT_OFFSETS", "DEFAULT_EXCLUDE_BAND", "DEFAULT_MAX_BYTES",
]
