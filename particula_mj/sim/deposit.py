"""Where and when grains are released, and when a layer is at rest.

Grains are released above the pile at random x-y positions inside the container, each tested
against the bounding spheres of the grains already in the air (and the pile top), at the
spec's deposition rate (or as fast as the free space at the release height allows), with a
random orientation and a small downward velocity (so a just-released grain is not mistaken
for a resting one by the sleep test).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from ..container import footprint_area, random_in_footprint
from ..errors import ContainerFull
from ..pack import ContainerGeometry

RELEASE_TRIES = 12
"""Random x-y positions tried per grain per release tick before it waits for the next tick."""


@dataclass(frozen=True)
class Release:
    """Grains released in one tick.

    Attributes:
        indices: (k,) grain ids.
        position: (k, 3) centroid positions, m.
        quaternion: (k, 4) orientations (w, x, y, z).
        velocity: (k, 3) initial linear velocities, m/s.
    """

    indices: np.ndarray
    position: np.ndarray
    quaternion: np.ndarray
    velocity: np.ndarray


class Depositor:
    """Plans releases for one layer.

    Args:
        container: the container.
        radius: (n,) bounding radius of every grain of the pack, m.
        pending: grain ids of this layer in release order.
        rate: grains per simulated second, or None (no limit beyond free space).
        drop_height: release height above the pile top, in mean diameters of the layer.
        ceiling: highest allowed centroid height, m (walls' top minus a margin).
        rng: random stream.
        gravity: m/s^2.
    """

    def __init__(self, container: ContainerGeometry, radius: np.ndarray, pending: np.ndarray,
                 rate: float | None, drop_height: float, ceiling: float, rng: np.random.Generator,
                 gravity: float = 9.81):
        self.c = container
        self.radius = radius
        self.pending = list(int(i) for i in pending)
        self.rate = rate
        self.credit = 0.0
        self.ceiling = ceiling
        d_mean = 2 * float(np.mean(radius[pending])) if len(pending) else 0.0
        self.drop = drop_height * d_mean
        self.rng = rng
        self.v0 = math.sqrt(2 * gravity * 0.5 * d_mean)
        # without a rate, at most a quarter of the release plane is filled per tick
        grain_area = math.pi * (d_mean / 2) ** 2 + 1e-30
        self.per_tick_cap = None if rate is not None else max(1, int(0.25 * footprint_area(container) / grain_area))

    @property
    def done(self) -> bool:
        return not self.pending

    def tick(self, dt: float, pile_top: float, airborne_pos: np.ndarray, airborne_r: np.ndarray) -> Release | None:
        """Release what fits now.

        Args:
            dt: simulated time since the last tick, s.
            pile_top: height of the resting pile's top, m.
            airborne_pos: (k, 3) centroids of grains that could overlap a new one, m.
            airborne_r: (k,) their bounding radii, m.
        """
        if not self.pending:
            return None
        if self.rate is not None:
            self.credit = min(self.credit + self.rate * dt, max(1.0, self.rate * dt) + 1.0)
            budget = int(self.credit)
        else:
            budget = self.per_tick_cap
        out_i, out_p = [], []
        pos = list(airborne_pos)
        rad = list(airborne_r)
        while self.pending and len(out_i) < budget:
            i = self.pending[0]
            r = self.radius[i]
            z = min(pile_top + self.drop + r, self.ceiling - r)
            if z < pile_top + r:
                raise ContainerFull(pile_top, self.ceiling)
            cand = random_in_footprint(self.c, r * 1.02, self.rng, RELEASE_TRIES)
            placed = None
            p_arr = np.asarray(pos).reshape(-1, 3)
            r_arr = np.asarray(rad)
            for xy in cand:
                p = np.array([xy[0], xy[1], z])
                if len(p_arr) == 0 or np.all(np.linalg.norm(p_arr - p, axis=1) >= r_arr + r):
                    placed = p
                    break
            if placed is None:
                break
            self.pending.pop(0)
            out_i.append(i)
            out_p.append(placed)
            pos.append(placed)
            rad.append(r)
        if not out_i:
            return None
        if self.rate is not None:
            self.credit -= len(out_i)
        k = len(out_i)
        quat = Rotation.random(k, random_state=self.rng).as_quat()[:, [3, 0, 1, 2]]
        vel = np.zeros((k, 3))
        vel[:, 2] = -self.v0
        return Release(np.array(out_i), np.array(out_p), quat, vel)


def pile_top(pos: np.ndarray, radius: np.ndarray, speed: np.ndarray, slow: float) -> float:
    """Height of the resting pile's top: the highest top of a slow grain, 0 for an empty
    container.

    Args:
        pos: (k, 3) centroids; radius: (k,) bounding radii; speed: (k,) m/s.
        slow: speed below which a grain counts as resting, m/s.
    """
    rest = speed < slow
    if not rest.any():
        return 0.0
    tops = pos[rest, 2] + radius[rest]
    return float(np.max(tops))
