import numpy as np
import pytest

from stochgram.simulate import diffusion_factor, iterate, noise_streams, simulate


def zero_drift(x, u, t):
    return np.zeros_like(x)


def test_euler_maruyama_covariance_is_QT():
    """Pure noise path: Cov[x(T)] = Q T and E[x(T)] = 0.

    Tolerance: 5 standard errors of the sample covariance entries,
    se(S_ij) = sqrt((Q_ii Q_jj + Q_ij^2) / N) * T, so a correct simulator fails
    with probability < 1e-5 (and never, at this fixed seed, once it passes).
    """
    Q = np.array([[0.5, 0.2], [0.2, 0.3]])
    N, T, steps = 20000, 2.0, 40
    t = np.linspace(0.0, T, steps + 1)
    x = simulate(zero_drift, np.zeros((N, 2)), t, Q=Q, seed=3)
    xT = x[-1]
    S = np.cov(xT.T, ddof=1)
    se = np.sqrt((np.outer(np.diag(Q), np.diag(Q)) + Q**2) / N) * T
    assert np.all(np.abs(S - Q * T) < 5 * se)
    assert np.all(np.abs(xT.mean(axis=0)) < 5 * np.sqrt(np.diag(Q) * T / N))
    # Independent increments: Cov[x(T/2), x(T) - x(T/2)] = 0
    half = x[steps // 2]
    cross = np.mean(half[:, 0] * (xT - half)[:, 0])
    assert abs(cross) < 5 * np.sqrt(Q[0, 0] * T / 2 * Q[0, 0] * T / 2 / N)


def test_noise_of_a_stream_does_not_depend_on_the_batch():
    Q = np.eye(1) * 0.7
    G = np.array([[1.0], [0.5]])
    t = np.linspace(0, 1, 101)
    x0 = np.zeros((5, 3, 2))
    full = simulate(lambda x, u, t: -x, x0, t, G=G, Q=Q, rngs=noise_streams(9, 5))
    part = simulate(lambda x, u, t: -x, x0[:2], t, G=G, Q=Q, rngs=noise_streams(9, 5)[:2])
    np.testing.assert_array_equal(full[:, :2], part)


def test_streams_match_spawn_and_do_not_advance_the_seed_sequence():
    ss = np.random.SeedSequence(42)
    first = [g.random(3) for g in noise_streams(ss, 3)]
    again = [g.random(3) for g in noise_streams(ss, 3)]
    spawned = [np.random.default_rng(c).random(3) for c in np.random.SeedSequence(42).spawn(3)]
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(first, spawned)


def test_rk4_matches_exponential_on_linear_system():
    A = np.array([[0.0, 1.0], [-4.0, -0.4]])
    t = np.linspace(0, 3, 31)
    x = simulate(lambda x, u, t: x @ A.T, np.array([1.0, 0.0]), t, method="rk4", substeps=8)
    lam, V = np.linalg.eig(A)
    exact = np.array(
        [(V @ np.diag(np.exp(lam * tk)) @ np.linalg.solve(V, [1.0, 0.0])).real for tk in t]
    )
    np.testing.assert_allclose(x, exact, atol=1e-6)


def test_input_array_is_zero_order_hold():
    t = np.linspace(0, 1, 11)
    u = np.arange(11.0)
    x = simulate(lambda x, u, t: np.full_like(x, u), np.zeros(1), t, u=u, substeps=3)
    np.testing.assert_allclose(x[-1, 0], 0.1 * u[:-1].sum())


@pytest.mark.parametrize(
    "Q, G, msg",
    [
        (np.array([[1.0, 2.0], [2.0, 1.0]]), np.eye(2), "positive semi-definite"),
        (np.array([[1.0, 0.5], [0.0, 1.0]]), np.eye(2), "symmetric"),
        (np.eye(2), np.eye(3), "G must have shape"),
        (np.ones((2, 3)), None, "square"),
        (np.array([[np.nan]]), None, "non-finite"),
    ],
)
def test_bad_noise_is_rejected(Q, G, msg):
    with pytest.raises(ValueError, match=msg):
        diffusion_factor(Q, G, 2)


def test_f_with_wrong_shape_is_rejected():
    with pytest.raises(ValueError, match="state's shape"):
        simulate(lambda x, u, t: x[..., :1], np.zeros(2), np.linspace(0, 1, 3))


def test_nonfinite_state_names_step():
    with pytest.raises(FloatingPointError, match="output step"), np.errstate(over="ignore"):
        simulate(lambda x, u, t: x**2 * 1e3, np.ones(2), np.linspace(0, 1, 50))


def test_rk4_with_noise_is_rejected():
    with pytest.raises(ValueError, match="deterministic only"):
        list(iterate(zero_drift, np.zeros(2), [0, 1], Q=np.eye(2), method="rk4"))


def test_nonincreasing_grid_is_rejected():
    with pytest.raises(ValueError, match="strictly increasing"):
        simulate(zero_drift, np.zeros(2), [0.0, 1.0, 1.0])
