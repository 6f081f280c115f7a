"""Gramian-based (un)observability measures, vectorised over leading axes.

All functions take ``W`` of shape ``(..., n, n)`` (symmetric positive semi-definite in
exact arithmetic) and return arrays of shape ``(...)``.

Numerical singularity
---------------------
An eigenvalue is treated as zero when ``lambda <= rtol * max|lambda|`` with the default
``rtol = 10 * n * machine_eps`` (about 6.7e-15 for n = 3): the accuracy to which a
symmetric eigensolver resolves the eigenvalues of a matrix with norm ``max|lambda|``.
Slightly negative eigenvalues from round-off fall in the same class. For such a
numerically singular (or indefinite-by-round-off) ``W``: ``nu = kappa = inf``,
``det_root = 0``, ``inv_det_root = inf`` and ``log_det = -inf``; never NaN.
A ``W`` with non-finite entries is rejected with ``ValueError``.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from .checks import nonnegative

__all__ = [
    "combined_cost",
    "cost_from_measures",
    "condition_number",
    "default_rtol",
    "det_root",
    "eigenvalues",
    "inv_det_root",
    "log_det",
    "numerical_rank",
    "trace",
    "trace_inverse",
    "unobservability_index",
]


def default_rtol(n: int) -> float:
    """Relative eigenvalue tolerance below which W counts as singular: ``10 n eps``."""
    return 10.0 * n * np.finfo(float).eps


def _as_gramian(W) -> np.ndarray:
    W = np.asarray(W, dtype=float)
    if W.ndim < 2 or W.shape[-1] != W.shape[-2]:
        raise ValueError(f"W must have shape (..., n, n), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise ValueError("W has non-finite entries")
    return W


def eigenvalues(W) -> np.ndarray:
    """Ascending eigenvalues of the symmetric part of ``W``, shape ``(..., n)``.

    2 x 2: the closed form ``lambda_max = (a + c)/2 + hypot((a - c)/2, b)`` and
    ``lambda_min = (a c - b^2) / lambda_max`` (no cancellation for diagonal matrices), five
    times faster than LAPACK on many small matrices and as accurate (both err by a few eps
    times the largest eigenvalue); larger: ``numpy.linalg.eigvalsh``. Where numba is
    already loaded (or for very many matrices), the 2 x 2 form runs as one compiled loop
    (:func:`_eig2_loop`): the same numbers bit for bit, in one pass instead of about ten
    temporaries (1.6-2.8 times faster for 252 000 matrices, ``python
    benchmarks/measures.py``).
    """
    W = _as_gramian(W)
    if W.shape[-1] == 2:
        kernel = _eig2_kernel(W.size // 4)
        if kernel is None:
            return _eig2_numpy(W)
        flat = np.ascontiguousarray(W).reshape(-1, 2, 2)
        out = np.empty((flat.shape[0], 2))
        kernel(flat, out)
        return out.reshape(W.shape[:-1])
    return np.linalg.eigvalsh(0.5 * (W + np.swapaxes(W, -1, -2)))


def _eig2_numpy(W: np.ndarray) -> np.ndarray:
    """:func:`eigenvalues` of 2 x 2 matrices ``W`` (..., 2, 2) in NumPy."""
    a, c = W[..., 0, 0], W[..., 1, 1]
    b = 0.5 * (W[..., 0, 1] + W[..., 1, 0])
    big = 0.5 * (a + c) + np.hypot(0.5 * (a - c), b)
    det = a * c - b * b
    with np.errstate(invalid="ignore", divide="ignore"):
        small = np.where(big > 0, det / np.where(big > 0, big, 1.0), a + c - big)
    return np.stack([np.minimum(small, big), np.maximum(small, big)], axis=-1)


def _eig2_loop(W, out):  # pragma: no cover - runs compiled (numba)
    """:func:`_eig2_numpy` one matrix at a time: W (m, 2, 2) -> out (m, 2).

    The same IEEE operations in the same order (numba contracts no multiply-adds by
    default) and the rules of ``np.minimum`` and ``np.maximum`` (NaN propagates; of equal
    values the second is returned), so the numbers are NumPy's bit for bit.
    """
    for i in range(W.shape[0]):
        a, c = W[i, 0, 0], W[i, 1, 1]
        b = 0.5 * (W[i, 0, 1] + W[i, 1, 0])
        big = 0.5 * (a + c) + math.hypot(0.5 * (a - c), b)
        det = a * c - b * b
        small = det / big if big > 0 else a + c - big
        out[i, 0] = small if (small < big or small != small) else big
        out[i, 1] = small if (small > big or small != small) else big


JIT_MATRICES = 1 << 20
"""2 x 2 matrices from which :func:`eigenvalues` loads numba itself (about 0.5 s, the time
NumPy takes for 5e6 matrices); below, it uses the compiled loop only if numba is loaded."""

_KERNEL: list = []  # [compiled _eig2_loop, or None without numba], built on first use


def _eig2_kernel(matrices: int):
    """The compiled :func:`_eig2_loop` (cached on disk by numba) if it pays for a batch of
    ``matrices``, else None (also without numba)."""
    if not _KERNEL:
        if matrices < JIT_MATRICES and "numba" not in sys.modules:
            return None
        try:
            import numba
        except ImportError:  # pragma: no cover - depends on the environment
            _KERNEL.append(None)
        else:
            _KERNEL.append(numba.njit(cache=True)(_eig2_loop))
    return _KERNEL[0]


def _sum_last(x: np.ndarray) -> np.ndarray:
    """``x.sum(axis=-1)``; for two entries ``x[..., 0] + x[..., 1]``, the same number
    without the slow reduction over a short axis."""
    return x[..., 0] + x[..., 1] if x.shape[-1] == 2 else x.sum(axis=-1)


def _rtol(rtol: float | None, n: int) -> float:
    """The eigenvalue tolerance: ``default_rtol(n)``, or ``rtol`` checked finite and >= 0."""
    return default_rtol(n) if rtol is None else nonnegative(rtol, "rtol")


def _lam_min_max(W, rtol: float | None):
    lam = eigenvalues(W)
    rtol = _rtol(rtol, lam.shape[-1])
    # max |lambda| of ascending eigenvalues is at one end (the same number as
    # np.abs(lam).max(axis=-1), whose reduction over so short an axis is 25x slower)
    lmax = np.maximum(np.abs(lam[..., 0]), np.abs(lam[..., -1]))
    lmin = lam[..., 0]
    singular = lmin <= rtol * lmax
    return lam, lmin, lam[..., -1], singular


def unobservability_index(W, rtol: float | None = None) -> np.ndarray:
    """Unobservability index ``nu = 1 / lambda_min(W)`` (inf when numerically singular).

    Units: inverse of the Gramian's (state^2 / (output^2 s)).
    """
    _, lmin, _, singular = _lam_min_max(W, rtol)
    with np.errstate(divide="ignore"):
        return np.where(singular, np.inf, 1.0 / np.where(singular, 1.0, lmin))


def condition_number(W, rtol: float | None = None) -> np.ndarray:
    """Condition number ``kappa = lambda_max / lambda_min`` (>= 1; inf when singular)."""
    _, lmin, lmax, singular = _lam_min_max(W, rtol)
    return np.where(singular, np.inf, lmax / np.where(singular, 1.0, lmin))


def det_root(W, rtol: float | None = None) -> np.ndarray:
    """``det(W)^(1/n)``, the geometric mean of the eigenvalues (0 when singular)."""
    lam, _, _, singular = _lam_min_max(W, rtol)
    safe = np.where(singular[..., None], 1.0, lam)
    return np.where(singular, 0.0, np.exp(_sum_last(np.log(safe)) / lam.shape[-1]))


def inv_det_root(W, rtol: float | None = None) -> np.ndarray:
    """``1 / det(W)^(1/n)`` (inf when singular)."""
    d = det_root(W, rtol)
    with np.errstate(divide="ignore"):
        return np.where(d > 0, 1.0 / np.where(d > 0, d, 1.0), np.inf)


def log_det(W, rtol: float | None = None) -> np.ndarray:
    """``log det(W)`` (-inf when singular)."""
    lam, _, _, singular = _lam_min_max(W, rtol)
    safe = np.where(singular[..., None], 1.0, lam)
    return np.where(singular, -np.inf, _sum_last(np.log(safe)))


def trace_inverse(W, rtol: float | None = None) -> np.ndarray:
    """``trace(W^-1)``, the sum of the reciprocal eigenvalues (inf when singular).

    Of a Fisher information F it is the A-optimal criterion: the sum of the Cramer--Rao
    bounds on the variances of the estimated states (state^2).
    """
    lam, _, _, singular = _lam_min_max(W, rtol)
    safe = np.where(singular[..., None], 1.0, lam)
    return np.where(singular, np.inf, _sum_last(1.0 / safe))


def trace(W) -> np.ndarray:
    """``trace(W)``, the output energy summed over the states of interest."""
    W = _as_gramian(W)
    return np.trace(W, axis1=-2, axis2=-1)


def numerical_rank(W, rtol: float | None = None) -> np.ndarray:
    """Number of eigenvalues above ``rtol * max|lambda|``."""
    lam = eigenvalues(W)
    rtol = _rtol(rtol, lam.shape[-1])
    return (lam > rtol * np.abs(lam).max(axis=-1, keepdims=True)).sum(axis=-1)


def cost_from_measures(kappa, nu, w_nu: float = 0.0) -> np.ndarray:
    """``j = kappa + w_nu * nu`` from measures already computed (``w_nu = 0`` gives kappa,
    also where nu is infinite: a singular Gramian costs inf, never NaN)."""
    kappa = np.asarray(kappa, dtype=float)
    return kappa if w_nu == 0 else kappa + w_nu * np.asarray(nu, dtype=float)


def combined_cost(W, w_nu: float = 0.0, rtol: float | None = None) -> np.ndarray:
    """The paper's combined unobservability cost ``j = kappa + w_nu * nu``.

    Parameters
    ----------
    W : (..., n, n) array_like
        Gramians.
    w_nu : float
        Weight of the unobservability index (units of kappa / nu, i.e. those of the
        Gramian); must be >= 0.
    """
    w_nu = nonnegative(w_nu, "w_nu")
    _, lmin, lmax, singular = _lam_min_max(W, rtol)
    safe = np.where(singular, 1.0, lmin)
    return np.where(singular, np.inf, (lmax + w_nu) / safe)
