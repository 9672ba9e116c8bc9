"""Scaling a grain to a target diameter D: the three sizing modes.

* ``'volume'``: the grain's volume equals that of the sphere of diameter D, pi D^3 / 6;
* ``'inside_sphere'``: the grain is inscribed in the sphere of diameter D centred at its
  centroid (largest vertex distance from the centroid = D / 2);
* ``'contains_sphere'``: the sphere of diameter D centred at the centroid is inscribed in
  the grain (smallest distance from the centroid to the face planes of the grain's convex
  hull = D / 2; for a non-convex grain that is the hull, not the surface).

For the exact MuJoCo primitives (``grain.primitive`` set: sphere, ellipsoid, box, cylinder)
the measures are the primitive's analytic ones, because the primitive is what is simulated:
a sphere sized to D by any mode has radius exactly D / 2, and its volume is pi D^3 / 6 (its
inscribed icosphere mesh is a little smaller). Other grains are measured on their
full-resolution mesh.

Size *distributions* (which D each grain gets) live in
:mod:`particula_mj.grains.distributions`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import MappingProxyType

import numpy as np

from particula_mj.grains import metrics
from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.grains.hull import hull_planes
from particula_mj.spec import SIZING_MODES, SpecError


@dataclass(frozen=True)
class SizeMeasures:
    """The three size measures of a grain, about its centroid (the origin).

    Attributes:
        volume: solid volume, m^3.
        circumradius: largest distance from the centroid to the surface, m.
        inradius: radius of the largest centroid-centred sphere inside the (hull of the)
            grain, m.
    """

    volume: float
    circumradius: float
    inradius: float


def primitive_measures(geom_type: str, size: tuple[float, ...]) -> SizeMeasures:
    """Analytic measures of a centred MuJoCo primitive.

    Args:
        geom_type: 'sphere', 'ellipsoid', 'box' or 'cylinder'.
        size: MuJoCo size: (r,), (a, b, c), half-sizes (hx, hy, hz), (r, half_height).
    """
    try:
        vol = metrics.primitive_solid(geom_type, size)["volume"]
    except ValueError:
        raise SpecError("primitive", geom_type, "must be one of 'sphere', 'ellipsoid', 'box', 'cylinder'") from None
    s = [float(x) for x in size]
    if geom_type in ("sphere", "ellipsoid"):
        return SizeMeasures(vol, max(s), min(s))
    if geom_type == "box":
        return SizeMeasures(vol, math.sqrt(sum(x * x for x in s)), min(s))
    return SizeMeasures(vol, math.hypot(s[0], s[1]), min(s))     # cylinder (r, half_height)


def size_measures(grain: Grain) -> SizeMeasures:
    """Volume, circumradius and inradius of a grain (analytic for primitives)."""
    if grain.primitive is not None:
        return primitive_measures(*grain.primitive)
    v = np.asarray(grain.vertices, dtype=float)
    _, offsets = hull_planes(v)
    return SizeMeasures(
        volume=metrics.volume(v, grain.faces),
        circumradius=float(np.linalg.norm(v, axis=1).max()),
        inradius=float(max(-offsets.max(), 0.0)),
    )


def scale_factor(grain: Grain, diameter: float, mode: str = "volume") -> float:
    """Uniform scale that brings ``grain`` to the target ``diameter`` in sizing ``mode``.

    Args:
        grain: a grain with its centroid at the origin.
        diameter: target diameter D, metres, > 0.
        mode: 'volume', 'inside_sphere' or 'contains_sphere'.

    Returns:
        The factor f > 0 (apply with ``grain.scaled(f)``).
    """
    if not (isinstance(diameter, (int, float, np.number)) and not isinstance(diameter, bool)
            and math.isfinite(diameter) and diameter > 0):
        raise SpecError("diameter", diameter, "must be a finite number > 0 (metres)")
    if mode not in SIZING_MODES:
        raise SpecError("sizing", mode, "must be one of " + ", ".join(repr(m) for m in SIZING_MODES))
    m = size_measures(grain)
    d = float(diameter)
    if mode == "volume":
        measure, target = m.volume, math.pi * d ** 3 / 6.0
        if not measure > 0:
            raise SpecError("grain", grain.kind, "has no positive volume to size by")
        return (target / measure) ** (1.0 / 3.0)
    measure = m.circumradius if mode == "inside_sphere" else m.inradius
    if not measure > 0:
        raise SpecError("sizing", mode, f"the {grain.kind} grain has a zero {mode} radius; use 'volume'")
    return (d / 2.0) / measure


def size_grain(grain: Grain, diameter: float, mode: str = "volume") -> Grain:
    """Return ``grain`` scaled to the target diameter in sizing ``mode``.

    ``params`` gains ``diameter`` (m), ``sizing`` and ``scale`` (the applied factor). The
    returned arrays are read-only, like those of the shape generators.
    """
    f = scale_factor(grain, diameter, mode)
    sized = grain.scaled(f)
    params = {**grain.params, "diameter": float(diameter), "sizing": mode, "scale": f}
    parts = tuple(ConvexPart(_readonly(p.vertices), p.faces) for p in sized.parts)
    return replace(sized, vertices=_readonly(sized.vertices), parts=parts, params=MappingProxyType(params))


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.flags.writeable = False
    return a


__all__ = ["SizeMeasures", "primitive_measures", "size_measures", "scale_factor", "size_grain"]
