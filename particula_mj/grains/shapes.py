"""Grain shapes: primitives, Perlin grains, deformed cubes and user meshes.

Each generator returns one :class:`~particula_mj.grains.grain.Grain` whose frame has its
origin at the solid's centroid, with

* ``vertices``/``faces``: the full-resolution closed surface (surface metrics; surface exports);
* ``parts``: convex collision hulls capped to ``max_hull_vertices`` (MuJoCo
  ``maxhullvert``), by greedy volume-maximising vertex selection (see
  :mod:`particula_mj.grains.hull`): the solid MuJoCo collides, and the grain's origin is
  its centroid;
* ``primitive``: the exact MuJoCo geom for sphere, ellipsoid, box and cylinder.

The generators return *unsized* grains (a unit sphere, unit-radius Perlin grain, ...);
:func:`make_grain` builds a grain from a :class:`~particula_mj.spec.GrainShape` and scales it
to a target diameter with :func:`~particula_mj.grains.sizing.size_grain`.

All arrays of a returned grain are read-only, so grains can be cached and shared.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
import math
from dataclasses import replace
from importlib import resources
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping

import numpy as np

from particula_mj.grains import metrics
from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.grains.hull import convex_hull, convex_part
from particula_mj.grains.noise import fbm
from particula_mj.grains.solid import collided_solid
from particula_mj.grains.sizing import size_grain
from particula_mj.spec import SHAPE_KINDS, GrainShape, SpecError

#: Floor on the Perlin radial factor ``1 + amplitude * noise`` (keeps vertices on their own side).
MIN_RADIAL_FACTOR = 0.05
#: Default CoACD settings for user meshes: concavity threshold 0.05 (relative to the mesh
#: size), a fixed seed, and a lighter tree search than CoACD's own defaults (150 iterations,
#: depth 3, resolution 2000), which on the example shell gave the same union volume (+3 %)
#: in a third of the time.
COACD_DEFAULTS: Mapping[str, Any] = MappingProxyType(
    {"threshold": 0.05, "seed": 0, "mcts_iterations": 50, "mcts_max_depth": 2, "resolution": 1000})
#: A user mesh counts as convex when its hull volume exceeds its own by at most this fraction.
CONVEX_TOLERANCE = 1e-4
MESH_SUFFIXES = (".stl", ".obj", ".ply")


# -- validation ------------------------------------------------------------------------------

def _positive(name: str, value: Any) -> float:
    ok = isinstance(value, (int, float, np.number)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
    if not ok:
        raise SpecError(name, value, "must be a finite number > 0")
    return float(value)


def _nonnegative(name: str, value: Any) -> float:
    ok = isinstance(value, (int, float, np.number)) and not isinstance(value, bool) and math.isfinite(value) and value >= 0
    if not ok:
        raise SpecError(name, value, "must be a finite number >= 0")
    return float(value)


def _integer(name: str, value: Any, low: int, high: int | None = None) -> int:
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value >= low
    ok = ok and (high is None or value <= high)
    if not ok:
        allowed = f"must be an integer in [{low}, {high}]" if high is not None else f"must be an integer >= {low}"
        raise SpecError(name, value, allowed)
    return int(value)


def _triple(name: str, value: Any) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        arr = None
    if arr is None or arr.shape != (3,) or not np.all(np.isfinite(arr)) or not np.all(arr > 0):
        raise SpecError(name, value, "must be three finite numbers > 0")
    return arr


# -- building blocks -------------------------------------------------------------------------

def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.flags.writeable = False
    return a


def icosphere(subdivisions: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Unit icosphere: an icosahedron split ``subdivisions`` times, vertices on the sphere.

    Args:
        subdivisions: int in [0, 7]; faces = 20 x 4^subdivisions (320 at 2, 1280 at 3).

    Returns:
        ``(vertices, faces)``: (10 x 4^s + 2, 3) float unit vectors; (20 x 4^s, 3) int,
        outward-oriented.
    """
    s = _integer("subdivisions", subdivisions, 0, 7)
    t = (1.0 + math.sqrt(5.0)) / 2.0
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0],
                  [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
                  [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=float)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                  [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                  [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                  [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    for _ in range(s):
        edges = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        key = np.sort(edges, axis=1)
        uniq, inverse = np.unique(key, axis=0, return_inverse=True)
        mid = v[uniq].mean(axis=1)
        mid /= np.linalg.norm(mid, axis=1, keepdims=True)
        m = (inverse.reshape(-1) + len(v)).reshape(3, -1).T      # (faces, 3): ab, bc, ca
        ab, bc, ca = m[:, 0], m[:, 1], m[:, 2]
        f = np.concatenate([np.stack([f[:, 0], ab, ca], 1), np.stack([f[:, 1], bc, ab], 1),
                            np.stack([f[:, 2], ca, bc], 1), np.stack([ab, bc, ca], 1)])
        v = np.concatenate([v, mid])
    if metrics.volume(v, f) < 0:
        f = f[:, [0, 2, 1]]
    return v, f


def cube_surface_points(divisions: int) -> np.ndarray:
    """Grid points on the surface of the cube [-1, 1]^3.

    Args:
        divisions: int >= 1, grid cells per cube edge.

    Returns:
        (6 d^2 + 2, 3) float, each point once.
    """
    d = _integer("divisions", divisions, 1)
    g = np.linspace(-1.0, 1.0, d + 1)
    pts = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    return pts[np.abs(pts).max(axis=1) == 1.0]


def _grain(kind: str, vertices: np.ndarray, faces: np.ndarray, part_points: list[np.ndarray],
           max_hull_vertices: int, params: Mapping, primitive=None) -> Grain:
    """Assemble a Grain: cap the parts, put the origin at the collided solid's centroid
    (a primitive's centre), freeze the arrays."""
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces, dtype=np.int64)
    parts = tuple(convex_part(np.asarray(pts, dtype=float), max_hull_vertices) for pts in part_points)
    c = np.zeros(3) if primitive is not None else collided_solid(Grain(kind, v, f, parts)).centroid
    parts = tuple(ConvexPart(_readonly(p.vertices - c), _readonly(p.faces)) for p in parts)
    return Grain(kind=kind, vertices=_readonly(v - c), faces=_readonly(f), parts=parts,
                 primitive=primitive, params=MappingProxyType(dict(params)))


# -- primitives ------------------------------------------------------------------------------

def sphere(diameter: float = 1.0, subdivisions: int = 3, max_hull_vertices: int = 32) -> Grain:
    """A sphere (MuJoCo primitive) with an icosphere mesh.

    Args:
        diameter: metres, > 0.
        subdivisions: icosphere level in [0, 7] for the mesh (3: 1280 faces).
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Grain of kind 'sphere', ``primitive = ("sphere", (r,))``.
    """
    r = _positive("diameter", diameter) / 2.0
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    v, f = icosphere(subdivisions)
    v = v * r
    return _grain("sphere", v, f, [v], hv, {"diameter": 2 * r, "subdivisions": subdivisions},
                  primitive=("sphere", (r,)))


def ellipsoid(semi_axes: tuple[float, float, float] | None = None, aspect_ratio: float = 1.0,
              subdivisions: int = 3, max_hull_vertices: int = 32) -> Grain:
    """An ellipsoid (MuJoCo primitive) with a scaled-icosphere mesh (vertices on the surface).

    Args:
        semi_axes: (a, b, c) metres along x, y, z; if None, ``(1, 1, aspect_ratio)``.
        aspect_ratio: c / a with a = b = 1 m; 0.2 is a disk, 5 a needle; > 0.
        subdivisions: icosphere level in [0, 7].
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Grain of kind 'ellipsoid', ``primitive = ("ellipsoid", (a, b, c))``.
    """
    if semi_axes is None:
        axes = np.array([1.0, 1.0, _positive("aspect_ratio", aspect_ratio)])
    else:
        axes = _triple("semi_axes", semi_axes)
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    v, f = icosphere(subdivisions)
    v = v * axes
    return _grain("ellipsoid", v, f, [v], hv,
                  {"semi_axes": tuple(float(a) for a in axes), "subdivisions": subdivisions},
                  primitive=("ellipsoid", tuple(float(a) for a in axes)))



def box(ratios: tuple[float, float, float] = (1.0, 1.0, 1.0), max_hull_vertices: int = 32) -> Grain:
    """A rectangular box (MuJoCo primitive); its mesh is the exact 8-vertex, 12-triangle box.

    Args:
        ratios: side lengths (x, y, z), metres, > 0.
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Grain of kind 'box', ``primitive = ("box", half_sizes)``.
    """
    half = _triple("ratios", ratios) / 2.0
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float) * half
    corners, faces = convex_hull(corners)
    return _grain("box", corners, faces, [corners], hv,
                  {"ratios": tuple(float(2 * h) for h in half)},
                  primitive=("box", tuple(float(h) for h in half)))


def cube(side: float = 1.0, max_hull_vertices: int = 32) -> Grain:
    """A cube of edge ``side`` metres (a :func:`box` with equal sides)."""
    s = _positive("side", side)
    return box((s, s, s), max_hull_vertices)


def cylinder(height_ratio: float = 1.0, segments: int = 64, diameter: float = 1.0,
             max_hull_vertices: int = 32) -> Grain:
    """A circular cylinder along z (MuJoCo primitive) with a prism mesh.

    The mesh has two rings of ``segments`` vertices on the true circle and a centre vertex
    on each cap (so caps are fans of well-shaped triangles).

    Args:
        height_ratio: height / diameter, > 0 (1: h = d).
        segments: vertices per ring, >= 3.
        diameter: metres, > 0.
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Grain of kind 'cylinder', ``primitive = ("cylinder", (r, half_height))``.
    """
    hr = _positive("height_ratio", height_ratio)
    n = _integer("segments", segments, 3)
    r = _positive("diameter", diameter) / 2.0
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    hh = hr * r
    phi = 2.0 * math.pi * np.arange(n) / n
    ring = np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)
    bottom = np.column_stack([ring, np.full(n, -hh)])
    top = np.column_stack([ring, np.full(n, hh)])
    v = np.vstack([bottom, top, [[0, 0, -hh], [0, 0, hh]]])
    i = np.arange(n)
    j = (i + 1) % n
    cb, ct = 2 * n, 2 * n + 1
    faces = np.concatenate([
        np.stack([i, j, n + j], 1), np.stack([i, n + j, n + i], 1),       # side
        np.stack([np.full(n, cb), j, i], 1),                               # bottom cap
        np.stack([np.full(n, ct), n + i, n + j], 1),                       # top cap
    ])
    return _grain("cylinder", v, faces, [v[: 2 * n]], hv,
                  {"height_ratio": hr, "segments": n, "diameter": 2 * r},
                  primitive=("cylinder", (r, hh)))


# -- noise-deformed grains -------------------------------------------------------------------

def _noise_params(amplitude, frequency, octaves, lacunarity, persistence, seed) -> dict:
    return {
        "amplitude": _nonnegative("amplitude", amplitude),
        "frequency": _positive("frequency", frequency),
        "octaves": _integer("octaves", octaves, 1, 12),
        "lacunarity": _positive("lacunarity", lacunarity),
        "persistence": _positive("persistence", persistence),
        "seed": _integer("seed", seed, 0),
    }


def _displace(points: np.ndarray, p: dict) -> np.ndarray:
    """Radial displacement ``x (1 + amplitude * fbm(frequency x))``, factor floored."""
    n = fbm(points, p["octaves"], p["frequency"], p["lacunarity"], p["persistence"], p["seed"])
    factor = np.maximum(1.0 + p["amplitude"] * n, MIN_RADIAL_FACTOR)
    return points * factor[:, None]


def perlin_grain(amplitude: float = 0.3, frequency: float = 1.0, octaves: int = 3,
                 lacunarity: float = 2.0, persistence: float = 0.5, subdivisions: int = 3,
                 seed: int = 0, max_hull_vertices: int = 32) -> Grain:
    """A "realistic" grain: a noise-displaced icosphere, then its convex hull (Particula).

    Each unit-icosphere vertex x moves to ``x (1 + amplitude * fbm(x))`` (radial factor
    floored at :data:`MIN_RADIAL_FACTOR`); the grain is the convex hull of the moved
    vertices. The full-resolution mesh is that hull (all its vertices); the collision part
    is the same hull capped to ``max_hull_vertices``.

    Args:
        amplitude: radial displacement relative to the unit radius, >= 0 (0: icosphere).
        frequency: noise frequency, cycles per unit radius, > 0.
        octaves: fBm octaves in [1, 12].
        lacunarity: frequency multiplier per octave, > 0.
        persistence: amplitude multiplier per octave, > 0.
        subdivisions: icosphere level in [0, 7] (3: 642 vertices).
        seed: integer >= 0; same seed, same grain.
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Unsized Grain of kind 'perlin' (base radius 1 m), centroid at the origin.
    """
    p = _noise_params(amplitude, frequency, octaves, lacunarity, persistence, seed)
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    v, _ = icosphere(subdivisions)
    hull_v, hull_f = convex_hull(_displace(v, p))
    return _grain("perlin", hull_v, hull_f, [hull_v], hv, {**p, "subdivisions": subdivisions})


def deformed_cube(amplitude: float = 0.3, frequency: float = 1.0, octaves: int = 3,
                  lacunarity: float = 2.0, persistence: float = 0.5, subdivisions: int = 3,
                  seed: int = 0, max_hull_vertices: int = 32) -> Grain:
    """A cube whose subdivided surface is displaced radially by fBm noise, then hulled.

    The surface of [-1, 1]^3 is sampled on a grid of ``2^subdivisions`` cells per edge;
    each point x moves to ``x (1 + amplitude * fbm(x))``; the grain is the convex hull.

    Args:
        amplitude: radial displacement relative to the distance from the centre, >= 0
            (0: the cube).
        frequency: noise frequency, cycles per unit half-edge, > 0.
        octaves, lacunarity, persistence: fBm settings as in :func:`perlin_grain`.
        subdivisions: in [0, 7]; 2^subdivisions grid cells per cube edge.
        seed: integer >= 0.
        max_hull_vertices: cap on the collision hull's vertices, >= 4.

    Returns:
        Unsized Grain of kind 'deformed_cube' (base half-edge 1 m), centroid at the origin.
    """
    p = _noise_params(amplitude, frequency, octaves, lacunarity, persistence, seed)
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    s = _integer("subdivisions", subdivisions, 0, 7)
    hull_v, hull_f = convex_hull(_displace(cube_surface_points(2 ** s), p))
    return _grain("deformed_cube", hull_v, hull_f, [hull_v], hv, {**p, "subdivisions": s})


# -- user meshes -----------------------------------------------------------------------------

MESH_CACHE_SIZE = 32
"""Decompositions of user meshes kept in memory (least recently used dropped first)."""
_MESH_CACHE: "OrderedDict[tuple, Grain]" = OrderedDict()


def example_mesh_path(name: str = "shell.obj") -> Path:
    """Path of an example mesh shipped in ``particula_mj.assets`` (default: a bowl-shaped
    thick shell, non-convex, for CoACD)."""
    try:
        path = Path(str(resources.files("particula_mj.assets").joinpath(name)))
        if path.is_file():
            return path
    except (ModuleNotFoundError, TypeError):
        pass
    path = Path(__file__).resolve().parents[2] / "assets" / name   # source checkout
    if not path.is_file():
        raise FileNotFoundError(f"example mesh {name!r}: not found in particula_mj.assets")
    return path


def _load_mesh(path: Path):
    import trimesh

    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise ValueError(f"mesh_path = '{path}': could not be read as a mesh ({exc})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ValueError(f"mesh_path = '{path}': contains no triangles")
    mesh.merge_vertices()
    mesh.remove_unreferenced_vertices()
    if not mesh.is_watertight:
        from trimesh.grouping import group_rows

        open_edges = len(group_rows(mesh.edges_sorted, require_count=1))
        raise ValueError(f"mesh_path = '{path}': mesh is not watertight ({open_edges} open edges); "
                         "a closed surface is required")
    if not mesh.is_winding_consistent:
        trimesh.repair.fix_winding(mesh)
    if mesh.volume < 0:
        mesh.invert()
    return np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int64)


def _coacd_parts(vertices: np.ndarray, faces: np.ndarray, options: Mapping[str, Any]) -> list[np.ndarray]:
    import coacd

    coacd.set_log_level("error")
    result = coacd.run_coacd(coacd.Mesh(vertices, faces), **options)
    return [np.asarray(pv, dtype=float) for pv, _ in result]


def mesh_grain(path: str | Path, max_hull_vertices: int = 32,
               coacd_options: Mapping[str, Any] | None = None, use_cache: bool = True) -> Grain:
    """A grain from a user mesh file (STL, OBJ or PLY).

    The mesh must be closed (watertight). A convex mesh (hull volume within
    :data:`CONVEX_TOLERANCE` of its own) becomes one part; a non-convex one is split by
    CoACD into convex parts that move as one rigid body. Every part is capped to
    ``max_hull_vertices``. The full-resolution mesh is the file's mesh, moved so that its
    solid centroid is the origin (for a shell the centroid may lie in the cavity).
    Decompositions are cached in memory per file content and settings (the last
    :data:`MESH_CACHE_SIZE`).

    Args:
        path: the mesh file.
        max_hull_vertices: cap on each part's vertices, >= 4.
        coacd_options: keyword arguments for ``coacd.run_coacd`` over
            :data:`COACD_DEFAULTS`, e.g. ``{"threshold": 0.1}``.
        use_cache: reuse an earlier decomposition of the same file and settings.

    Returns:
        Unsized Grain of kind 'mesh' (the file's units, taken as metres).

    Raises:
        FileNotFoundError: the file does not exist.
        ValueError: unsupported suffix, unreadable, or not watertight; names the file.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"mesh_path = '{path}': file not found")
    if path.suffix.lower() not in MESH_SUFFIXES:
        raise ValueError(f"mesh_path = '{path}': unsupported format {path.suffix!r}; "
                         f"allowed: {', '.join(MESH_SUFFIXES)}")
    hv = _integer("max_hull_vertices", max_hull_vertices, 4)
    options = {**COACD_DEFAULTS, **(coacd_options or {})}
    digest = hashlib.sha1(path.read_bytes()).hexdigest()
    key = (digest, path.suffix.lower(), hv, tuple(sorted(options.items())))
    if use_cache and key in _MESH_CACHE:
        _MESH_CACHE.move_to_end(key)
        return _MESH_CACHE[key]

    v, f = _load_mesh(path)
    vol = metrics.volume(v, f)
    hull_v, _ = convex_hull(v)
    from scipy.spatial import ConvexHull

    convex = ConvexHull(hull_v).volume <= vol * (1.0 + CONVEX_TOLERANCE)
    part_points = [v] if convex else _coacd_parts(v, f, options)
    grain = _grain("mesh", v, f, part_points, hv,
                   {"mesh_path": str(path), "convex": bool(convex), "coacd": dict(options) if not convex else None})
    if use_cache:
        _MESH_CACHE[key] = grain
        while len(_MESH_CACHE) > MESH_CACHE_SIZE:
            _MESH_CACHE.popitem(last=False)
    return grain


# -- factory ---------------------------------------------------------------------------------

def _from_shape(shape: GrainShape, seed: int) -> Grain:
    hv = shape.max_hull_vertices
    noise = dict(amplitude=shape.amplitude, frequency=shape.frequency, octaves=shape.octaves,
                 lacunarity=shape.lacunarity, persistence=shape.persistence,
                 subdivisions=shape.subdivisions, seed=seed, max_hull_vertices=hv)
    kind = shape.kind
    if kind == "sphere":
        return sphere(1.0, shape.subdivisions, hv)
    if kind == "ellipsoid":
        return ellipsoid(shape.semi_axes, shape.aspect_ratio, shape.subdivisions, hv)
    if kind == "box":
        return box(shape.box_ratios, hv)
    if kind == "cylinder":
        return cylinder(shape.height_ratio, max_hull_vertices=hv)
    if kind == "perlin":
        return perlin_grain(**noise)
    if kind == "deformed_cube":
        return deformed_cube(**noise)
    if kind == "mesh":
        if not shape.mesh_path:
            raise SpecError("mesh_path", shape.mesh_path, "a mesh file path is required for kind 'mesh'")
        return mesh_grain(shape.mesh_path, hv)
    raise SpecError("kind", kind, "must be one of " + ", ".join(repr(k) for k in SHAPE_KINDS))


def make_grain(shape: GrainShape, diameter: float, seed: int = 0) -> Grain:
    """Build one grain from a shape spec and scale it to a target diameter.

    Args:
        shape: the :class:`~particula_mj.spec.GrainShape` (kind, noise settings, sizing
            mode, hull cap, ...).
        diameter: target diameter, metres, > 0, in the sense of ``shape.sizing``.
        seed: integer >= 0 for the noise shapes (perlin, deformed_cube); other kinds ignore
            it (a user mesh is decomposed with CoACD's own fixed seed, so it is decomposed once).

    Returns:
        The sized Grain; ``params`` records the shape settings, ``seed``, ``diameter``,
        ``sizing`` and the applied ``scale``.

    Raises:
        ValueError (SpecError): a bad value, naming the parameter.
        FileNotFoundError: a missing mesh file.
    """
    if not isinstance(shape, GrainShape):
        raise SpecError("shape", shape, "must be a GrainShape")
    d = _positive("diameter", diameter)
    s = _integer("seed", seed, 0)
    grain = _from_shape(shape, s)
    sized = size_grain(grain, d, shape.sizing)
    return replace(sized, params=MappingProxyType({"kind": shape.kind, **sized.params, "seed": s}))


__all__ = [
    "MIN_RADIAL_FACTOR", "COACD_DEFAULTS", "CONVEX_TOLERANCE", "MESH_SUFFIXES",
    "icosphere", "cube_surface_points", "sphere", "ellipsoid", "box", "cube", "cylinder",
    "perlin_grain", "deformed_cube", "mesh_grain", "example_mesh_path", "make_grain",
]
