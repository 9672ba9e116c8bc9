"""Write a pack as Particula's ``Results.dat``.

Particula's ``DataSaver.saveLocationData`` writes one header line and one space-separated
line per grain, beds in order, then grain groups, then grains in deposition order::

    Name PositionX PositionY PositionZ RotationEu1 RotationEu2 RotationEu3 ScaleX ScaleY ScaleZ Mass Density Volume SurfaceArea

* ``Name``: ``B<bed>-G<group>-I<k>``, all 1-based; k counts the grains of that group in the
  order they were released (Particula's grain identifier).
* ``PositionX/Y/Z``: the grain centre. Particula writes Unity's (x, z, y), i.e. a z-up frame
  with the container floor at z = 0 and its axis at x = y = 0 -- our own frame, so our
  positions are written as they are.
* ``RotationEu1/2/3``: Unity Euler angles in degrees, in [0, 360), written in Particula's
  column order (Unity x, z, y). With P the y/z swap between our frame and Unity's, a grain's
  rotation R (grain frame -> world, our frame) satisfies
  ``P R P = Ry(Eu3) Rx(Eu1) Rz(Eu2)`` (Unity applies z, then x, then y, about fixed axes).
  :func:`particula_euler` and :func:`quaternion_from_particula_euler` convert.
* ``ScaleX/Y/Z``: Particula's local scale, which for its grains is the PDF size (a sphere's
  diameter); we write the grain's target diameter (``Pack.scale``) in all three.
* ``Mass``, ``Density``, ``Volume``, ``SurfaceArea``: per grain (Particula leaves the area 0;
  we write the mesh area). ``Mass`` is always ``Density x Volume`` in the written units.

Lengths are written in units of ``length_unit`` metres (1: SI; 0.01: Particula units at our
default 1 cm scale). Particula's MATLAB reader (``GrainPack.m``) expects exactly these 14
columns; ``extended=True`` appends ``Layer Group Active Cemented Sphericity
EquivalentDiameter`` for other readers.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from ...pack import Pack
from .._atomic import write_text

COLUMNS = ("Name", "PositionX", "PositionY", "PositionZ", "RotationEu1", "RotationEu2", "RotationEu3",
           "ScaleX", "ScaleY", "ScaleZ", "Mass", "Density", "Volume", "SurfaceArea")
"""Particula's Results.dat columns, in order."""
EXTENDED_COLUMNS = ("Layer", "Group", "Active", "Cemented", "Sphericity", "EquivalentDiameter")
"""Columns appended with ``extended=True`` (layer/group 0-based as in the Pack)."""

_SWAP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])  # our frame <-> Unity's


def particula_euler(quaternion: np.ndarray) -> np.ndarray:
    """Particula's (RotationEu1, Eu2, Eu3) of grain orientations.

    Args:
        quaternion: (n, 4) float, (w, x, y, z), our z-up frame.

    Returns:
        (n, 3) float, degrees in [0, 360): Unity's Euler x, z, y of ``P R P``.
    """
    q = np.atleast_2d(np.asarray(quaternion, float))
    unity = _SWAP @ Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix() @ _SWAP
    ezxy = Rotation.from_matrix(unity).as_euler("zxy", degrees=True)  # R = Ry(c) Rx(b) Rz(a)
    out = np.mod(ezxy[:, [1, 0, 2]], 360.0)  # (x, z, y)
    out[np.isclose(out, 360.0)] = 0.0
    return out


def quaternion_from_particula_euler(angles: np.ndarray) -> np.ndarray:
    """Inverse of :func:`particula_euler`.

    Args:
        angles: (n, 3) degrees, Particula's (RotationEu1, Eu2, Eu3).

    Returns:
        (n, 4) unit quaternions (w, x, y, z), our frame, with w >= 0.
    """
    a = np.atleast_2d(np.asarray(angles, float))
    unity = Rotation.from_euler("zxy", a[:, [1, 0, 2]], degrees=True).as_matrix()
    xyzw = Rotation.from_matrix(_SWAP @ unity @ _SWAP).as_quat()
    q = xyzw[:, [3, 0, 1, 2]]
    return q * np.where(q[:, :1] < 0, -1.0, 1.0)


def _local_group_index(layer: np.ndarray, group: np.ndarray) -> np.ndarray:
    """Group number inside its layer (0-based): rank of the global group id among the
    layer's groups (global ids run layer by layer, so this is the spec's order)."""
    out = np.zeros(len(group), int)
    for li in np.unique(layer):
        sel = layer == li
        ids = np.unique(group[sel])
        out[sel] = np.searchsorted(ids, group[sel])
    return out


def _check(pack: Pack) -> None:
    n = pack.n
    for name in ("position", "quaternion"):
        arr = np.asarray(getattr(pack, name))
        if arr.shape != (n, 3 if name == "position" else 4):
            raise ValueError(f"pack.{name} has shape {arr.shape}; expected ({n}, {3 if name == 'position' else 4})")
    for name in ("layer", "group", "density", "volume", "area", "mass", "sphericity", "equivalent_diameter"):
        if np.shape(getattr(pack, name)) != (n,):
            raise ValueError(f"pack.{name} has shape {np.shape(getattr(pack, name))}; expected ({n},)")
    bad = ~np.isfinite(pack.position).all(axis=1)
    if bad.any():
        raise ValueError(f"pack.position of grain {int(np.flatnonzero(bad)[0])} is not finite; "
                         "a diverged pack cannot be written")


def results_table(pack: Pack, length_unit: float = 1.0, extended: bool = False) -> tuple[list[str], list[list[str]]]:
    """The Results.dat header and rows (as strings), in Particula's order.

    Args:
        pack: the pack.
        length_unit: metres per written length unit (> 0).
        extended: append :data:`EXTENDED_COLUMNS`.

    Returns:
        ``(header, rows)``; rows sorted by layer, group in layer, release order.
    """
    if not (isinstance(length_unit, (int, float)) and np.isfinite(length_unit) and length_unit > 0):
        raise ValueError(f"length_unit = {length_unit!r}: must be a number > 0 (metres per unit)")
    _check(pack)
    layer = np.asarray(pack.layer, int)
    group = np.asarray(pack.group, int)
    local = _local_group_index(layer, group)
    order = np.lexsort((np.arange(pack.n), local, layer))  # stable: release order within a group
    ident = np.zeros(pack.n, int)
    for key in set(zip(layer.tolist(), local.tolist())):
        sel = order[(layer[order] == key[0]) & (local[order] == key[1])]
        ident[sel] = np.arange(1, len(sel) + 1)
    u = float(length_unit)
    pos = np.asarray(pack.position, float) / u
    euler = particula_euler(pack.quaternion) if pack.n else np.zeros((0, 3))
    scale = np.asarray(pack.scale, float) / u
    volume = np.asarray(pack.volume, float) / u ** 3
    area = np.asarray(pack.area, float) / u ** 2
    density = np.asarray(pack.density, float)
    mass = density * volume
    header = list(COLUMNS) + (list(EXTENDED_COLUMNS) if extended else [])
    f = "{:.9g}".format
    rows = []
    for i in order:
        row = [f"B{layer[i] + 1}-G{local[i] + 1}-I{ident[i]}", f(pos[i, 0]), f(pos[i, 1]), f(pos[i, 2]),
               f(euler[i, 0]), f(euler[i, 1]), f(euler[i, 2]), f(scale[i]), f(scale[i]), f(scale[i]),
               f(mass[i]), f(density[i]), f(volume[i]), f(area[i])]
        if extended:
            row += [str(layer[i]), str(group[i]), str(int(bool(pack.active[i]))), str(int(bool(pack.cemented[i]))),
                    f(pack.sphericity[i]), f(pack.equivalent_diameter[i] / u)]
        rows.append(row)
    return header, rows


def write_results_dat(pack: Pack, path: str | Path, *, length_unit: float = 1.0,
                      extended: bool = False) -> Path:
    """Write Particula's ``Results.dat`` for ``pack``.

    The text goes to a temporary file in the same folder, is flushed to disk, and is then
    renamed over ``path``, so an interrupted write leaves either the old file or none --
    never a truncated file that looks complete.

    Args:
        pack: the pack.
        path: the file to write (conventionally ``Results.dat``).
        length_unit: metres per written length unit (1: metres; 0.01: Particula units at
            the default 1 cm scale of :mod:`.parameters`).
        extended: append :data:`EXTENDED_COLUMNS` (breaks Particula's MATLAB reader).

    Returns:
        The path written.
    """
    header, rows = results_table(pack, length_unit, extended)
    path = Path(path)
    folder = path.resolve().parent
    if not folder.is_dir():
        raise ValueError(f"path = {str(path)!r}: folder {str(folder)!r} does not exist")
    text = "".join(" ".join(line) + "\n" for line in [header, *rows])
    return write_text(path, text, encoding="ascii")


def read_results_dat(path: str | Path) -> dict[str, np.ndarray]:
    """Read a Results.dat (ours or Particula's) into columns.

    Args:
        path: the file.

    Returns:
        Column name -> (n,) array ('Name' as str, the rest float).
    """
    lines = Path(path).read_text().splitlines()
    if not lines:
        raise ValueError(f"{path}: empty file, expected the header line {' '.join(COLUMNS)!r}")
    header = lines[0].split()
    if header[:len(COLUMNS)] != list(COLUMNS):
        raise ValueError(f"{path}: header {lines[0]!r} is not Particula's ({' '.join(COLUMNS)})")
    rows = [ln.split() for ln in lines[1:] if ln.strip()]
    for k, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise ValueError(f"{path} line {k}: {len(row)} fields, expected {len(header)}")
    cols: dict[str, np.ndarray] = {}
    for j, name in enumerate(header):
        values = [r[j] for r in rows]
        cols[name] = np.array(values, dtype=str if name == "Name" else float)
    return cols


__all__ = ["COLUMNS", "EXTENDED_COLUMNS", "particula_euler", "quaternion_from_particula_euler",
           "results_table", "write_results_dat", "read_results_dat"]
