"""The Kalman-whitened Fisher information against the dense linear-Gaussian formula."""

import functools

import numpy as np
import pytest
from conftest import pendulum, random_stable_system

from stochgram import Integration, Noise, empirical_gramian
from stochgram.fisher import fisher_information


def dense_fisher(A, C, G, Q, R, x_idx, t, substeps):
    """F = Obs^T Sigma^-1 Obs for y = Obs theta + (process-noise response) + v, built densely for
    the Euler-Maruyama recursion x <- (I + hA) x + G dW, E dW dW^T = Q h."""
    n, p = A.shape[0], C.shape[0]
    h = (t[1] - t[0]) / substeps
    F = np.eye(n) + h * A
    E = np.eye(n)[:, x_idx]
    steps = (t.size - 1) * substeps
    Phi = [np.linalg.matrix_power(F, j) for j in range(steps + 1)]
    Obs = np.vstack([C @ Phi[k * substeps] @ E for k in range(t.size)])
    # noise response: y_k gets C F^(k s - 1 - j) G dW_j for j < k s
    M = np.zeros((t.size * p, steps * G.shape[1]))
    for k in range(t.size):
        for j in range(k * substeps):
            M[k * p : (k + 1) * p, j * G.shape[1] : (j + 1) * G.shape[1]] = (
                C @ Phi[k * substeps - 1 - j] @ G
            )
    Sigma = M @ np.kron(np.eye(steps), Q * h) @ M.T + np.kron(np.eye(t.size), R)
    return Obs.T @ np.linalg.solve(Sigma, Obs)


@pytest.mark.parametrize("substeps", [1, 2])
def test_kalman_whitening_equals_the_dense_fisher_information(rng, substeps):
    """Exact for a linear system (the same discrete model): 1e-8 relative, round-off of the
    dense solve with a condition number ~1e4."""
    A, C = random_stable_system(rng, n=3, p=2)
    G = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, -0.3]])
    Q = np.array([[0.3, 0.05], [0.05, 0.2]])
    R = np.diag([0.02, 0.05])
    t = np.linspace(0.0, 1.5, 31)
    Fk = fisher_information(
        lambda x, u, tt: x @ A.T,
        lambda x: x @ C.T,
        np.array([0.3, -0.1, 0.2]),
        t,
        1e-3,
        states=[0, 2],
        R=R,
        noise=Noise(Q=Q, G=G),
        integration=Integration(substeps=substeps),
    ).values[0]
    Fd = dense_fisher(A, C, G, Q, R, [0, 2], t, substeps)
    np.testing.assert_allclose(Fk, Fd, rtol=1e-8, atol=1e-10 * np.abs(Fd).max())


def test_without_process_noise_it_is_the_gramian_over_dt_sigma2(rng):
    """Q = 0, R = sigma^2 I: F = sum_k S_k^T S_k / sigma^2 = W / (dt sigma^2)."""
    A, C = random_stable_system(rng, n=3, p=2)
    f, h = (lambda x, u, tt: x @ A.T), (lambda x: x @ C.T)
    t = np.linspace(0.0, 2.0, 41)
    x0 = np.array([0.3, -0.1, 0.2])
    F = fisher_information(f, h, x0, t, 1e-3, R=0.04).values[0]
    W = empirical_gramian(f, h, x0, t, 1e-3).values[0]
    np.testing.assert_allclose(F, W / ((t[1] - t[0]) * 0.04), rtol=1e-9)


def test_process_noise_lowers_the_information_while_the_gramian_grows(rng):
    """The UAV's trap in one line: more process noise, less information, larger W."""
    A, C = random_stable_system(rng, n=3, p=2)
    f, h = (lambda x, u, tt: x @ A.T), (lambda x: x @ C.T)
    t = np.linspace(0.0, 2.0, 41)
    x0 = np.array([0.3, -0.1, 0.2])
    info = [
        np.trace(
            fisher_information(f, h, x0, t, 1e-3, R=0.04, noise=Noise(Q=q * np.eye(3))).values[0]
        )
        for q in (0.0, 0.1, 1.0)
    ]
    assert info[0] > info[1] > info[2]
    gram = [
        np.trace(
            empirical_gramian(
                f, h, x0, t, 1e-3, noise=Noise(Q=q * np.eye(3), builds=20)
            ).values.mean(axis=0)
        )
        for q in (0.1, 1.0)
    ]
    assert gram[1] > gram[0]


def test_bad_measurement_covariance_is_rejected(rng):
    A, C = random_stable_system(rng, n=3, p=2)
    with pytest.raises(ValueError, match="positive definite"):
        fisher_information(
            lambda x, u, tt: x @ A.T,
            lambda x: x @ C.T,
            np.ones(3),
            np.linspace(0, 1, 5),
            1e-3,
            R=np.diag([1.0, -1.0]),
        )


def test_common_sensitivity_on_a_linear_system_is_the_deterministic_one(rng):
    """Linear: the sensitivity and the linearisation do not depend on the noise path."""
    A, C = random_stable_system(rng, n=3, p=2)
    f, h = (lambda x, u, tt: x @ A.T), (lambda x: x @ C.T)
    t = np.linspace(0.0, 1.0, 21)
    kw = dict(R=0.04)
    det = fisher_information(f, h, np.ones(3), t, 1e-3, noise=Noise(Q=0.2 * np.eye(3)), **kw)
    det = det.values[0]
    noise = Noise(Q=0.2 * np.eye(3), builds=3)
    com = fisher_information(f, h, np.ones(3), t, 1e-3, sensitivity="common", noise=noise, **kw)
    np.testing.assert_allclose(com.values, np.broadcast_to(det, com.shape), rtol=1e-7)


def test_heading_noise_makes_the_wind_observable_only_along_the_noisy_path():
    """UAV, u = 0: about the nominal straight flight the wind is unobservable (F singular);
    heading noise turns the aircraft, and along the turns it is observable."""
    from stochgram.models.uav import model as uav

    t = np.arange(0.0, 30.0001, 0.05)
    x0 = uav.initial_state({"x_E": 0, "y_N": 0, "theta": 0.5, "W_x": 0.35, "W_y": -0.15})
    Gm, Qm = uav.noise_model(0.1, 1e-2)
    kw = dict(states=[2, 3, 4], R=0.25 * np.eye(2))
    one, three = Noise(Q=Qm, G=Gm), Noise(Q=Qm, G=Gm, builds=3)
    det = fisher_information(uav.dynamics(10.0), uav.output, x0, t, 1e-3, noise=one, **kw)
    det = det.values[0]
    com = fisher_information(
        uav.dynamics(10.0), uav.output, x0, t, 1e-3, sensitivity="common", noise=three, **kw
    ).values
    lam_det = np.linalg.eigvalsh(det)
    lam_com = np.linalg.eigvalsh(com)
    assert lam_det[0] < 1e-8 * lam_det[-1]
    assert np.all(lam_com[:, 0] > 1e-6 * lam_com[:, -1])


@functools.cache
def compiled_models():
    """A linear system (A, C from a fixed seed) and the damped pendulum of conftest, as
    compiled models (stochgram.compiled); built once, so each kernel compiles once."""
    import numba

    from stochgram import compiled

    A, C = random_stable_system(np.random.default_rng(11), n=3, p=2)

    @numba.njit
    def linear_f(x, u, t, dx):
        dx[:] = A @ x

    @numba.njit
    def linear_h(x, y):
        y[:] = C @ x

    pendulum_f, pendulum_h, _, _ = pendulum()

    linear = (A, C, compiled.dynamics(linear_f), compiled.output(linear_h, 2))
    return linear, (compiled.dynamics(pendulum_f), compiled.output(pendulum_h, 2))


@pytest.mark.parametrize("substeps", [1, 2])
def test_compiled_filter_equals_the_dense_fisher_information(substeps):
    """The compiled Kalman filter (stochgram.compiled.kalman) on a compiled linear model: the
    same closed form and tolerance as the NumPy filter."""
    (A, C, f, h), _ = compiled_models()
    G = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, -0.3]])
    Q = np.array([[0.3, 0.05], [0.05, 0.2]])
    R = np.diag([0.02, 0.05])
    t = np.linspace(0.0, 1.5, 31)
    kw = dict(
        states=[0, 2], noise=Noise(Q=Q, G=G), R=R, integration=Integration(substeps=substeps)
    )
    Fk = fisher_information(f, h, np.array([0.3, -0.1, 0.2]), t, 1e-3, **kw).values[0]
    Fd = dense_fisher(A, C, G, Q, R, [0, 2], t, substeps)
    np.testing.assert_allclose(Fk, Fd, rtol=1e-8, atol=1e-10 * np.abs(Fd).max())


@pytest.mark.parametrize("sensitivity", ["deterministic", "common"])
def test_compiled_filter_equals_the_numpy_filter_on_a_nonlinear_model(sensitivity):
    """A damped pendulum with an input and 3 substeps, noise on the velocity (so the common
    path changes the linearisation): the compiled filter takes the same noise and differs
    only in the order of its floating-point operations (Cholesky instead of an inverse).
    1e-10 of the largest entry allows round-off to grow over 300 samples."""
    _, (f1, h1) = compiled_models()
    f, h = pendulum()[2:]

    t = np.linspace(0.0, 3.0, 301)
    kw = dict(
        u=0.2 * np.sin(t),
        noise=Noise(Q=[[0.05]], G=[[0.0], [1.0]], builds=3, seed=7),
        R=np.diag([0.01, 0.02]),
        integration=Integration(substeps=3),
        sensitivity=sensitivity,
    )
    plain = fisher_information(f, h, [0.4, 0.0], t, 1e-3, **kw).values
    fast = fisher_information(f1, h1, [0.4, 0.0], t, 1e-3, **kw).values
    assert fast.shape == plain.shape == (1 if sensitivity == "deterministic" else 3, 2, 2)
    np.testing.assert_allclose(fast, plain, rtol=0, atol=1e-10 * np.abs(plain).max())
    if sensitivity == "common":  # the builds' noise paths differ, and so do their F
        assert np.abs(plain[0] - plain[1]).max() > 1e-6 * np.abs(plain).max()
