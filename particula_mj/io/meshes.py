"""Mesh export of a pack: the whole pack in one file, or one file per grain (STL, PLY, OBJ).

Grains are written in the world frame (metres). ``geometry`` picks which solid:

* ``'collided'`` (the default): the solid MuJoCo collided and the pack reports
  (:func:`~particula_mj.grains.solid.collided_pieces`: one closed hull per convex part; a
  primitive as its inscribed tessellation), so exported grains overlap no more than the
  simulation let them;
* ``'surface'``: the full-resolution surface meshes (what the grain generator made; scaled
  like the collided solid, they reach a little beyond it and can overlap their neighbours);
* ``'collision'``: the raw convex parts as stored (a primitive's parts are not simulated). Meshes are
assembled with numpy and written by trimesh; the whole-pack file is one triangle soup whose
connected components are the grains (PLY files also carry a per-face ``grain`` property).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._atomic import atomic_path

MESH_FORMATS = ("stl", "ply", "obj")
GEOMETRIES = ("collided", "surface", "collision")
"""Which solid an export describes (see the module docstring)."""


def _grain_meshes(pack, geometry: str):
    """Per shape, the list of (vertices, faces) pieces in the unit-shape frame."""
    from scipy.spatial import ConvexHull

    from ..grains.solid import collided_pieces

    out = []
    for s in pack.shapes:
        if geometry == "collided":
            out.append(collided_pieces(s))
        elif geometry == "surface":
            out.append([(np.asarray(s.vertices, float), np.asarray(s.faces, np.int64))])
        elif geometry == "collision":
            pieces = []
            for p in s.parts or ():
                v = np.asarray(p.vertices, float)
                f = np.asarray(p.faces, np.int64) if len(p.faces) else _hull_faces(ConvexHull(v), v)
                pieces.append((v, f))
            out.append(pieces or [(np.asarray(s.vertices, float), np.asarray(s.faces, np.int64))])
        else:
            raise ValueError(f"geometry = {geometry!r}: must be one of {', '.join(map(repr, GEOMETRIES))}")
    return out


def _hull_faces(hull, v):
    f = hull.simplices.copy()
    c = v.mean(axis=0)
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    flip = (n * (v[f[:, 0]] - c)).sum(axis=1) < 0
    f[flip] = f[flip][:, ::-1]
    return f


def pack_mesh_arrays(pack, geometry: str = "collided", include_inactive: bool = False,
                     grains=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World-frame triangle soup of the pack.

    Args:
        pack: the pack.
        geometry: one of :data:`GEOMETRIES` (default the collided solid).
        include_inactive: also grains of disappeared layers.
        grains: grain indices to include (default all active).

    Returns:
        (vertices (v, 3) float m, faces (f, 3) int, face_grain (f,) int grain index).
    """
    pieces = _grain_meshes(pack, geometry)
    if grains is None:
        grains = np.arange(pack.n) if include_inactive else np.flatnonzero(np.asarray(pack.active, bool))
    return _assemble(pack, pieces, pack.rotation_matrices(), np.asarray(grains, int))


def _assemble(pack, pieces, rot, grains):
    verts, faces, owner = [], [], []
    base = 0
    sid = np.asarray(pack.shape_id, int)
    scale = np.asarray(pack.scale, float)
    pos = np.asarray(pack.position, float)
    for k in np.unique(sid[grains]):
        rows = grains[sid[grains] == k]
        for v, f in pieces[k]:
            w = np.einsum("nij,vj->nvi", rot[rows], v) * scale[rows, None, None] + pos[rows, None, :]
            nv = len(v)
            offs = base + nv * np.arange(len(rows))
            verts.append(w.reshape(-1, 3))
            faces.append((f[None, :, :] + offs[:, None, None]).reshape(-1, 3))
            owner.append(np.repeat(rows, len(f)))
            base += nv * len(rows)
    if not verts:
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros(0, int)
    return np.vstack(verts), np.vstack(faces), np.concatenate(owner)


def _fmt(path: Path, fmt: str | None) -> str:
    f = (fmt or path.suffix.lstrip(".")).lower()
    if f not in MESH_FORMATS:
        raise ValueError(f"{str(path)!r}: mesh format {f!r} not supported; use one of {', '.join(MESH_FORMATS)}")
    return f


def export_meshes(pack, path: str | Path, per_grain: bool = False, fmt: str | None = None,
                  geometry: str = "collided", include_inactive: bool = False) -> list[Path]:
    """Write the pack's grain meshes (``particula-mj export ... meshes``).

    Args:
        pack: the pack.
        path: whole pack: the output file (``pack.stl``). ``per_grain``: a file name
            pattern (``out/grain.stl`` gives ``out/grain_00000.stl``, ... numbered by grain
            index) or an existing directory / a path without suffix (then
            ``<path>/grain_00000.<fmt>``, ``fmt`` defaulting to stl).
        per_grain: one file per grain instead of one for the pack.
        fmt: 'stl', 'ply' or 'obj' (default from the suffix).
        geometry: 'collided' (default: the simulated solid), 'surface' (full-resolution
            meshes) or 'collision' (the stored convex parts).
        include_inactive: also export grains of disappeared layers.

    Returns:
        The files written.
    """
    import trimesh

    path = Path(path)
    if per_grain and (path.is_dir() or not path.suffix):
        path = path / f"grain.{fmt or 'stl'}"
    f = _fmt(path, fmt)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not per_grain:
        v, faces, owner = pack_mesh_arrays(pack, geometry, include_inactive)
        mesh = trimesh.Trimesh(v, faces, process=False)
        if f == "ply":
            mesh.face_attributes["grain"] = owner.astype(np.int32)
        with atomic_path(path) as tmp:
            mesh.export(tmp, file_type=f)
        return [path]
    grains = np.arange(pack.n) if include_inactive else np.flatnonzero(np.asarray(pack.active, bool))
    width = max(5, len(str(pack.n - 1)))
    pieces = _grain_meshes(pack, geometry)
    rot = pack.rotation_matrices()
    written = []
    for i in grains:
        v, faces, _ = _assemble(pack, pieces, rot, np.array([i]))
        out = path.with_name(f"{path.stem}_{int(i):0{width}d}.{f}")
        with atomic_path(out) as tmp:
            trimesh.Trimesh(v, faces, process=False).export(tmp, file_type=f)
        written.append(out)
    return written


__all__ = ["MESH_FORMATS", "GEOMETRIES", "pack_mesh_arrays", "export_meshes"]
