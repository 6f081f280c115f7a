"""Lower bounds on the condition number of every relaxed design, per build.

The condition number is quasi-convex for one matrix, not for the mean over builds; for each
build i the bound is ``min kappa(W_i(gamma))`` over the relaxed designs ``gamma in [0, 1]^p``,
``sum gamma = r``, and the mean of these bounds lies below the mean kappa of every node
design (the minimum of a sum is at least the sum of the minima).

2 x 2 Gramians ``W = [[a, b], [b, c]]``: ``kappa = (1 + rho) / (1 - rho)`` with ``rho = ||x||``,
``x = (a - c, 2b) / (a + c)``. The points x of the relaxed designs form a convex set C (the
normalised slice of the cone over the capped simplex), so ``min rho`` is the distance from 0
to C, and for every unit direction theta

    phi(theta) = min over gamma of  sum_k gamma_k q_k(theta) / sum_k gamma_k s_k  <=  min rho

(Cauchy-Schwarz), with ``q_k = theta . (a_k - c_k, 2 b_k)`` and ``s_k = a_k + c_k``; equality
holds at the direction of the nearest point. The linear-fractional minimum over the capped
simplex is exact by Dinkelbach's iteration (each step picks the r smallest of ``q - lambda
s``), so every evaluated direction gives a bound that holds without a solver's tolerance;
the largest one, over a scan of directions refined by golden sections, is returned after a
check in floating point that it is below the minimum (``min sum gamma (q - lambda s) >= 0``).
All builds and directions are vectorised; with numba installed, one compiled loop runs the
iteration of every (build, direction) (:mod:`.kappa_compiled`: the same steps, bounds equal
to NumPy's to round-off and verified in the same way; ``python
benchmarks/certificates.py``).

Larger Gramians: ``min t`` subject to ``I <= W(g) <= t I`` over the homogenised designs, a
linear matrix inequality program per build (cvxpy), lowered by its tolerance.
"""

from __future__ import annotations

import numpy as np

__all__ = ["kappa_bounds"]

SCAN = 16  # directions of the first scan (22.5 degrees apart)
GOLDEN = 30  # golden-section steps around the best (the bracket shrinks by 0.618^30)


def _smallest_sum(v: np.ndarray, r: int) -> np.ndarray:
    """Sum of the r smallest entries along the last axis."""
    return np.partition(v, r - 1, axis=-1)[..., :r].sum(axis=-1)


def _phi(u: np.ndarray, v: np.ndarray, s: np.ndarray, theta: np.ndarray, r: int) -> np.ndarray:
    """Verified lower bounds (K, M) on phi(theta) for directions theta (K, M).

    u, v, s: (K, p) entries ``a - c``, ``2 b``, ``a + c`` of every node and build.
    Compiled (:func:`_phi_compiled`) when numba is installed, else :func:`_phi_numpy`.
    """
    kernel = _dinkelbach_kernel()
    if kernel is None:
        return _phi_numpy(u, v, s, theta, r)
    return _phi_compiled(kernel, u, v, s, theta, r)


def _phi_numpy(
    u: np.ndarray, v: np.ndarray, s: np.ndarray, theta: np.ndarray, r: int
) -> np.ndarray:
    """:func:`_phi` in NumPy: each Dinkelbach step works on the (build, direction) rows that
    have not converged."""
    K, M = theta.shape
    q = (np.cos(theta)[..., None] * u[:, None] + np.sin(theta)[..., None] * v[:, None]).reshape(
        K * M, -1
    )
    S = np.repeat(s, M, axis=0)  # (K M, p)
    # start from the r largest traces (a design with a positive denominator)
    idx = np.argpartition(-S, r - 1, axis=-1)[:, :r]
    lam = np.take_along_axis(q, idx, -1).sum(-1) / np.take_along_axis(S, idx, -1).sum(-1)
    rows = np.arange(K * M)
    for _ in range(100):
        qa, Sa = q[rows], S[rows]
        vals = qa - lam[rows, None] * Sa
        idx = np.argpartition(vals, r - 1, axis=-1)[:, :r]
        moving = np.take_along_axis(vals, idx, -1).sum(-1) < -1e-14
        if not moving.any():
            break
        idx, qa, Sa = idx[moving], qa[moving], Sa[moving]
        rows = rows[moving]
        lam[rows] = np.take_along_axis(qa, idx, -1).sum(-1) / np.take_along_axis(Sa, idx, -1).sum(
            -1
        )
    # verify: lambda is a lower bound iff min_gamma sum gamma (q - lambda s) >= 0
    low = lam - 1e-10 * np.maximum(1.0, np.abs(lam))
    ok = _smallest_sum(q - low[:, None] * S, r) >= 0
    return np.where(ok, low, -np.inf).reshape(K, M)


def _phi_compiled(kernel, u, v, s, theta, r: int) -> np.ndarray:
    """:func:`_phi` by the compiled kernel (:mod:`.kappa_compiled`)."""
    theta = np.ascontiguousarray(theta, dtype=float)
    out = np.empty(theta.shape)
    u, v, s = (np.ascontiguousarray(a, dtype=float) for a in (u, v, s))
    kernel(u, v, s, np.cos(theta), np.sin(theta), r, out)
    return out


def _dinkelbach_kernel():
    """:func:`stochgram.placement.kappa_compiled.dinkelbach_rows` (numba), or None."""
    try:
        from .kappa_compiled import dinkelbach_rows
    except ImportError:  # pragma: no cover - depends on the environment
        return None
    return dinkelbach_rows


def _kappa_bounds_2x2(Wn: np.ndarray, r: int) -> np.ndarray:
    a, b, c = Wn[:, :, 0, 0].T, Wn[:, :, 0, 1].T, Wn[:, :, 1, 1].T  # (K, p)
    s = a + c
    scale = s.max(axis=1, keepdims=True)
    if np.any(scale <= 0):
        raise ValueError("a build has no node with a nonzero Gramian")
    u, v, s = (a - c) / scale, 2 * b / scale, s / scale
    K = s.shape[0]
    theta = np.broadcast_to(np.linspace(0, 2 * np.pi, SCAN, endpoint=False), (K, SCAN))
    phi = _phi(u, v, s, theta, r)
    best = phi.max(axis=1)
    k = phi.argmax(axis=1)
    lo = theta[np.arange(K), k] - 2 * np.pi / SCAN
    hi = lo + 4 * np.pi / SCAN
    g = (np.sqrt(5) - 1) / 2
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = _phi(u, v, s, x1[:, None], r)[:, 0], _phi(u, v, s, x2[:, None], r)[:, 0]
    for _ in range(GOLDEN):
        best = np.maximum(best, np.maximum(f1, f2))
        left = f1 > f2  # the maximum lies in [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x2n = np.where(left, x1, lo + g * (hi - lo))
        x1n = np.where(left, hi - g * (hi - lo), x2)
        fnew = _phi(u, v, s, np.where(left, x1n, x2n)[:, None], r)[:, 0]
        f1, f2 = np.where(left, fnew, f2), np.where(left, f1, fnew)
        x1, x2 = x1n, x2n
    rho = np.clip(np.maximum(best, np.maximum(f1, f2)), 0.0, None)
    with np.errstate(divide="ignore"):
        return np.where(rho < 1, (1 + rho) / (1 - rho), np.inf)


def _kappa_bound_lmi(Wn: np.ndarray, r: int, build: int) -> float:
    import cvxpy as cp

    from .relax import _design_matrices, _solve

    p, _, n = Wn.shape[:3]
    s = float(np.abs(Wn).max())
    g, tau = cp.Variable(p), cp.Variable(nonneg=True)
    X = _design_matrices(Wn[:, build : build + 1] / s, g)[0]
    t = cp.Variable()
    cons = [g >= 0, g <= tau, cp.sum(g) == r * tau, X >> np.eye(n), t * np.eye(n) - X >> 0]
    prob = cp.Problem(cp.Minimize(t), cons)
    status = _solve(prob)
    if status != "optimal":
        raise RuntimeError(f"the kappa bound of build {build} ended {status}")
    return max(1.0, float(prob.value) * (1 - 1e-7))


def kappa_bounds(Wn: np.ndarray, r: int) -> np.ndarray:
    """Per-build lower bounds (K,) on kappa of every relaxed r-candidate design.

    Parameters
    ----------
    Wn : (p, K, n, n) ndarray
        Per-candidate Gramians.
    r : int
        Number of candidates in a design.

    Returns
    -------
    (K,) ndarray
        ``min kappa(W_i(gamma))`` from below, >= 1; their mean bounds the mean kappa of
        every node design. For n > 2 a solve that does not end optimal raises
        ``RuntimeError``.
    """
    Wn = np.asarray(Wn, dtype=float)
    p, K, n = Wn.shape[:3]
    if not 1 <= r <= p:
        raise ValueError(f"r must be in 1..{p}, got {r}")
    if n == 2:
        return _kappa_bounds_2x2(Wn, r)
    return np.array([_kappa_bound_lmi(Wn, r, i) for i in range(K)])
