"""Grain generation: shapes, seeded noise, sizing modes and shape metrics.

``make_grain(shape, diameter, seed)`` is the entry point; the shape generators, sizing and
metrics functions are re-exported here for direct use.
"""

from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.grains.hull import cap_hull, convex_hull, convex_part, hull_planes
from particula_mj.grains.metrics import (
    GrainMetrics,
    centroid,
    equivalent_diameter,
    grain_metrics,
    inertia_tensor,
    mean_curvature,
    principal_axes,
    sphericity,
    surface_area,
    volume,
)
from particula_mj.grains.noise import fbm, perlin, permutation
from particula_mj.grains.shapes import (
    box,
    cube,
    cylinder,
    deformed_cube,
    ellipsoid,
    example_mesh_path,
    icosphere,
    make_grain,
    mesh_grain,
    perlin_grain,
    sphere,
)
from particula_mj.grains.solid import CollidedSolid, collided_solid
from particula_mj.grains.sizing import SizeMeasures, scale_factor, size_grain, size_measures

__all__ = [
    "ConvexPart", "Grain",
    "make_grain", "sphere", "ellipsoid", "box", "cube", "cylinder", "perlin_grain",
    "deformed_cube", "mesh_grain", "example_mesh_path", "icosphere",
    "size_grain", "scale_factor", "size_measures", "SizeMeasures",
    "GrainMetrics", "grain_metrics", "volume", "surface_area", "centroid", "sphericity",
    "equivalent_diameter", "mean_curvature", "principal_axes", "inertia_tensor",
    "CollidedSolid", "collided_solid",
    "fbm", "perlin", "permutation",
    "convex_hull", "convex_part", "cap_hull", "hull_planes",
]
