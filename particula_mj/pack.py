"""Pack: the one result object of a run.

A pack holds a small library of unit grain shapes (each sized so that its target diameter
is 1 m) and, per grain, which shape it uses, its scale (its target diameter, m), pose and
properties. Grain ``i``'s collided solid (every convex part ``p`` of its shape; a primitive's size) in the
world frame is::

    R(quaternion[i]) @ (scale[i] * shapes[shape_id[i]].parts[p].vertices).T + position[i]

and its full-resolution surface the same with ``.vertices``. ``position`` is the collided
solid's centroid; ``quaternion`` is (w, x, y, z).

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
        volume, area, sphericity, equivalent_diameter, mass: (n,) float (m^3, m^2, -, m, kg),
            all of the collided solid (what MuJoCo simulated; ``mass`` is MuJoCo's body mass).
        principal_axes: (n, 3) float, m, or None: full axis lengths of each collided solid's
            equal-second-moment ellipsoid, descending.
        inertia: (n, 3, 3) float, kg m^2, or None: each collided solid's inertia tensor about
            its centroid, in the grain frame.
        active: (n,) bool, False for grains of disappeared layers.
        cemented: (n,) bool.
        contacts: final contacts.
        container: container geometry.
        lid: final lid state or None.
        model_xml: the MuJoCo model of the settled pack as XML, keyframe 0 its final state
            (:meth:`to_mujoco`).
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
    principal_axes: np.ndarray | None = None
    inertia: np.ndarray | None = None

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
        """(n,) radius of each grain's collided solid's bounding sphere about its centroid, m."""
        from .grains.solid import collided_solid

        unit = np.array([collided_solid(s).circumradius for s in self.shapes])
        return unit[self.shape_id] * self.scale

    def to_mujoco(self):
        """The settled pack as a MuJoCo model and state.

        Returns:
            ``(mujoco.MjModel, mujoco.MjData)``: the stored model (``model_xml``) reset to
            its keyframe 0, the pack as it ended (grains at their final poses with contacts
            on, container and lid where they ended; see
            :mod:`particula_mj.sim.settled_model`), with ``mj_forward`` applied. MJCF text
            keeps 6 significant digits, so the grains' poses are then set from
            ``position``/``quaternion`` (float64) as well.

        Raises:
            ValueError: the pack has no model, or one without that keyframe (a pack written
                before packs stored their settled state).
        """
        import mujoco

        if not self.model_xml:
            raise ValueError("pack.model_xml: empty; only packs built by a simulation carry a MuJoCo model")
        m = mujoco.MjModel.from_xml_string(self.model_xml)
        if m.nkey == 0:
            raise ValueError("pack.model_xml: has no keyframe, so not the settled state (the pack was written "
                             "by an older particula_mj); rebuild the pack from its spec")
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, 0)
        for i in np.flatnonzero(np.asarray(self.active, bool) & ~np.asarray(self.cemented, bool)):
            body = m.body(f"grain{i}")
            if body.jntnum[0] == 1:
                a = m.jnt_qposadr[body.jntadr[0]]
                d.qpos[a:a + 3] = self.position[i]
                d.qpos[a + 3:a + 7] = self.quaternion[i]
        mujoco.mj_forward(m, d)
        return m, d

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
