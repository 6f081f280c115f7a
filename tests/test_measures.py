import numpy as np
import pytest

from stochgram import measures as M


def test_diagonal_matrix():
    W = np.diag([4.0, 1.0, 0.25])
    assert M.unobservability_index(W) == pytest.approx(4.0)
    assert M.condition_number(W) == pytest.approx(16.0)
    assert M.det_root(W) == pytest.approx(1.0)
    assert M.inv_det_root(W) == pytest.approx(1.0)
    assert M.log_det(W) == pytest.approx(0.0, abs=1e-15)
    assert M.trace(W) == pytest.approx(5.25)
    assert M.combined_cost(W, 0.5) == pytest.approx(16.0 + 0.5 * 4.0)
    assert M.numerical_rank(W) == 3


def test_rotation_invariance_and_vectorisation(rng):
    Qm, _ = np.linalg.qr(rng.standard_normal((3, 3)))
    lam = np.array([[3.0, 2.0, 0.5], [1.0, 1.0, 1.0]])
    W = np.stack([Qm @ np.diag(v) @ Qm.T for v in lam])
    np.testing.assert_allclose(M.condition_number(W), [6.0, 1.0], rtol=1e-12)
    np.testing.assert_allclose(M.unobservability_index(W), [2.0, 1.0], rtol=1e-12)
    np.testing.assert_allclose(M.det_root(W), [3.0 ** (1 / 3), 1.0], rtol=1e-12)
    assert M.condition_number(W[None]).shape == (1, 2)


@pytest.mark.parametrize(
    "W",
    [
        np.diag([1.0, 0.0]),
        np.zeros((2, 2)),
        np.array([[1.0, 1.0], [1.0, 1.0]]),  # rank 1
        np.array([[1.0, 1.0], [1.0, 1.0 - 1e-17]]),  # indefinite by round-off
        np.diag([1.0, -1e-18]),
    ],
)
def test_singular_and_roundoff_indefinite_give_inf_never_nan(W):
    assert M.unobservability_index(W) == np.inf
    assert M.condition_number(W) == np.inf
    assert M.det_root(W) == 0.0
    assert M.inv_det_root(W) == np.inf
    assert M.log_det(W) == -np.inf
    assert M.combined_cost(W, 1.0) == np.inf
    assert M.numerical_rank(W) <= 1


def test_near_singular_but_resolvable_is_finite():
    W = np.diag([1.0, 1e-12])  # well above the 10 n eps ~ 4.4e-15 tolerance
    assert M.condition_number(W) == pytest.approx(1e12)


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match="non-finite"):
        M.condition_number(np.array([[np.nan, 0], [0, 1.0]]))
    with pytest.raises(ValueError, match=r"\(\.\.\., n, n\)"):
        M.condition_number(np.ones((2, 3)))
    with pytest.raises(ValueError, match="w_nu"):
        M.combined_cost(np.eye(2), -1.0)


def test_closed_form_2x2_eigenvalues_match_lapack():
    """Both are backward stable: they agree to a few eps of the largest eigenvalue (4 eps
    allowed), for full-rank, rank-one and round-off-indefinite matrices."""
    rng = np.random.default_rng(11)
    v = rng.standard_normal((3000, 2, 3))
    W = v @ np.swapaxes(v, -1, -2)
    W[:1000] = np.einsum("ki,kj->kij", v[:1000, :, 0], v[:1000, :, 0])  # rank one
    W[1000:1100] *= 10.0 ** rng.uniform(-12, 12, (100, 1, 1))
    lam = M.eigenvalues(W)
    ref = np.linalg.eigvalsh(W)
    err = np.abs(lam - ref).max(axis=-1) / np.abs(ref).max(axis=-1)
    assert err.max() <= 4 * np.finfo(float).eps
    assert np.all(lam[:, 0] <= lam[:, 1])


def test_cost_from_measures_is_kappa_alone_for_zero_weight_even_when_singular():
    kappa = np.array([2.0, np.inf])
    nu = np.array([0.5, np.inf])
    np.testing.assert_array_equal(M.cost_from_measures(kappa, nu, 0.0), [2.0, np.inf])
    np.testing.assert_array_equal(M.cost_from_measures(kappa, nu, 2.0), [3.0, np.inf])
    W = np.array([[[2.0, 0.0], [0.0, 1.0]]])
    direct = M.combined_cost(W, 0.3)
    via = M.cost_from_measures(M.condition_number(W), M.unobservability_index(W), 0.3)
    np.testing.assert_allclose(via, direct, rtol=1e-15)


@pytest.mark.parametrize("n", [2, 3])
def test_measures_are_their_definitions_from_the_eigenvalues_bit_for_bit(rng, n):
    """The measures skip NumPy's reductions over the short eigenvalue axis (max |lambda| from
    the ends, a sum of two as one addition); the numbers are those of the reductions, exactly,
    for definite, singular and negative definite matrices alike."""
    A = rng.normal(size=(200, n, n)) * rng.lognormal(0, 6, size=(200, 1, 1))
    W = A @ np.swapaxes(A, -1, -2)
    W[:20] *= -1.0
    lam = M.eigenvalues(W)
    lmax = np.abs(lam).max(axis=-1)
    singular = lam[..., 0] <= M.default_rtol(n) * lmax
    safe = np.where(singular[..., None], 1.0, lam)
    with np.errstate(divide="ignore"):
        kappa = np.where(singular, np.inf, lam[..., -1] / np.where(singular, 1.0, lam[..., 0]))
    np.testing.assert_array_equal(M.condition_number(W), kappa)
    np.testing.assert_array_equal(
        M.det_root(W), np.where(singular, 0.0, np.exp(np.log(safe).mean(axis=-1)))
    )
    np.testing.assert_array_equal(
        M.log_det(W), np.where(singular, -np.inf, np.log(safe).sum(axis=-1))
    )
    assert singular[:20].all() and not singular[20:].all()


def test_compiled_2x2_eigenvalues_are_numpys_bit_for_bit(rng):
    """The compiled 2 x 2 loop (used where numba is loaded) gives NumPy's closed form bit for
    bit: random matrices over 400 decades of scale, diagonal, zero, negative, equal diagonal,
    exactly singular and non-symmetric ones (-0.0 and NaN from overflow included)."""
    pytest.importorskip("numba")
    m = 20000
    W = rng.standard_normal((m, 2, 2)) * 10.0 ** rng.uniform(-200, 200, (m, 1, 1))
    W[:1000, 0, 1] = W[:1000, 1, 0] = 0.0
    W[1000:2000] = 0.0
    W[2000:3000] *= -1.0
    W[3000:4000, 1, 1] = W[3000:4000, 0, 0]
    v = rng.standard_normal((1000, 2))
    W[4000:5000] = v[:, :, None] * v[:, None, :]  # rank one
    W[5000:6000, 1, 0] = 0.0  # not symmetric: the symmetric part's eigenvalues
    with np.errstate(all="ignore"):
        plain = M._eig2_numpy(W)
        M._eig2_kernel(M.JIT_MATRICES)  # compile (loads numba)
        compiled = M.eigenvalues(W)
    assert np.array_equal(plain.view(np.int64), compiled.view(np.int64))
    assert compiled.shape == (m, 2)
    assert M.eigenvalues(W[:3].reshape(3, 1, 2, 2)).shape == (3, 1, 2)
