import numpy as np
import pytest

from stochgram.models.wing import encoder

A, B, W, N, DT = 0.005, 0.004, 1000.0, 0.04, 5e-4


def test_impulse_returns_the_sta_delayed_by_a():
    taps = encoder.sta_taps(DT, A, B, W, N)
    strain = np.zeros(200)
    strain[10] = 1.0 / DT  # unit impulse at sample 10
    xi = encoder.project(strain, taps, DT)
    np.testing.assert_allclose(xi[10 : 10 + taps.size], taps, rtol=1e-12, atol=1e-15)
    assert np.all(xi[:10] == 0)
    assert np.argmax(xi) - 10 == round(A / DT)  # the STA peaks at the delay a
    assert taps[round(A / DT)] == pytest.approx(1.0)


def test_convolution_equals_brute_force_sum(rng):
    taps = encoder.sta_taps(DT, A, B, W, N)
    strain = rng.standard_normal((3, 300))
    xi = encoder.project(strain, taps, DT, C_xi=2.5, axis=1)
    brute = np.zeros_like(strain)
    for k in range(strain.shape[1]):
        for j in range(min(k, taps.size - 1) + 1):
            brute[:, k] += DT * taps[j] * strain[:, k - j] / 2.5
    np.testing.assert_allclose(xi, brute, rtol=1e-12, atol=1e-14)


def test_sigmoid_and_bad_input():
    assert encoder.p_fire(0.5, 10, 0.5) == pytest.approx(0.5)
    p = encoder.p_fire(np.array([-1e3, 0.0, 1.0, 1e3]), 10, 0.5)
    assert np.all(np.diff(p) > 0) and p[0] == 0.0 and p[-1] == 1.0
    with pytest.raises(ValueError, match="C_xi"):
        encoder.project(np.ones(3), np.ones(2), DT, C_xi=0.0)
    with pytest.raises(ValueError, match="whole number"):
        encoder.sta_taps(DT, A, B, W, 0.0401)
    with pytest.raises(ValueError, match="width b"):
        encoder.sta(0.0, A, 0.0, W)
