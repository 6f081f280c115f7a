"""Compiled standard normals are NumPy's, bit for bit, and leave the generators where
NumPy's draws would (exact equality: the same ziggurat on the same 64-bit integers)."""

import math

import numba
import numpy as np
import pytest

from stochgram import compiled
from stochgram.compiled import normals as compiled_normals
from stochgram.noise_sources import NoiseSource, noise_streams

# P(|z| > r = 3.654) = 2.6e-4 (the tail strip) and about 1 % rejection tests: 2e6 values
# hold about 500 tail draws and 2e4 wedge tests.
TAIL = 3.6541528853610088


@pytest.mark.parametrize(
    "kind",
    [np.random.PCG64, np.random.PCG64DXSM, np.random.SFC64, np.random.Philox, np.random.MT19937],
)
def test_fill_gives_numpys_normals_and_state(kind):
    ours = [np.random.Generator(kind(s)) for s in (1, 2)]
    numpy = [np.random.Generator(kind(s)) for s in (1, 2)]
    fill = compiled_normals.filler(ours)
    z = np.empty((2, 1_000_000))
    fill(z)
    ref = np.stack([g.standard_normal(1_000_000) for g in numpy])
    assert np.sum(np.abs(ref) > TAIL) > 200  # the tail strip was exercised
    np.testing.assert_array_equal(z, ref)
    for a, b in zip(ours, numpy, strict=True):  # and the streams continue alike
        np.testing.assert_array_equal(a.standard_normal(5), b.standard_normal(5))


def test_fill_serves_any_row_shape_and_refuses_a_mismatch():
    rngs = noise_streams(5, 3)
    fill = compiled_normals.filler(rngs)
    z = np.empty((3, 4, 2, 2))
    fill(z)
    ref = [g.standard_normal((4, 2, 2)) for g in noise_streams(5, 3)]
    np.testing.assert_array_equal(z, np.stack(ref))
    with pytest.raises(ValueError, match="one row per generator"):
        fill(np.empty((2, 4)))
    with pytest.raises(ValueError, match="C-contiguous"):
        fill(np.empty((4, 3)).T)


def test_unknown_or_mixed_generators_fall_back_to_numpy():
    mixed = [np.random.default_rng(1), np.random.Generator(np.random.SFC64(1))]
    assert compiled_normals.filler(mixed) is None


def test_noise_source_take_with_the_fill_gives_the_per_step_increments():
    """take() with the compiled fill, in pieces that cross the 64-step blocks, into a reused
    buffer, equals the plain source called step by step with NumPy's draws."""
    L = np.array([[0.3, 0.0], [0.0, 0.7], [0.0, 0.0]])
    hs = np.r_[np.full(100, 0.01), np.full(50, 0.004), np.full(30, 0.01)]  # rescaled steps
    plain = NoiseSource(L, (4, 6), noise_streams(9, 4))
    steps = np.stack([plain(h).copy() for h in hs], axis=1)  # a view of the block
    rngs = noise_streams(9, 4)
    fast = NoiseSource(L, (4, 6), rngs, fill=compiled_normals.filler(rngs))
    buffer = np.empty(4 * 100 * 6 * 2)
    pieces = [fast.take(hs[a:b], out=buffer).copy() for a, b in ((0, 70), (70, 170), (170, 180))]
    np.testing.assert_array_equal(np.concatenate(pieces, axis=1), steps)
    with pytest.raises(ValueError, match="out needs room"):
        fast.take(hs, out=buffer)


def test_sincos_is_math_sin_and_cos():
    sincos = compiled.sincos()

    @numba.njit
    def both(xs, out):
        for k in range(xs.size):
            sincos(xs[k], out[k], 0, 1)

    xs = np.r_[np.linspace(-10, 10, 1001), 1e5 * np.random.default_rng(3).normal(size=1000)]
    out = np.empty((xs.size, 2))
    both(xs, out)
    np.testing.assert_array_equal(out[:, 0], [math.sin(x) for x in xs])
    np.testing.assert_array_equal(out[:, 1], [math.cos(x) for x in xs])
    with pytest.raises(IndexError):
        sincos(0.1, np.empty(1), 0, 1)
