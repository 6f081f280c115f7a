"""Noise in the stochastic Gramian: common random numbers, the independent-noise floor and
its removal, against closed forms on linear systems."""

import numpy as np
import pytest
from conftest import random_stable_system

from stochgram import Noise, empirical_gramian
from stochgram.noise import bias_corrected, noise_floor

T1, DT, EPS, Q = 4.0, 0.01, 0.05, 0.02


def linear(rng, n=3, p=2):
    A, C = random_stable_system(rng, n, p)
    return A, C, (lambda x, u, t: x @ A.T), (lambda x: x @ C.T)


def floor_closed_form(A, C, t, eps, q):
    """beta = sum_k w_k 2 tr(C P_k C^T) / (4 eps^2) for the Euler-Maruyama recursion
    P_{k+1} = F P_k F^T + q h I (x0 known, P_0 = 0), rectangle weights w_k = dt."""
    n, h = A.shape[0], t[1] - t[0]
    F = np.eye(n) + h * A
    P, total = np.zeros((n, n)), 0.0
    for _ in t:
        total += h * 2 * np.trace(C @ P @ C.T)
        P = F @ P @ F.T + q * h * np.eye(n)
    return total / (4 * eps**2)


def ensemble(rng, noise, builds=300, seed=1):
    A, C, f, h = linear(rng)
    t = np.arange(0, T1 + DT / 2, DT)
    x0 = np.array([0.5, -0.2, 0.1])
    W = empirical_gramian(
        f, h, x0, t, EPS, noise=Noise(Q=Q * np.eye(3), builds=builds, seed=seed, paths=noise)
    )
    W_det = empirical_gramian(f, h, x0, t, EPS).values[0]
    return A, C, t, W, W_det


def test_common_noise_on_a_linear_system_is_the_deterministic_gramian(rng):
    """Additive noise enters y^{+i} and y^{-i} identically, so their difference is noise-free:
    equal to round-off (differences of O(1) outputs, 1e-12 relative)."""
    _, _, _, W, W_det = ensemble(rng, "common", builds=5)
    np.testing.assert_allclose(W.values, np.broadcast_to(W_det, W.shape), rtol=1e-9, atol=1e-12)
    assert "noise_floor" not in W.attrs


def test_independent_noise_mean_is_deterministic_plus_the_floor(rng):
    """E[W] = W_det + beta I with beta from the state-covariance recursion; tolerance: four
    Monte Carlo standard errors of each entry's mean over the builds."""
    A, C, t, W, W_det = ensemble(rng, "independent")
    beta = floor_closed_form(A, C, t, EPS, Q)
    assert beta > 5 * np.abs(np.diag(W_det)).max()  # the floor dominates here: a real test
    Wv = W.values
    se = Wv.std(axis=0, ddof=1) / np.sqrt(Wv.shape[0])
    assert np.all(np.abs(Wv.mean(axis=0) - (W_det + beta * np.eye(3))) < 4 * se)
    # the ensemble's own estimate of the floor matches the closed form (4 s.e. of beta_i,
    # which is about that of the mean diagonal)
    est = np.asarray(W.attrs["noise_floor"])
    assert np.all(np.abs(est - beta) < 4 * np.diag(se))
    assert np.all(np.asarray(W.attrs["noise_share"]) > 0.8)


def test_bias_corrected_mean_is_the_deterministic_gramian(rng):
    """mean_b (W_b - diag(beta_hat)) = W_det within four standard errors; uncorrected, the
    mean is far outside them."""
    _, _, _, W, W_det = ensemble(rng, "independent")
    Wc = bias_corrected(W).values
    se = W.values.std(axis=0, ddof=1) / np.sqrt(W.sizes["build"])
    assert np.all(np.abs(Wc.mean(axis=0) - W_det) < 4 * se)
    assert np.any(np.abs(W.values.mean(axis=0) - W_det) > 20 * se)


def test_common_noise_differs_when_the_noise_changes_the_trajectory():
    """Pendulum with noise on the velocity: the sensitivity depends on the noisy path."""

    def f(x, u, t):
        return np.stack([x[..., 1], -np.sin(x[..., 0])], axis=-1)

    t = np.arange(0, 10.0001, 0.01)
    kw = dict(G=[[0.0], [1.0]], Q=[[0.05]], builds=4, seed=3)
    W_det = empirical_gramian(f, lambda x: x[..., :1], [1.2, 0.0], t, 1e-3).values[0]
    common = Noise(paths="common", **kw)
    W_c = empirical_gramian(f, lambda x: x[..., :1], [1.2, 0.0], t, 1e-3, noise=common)
    rel = np.abs(W_c.values - W_det).max(axis=(1, 2)) / np.abs(W_det).max()
    assert np.all(rel > 0.01)


def test_noise_floor_needs_two_builds_and_bad_noise_is_rejected(rng):
    with pytest.raises(ValueError, match="two builds"):
        noise_floor(np.ones((1, 2, 2)), np.ones((2, 2)))
    A, C, f, h = linear(rng)
    with pytest.raises(ValueError, match="paths must be one of"):
        empirical_gramian(f, h, np.zeros(3), np.arange(3.0), 0.1, noise=Noise(paths="shared"))
    with pytest.raises(ValueError, match="noise_floor"):
        bias_corrected(empirical_gramian(f, h, np.ones(3), np.arange(3.0), 0.1))


def test_common_noise_simulations_follow_the_unperturbed_noisy_path():
    """The simulations of a stream share its path: a +/- eps pair's centre is the
    unperturbed trajectory on that path (simulated alone, one trajectory per stream) up to
    O(eps^2). The Fisher information's linearisation relies on this."""
    from stochgram.simulate import noise_streams, simulate

    def f(x, u, t):
        return np.stack([x[..., 1], -np.sin(x[..., 0])], axis=-1)

    t = np.arange(0, 3.0001, 0.01)
    G, Qn, eps, seed = [[0.0], [1.0]], [[0.1]], 1e-4, np.random.SeedSequence(4)
    path = simulate(f, np.tile([1.0, 0.0], (3, 1, 1)), t, G=G, Q=Qn, rngs=noise_streams(seed, 3))
    X0 = np.tile([1.0, 0.0], (3, 2, 1))
    X0[:, 0, 0] += eps
    X0[:, 1, 0] -= eps
    pm = simulate(f, X0, t, G=G, Q=Qn, rngs=noise_streams(seed, 3), common_noise=True)
    np.testing.assert_allclose(0.5 * (pm[:, :, 0] + pm[:, :, 1]), path[:, :, 0], atol=1e-6)
    assert np.ptp(path[-1, :, 0, 0]) > 0.05  # the streams' paths do differ
