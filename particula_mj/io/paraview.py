"""VTK files of a pack for ParaView (``particula-mj export pack.h5 mesh --out pack.vtu``).

Two files, written with meshio: the grains (``pack.vtu`` or legacy ``pack.vtk``), one
triangle soup in the world frame (metres) whose cells carry per-grain data so that ParaView
can colour or threshold the pack by it, and the container (``pack_container.vtu``): the inner
surface of the floor and the walls up to the container's height (and the lid, where the pack
has one) with a cell field ``part`` (0 floor, 1 wall, 2 lid).

Cell data of the grain file (one value per triangle, repeated from its grain):

=================== ====================================================================
``grain_id``        grain index (as in the pack file)
``layer``           layer index
``group``           global group index (``Pack.group_names``)
``diameter``        target diameter (the grain's scale), m
``equivalent_diameter``  diameter of the sphere of the grain's volume, m
``sphericity``      Wadell sphericity
``coordination``    distinct grain neighbours in contact (walls not counted)
=================== ====================================================================
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._atomic import atomic_path

VTK_FORMATS = ("vtu", "vtk")
CONTAINER_FLOOR, CONTAINER_WALL, CONTAINER_LID = 0, 1, 2


def container_path(path: str | Path) -> Path:
    """Where the container goes next to the grain file ``path``: ``<stem>_container.<suffix>``."""
    path = Path(path)
    return path.with_name(f"{path.stem}_container{path.suffix}")


def grain_cell_data(pack, face_grain: np.ndarray) -> dict[str, np.ndarray]:
    """The per-grain fields of the module docstring, expanded to faces ((f,) each)."""
    from ..analysis.contacts import contact_counts

    per_grain = {
        "grain_id": np.arange(pack.n, dtype=np.int32),
        "layer": np.asarray(pack.layer, np.int32),
        "group": np.asarray(pack.group, np.int32),
        "diameter": np.asarray(pack.scale, float),
        "equivalent_diameter": np.asarray(pack.equivalent_diameter, float),
        "sphericity": np.asarray(pack.sphericity, float),
        "coordination": contact_counts(pack).astype(np.int32),
    }
    return {name: values[face_grain] for name, values in per_grain.items()}


def container_surface(pack, segments: int = 64) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inner surface of the container (and lid) as triangles.

    Returns:
        (vertices (v, 3) m, faces (f, 3) int, part (f,) int: CONTAINER_FLOOR / _WALL / _LID).
    """
    from ..container import half_extent, is_round

    c = pack.container
    height = float(c.size[2])
    hx, hy = half_extent(c)
    if is_round(c):
        t = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
        ring = np.column_stack([hx * np.cos(t), hy * np.sin(t)])
    else:
        ring = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    n = len(ring)
    verts, faces, part = [], [], []

    def cap(z: float, kind: int) -> None:
        base = sum(len(v) for v in verts)
        verts.append(np.vstack([[0.0, 0.0, z], np.column_stack([ring, np.full(n, z)])]))
        k = np.arange(n)
        faces.append(np.column_stack([np.full(n, base), base + 1 + k, base + 1 + (k + 1) % n]))
        part.append(np.full(n, kind))

    cap(0.0, CONTAINER_FLOOR)
    base = sum(len(v) for v in verts)
    verts.append(np.vstack([np.column_stack([ring, np.zeros(n)]), np.column_stack([ring, np.full(n, height)])]))
    k = np.arange(n)
    lower, upper = base + k, base + n + k
    lower_next, upper_next = base + (k + 1) % n, base + n + (k + 1) % n
    faces.append(np.vstack([np.column_stack([lower, lower_next, upper_next]), np.column_stack([lower, upper_next, upper])]))
    part.append(np.full(2 * n, CONTAINER_WALL))
    if pack.lid is not None:
        cap(float(pack.lid.height), CONTAINER_LID)
    return np.vstack(verts), np.vstack(faces).astype(np.int64), np.concatenate(part).astype(np.int32)


def export_vtk(pack, path: str | Path, geometry: str = "surface", include_inactive: bool = False) -> list[Path]:
    """Write the grains to ``path`` (.vtu or .vtk) and the container beside it.

    Args:
        pack: the pack.
        path: the grain file; its suffix picks XML ``.vtu`` or legacy ``.vtk``.
        geometry: 'surface' or 'collision' (see :mod:`particula_mj.io.meshes`).
        include_inactive: also grains of disappeared layers.

    Returns:
        [grain file, container file].
    """
    import meshio

    from .meshes import pack_mesh_arrays

    path = Path(path)
    if path.suffix.lower().lstrip(".") not in VTK_FORMATS:
        raise ValueError(f"{str(path)!r}: VTK format must be one of {', '.join('.' + f for f in VTK_FORMATS)}")
    v, faces, owner = pack_mesh_arrays(pack, geometry, include_inactive)
    data = {name: [values] for name, values in grain_cell_data(pack, owner).items()}
    cv, cf, part = container_surface(pack)
    out_container = container_path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fmt = path.suffix.lower().lstrip(".")
    with atomic_path(path) as tmp:
        meshio.write(tmp, meshio.Mesh(v, [("triangle", faces)], cell_data=data), file_format=fmt)
    with atomic_path(out_container) as tmp:
        meshio.write(tmp, meshio.Mesh(cv, [("triangle", cf)], cell_data={"part": [part]}), file_format=fmt)
    return [path, out_container]


__all__ = ["VTK_FORMATS", "container_path", "grain_cell_data", "container_surface", "export_vtk"]
