import numpy as np

from stochgram.estimation import crb, ekf, ls_study, sensitivity, uav_wind_filter


def test_least_squares_is_unbiased_and_attains_the_bound_on_a_linear_system(rng):
    """With identical builds (no model mismatch) the estimate is unbiased and its error
    covariance is the Cramer-Rao bound. Tolerance: 5 standard errors of the Monte Carlo
    second moment (N = 20000 errors; se of a variance estimate is var * sqrt(2 / N))."""
    H1 = rng.standard_normal((60, 2))
    H = np.repeat(H1[None], 4, axis=0)
    out = ls_study(H, 0.3, np.array([0.01, -0.02]), 5000, rng)
    C = out["crb"]
    N = 20000
    np.testing.assert_allclose(
        np.diag(out["error_second_moment"]), np.diag(C), rtol=5 * np.sqrt(2 / N)
    )
    assert np.all(np.abs(out["bias"]) < 5 * np.sqrt(np.diag(C) / N))
    np.testing.assert_allclose(C, 0.09 * np.linalg.inv(H1.T @ H1))


def test_sensitivity_and_gramian_scaling(rng):
    """W = dt H^T H for H from sensitivity(): the bound is sigma^2 dt W^-1."""
    P = rng.random((3, 4, 10, 2))
    eps, dt = 0.01, 5e-4
    H = sensitivity(P, eps)
    D = P[:, 0::2] - P[:, 1::2]
    W = np.einsum("kitn,kjtn->kij", D, D) * dt / (4 * eps**2)
    np.testing.assert_allclose(dt * np.einsum("kmi,kmj->kij", H, H), W, rtol=1e-12)
    np.testing.assert_allclose(crb(H[0], 0.2), 0.04 * dt * np.linalg.inv(W[0]), rtol=1e-10)


def test_ekf_equals_the_kalman_filter_on_a_linear_gaussian_system(rng):
    A = np.array([[1.0, 0.1], [0.0, 0.95]])
    Hm = np.array([[1.0, 0.0]])
    Q, R = np.diag([1e-3, 2e-3]), np.array([[0.05]])
    ys = [rng.standard_normal(1) for _ in range(30)]
    xs, Ps = ekf(
        np.zeros(2),
        np.eye(2),
        ys,
        lambda x: A @ x,
        lambda x: A,
        lambda x: Hm @ x,
        lambda x: Hm,
        Q,
        R,
    )
    x, P = np.zeros(2), np.eye(2)
    for k, y in enumerate(ys):
        x, P = A @ x, A @ P @ A.T + Q
        K = P @ Hm.T / (Hm @ P @ Hm.T + R)
        x, P = x + (K @ (y - Hm @ x)).ravel(), (np.eye(2) - K @ Hm) @ P
        np.testing.assert_allclose(xs[k], x, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(Ps[k], P, rtol=1e-10, atol=1e-14)


def test_uav_filter_is_consistent_and_cannot_learn_the_unobservable_direction():
    """With q > 0 the filter's wind covariance matches its Monte Carlo error (factor 2, 30
    runs); heading and wind are not separable from positions (u = 0), so the error stays
    at the order of the prior (0.5 m/s) instead of shrinking with the 1500 measurements."""
    kw = dict(
        airspeed=10.0,
        sigma=0.5,
        dt=0.1,
        t1=150.0,
        x0=np.array([0, 0, np.pi / 6, 0.35, -0.15]),
        wind_guess=np.array([0.35, -0.15]),
        wind_std=0.5,
        heading_std=0.3,
        runs=30,
    )
    out = uav_wind_filter(q=0.2, rng=np.random.default_rng(1), **kw)
    mse = float((out["rmse"] ** 2).sum())
    assert 0.5 < out["cov_trace"] / mse < 2.0
    assert mse > 0.25 * 2 * 0.5**2
