"""Optimal designs of the estimation error: Fisher information from per-output Gramians,
A-/D-/E-optimal selection and the A-optimal relaxation's certificate."""

import numpy as np
import pytest
from conftest import random_stable_system

import stochgram.placement as placement
from stochgram import Noise, empirical_gramian, measures
from stochgram.fisher import fisher_information, gaussian_information
from stochgram.placement.objectives import DESIGNS
from stochgram.placement.relax import _value_gradient, relax

pytest.importorskip("cvxpy")


def linear_case(n=3, p=6, seed=11, per_output=False, **noise):
    """A random stable system's arguments and Gramian; ``noise``: fields of its Noise."""
    rng = np.random.default_rng(seed)
    A, C = random_stable_system(rng, n=n, p=p)
    t = np.linspace(0.0, 2.0, 41)
    args = (lambda x, u, tt: x @ A.T, lambda x: x @ C.T, rng.uniform(-1, 1, n), t, 1e-3)
    return args, empirical_gramian(*args, noise=Noise(**noise), per_output=per_output)


def test_gaussian_information_is_the_gramian_over_sigma_squared_dt_and_the_exact_fisher():
    """F = W / (sigma^2 dt) for white measurement noise equals the Kalman-whitened Fisher
    information without process noise (the same differences): to 1e-12, round-off."""
    args, W = linear_case(p=2)
    sigma = 0.05
    F = gaussian_information(W, sigma)
    np.testing.assert_allclose(F.values, W.values / (sigma**2 * 0.05), rtol=1e-14)
    exact = fisher_information(*args, R=sigma**2 * np.eye(2)).values
    np.testing.assert_allclose(F.values, exact, rtol=1e-12, atol=1e-12 * np.abs(exact).max())
    assert F.attrs["units"] == "1 / state^2" and F.name == "F"


def test_per_sensor_information_adds_up_and_takes_one_sigma_per_output():
    _, Wo = linear_case(p=3, per_output=True)
    sig = np.array([0.1, 0.2, 0.4])
    F = gaussian_information(Wo, sig)
    for s in range(3):
        np.testing.assert_allclose(F.isel(output=s), Wo.isel(output=s) / (sig[s] ** 2 * 0.05))
    with pytest.raises(ValueError, match="one per output needs"):
        gaussian_information(Wo, [0.1, 0.2])
    with pytest.raises(ValueError, match="sigma must be finite and > 0"):
        gaussian_information(Wo, 0.0)


def test_an_independent_noise_ensemble_is_not_a_sensitivity():
    _, W = linear_case(Q=0.01 * np.eye(3), builds=3)
    with pytest.raises(ValueError, match="noise floor"):
        gaussian_information(W, 0.1)
    _, Wc = linear_case(Q=0.01 * np.eye(3), builds=3, paths="common")
    assert gaussian_information(Wc, 0.1).sizes["build"] == 3


def test_trace_inverse_is_the_sum_of_reciprocal_eigenvalues():
    rng = np.random.default_rng(2)
    M = rng.standard_normal((5, 3, 3))
    W = M @ np.swapaxes(M, -1, -2) + 0.1 * np.eye(3)
    np.testing.assert_allclose(
        measures.trace_inverse(W), np.trace(np.linalg.inv(W), axis1=1, axis2=2), rtol=1e-12
    )
    assert measures.trace_inverse(np.diag([1.0, 0.0])) == np.inf


@pytest.mark.parametrize("n", [2, 3])
def test_trace_inverse_gradient_matches_finite_differences(n):
    rng = np.random.default_rng(n)
    V = rng.standard_normal((7, 2, n, n + 1))
    Wn = V @ np.swapaxes(V, -1, -2)
    gamma = rng.uniform(0.2, 1.0, 7)
    f, g = _value_gradient(Wn, gamma, "trace_inv")
    h = 1e-6
    fd = [
        (
            _value_gradient(Wn, gamma + h * e, "trace_inv")[0]
            - _value_gradient(Wn, gamma - h * e, "trace_inv")[0]
        )
        / (2 * h)
        for e in np.eye(7)
    ]
    np.testing.assert_allclose(g, fd, rtol=1e-6)


@pytest.mark.parametrize("n", [2, 3])
@pytest.mark.parametrize("design", ["A", "D", "E"])
def test_exhaustive_optimum_lies_within_the_relaxations_certificate(n, design):
    """On a linear-Gaussian system (noise-free sensitivities, white measurement noise), the
    exhaustive A-/D-/E-optimal layout of 3 of 8 sensors lies between the relaxation's
    certified bound and its rounded layout; where the gap closes they are the same layout."""
    _, Wo = linear_case(n=n, p=8, per_output=True)
    F = gaussian_information(Wo, 0.1)
    objective = DESIGNS[design]
    best = placement.select(F, 3, objective=objective, method="exhaustive")
    rel = placement.select(F, 3, objective=objective, method="relaxation")
    tol = 1e-9 * abs(best.cost)
    assert rel.bound <= best.cost + tol <= rel.cost + 2 * tol
    assert best.bound == pytest.approx(rel.bound, rel=1e-9)
    if rel.gap < 1e-9:
        assert sorted(rel.outputs) == sorted(best.outputs)
    greedy = placement.select(F, 3, objective=objective, method="grid", certify=False)
    assert greedy.cost >= best.cost - tol


def test_the_a_optimal_bound_does_not_rest_on_the_solvers_tolerance():
    """The Frank-Wolfe bound at the solver's design lies below the objective of every design
    of the capped simplex: checked against 200 random relaxed designs."""
    _, Wo = linear_case(n=2, p=8, per_output=True, seed=5)
    Wn = np.moveaxis(gaussian_information(Wo, 0.1).values, 1, 0)  # (candidate, build, 2, 2)
    res = relax(Wn, 3, "trace_inv")
    assert res["status"] == "optimal" and res["bound"] <= res["value"]
    rng = np.random.default_rng(0)
    for _ in range(200):
        g = rng.dirichlet(np.ones(8)) * 3
        if g.max() > 1:
            continue
        assert _value_gradient(Wn, g, "trace_inv")[0] >= res["bound"]
