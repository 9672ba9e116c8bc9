"""Voxel images of a pack: pore/solid array and grain-label array, saved as .npy, HDF5 or TIFF.

Conventions (also written into every file's metadata):

* **region**: by default the image covers the pack: the container's inside from the floor
  to the pack's top surface (``region='pack'``); ``'container'`` takes the container up to
  its height, ``'interior'`` the interior region of the porosity analysis (wall band adapted
  to the pack), ``'grains'`` the container up to the highest grain top.
* **pore image**: boolean, ``True`` = pore, ``False`` = solid (PoreSpy's convention). Voxels
  outside a cylindrical region (inside its bounding box) are solid, as the wall would be.
* **mask** (cylindrical regions): boolean, ``True`` = inside the region. Porosity is the pore
  fraction inside the mask, ``pore[mask].mean()`` (a box's mask is every voxel); that is the
  sidecar's ``porosity``. ``porespy.metrics.porosity(pore)`` counts the voxels outside the wall
  as solid and so reads lower in a cylinder.
* **label image**: int32, ``0`` = pore, ``k >= 1`` = grain index ``k - 1`` (the row in the
  pack's grain table), ``-1`` = outside the region (cylinders). Where two grains overlap
  the higher grain index wins.
* **axes**: arrays are indexed ``[ix, iy, iz]`` (x, y, z) in memory, ``.npy`` and HDF5;
  TIFF stacks are written ``[iz, iy, ix]`` (one page per horizontal slice, bottom first, as
  ImageJ/Fiji and most viewers expect) and :func:`load_voxels` turns them back.
* **geometry**: voxel ``(i, j, k)`` is the cube of edge ``voxel_size`` (m) whose lower
  corner is ``origin + (i, j, k) * voxel_size``; it is solid iff its centre lies inside a
  grain as MuJoCo collided it (see :mod:`particula_mj.analysis.raster`).
* **files**: ``pack.npy`` (or ``.tif``) holds the pore image, ``pack.labels.npy`` the labels,
  ``pack.mask.npy`` the mask; each file has its own sidecar ``<file>.json`` (``pack.npy.json``,
  ...) with the voxel size, origin, conventions, porosity and the names of its siblings.
  TIFF stacks carry the voxel size too: the pore and mask stacks are ImageJ hyperstacks
  (``spacing`` and X/Y resolution in micrometres), the int32 label stack has the X/Y
  resolution in pixels per centimetre.

Each grain is rasterised only inside its bounding box, so memory is the output arrays
(1 byte per voxel, + 4 with labels) and nothing per grain over the whole domain; a grid
that would need more than ``max_bytes`` raises a ValueError naming the resolution.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._atomic import atomic_path, write_text
from ..analysis.porosity import DEFAULT_MAX_BYTES, mean_diameter, top_surface
from ..analysis.raster import Grid, check_memory, pack_solids, rasterize

PORE_CONVENTION = "True (1) = pore, False (0) = solid (PoreSpy convention)"
LABEL_CONVENTION = "0 = pore, k >= 1 = grain index k - 1, -1 = outside the region (cylinder)"
MASK_CONVENTION = "True (1) = inside the imaged region; porosity = pore fraction inside the mask"
REGIONS = ("pack", "container", "interior", "grains")
"""What the default box of an image covers (see the module docstring)."""
FORMATS = {".npy": "npy", ".h5": "hdf5", ".hdf5": "hdf5", ".tif": "tiff", ".tiff": "tiff"}


@dataclass(frozen=True, eq=False)
class VoxelImage:
    """A voxel image of a pack.

    Attributes:
        pore: (nx, ny, nz) bool, True = pore.
        labels: (nx, ny, nz) int32 grain labels (see module docstring) or None.
        voxel_size: voxel edge, m.
        origin: (3,) lower corner of voxel (0, 0, 0), m.
        meta: extra metadata (mean diameter, voxels per diameter, offset, region, ...).
        mask: (nx, ny, nz) bool, True inside a cylindrical region; None: every voxel.
    """

    pore: np.ndarray
    labels: np.ndarray | None
    voxel_size: float
    origin: tuple[float, float, float]
    meta: dict
    mask: np.ndarray | None = None

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(self.pore.shape)

    @property
    def porosity(self) -> float:
        """Pore fraction of the voxels inside the mask (every voxel without one)."""
        if self.mask is not None:
            return float(np.count_nonzero(self.pore & self.mask) / max(np.count_nonzero(self.mask), 1))
        return float(np.count_nonzero(self.pore) / self.pore.size)

    def grain_voxel_counts(self, n: int | None = None) -> np.ndarray:
        """(n,) voxels per grain index, from the label image (needs labels)."""
        if self.labels is None:
            raise ValueError("this VoxelImage has no label image (voxelize with labels=True)")
        lab = self.labels[self.labels > 0].ravel()
        counts = np.bincount(lab - 1, minlength=n or 0)
        return counts if n is None else counts[:n]

    def metadata(self) -> dict:
        return {
            "voxel_size": self.voxel_size, "units": "m", "origin": list(self.origin),
            "shape": list(self.shape), "pore_convention": PORE_CONVENTION,
            "label_convention": LABEL_CONVENTION, "mask_convention": MASK_CONVENTION,
            "porosity": self.porosity, **self.meta,
        }


def _resolution(pack, voxels_per_diameter, voxel_size) -> tuple[float, float, float]:
    d = mean_diameter(pack)
    if voxels_per_diameter is not None and voxel_size is not None:
        raise ValueError("give either voxels_per_diameter or voxel_size, not both")
    if voxel_size is None:
        vpd = 20.0 if voxels_per_diameter is None else float(voxels_per_diameter)
        if not vpd > 0:
            raise ValueError(f"voxels_per_diameter = {voxels_per_diameter!r}: must be > 0")
        return d / vpd, vpd, d
    h = float(voxel_size)
    if not h > 0:
        raise ValueError(f"voxel_size = {voxel_size!r}: must be > 0 (m)")
    return h, d / h, d


def image_region(pack, solids, region: str):
    """The :class:`~particula_mj.analysis.porosity.Region` an image covers by default."""
    from ..analysis.porosity import container_region, interior_region

    c = pack.container
    if region == "pack":
        return container_region(pack, top_surface(pack))
    if region == "interior":
        return interior_region(pack)
    if region in ("container", "grains"):
        top = c.size[2] if region == "container" else (float(solids.upper[:, 2].max()) if solids.n else c.size[2])
        return container_region(pack, top)
    raise ValueError(f"region = {region!r}: must be one of {', '.join(map(repr, REGIONS))}")


def voxelize(pack, voxels_per_diameter: float | None = None, voxel_size: float | None = None, *,
             bounds=None, region: str = "pack", labels: bool = True, offset=None, seed: int | None = None,
             include_inactive: bool = False, max_bytes: float = DEFAULT_MAX_BYTES) -> VoxelImage:
    """Rasterise a pack into a pore image (and a label image).

    Args:
        pack: the pack.
        voxels_per_diameter: voxels per mean (volume-equivalent) diameter (default 20).
        voxel_size: voxel edge in m instead.
        bounds: ``(lower, upper)`` corners of an imaged box, m (overrides ``region``).
        region: what the image covers: 'pack' (default: the container's inside from the
            floor to the pack's top surface), 'container' (up to the container's height),
            'interior' (the porosity analysis's interior region) or 'grains' (up to the
            highest grain top). A cylindrical region gets a mask of its inside.
        labels: also build the label image (4 more bytes per voxel).
        offset: (3,) fractions in [0, 1) placing the first voxel centre at
            ``lower + offset * voxel_size``; default 0.5 (voxels tile the box); 'random'
            draws it (unbiased volume counts, for bias checks over several images).
        seed: seed for ``offset='random'``.
        include_inactive: also rasterise grains of disappeared layers.
        max_bytes: memory cap for the output arrays, bytes.

    Returns:
        The :class:`VoxelImage`.

    Raises:
        ValueError: bad arguments, or the grid needs more memory than ``max_bytes``.
    """
    h, vpd, d = _resolution(pack, voxels_per_diameter, voxel_size)
    solids = pack_solids(pack, include_inactive=include_inactive)
    reg = None
    if bounds is None:
        reg = image_region(pack, solids, region)
        lower, upper = np.asarray(reg.lower, float), np.asarray(reg.upper, float)
    else:
        lower, upper = (np.asarray(b, float) for b in bounds)
        if lower.shape != (3,) or upper.shape != (3,) or not (upper > lower).all():
            raise ValueError(f"bounds = {bounds!r}: need (lower, upper) corners with upper > lower")
    if isinstance(offset, str):
        if offset != "random":
            raise ValueError(f"offset = {offset!r}: must be 'random', None or three fractions in [0, 1)")
        off = np.random.default_rng(seed).random(3)
    else:
        off = np.full(3, 0.5) if offset is None else np.broadcast_to(np.asarray(offset, float), (3,))
        if ((off < 0) | (off >= 1)).any():
            raise ValueError(f"offset = {offset!r}: fractions must lie in [0, 1)")
    grid = Grid.covering(lower, upper, h, off)
    check_memory(grid, 1 + (4 if labels else 0), max_bytes, "voxel image", vpd)
    if labels:
        lab = np.zeros(grid.shape, np.int32)
        rasterize(solids, grid, labels=lab)
        pore = lab == 0
    else:
        lab = None
        pore = np.zeros(grid.shape, bool)
        rasterize(solids, grid, solid=pore)
        np.logical_not(pore, out=pore)
    mask = None
    if reg is not None and reg.kind == "cylinder":
        ax, ay = reg.axis
        x, y = grid.centres(0) - ax, grid.centres(1) - ay
        inside = x[:, None] ** 2 + y[None, :] ** 2 <= reg.radius ** 2
        mask = np.broadcast_to(inside[:, :, None], grid.shape).copy()
        pore[~inside] = False
        if lab is not None:
            lab[~inside] = -1
    meta = {"mean_diameter": d, "voxels_per_diameter": vpd, "offset": [float(v) for v in off],
            "container": pack.container.kind, "n_grains": int(solids.n),
            "region": region if reg is not None else "bounds",
            "region_geometry": reg.to_dict() if reg is not None else {"kind": "box", "lower": lower.tolist(),
                                                                      "upper": upper.tolist()},
            "geometry": "MuJoCo collision solids (primitives or convex parts), voxel centres sampled"}
    return VoxelImage(pore, lab, h, tuple(float(v) for v in grid.origin), meta, mask)


def _format(path: Path, fmt: str | None) -> str:
    if fmt is not None:
        if fmt not in ("npy", "hdf5", "tiff"):
            raise ValueError(f"fmt = {fmt!r}: must be 'npy', 'hdf5' or 'tiff'")
        return fmt
    if path.suffix.lower() not in FORMATS:
        raise ValueError(f"{str(path)!r}: unknown voxel format {path.suffix!r}; use one of "
                         + ", ".join(FORMATS))
    return FORMATS[path.suffix.lower()]


def sibling(path: Path, content: str) -> Path:
    """File of ``content`` ('pore', 'labels', 'mask') next to the pore image ``path``:
    ``pack.npy``, ``pack.labels.npy``, ``pack.mask.npy``."""
    return path if content == "pore" else path.with_name(f"{path.stem}.{content}{path.suffix}")


def sidecar(path: Path) -> Path:
    """The metadata file of an exported image file: ``<file>.json``."""
    return path.with_name(path.name + ".json")


def _tiff(path: Path, data: np.ndarray, voxel_size: float) -> None:
    """A z-stack (pages = horizontal slices, bottom first) with the voxel size in it."""
    import tifffile

    um = voxel_size * 1e6
    stack = np.ascontiguousarray(data.transpose(2, 1, 0))
    if stack.dtype == bool:
        stack = stack.astype(np.uint8)
    if stack.dtype == np.uint8:        # ImageJ hyperstack: spacing and resolution in micrometres
        tifffile.imwrite(path, stack, imagej=True, resolution=(1 / um, 1 / um),
                         metadata={"axes": "ZYX", "spacing": um, "unit": "um"})
    else:                              # int32 labels: plain TIFF, resolution in pixels per cm
        cm = voxel_size * 100
        tifffile.imwrite(path, stack, photometric="minisblack", resolution=(1 / cm, 1 / cm),
                         resolutionunit="CENTIMETER", metadata={"axes": "ZYX", "spacing_m": voxel_size})


def save_voxels(image: VoxelImage, path: str | Path, fmt: str | None = None, dataset: str = "voxels",
                compression: str | None = "gzip") -> list[Path]:
    """Write a voxel image.

    * ``.npy``: ``<stem>.npy`` (pore, bool), ``<stem>.labels.npy`` (int32), ``<stem>.mask.npy``
      (bool, cylinders), each with its sidecar ``<file>.json``.
    * ``.tif``/``.tiff``: the same names with the TIFF suffix (pore and mask uint8 0/1, pages =
      z slices, voxel size in the TIFF), each with its sidecar ``<file>.json``.
    * ``.h5``/``.hdf5``: group ``dataset`` with datasets ``pore`` (bool), ``labels``, ``mask``,
      metadata as group attributes; the file is opened in append mode, so the image can go
      into an existing pack file (an existing group of that name is replaced).

    Args:
        image: the image.
        path: output path; its suffix picks the format unless ``fmt`` is given.
        fmt: 'npy', 'hdf5' or 'tiff'.
        dataset: HDF5 group name.
        compression: HDF5 compression filter (None for none).

    Returns:
        The files written.
    """
    path = Path(path)
    fmt = _format(path, fmt)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = image.metadata()
    arrays = {"pore": image.pore, "labels": image.labels, "mask": image.mask}
    arrays = {k: v for k, v in arrays.items() if v is not None}
    if fmt == "hdf5":
        import h5py

        with atomic_path(path, keep=True) as tmp, h5py.File(tmp, "a") as f:
            if dataset in f:
                del f[dataset]
            g = f.create_group(dataset)
            for name, data in arrays.items():
                g.create_dataset(name, data=data, compression=compression)
            for k, v in meta.items():
                g.attrs[k] = json.dumps(v) if isinstance(v, (dict, list)) else v
            g.attrs["axes"] = "XYZ"
        return [path]
    if fmt == "tiff":
        try:
            import tifffile  # noqa: F401
        except ImportError as exc:  # optional dependency
            raise ImportError("writing TIFF stacks needs tifffile (pip install tifffile)") from exc
    files = {name: sibling(path, name).name for name in arrays}
    written = []
    for name, data in arrays.items():
        target = sibling(path, name)
        with atomic_path(target) as tmp:
            if fmt == "npy":
                with open(tmp, "wb") as fh:
                    np.save(fh, data)
            else:
                _tiff(tmp, data, image.voxel_size)
        side = sidecar(target)
        write_text(side, json.dumps({**meta, "content": name, "axes": "XYZ" if fmt == "npy" else "ZYX",
                                     "files": files}, indent=2))
        written += [target, side]
    return written


def export_voxels(pack, path: str | Path, voxels_per_diameter: float | None = None,
                  voxel_size: float | None = None, *, labels: bool = True, fmt: str | None = None,
                  dataset: str = "voxels", **kwargs) -> list[Path]:
    """Voxelise a pack and write the image (``particula-mj export ... voxels``).

    Args:
        pack: the pack.
        path: output file (.npy, .h5/.hdf5, .tif/.tiff); see :func:`save_voxels`.
        voxels_per_diameter, voxel_size, labels: see :func:`voxelize`.
        fmt: format override.
        dataset: HDF5 group name.
        **kwargs: more :func:`voxelize` options (region, bounds, offset, seed, max_bytes).

    Returns:
        The files written.
    """
    _format(Path(path), fmt)  # fail on a bad suffix before the work
    image = voxelize(pack, voxels_per_diameter, voxel_size, labels=labels, **kwargs)
    return save_voxels(image, path, fmt=fmt, dataset=dataset)


def load_voxels(path: str | Path, dataset: str = "voxels") -> VoxelImage:
    """Read an image written by :func:`save_voxels` (axes back to x, y, z).

    Raises:
        FileNotFoundError: no such file.
        ValueError: the file holds no voxel image of this format.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"voxel file {str(path)!r} not found")
    fmt = _format(path, None)
    if fmt == "hdf5":
        import h5py

        with h5py.File(path, "r") as f:
            if dataset not in f or "pore" not in f[dataset]:
                raise ValueError(f"{str(path)!r} has no voxel image group {dataset!r}")
            g = f[dataset]
            meta = {k: (json.loads(v) if isinstance(v, str) and v[:1] in "[{" else v) for k, v in g.attrs.items()}
            pore = g["pore"][()]
            lab = g["labels"][()] if "labels" in g else None
            mask = g["mask"][()] if "mask" in g else None
    else:
        side = sidecar(path)
        if not side.is_file():
            raise ValueError(f"{str(path)!r}: sidecar {side.name!r} with the voxel size is missing")
        meta = json.loads(side.read_text())
        files = {k: path.with_name(v) for k, v in meta.get("files", {}).items()}
        if fmt == "npy":
            read = np.load
        else:
            import tifffile

            def read(p):
                return tifffile.imread(p).transpose(2, 1, 0)
        pore = read(files.get("pore", path)).astype(bool)
        lab = read(files["labels"]) if "labels" in files else None
        mask = read(files["mask"]).astype(bool) if "mask" in files else None
    extra = {k: v for k, v in meta.items() if k not in ("voxel_size", "origin", "shape", "units", "files", "axes",
                                                        "pore_convention", "label_convention", "mask_convention",
                                                        "porosity", "content")}
    return VoxelImage(np.asarray(pore, bool), None if lab is None else np.asarray(lab, np.int32),
                      float(meta["voxel_size"]), tuple(float(v) for v in meta["origin"]), extra,
                      None if mask is None else np.asarray(mask, bool))


__all__ = ["PORE_CONVENTION", "LABEL_CONVENTION", "MASK_CONVENTION", "REGIONS", "VoxelImage", "image_region",
           "voxelize", "sibling", "sidecar", "save_voxels", "export_voxels", "load_voxels"]
