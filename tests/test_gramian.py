import numpy as np
import pytest
from conftest import random_stable_system
from scipy.linalg import expm

from stochgram import Integration, Noise, empirical_gramian
from stochgram.measures import eigenvalues


def linear(A):
    return lambda x, u, t: x @ A.T


def test_euler_gramian_equals_discrete_closed_form(rng):
    """W = dt sum_k ((I + A dt)^k)^T C^T C (I + A dt)^k, restricted, to 1e-10, for any eps."""
    A, C = random_stable_system(rng)
    dt, N = 0.01, 300
    t = dt * np.arange(N + 1)
    M = np.eye(4) + A * dt
    expected = np.zeros((4, 4))
    P = np.eye(4)
    for _ in range(N + 1):
        expected += dt * P.T @ C.T @ C @ P
        P = M @ P
    states = [0, 2, 3]
    expected = expected[np.ix_(states, states)]
    x0 = rng.standard_normal(4)
    for eps in (1e-3, 0.1, 10.0):
        W = empirical_gramian(linear(A), lambda x: x @ C.T, x0, t, eps, states=states)
        assert W.dims == ("build", "row", "col") and W.shape == (1, 3, 3)
        rel = np.abs(W.values[0] - expected).max() / np.abs(expected).max()
        assert rel < 1e-10, (eps, rel)


def test_rk4_gramian_converges_at_fourth_order(rng):
    """RK4 with S substeps per output sample -> the sampled continuous Gramian, error ~ S^-4."""
    A, C = random_stable_system(rng, n=3)
    dt, N = 0.2, 20
    t = dt * np.arange(N + 1)
    exact = sum(dt * expm(A * tk).T @ C.T @ C @ expm(A * tk) for tk in t)
    errors = []
    for S in (1, 2, 4, 8):
        W = empirical_gramian(
            linear(A),
            lambda x: x @ C.T,
            np.zeros(3),
            t,
            0.1,
            integration=Integration(method="rk4", substeps=S),
        )
        errors.append(np.abs(W.values[0] - exact).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.7) & (orders < 4.3)), orders


def test_trapezoid_quadrature_halves_end_samples(rng):
    A, C = random_stable_system(rng, n=2, p=1)
    t = 0.1 * np.arange(11)
    f, h = linear(A), lambda x: x @ C.T
    rect = empirical_gramian(f, h, np.zeros(2), t, 0.1).values[0]
    trap = empirical_gramian(
        f, h, np.zeros(2), t, 0.1, integration=Integration(quadrature="trapezoid")
    ).values[0]
    first = C.T @ C  # sample 0 per unit weight: y+ - y- = 2 eps C e_i
    last_x = np.linalg.matrix_power(np.eye(2) + 0.1 * A, 10)
    last = (C @ last_x).T @ (C @ last_x)
    np.testing.assert_allclose(rect - trap, 0.05 * (first + last), rtol=1e-10)


def noisy_linear_case(rng):
    A, C = random_stable_system(rng, n=3)
    G = np.array([[1.0], [0.0], [0.5]])
    return A, C, G


def test_stochastic_builds_are_psd_and_differ(rng):
    A, C, G = noisy_linear_case(rng)
    t = 0.01 * np.arange(201)
    W = empirical_gramian(
        linear(A),
        lambda x: x @ C.T,
        np.zeros(3),
        t,
        0.05,
        noise=Noise(Q=[[0.2]], G=G, builds=6, seed=4),
    )
    lam = eigenvalues(W.values)
    assert np.all(lam > -1e-12 * lam.max())
    assert not np.allclose(W.values[0], W.values[1])
    np.testing.assert_allclose(W.values, W.values.transpose(0, 2, 1))


def test_builds_do_not_depend_on_chunking(rng):
    """Builds 3..5 computed alone equal builds 3..5 of a run of 6 (per-build noise streams)."""
    A, C, G = noisy_linear_case(rng)
    t = 0.01 * np.arange(101)
    args = (linear(A), lambda x: x @ C.T, np.zeros(3), t, 0.05)
    kw = dict(G=G, Q=[[0.2]], seed=11)
    full = empirical_gramian(*args, noise=Noise(builds=6, **kw))
    tail = empirical_gramian(*args, noise=Noise(builds=3, first_build=3, **kw))
    np.testing.assert_array_equal(full.values[3:], tail.values)
    np.testing.assert_array_equal(tail["build"].values, [3, 4, 5])


def test_noise_free_average_of_stochastic_gramian_is_not_needed_for_Q_zero(rng):
    """Q = 0 gives the deterministic Gramian repeated over builds."""
    A, C, _ = noisy_linear_case(rng)
    t = 0.01 * np.arange(51)
    args = (linear(A), lambda x: x @ C.T, np.ones(3), t, 0.05)
    det = empirical_gramian(*args)
    rep = empirical_gramian(*args, noise=Noise(Q=np.zeros((3, 3)), builds=4))
    assert rep.shape == (4, 3, 3)
    np.testing.assert_array_equal(rep.values, np.repeat(det.values, 4, axis=0))


def test_names_and_attributes():
    f = lambda x, u, t: np.zeros_like(x)  # noqa: E731
    W = empirical_gramian(
        f, lambda x: x[..., :1], [1.0, 2.0], [0, 1, 2], 0.1, states=["b"], state_names=["a", "b"]
    )
    assert list(W["row"].values) == ["b"]
    assert W.attrs["dt"] == 1.0 and W.attrs["t1"] == 2.0 and W.attrs["states"] == ["b"]


@pytest.mark.parametrize("eps", [0.0, -1.0, np.nan])
def test_bad_eps_is_rejected(eps):
    f = lambda x, u, t: -x  # noqa: E731
    with pytest.raises(ValueError, match="eps must be > 0"):
        empirical_gramian(f, lambda x: x, [1.0, 2.0], [0, 1], eps)


def test_bad_shapes_are_rejected():
    f = lambda x, u, t: -x  # noqa: E731
    with pytest.raises(ValueError, match="x0 must be a 1-D"):
        empirical_gramian(f, lambda x: x, np.ones((2, 2)), [0, 1], 0.1)
    with pytest.raises(ValueError, match=r"h\(x\) must map"):
        empirical_gramian(f, lambda x: x[0], np.ones(2), [0, 1], 0.1)
    with pytest.raises(ValueError, match="unknown state"):
        empirical_gramian(f, lambda x: x, np.ones(2), [0, 1], 0.1, states=["z"])
    with pytest.raises(ValueError, match="uniformly spaced"):
        empirical_gramian(f, lambda x: x, np.ones(2), [0, 1, 3], 0.1)


def test_nonfinite_output_names_build_and_step():
    f = lambda x, u, t: np.ones_like(x)  # noqa: E731

    def h(x):  # x = 1 + k +- 0.1 at step k: log of a negative number from step 4 on
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.log(5.0 - x)

    with pytest.raises(FloatingPointError, match=r"build 0 at output step 4"):
        empirical_gramian(f, h, np.ones(1), np.arange(8.0), 0.1, integration=Integration(block=3))


def test_tiny_eps_warns_about_round_off():
    f = lambda x, u, t: np.zeros_like(x)  # noqa: E731
    with pytest.warns(RuntimeWarning, match="eps may be too small"):
        empirical_gramian(f, lambda x: x, np.full(2, 1e6), [0.0, 1.0], 1e-6)


def test_a_chunk_of_builds_equals_the_whole_ensemble_bit_for_bit():
    """hypothesis's shrunk counterexample: with a strided difference array the product's
    summation order depended on the number of builds, so build 1 of a 2-build ensemble
    differed by an ulp from the same build computed alone (0.005719258954538761 against
    ...876). The kernel now works on C-ordered arrays."""
    rng = np.random.default_rng(0)
    M = rng.standard_normal((1, 1))
    A = M - (np.max(np.linalg.eigvals(M).real) + 0.5) * np.eye(1)
    C = rng.standard_normal((1, 1))
    x0 = rng.uniform(-1, 1, 1)
    kw = dict(Q=1e-3 * np.eye(1), seed=0)

    def run(builds, first_build):
        return empirical_gramian(
            lambda x, u, t: x @ A.T,
            lambda x: x @ C.T,
            x0,
            np.arange(4) * 0.01,
            1e-3,
            noise=Noise(builds=builds, first_build=first_build, **kw),
        ).values

    whole = run(2, 0)
    np.testing.assert_array_equal(np.concatenate([run(1, 0), run(1, 1)]), whole)
