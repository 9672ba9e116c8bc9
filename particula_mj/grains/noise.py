"""Seeded improved Perlin noise and fractal Brownian motion (fBm), vectorised over points.

The gradient noise is Ken Perlin's *improved* noise: a 256-entry permutation table (here
shuffled from a ``numpy.random.Generator`` seed instead of Perlin's fixed table), the twelve
cube-edge gradients picked by ``hash & 15``, and the quintic fade ``6t^5 - 15t^4 + 10t^3``
that makes the noise C2-continuous across lattice cells. The noise is zero at integer
lattice points and periodic with period 256 in each coordinate.

:func:`fbm` sums octaves in the LibNoise convention used by Particula (first octave weight
1, each further octave's frequency times ``lacunarity`` and weight times ``persistence``;
the sum is not normalised). Each octave draws its own permutation table and a random
lattice offset from the one seed, so octaves are independent and no sample point sits on
the lattice by construction.

References:
    Perlin, K. (2002). Improving noise. ACM Transactions on Graphics 21(3), 681-682.
"""

from __future__ import annotations

import numpy as np

PERIOD = 256


def permutation(seed: int | np.random.Generator = 0) -> np.ndarray:
    """A doubled permutation table for :func:`perlin`.

    Args:
        seed: integer seed or a ``numpy.random.Generator`` (consumed: one shuffle).

    Returns:
        (512,) int64: a random permutation of 0..255, repeated twice (so ``p[i + j]``
        never needs a modulo for ``i, j < 256``).
    """
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    p = rng.permutation(PERIOD).astype(np.int64)
    return np.concatenate([p, p])


def fade(t: np.ndarray) -> np.ndarray:
    """Perlin's quintic fade ``6t^5 - 15t^4 + 10t^3`` (zero first and second derivative at 0, 1)."""
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def _grad(h: np.ndarray, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Dot product of the gradient picked by ``h & 15`` with the offset (x, y, z)."""
    h = h & 15
    u = np.where(h < 8, x, y)
    v = np.where(h < 4, y, np.where((h == 12) | (h == 14), x, z))
    return np.where(h & 1, -u, u) + np.where(h & 2, -v, v)


def perlin(points: np.ndarray, perm: np.ndarray | None = None, seed: int = 0) -> np.ndarray:
    """Improved Perlin noise at 3-D points.

    Args:
        points: (n, 3) float, noise-space coordinates (one lattice cell per unit).
        perm: (512,) int table from :func:`permutation`; built from ``seed`` when None.
        seed: used only when ``perm`` is None.

    Returns:
        (n,) float noise values, roughly in [-1, 1]; exactly 0 at integer points.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points: shape {pts.shape}: must be (n, 3)")
    p = permutation(seed) if perm is None else np.asarray(perm, dtype=np.int64)
    if p.shape != (2 * PERIOD,):
        raise ValueError(f"perm: shape {p.shape}: must be ({2 * PERIOD},), see permutation()")

    floor = np.floor(pts)
    cell = floor.astype(np.int64) & (PERIOD - 1)
    f = pts - floor                       # position inside the cell, [0, 1)
    X, Y, Z = cell[:, 0], cell[:, 1], cell[:, 2]
    x, y, z = f[:, 0], f[:, 1], f[:, 2]
    u, v, w = fade(x), fade(y), fade(z)

    A = p[X] + Y
    AA = p[A] + Z
    AB = p[A + 1] + Z
    B = p[X + 1] + Y
    BA = p[B] + Z
    BB = p[B + 1] + Z

    def lerp(t, a, b):
        return a + t * (b - a)

    x1, y1, z1 = x - 1.0, y - 1.0, z - 1.0
    return lerp(
        w,
        lerp(v, lerp(u, _grad(p[AA], x, y, z), _grad(p[BA], x1, y, z)),
             lerp(u, _grad(p[AB], x, y1, z), _grad(p[BB], x1, y1, z))),
        lerp(v, lerp(u, _grad(p[AA + 1], x, y, z1), _grad(p[BA + 1], x1, y, z1)),
             lerp(u, _grad(p[AB + 1], x, y1, z1), _grad(p[BB + 1], x1, y1, z1))),
    )


def fbm(
    points: np.ndarray,
    octaves: int = 3,
    frequency: float = 1.0,
    lacunarity: float = 2.0,
    persistence: float = 0.5,
    seed: int = 0,
) -> np.ndarray:
    """Fractal Brownian motion: a weighted sum of Perlin octaves.

    ``sum_k persistence^k * perlin(points * frequency * lacunarity^k + offset_k, perm_k)``
    for ``k = 0 .. octaves-1``; ``perm_k`` and ``offset_k`` (uniform in [0, 256)^3) are
    drawn in order from ``numpy.random.default_rng(seed)``.

    Args:
        points: (n, 3) float, sample points (for a grain: the unit sphere or cube surface).
        octaves: number of octaves, >= 1.
        frequency: base frequency, cycles per unit length of ``points``, > 0.
        lacunarity: frequency multiplier per octave, > 0.
        persistence: weight multiplier per octave, > 0.
        seed: integer >= 0; the same seed gives the same field.

    Returns:
        (n,) float. Not normalised: the range grows with ``sum_k persistence^k``.
    """
    if not (isinstance(octaves, (int, np.integer)) and octaves >= 1):
        raise ValueError(f"octaves = {octaves!r}: must be an integer >= 1")
    for name, val in (("frequency", frequency), ("lacunarity", lacunarity), ("persistence", persistence)):
        if not (np.isfinite(val) and val > 0):
            raise ValueError(f"{name} = {val!r}: must be a finite number > 0")
    pts = np.asarray(points, dtype=float)
    rng = np.random.default_rng(seed)
    total = np.zeros(len(pts))
    freq, weight = float(frequency), 1.0
    for _ in range(int(octaves)):
        perm = permutation(rng)
        offset = rng.uniform(0.0, PERIOD, size=3)
        total += weight * perlin(pts * freq + offset, perm)
        freq *= lacunarity
        weight *= persistence
    return total


__all__ = ["PERIOD", "permutation", "fade", "perlin", "fbm"]
