"""Improved Perlin noise and fBm: against a scalar transcription of Perlin (2002), lattice
zeros, range, continuity, periodicity and seeding."""

import math

import numpy as np
import pytest

from particula_mj.grains import noise


def _scalar_noise(x, y, z, p):
    """Perlin's reference algorithm, one point at a time, for a given doubled table ``p``."""
    def fade(t):
        return t * t * t * (t * (t * 6 - 15) + 10)

    def lerp(t, a, b):
        return a + t * (b - a)

    def grad(h, x, y, z):
        h &= 15
        u = x if h < 8 else y
        v = y if h < 4 else (x if h in (12, 14) else z)
        return (u if h & 1 == 0 else -u) + (v if h & 2 == 0 else -v)

    X, Y, Z = int(math.floor(x)) & 255, int(math.floor(y)) & 255, int(math.floor(z)) & 255
    x, y, z = x - math.floor(x), y - math.floor(y), z - math.floor(z)
    u, v, w = fade(x), fade(y), fade(z)
    A = p[X] + Y; AA = p[A] + Z; AB = p[A + 1] + Z          # noqa: E702
    B = p[X + 1] + Y; BA = p[B] + Z; BB = p[B + 1] + Z      # noqa: E702
    return lerp(w, lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                        lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                        lerp(u, grad(p[AB + 1], x, y - 1, z - 1), grad(p[BB + 1], x - 1, y - 1, z - 1))))


def test_matches_scalar_reference():
    perm = noise.permutation(7)
    pts = np.random.default_rng(1).uniform(-300, 300, size=(300, 3))
    ref = np.array([_scalar_noise(*p, perm) for p in pts])
    np.testing.assert_allclose(noise.perlin(pts, perm), ref, rtol=0, atol=1e-12)


def test_permutation_is_seeded_shuffle():
    p = noise.permutation(3)
    assert p.shape == (512,)
    assert sorted(p[:256]) == list(range(256))
    np.testing.assert_array_equal(p[:256], p[256:])
    np.testing.assert_array_equal(p, noise.permutation(3))
    assert not np.array_equal(p, noise.permutation(4))


def test_zero_on_lattice_and_bounded():
    lattice = np.random.default_rng(0).integers(-1000, 1000, size=(500, 3)).astype(float)
    np.testing.assert_allclose(noise.perlin(lattice, seed=5), 0.0, atol=1e-15)
    pts = np.random.default_rng(2).uniform(-40, 40, size=(200_000, 3))
    n = noise.perlin(pts, seed=5)
    assert np.abs(n).max() <= 1.0
    assert abs(n.mean()) < 0.01 and 0.2 < n.std() < 0.35


def test_fade_is_quintic():
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(noise.fade(t), 6 * t**5 - 15 * t**4 + 10 * t**3, atol=1e-15)
    assert noise.fade(np.array([0.0, 0.5, 1.0])).tolist() == [0.0, 0.5, 1.0]


def test_smooth_across_cell_faces():
    """Value and first and second derivatives are continuous across x = integer (C2 fade)."""
    rng = np.random.default_rng(3)
    yz = rng.uniform(0, 10, size=(50, 2))
    perm = noise.permutation(11)
    h = 1e-4

    def at(x):
        return noise.perlin(np.column_stack([np.full(len(yz), x), yz]), perm)

    x0 = 4.0
    left = (at(x0) - at(x0 - h)) / h
    right = (at(x0 + h) - at(x0)) / h
    np.testing.assert_allclose(left, right, atol=1e-3)
    second_left = (at(x0) - 2 * at(x0 - h) + at(x0 - 2 * h)) / h**2
    second_right = (at(x0 + 2 * h) - 2 * at(x0 + h) + at(x0)) / h**2
    np.testing.assert_allclose(second_left, second_right, atol=5e-2)


def test_periodic_256():
    pts = np.random.default_rng(4).uniform(0, 5, size=(100, 3))
    perm = noise.permutation(0)
    np.testing.assert_allclose(noise.perlin(pts + [256, -512, 768], perm), noise.perlin(pts, perm), atol=1e-9)


def test_fbm_seeding_and_octaves():
    pts = np.random.default_rng(5).normal(size=(400, 3))
    a = noise.fbm(pts, octaves=3, frequency=2.0, seed=9)
    np.testing.assert_array_equal(a, noise.fbm(pts, octaves=3, frequency=2.0, seed=9))
    assert not np.allclose(a, noise.fbm(pts, octaves=3, frequency=2.0, seed=10))
    # first octave alone: the permutation and offset drawn first from the seed
    rng = np.random.default_rng(9)
    perm, offset = noise.permutation(rng), rng.uniform(0, 256, size=3)
    np.testing.assert_allclose(noise.fbm(pts, octaves=1, frequency=2.0, seed=9),
                               noise.perlin(pts * 2.0 + offset, perm), atol=1e-15)
    # more octaves add (weaker) detail; the sum of weights bounds the range
    b = noise.fbm(pts, octaves=6, frequency=2.0, persistence=0.5, seed=9)
    assert np.abs(b).max() <= sum(0.5**k for k in range(6))
    assert 0 < np.abs(b - a).max() < 0.5


@pytest.mark.parametrize("kwargs, name", [
    ({"octaves": 0}, "octaves"), ({"frequency": 0.0}, "frequency"),
    ({"lacunarity": -1.0}, "lacunarity"), ({"persistence": float("nan")}, "persistence"),
])
def test_fbm_rejects_bad_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        noise.fbm(np.zeros((3, 3)), **kwargs)


def test_points_shape_checked():
    with pytest.raises(ValueError, match="points"):
        noise.perlin(np.zeros((4, 2)))
