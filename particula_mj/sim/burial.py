"""Burial freezing: grains at rest deep under the pile's local surface become static geometry.

A pile is one MuJoCo constraint island, and MuJoCo sleeps whole islands: while grains keep
landing on top, every grain of the pile stays awake and in the solver, though those a few
diameters down no longer move (measured on a 1000-sphere pour: from 0.6 s to the end at
1.6 s simulated every grain was awake, 40 % of them more than 4 diameters deep at a median
speed of 0.4 mm/s). Freezing such grains (what cementing does: static geometry, no joint)
cuts the island to the surface layer; they keep their poses, and are live again before a
phase that shakes or presses and for the output's contacts (:meth:`.cpu.Simulation.thaw`).

**The rule** (checked every ``solver.freeze_interval`` s simulated, :class:`BurialFreezer`):
a released grain is frozen when, at two checks in a row, it was slower than the settle speed
(times :data:`SPEED_SHARE`, 1) and its top lay more than ``solver.freeze_depth`` mean diameters
under the local free surface.
The local surface: the footprint is cut into square cells of :data:`SURFACE_CELL` mean
diameters; a cell's height is the highest top (centroid height + bounding radius) of a grain
at rest in it (slower than ``slow``, or static); a grain's local surface is the lowest cell
height among its cell and the 8 around it (an empty cell counts as the floor, so a grain next
to a hole or a bare floor is never deep). Each freeze recompiles the scene
(:meth:`.cpu.Simulation.rebuild`), so grains are frozen in batches: at least
:data:`MIN_BATCH` grains and :data:`MIN_SHARE` of the live ones.

**What it changes** (benchmarks/freezing.py, RESULTS.md): at 2000 spheres and 2000 Perlin
grains (5 seeds, 4 d) interior porosity and coordination agree with freezing off within
their 95 % intervals; seed by seed, Perlin packs came out 0.0014 looser with 0.066 fewer
contacts a grain (a frozen grain stops creeping into contact with its neighbours), spheres
showed no resolved change. **What it saves** depends on how deep the pile gets: 0.77x the
CPU time at 2000 Perlin grains and 0.57x the wall time at 5000 spheres (one seed), but
1.17x (a cost; median, 0.71-1.48x by seed) at 2000 spheres (a pile ~9 diameters deep). There
the pour is faster, but a frozen grain was only slower than the settle speed, not still: thawed
under the pile that grew on it, the bed resumes its creep at once (the top sinks 3-7 % of a
diameter, against 1 % without freezing) and the re-open replay repairs that with every grain
live (benchmarks/thaw_settling.py). Freezing only slower grains (:data:`SPEED_SHARE` 0.1-0.3)
removes most of that repair at 2000 spheres but made 5000 spheres 1.3-1.5x slower.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import container
from .cpu import STATIC, Simulation

SURFACE_CELL = 2.0
"""Cell size of the local-surface estimate, mean diameters."""
MIN_BATCH = 50
"""Fewest grains frozen at once (each freeze recompiles the scene)."""
MIN_SHARE = 0.1
"""Fewest grains frozen at once, as a share of the live grains."""
SPEED_SHARE = 1.0
"""A grain is frozen only while slower than this share of the settle speed (see the module
docstring for 0.1 and 0.3)."""


def local_depth(c, pos: np.ndarray, radius: np.ndarray, resting: np.ndarray, cell: float) -> np.ndarray:
    """(k,) depth of each grain's top under the local free surface, m (see the module docstring).

    Args:
        c: the container.
        pos: (k, 3) grain centroids, m (floor at z = 0).
        radius: (k,) bounding radii, m.
        resting: (k,) bool, grains at rest (they alone make the surface).
        cell: cell size, m.
    """
    half = np.array(container.half_extent(c))
    ncell = np.maximum(1, np.floor(2 * half / cell).astype(int))
    ij = np.clip(((pos[:, :2] + half) / (2 * half) * ncell).astype(int), 0, ncell - 1)
    top = np.zeros(tuple(ncell))
    np.maximum.at(top, (ij[resting, 0], ij[resting, 1]), pos[resting, 2] + radius[resting])
    centres = [(np.arange(k) + 0.5) / k * 2 * h - h for k, h in zip(ncell, half)]
    cx, cy = np.meshgrid(*centres, indexing="ij")
    xyz = np.stack([cx.ravel(), cy.ravel(), np.zeros(cx.size)], axis=1)
    outside = ~container.inside_container(c, xyz, np.zeros(len(xyz))).reshape(top.shape)
    top[outside] = np.inf  # cells outside a cylinder's wall do not lower the surface
    pad = np.pad(top, 1, constant_values=np.inf)
    low = np.min([pad[1 + di:1 + di + ncell[0], 1 + dj:1 + dj + ncell[1]]
                  for di in (-1, 0, 1) for dj in (-1, 0, 1)], axis=0)
    return low[ij[:, 0], ij[:, 1]] - (pos[:, 2] + radius)


def buried_at_rest(sim: Simulation, depth: float, gravity: float = 9.81) -> np.ndarray:
    """Ids of released grains slower than the settle speed whose top lies more than ``depth``
    mean diameters under the local free surface (:func:`local_depth`)."""
    live = sim.live()
    if len(live) == 0:
        return live
    pop = sim.pop
    fixed = np.flatnonzero(np.isin(sim.status, STATIC))
    ids = np.concatenate([live, fixed])
    pos = np.vstack([sim.qpos(live)[:, :3], sim.final_pose[fixed, :3]])
    speed = np.concatenate([sim.speeds(live), np.zeros(len(fixed))])
    d = float(pop.diameter.mean())
    resting = speed < 0.1 * math.sqrt(gravity * d)  # the pile-top test of the pour
    under = local_depth(pop.container, pos, pop.radius[ids], resting, SURFACE_CELL * d)[:len(live)]
    return live[(under > depth * d) & (speed[:len(live)] < SPEED_SHARE * sim.opts.settle_speed)]


@dataclass
class BurialFreezer:
    """Freezes buried grains at rest (see the module docstring); call it after every tick.

    Attributes:
        depth: mean diameters under the local surface.
        interval: simulated s between checks.
        gravity: m/s^2.
        frozen: grains frozen so far.
        events: freezes so far (each one a recompile).
    """

    depth: float
    interval: float
    gravity: float = 9.81
    frozen: int = 0
    events: int = 0
    _next: float = -math.inf
    _candidates: np.ndarray = field(default_factory=lambda: np.zeros(0, int))

    def __call__(self, sim: Simulation) -> None:
        now = sim.data.time
        if now < self._next:
            return
        self._next = now + self.interval - 0.5 * sim.opts.timestep
        found = buried_at_rest(sim, self.depth, self.gravity)
        ready = np.intersect1d(found, self._candidates)
        self._candidates = found
        if len(ready) >= max(MIN_BATCH, MIN_SHARE * len(sim.live())):
            sim.freeze(ready)
            self.frozen += len(ready)
            self.events += 1
            self._candidates = np.setdiff1d(found, ready)

    def diagnostics(self) -> dict:
        return {"frozen": self.frozen, "freeze_events": self.events}


__all__ = ["SURFACE_CELL", "MIN_BATCH", "MIN_SHARE", "local_depth", "buried_at_rest", "BurialFreezer"]
