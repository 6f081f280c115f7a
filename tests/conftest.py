import functools

import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


def random_stable_system(rng, n=4, p=2):
    """A random linear system x' = A x, y = C x with eigenvalues of A in Re < -0.1."""
    M = rng.standard_normal((n, n))
    A = M - (np.max(np.linalg.eigvals(M).real) + 0.5) * np.eye(n)
    C = rng.standard_normal((p, n))
    return A, C


@functools.cache
def pendulum():
    """A damped pendulum with an input u (one per time) and outputs (x0, x0 x1): the
    compiled one-trajectory functions ``f1, h1`` (numba) and the plain vectorised ``f, h``
    with the same arithmetic. Built once, so the kernels of its compiled model compile once."""
    import math

    import numba

    @numba.njit
    def f1(x, u, t, dx):
        dx[0] = x[1]
        dx[1] = -math.sin(x[0]) - 0.1 * x[1] + u[0]

    @numba.njit
    def h1(x, y):
        y[0] = x[0]
        y[1] = x[0] * x[1]

    def f(x, u, t):
        u = 0.0 if u is None else u
        return np.stack([x[..., 1], -np.sin(x[..., 0]) - 0.1 * x[..., 1] + u], axis=-1)

    def h(x):
        return np.stack([x[..., 0], x[..., 0] * x[..., 1]], axis=-1)

    return f1, h1, f, h
