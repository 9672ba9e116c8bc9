"""Scaling a grain to a target diameter D: the three sizing modes.

Every mode sizes the **collided solid**, the geometry MuJoCo simulates and the pack reports
(:func:`~particula_mj.grains.solid.collided_solid`: the exact primitive, or the union of
the capped convex hulls); the full-resolution surface is scaled by the same factor, so it
may reach a little beyond the collided solid.

* ``'volume'``: the collided volume equals that of the sphere of diameter D, pi D^3 / 6
  (the target volume);
* ``'inside_sphere'``: the collided solid is inscribed in the sphere of diameter D centred
  at its centroid (largest distance of a hull vertex from the centroid = D / 2); its
  volume is then whatever the shape gives, below pi D^3 / 6;
* ``'contains_sphere'``: the sphere of diameter D centred at the centroid is inscribed in
  the collided solid (smallest distance from the centroid to the face planes of its convex
  hull = D / 2; for several CoACD parts, the hull of their union); its volume is then above
  pi D^3 / 6.

A sphere sized to D by any mode has radius exactly D / 2 (the primitive is simulated; its
inscribed icosphere mesh is a little smaller).

Size *distributions* (which D each grain gets) live in
:mod:`particula_mj.grains.distributions`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import MappingProxyType

import numpy as np

from particula_mj.grains.grain import ConvexPart, Grain
from particula_mj.grains.solid import collided_solid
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


def size_measures(grain: Grain) -> SizeMeasures:
    """Volume, circumradius and inradius of the grain's collided solid (analytic for
    primitives; see :func:`~particula_mj.grains.solid.collided_solid`)."""
    solid = collided_solid(grain)
    return SizeMeasures(solid.volume, solid.circumradius, solid.inradius)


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


__all__ = ["SizeMeasures", "size_measures", "scale_factor", "size_grain"]
