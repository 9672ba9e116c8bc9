"""Pack: the one result object of a run.

A pack holds a small library of unit grain shapes (each sized so that its target diameter
is 1 m) and, per grain, which shape it uses, its scale (its target diameter, m), pose and
properties. Grain ``i``'s surface in the world frame is::

    R(quaternion[i]) @ (scale[i] * shapes[shape_id[i]].vertices).T + position[i]

The container's floor is the plane z = 0 and its axis is the z axis (x = y = 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .grains.grain import Grain
from .spec import PackSpec

CONTAINER_ID = -1
"""Pair index standing for the container in :class:`Contacts`."""
LID_ID = -2
"""Pair index standing for the lid in :class:`Contacts`."""


@dataclass(frozen=True, eq=False)
class Contacts:
    """Contacts of a settled pack.

    Attributes:
        pairs: (k, 2) int, grain ids (CONTAINER_ID / LID_ID for walls and lid).
        points: (k, 3) float, contact points, m.
        normals: (k, 3) float, unit normals pointing from pairs[:, 0] to pairs[:, 1].
        normal_force: (k,) float, N (>= 0).
        tangential_force: (k,) float, N (magnitude).
        distance: (k,) float, signed gap, m (negative: interpenetration).
    """

    pairs: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    distance: np.ndarray

    @staticmethod
    def empty() -> "Contacts":
        return Contacts(np.zeros((0, 2), int), np.zeros((0, 3)), np.zeros((0, 3)),
                        np.zeros(0), np.zeros(0), np.zeros(0))

    def __len__(self) -> int:
        return len(self.pairs)

    def between_grains(self) -> "Contacts":
        """The subset whose both ends are grains."""
        keep = (self.pairs >= 0).all(axis=1)
        return Contacts(*(getattr(self, f)[keep] for f in
                          ("pairs", "points", "normals", "normal_force", "tangential_force", "distance")))


@dataclass(frozen=True)
class ContainerGeometry:
    """The container as built.

    Attributes:
        kind: 'box' or 'cylinder'.
        size: inner (x, y, z), m (cylinder: x = y = diameter).
        wall_thickness: m.
        friction: wall friction coefficient.
    """

    kind: str
    size: tuple[float, float, float]
    wall_thickness: float
    friction: float


@dataclass(frozen=True)
class LidState:
    """Final state of the lid (None on a pack without one).

    Attributes:
        height: z of the lid's lower face, m.
        force: contact force the pack exerts on the lid at the end, N.
        target_force: force asked for (pressure x area), N; NaN in height mode.
        area: lid area, m^2.
    """

    height: float
    force: float
    target_force: float
    area: float


@dataclass(frozen=True, eq=False)
class Pack:
    """A built grain pack (see module docstring for the geometry convention).

    Attributes:
        spec: the spec it was built from.
        shapes: unit grain shapes (target diameter 1 m).
        shape_id: (n,) int into ``shapes``.
        scale: (n,) float, target diameter, m.
        position: (n, 3) float, grain centroid, m.
        quaternion: (n, 4) float, orientation (w, x, y, z).
        layer: (n,) int, layer index.
        group: (n,) int, global group index into ``group_names``.
        group_names: names "layer/group".
        density: (n,) float, kg/m^3.
        volume, area, sphericity, equivalent_diameter, mass: (n,) float (m^3, m^2, -, m, kg).
        active: (n,) bool, False for grains of disappeared layers.
        cemented: (n,) bool.
        contacts: final contacts.
        container: container geometry.
        lid: final lid state or None.
        model_xml: compiled MuJoCo model as XML (re-open the pack in MuJoCo).
        provenance: seed, versions, wall time per stage, settle diagnostics.
        analysis: results of analysis functions stored with the pack.
    """

    spec: PackSpec
    shapes: tuple[Grain, ...]
    shape_id: np.ndarray
    scale: np.ndarray
    position: np.ndarray
    quaternion: np.ndarray
    layer: np.ndarray
    group: np.ndarray
    group_names: tuple[str, ...]
    density: np.ndarray
    volume: np.ndarray
    area: np.ndarray
    sphericity: np.ndarray
    equivalent_diameter: np.ndarray
    mass: np.ndarray
    active: np.ndarray
    cemented: np.ndarray
    contacts: Contacts
    container: ContainerGeometry
    lid: LidState | None = None
    model_xml: str = ""
    provenance: dict[str, Any] = field(default_factory=dict)
    analysis: dict[str, Any] = field(default_factory=dict)

    @property
    def n(self) -> int:
        """Number of grains."""
        return len(self.scale)

    def rotation_matrices(self) -> np.ndarray:
        """(n, 3, 3) rotation matrices of the grains."""
        from scipy.spatial.transform import Rotation

        q = self.quaternion
        return Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()

    def grain(self, i: int) -> Grain:
        """Grain ``i``'s shape at its size (grain frame)."""
        return self.shapes[self.shape_id[i]].scaled(self.scale[i])

    def bounding_radius(self) -> np.ndarray:
        """(n,) radius of each grain's bounding sphere about its centroid, m."""
        unit = np.array([np.linalg.norm(s.vertices, axis=1).max() for s in self.shapes])
        return unit[self.shape_id] * self.scale

    def save(self, path: str | Path) -> Path:
        """Write the pack to HDF5 (see :mod:`particula_mj.io.hdf5`)."""
        from .io.hdf5 import save_pack

        return save_pack(self, path)

    @staticmethod
    def load(path: str | Path) -> "Pack":
        """Read a pack written by :meth:`save`."""
        from .io.hdf5 import load_pack

        return load_pack(path)


def _rotation(q: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
