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
