"""The rest rule both backends use: how fast a pack still moves, for its rest test.

At each check (a settle tick of backend 'cpu', :mod:`.settle`; a chunk end of backend 'mjx',
:mod:`.mjx.protocol`) the pack's *rest speed* is its fastest grain's speed at that instant,
or, if lower, the fastest *mean* speed of a grain over a recent interval (net displacement
over the interval, :func:`mean_speed`; backend 'cpu': the last tick, or the last 0.2 s once
a rest phase is damped, :data:`.settle.QUENCHED_WINDOW_SECONDS`; backend 'mjx': since the
previous chunk end). A pack is
at rest once its rest speed has been below the phase's threshold at several checks in a row
(the threshold, the interval and the count are each backend's own).

The mean speed recognises a jammed frictionless pack: with nothing but the contacts' normal
damping, its grains jitter in their cages (solver noise) faster than the settle speed at any
instant, but go nowhere. A grain that falls, slides along a floor or circles along a wall
moves about as fast on average as at any instant, so it still keeps the pack from resting.
Numpy only, so that the device side of backend 'mjx' can use it.
"""

from __future__ import annotations

from collections import deque

import numpy as np


def mean_speed(start: np.ndarray, end: np.ndarray, interval: float) -> np.ndarray:
    """Fastest net displacement over an interval, divided by it.

    Args:
        start, end: (..., n, 3) grain positions at the previous check and now, m (n may be 0).
        interval: simulated s between them (> 0).

    Returns:
        (...,) m/s (0 for no grains).
    """
    shift = np.linalg.norm(np.asarray(end, float) - np.asarray(start, float), axis=-1)
    return shift.max(axis=-1, initial=0.0) / interval


def mean_speed_of(ids_before: np.ndarray, start: np.ndarray, ids: np.ndarray, end: np.ndarray,
                  interval: float) -> float:
    """:func:`mean_speed` of a set of grains that may have changed since the last check.

    Args:
        ids_before, start: (k0,) sorted grain ids at the last check and their (k0, 3) positions.
        ids, end: (k,) sorted grain ids now and their (k, 3) positions, m.
        interval: simulated s since the last check.

    Returns:
        m/s; inf when a grain of ``ids`` was not there at the last check (it was just
        released, so it has no mean speed) or no time has passed. Grains gone since (frozen,
        cemented) drop out.
    """
    at = np.searchsorted(ids_before, ids)
    if interval <= 0 or np.any(at >= len(ids_before)) or np.any(ids_before[np.minimum(at, len(ids_before) - 1)] != ids):
        return float("inf")
    return float(mean_speed(start[at], end, interval))


class MeanSpeedWindow:
    """The fastest grain's mean speed over the last ``window`` s of checks.

    Feed it each check's grains (:meth:`update`); it compares them with the newest earlier
    check at least ``window`` s old (or the oldest it has, early in a phase: a shorter
    interval, which can only give a higher mean speed to a jittering grain).

    Args:
        window: simulated s (>= 0; 0 or less than the checks' spacing: the previous check).

    Attributes:
        window: may be changed between updates (a phase that is damped widens it).
        reference: (ids, (k, 3) positions, time) of the check the last update compared
            with (None before the second update).
    """

    def __init__(self, window: float):
        self.window = float(window)
        self.reference: tuple | None = None
        self._past: deque = deque()          # (ids, (k, 3) positions, time), oldest first

    def update(self, ids: np.ndarray, pos: np.ndarray, time: float) -> float:
        """The check now: (k,) sorted grain ids, their (k, 3) positions (m), simulated s.

        Returns:
            :func:`mean_speed_of` since the reference check, m/s (inf at the first check).
        """
        past = self._past
        while len(past) > 1 and time - past[1][2] >= self.window * (1 - 1e-9):
            past.popleft()
        self.reference = past[0] if past else None
        speed = mean_speed_of(*past[0][:2], ids, pos, time - past[0][2]) if past else float("inf")
        past.append((np.array(ids), np.array(pos, float), float(time)))
        return speed


def rest_speed(fastest, mean) -> np.ndarray:
    """The speed a rest test compares with its threshold: the fastest grain's speed now
    (..., m/s) or, if lower, the fastest mean speed over the rule's interval (..., m/s;
    :func:`mean_speed`, ``inf`` where unknown)."""
    return np.minimum(np.asarray(fastest, float), np.asarray(mean, float))


__all__ = ["mean_speed", "mean_speed_of", "MeanSpeedWindow", "rest_speed"]
