"""Sphere packs built in code, without simulation: lattices and a quick random packing.

They are analytic fixtures for the analysis (a simple-cubic lattice has porosity 1 - pi/6)
and a way to bring external sphere packs (centres and diameters from another code or a
scan) into the :class:`~particula_mj.pack.Pack` world.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from ..container import KINDS, enclosing_size, footprint_area, pull_inside_side_walls, uniform_in_volume
from ..grains.grain import ConvexPart, Grain
from ..pack import Contacts, ContainerGeometry, Pack

LATTICES = {
    # kind: (cell edge / diameter, basis in cell units, porosity, coordination)
    "sc": (1.0, [(0, 0, 0)], 1 - math.pi / 6, 6),
    "bcc": (2 / math.sqrt(3), [(0, 0, 0), (0.5, 0.5, 0.5)], 1 - math.pi * math.sqrt(3) / 8, 8),
    "fcc": (math.sqrt(2), [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)],
            1 - math.pi / (3 * math.sqrt(2)), 12),
}
"""Cubic sphere lattices: cell edge in diameters, basis, exact porosity, coordination."""


def unit_sphere(subdivisions: int = 3) -> Grain:
    """The unit sphere grain (diameter 1 m, primitive ``("sphere", (0.5,))``).

    Uses :func:`particula_mj.grains.shapes.sphere` when available, else a trimesh icosphere.
    """
    try:
        from ..grains.shapes import sphere
    except ImportError:  # grain factory not present: build it here
        import trimesh

        m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=0.5)
        v, f = np.asarray(m.vertices), np.asarray(m.faces)
        return Grain("sphere", v, f, (ConvexPart(v, f),), ("sphere", (0.5,)))
    return sphere(1.0, subdivisions=subdivisions)


def sphere_pack(positions, diameters, container_kind: str = "box", container_size=None,
                density: float = 2650.0, shape: Grain | None = None) -> Pack:
    """A :class:`Pack` of spheres at given positions.

    Args:
        positions: (n, 3) float, sphere centres, m (container floor z = 0, axis x = y = 0).
        diameters: (n,) float or a scalar, m.
        container_kind: 'box' or 'cylinder'.
        container_size: inner (x, y, z), m (cylinder: x = y = diameter); default: the
            spheres' bounding box about the z axis, from the floor.
        density: kg/m^3.
        shape: unit sphere shape to use (default :func:`unit_sphere`).

    Returns:
        The pack (one layer, one group, no stored contacts).
    """
    from ..spec import Container, PackSpec

    pos = np.atleast_2d(np.asarray(positions, float))
    n = len(pos)
    d = np.broadcast_to(np.asarray(diameters, float), (n,)).copy()
    if n == 0 or pos.shape[1] != 3:
        raise ValueError(f"positions: shape {pos.shape}: need (n >= 1, 3) sphere centres")
    if (d <= 0).any():
        raise ValueError("diameters: must all be > 0")
    if container_size is None:
        container_size = enclosing_size(container_kind, pos, d / 2)
    size = tuple(float(s) for s in container_size)
    spec = PackSpec(name=f"{container_kind} sphere pack", grain_count=n,
                    container=Container(kind=container_kind, size=size, auto_size=False))
    vol = math.pi / 6 * d**3
    q = np.zeros((n, 4))
    q[:, 0] = 1
    return Pack(spec=spec, shapes=(shape or unit_sphere(),), shape_id=np.zeros(n, int), scale=d,
                position=pos, quaternion=q, layer=np.zeros(n, int), group=np.zeros(n, int),
                group_names=("layer/spheres",), density=np.full(n, float(density)), volume=vol,
                area=math.pi * d**2, sphericity=np.ones(n), equivalent_diameter=d.copy(),
                mass=density * vol, active=np.ones(n, bool), cemented=np.zeros(n, bool),
                contacts=Contacts.empty(), container=ContainerGeometry(container_kind, size, 0.0, 0.0),
                provenance={"source": "particula_mj.analysis.synthetic"})


def lattice_pack(kind: str, n_cells: int, diameter: float = 1.0) -> Pack:
    """A cubic sphere lattice filling a box container of ``n_cells`` unit cells a side.

    The box spans ``[-L/2, L/2]^2 x [0, L]`` with ``L = n_cells * a`` (a: cell edge) and has
    lattice sites on its corners; every sphere that overlaps the box is included (spheres on
    the faces stick out of it by up to a radius), so any sub-box of whole unit cells aligned
    with the box corners has exactly the lattice porosity, and interior spheres have the
    lattice coordination number.

    Args:
        kind: 'sc' (simple cubic), 'bcc' or 'fcc'.
        n_cells: unit cells along each edge, >= 1.
        diameter: sphere diameter, m.

    Returns:
        The pack; the cell edge is ``LATTICES[kind][0] * diameter``.
    """
    if kind not in LATTICES:
        raise ValueError(f"kind = {kind!r}: must be one of {', '.join(map(repr, LATTICES))}")
    if not isinstance(n_cells, (int, np.integer)) or n_cells < 1:
        raise ValueError(f"n_cells = {n_cells!r}: must be an integer >= 1")
    edge, basis, _, _ = LATTICES[kind]
    a = edge * diameter
    r = diameter / 2
    L = n_cells * a
    i = np.arange(-1, n_cells + 2)
    cells = np.stack(np.meshgrid(i, i, i, indexing="ij"), axis=-1).reshape(-1, 3)
    sites = (cells[:, None, :] + np.asarray(basis, float)[None]).reshape(-1, 3) * a
    gap = np.maximum(np.maximum(-sites, sites - L), 0)  # distance to the box per axis
    keep = np.sqrt((gap**2).sum(axis=1)) < r * (1 - 1e-9)
    pos = sites[keep] - np.array([L / 2, L / 2, 0.0])
    return sphere_pack(pos, diameter, "box", (L, L, L))


def random_sphere_pack(n: int, diameter: float = 1.0, container_kind: str = "box",
                       width: float | None = None, solid_fraction: float = 0.5,
                       polydispersity: float = 0.0, seed: int = 0, max_iterations: int = 20000,
                       tolerance: float = 1e-3) -> Pack:
    """A random sphere packing made by inflation and overlap relaxation (no dynamics).

    Spheres start at uniformly random positions with 0.6 x their diameter in a container
    sized for the target solid fraction. Each sweep pushes every overlapping pair apart by
    half its overlap each (and spheres back inside the walls, floor and lid); whenever the
    deepest overlap is small the spheres are inflated by 2 %, until they have their full
    size and no overlap deeper than ``tolerance`` diameters remains. The hard walls order
    the spheres next to them as in real packs (porosity 1 at the wall), so it is a quick
    fixture for wall-effect and voxel checks. It is not a poured pack: no gravity, no
    friction; the top is the flat lid at the container height. Cost grows steeply near
    jamming: 500 spheres take ~1 s at solid fraction 0.5 and ~6 s at 0.55 (2-core machine).
    Small containers jam earlier (the walls exclude a shell of centres): 40 spheres need a
    solid fraction of ~0.3.

    Args:
        n: number of spheres.
        diameter: mean diameter, m.
        container_kind: 'box' (square footprint) or 'cylinder'.
        width: box side or cylinder diameter, m (default: as wide as tall).
        solid_fraction: target solid fraction, in (0, 0.6].
        polydispersity: relative std of a uniform diameter spread (0: monodisperse).
        seed: random seed.
        max_iterations: relaxation sweeps before giving up with a ValueError.
        tolerance: largest overlap accepted, in mean diameters.

    Returns:
        The pack.
    """
    if container_kind not in KINDS:
        raise ValueError(f"container_kind = {container_kind!r}: must be 'box' or 'cylinder'")
    if not 0 < solid_fraction <= 0.6:
        raise ValueError(f"solid_fraction = {solid_fraction!r}: must be in (0, 0.6]")
    if not 0 <= polydispersity < 0.5:
        raise ValueError(f"polydispersity = {polydispersity!r}: must be in [0, 0.5)")
    rng = np.random.default_rng(seed)
    spread = math.sqrt(3) * polydispersity
    d = diameter * (1 + spread * (2 * rng.random(n) - 1))
    vol = (math.pi / 6 * d**3).sum() / solid_fraction
    area_f = footprint_area(ContainerGeometry(container_kind, (1.0, 1.0, 1.0), 0.0, 0.0))  # per width^2
    if width is None:
        width = (vol / area_f) ** (1 / 3)
    height = vol / (area_f * width**2)
    box = ContainerGeometry(container_kind, (width, width, height), 0.0, 0.0)
    pos = uniform_in_volume(box, rng, n)

    def clamp(p, r):
        p[:, 2] = np.clip(p[:, 2], r, height - r)
        pull_inside_side_walls(box, p, r)

    tol = tolerance * diameter
    s = 0.6
    for _ in range(max_iterations):
        r = s * d / 2
        clamp(pos, r)
        pairs = cKDTree(pos).query_pairs(2 * r.max(), output_type="ndarray")
        i, j = pairs[:, 0], pairs[:, 1]
        v = pos[j] - pos[i]
        dist = np.linalg.norm(v, axis=1)
        over = r[i] + r[j] - dist
        worst = over.max() if len(over) else 0.0
        if worst < (tol if s == 1.0 else 0.02 * diameter):
            if s == 1.0:
                break
            s = min(1.0, 1.02 * s)
            continue
        hit = over > 0
        i, j, v, dist, over = i[hit], j[hit], v[hit], dist[hit], over[hit]
        u = v / np.maximum(dist, 1e-9 * diameter)[:, None]
        push = 0.5 * (over + 0.1 * tol)[:, None] * u
        delta = np.zeros_like(pos)
        np.add.at(delta, i, -push)
        np.add.at(delta, j, push)
        pos += delta
    else:
        raise ValueError(f"random_sphere_pack: overlaps above {tolerance} diameters after "
                         f"{max_iterations} sweeps; lower solid_fraction ({solid_fraction})")
    return sphere_pack(pos, d, container_kind, (width, width, height))


__all__ = ["LATTICES", "unit_sphere", "sphere_pack", "lattice_pack", "random_sphere_pack"]
