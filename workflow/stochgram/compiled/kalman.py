"""The Kalman filter of :func:`stochgram.fisher.fisher_information`, compiled for a compiled
model (:mod:`stochgram.compiled.core`).

The NumPy filter steps all builds together, one Python iteration per step and about twenty
small batched matrix products in each; for the UAV (n = 5, p = 2, m = 3) that overhead is
the whole cost. Here one jitted loop runs build by build through a block of output samples.
The arithmetic is the NumPy filter's, rearranged with the Cholesky factor of the innovation
covariance: with ``Sigma = C P C^T + R = L L^T``, ``Z = L^-1 (S_k - C Xhat)`` and ``Y = L^-1 C
P``, the update ``F += psi^T Sigma^-1 psi``, ``Xhat += P C^T Sigma^-1 psi``, ``P -= P C^T
Sigma^-1 C P`` is ``F += Z^T Z``, ``Xhat += Y^T Z``, ``P -= Y^T Y`` (no inverse; P stays
symmetric). The results agree with the NumPy filter to round-off (tests/test_fisher.py).
"""

from __future__ import annotations

import numpy as np

from .core import CompiledDynamics, CompiledOutput, _kernel

__all__ = ["kalman_kernel"]


def _central_differences(numba, fun):
    """A jitted ``jac(xb, u, ts, step, xp, plus, minus, J)``: ``J = d fun / dx`` at xb by
    central differences (as fisher._jacobian), for ``fun(x, u, t, out)``."""

    @numba.njit(cache=False)
    def jac(xb, u, ts, step, xp, plus, minus, J):
        n = xb.size
        for i in range(n):
            for a in range(n):
                xp[a] = xb[a]
            xp[i] = xb[i] + step[i]
            fun(xp, u, ts, plus)
            xp[i] = xb[i] - step[i]
            fun(xp, u, ts, minus)
            for r in range(plus.size):
                J[r, i] = (plus[r] - minus[r]) / (2.0 * step[i])

    return jac


def _make_kalman_block(numba, pair):
    f1, h1 = pair

    @numba.njit(cache=False)
    def h_of_x(x, u, t, y):  # the output map in the drift's signature
        h1(x, y)

    jacobian_f = _central_differences(numba, f1)
    jacobian_h = _central_differences(numba, h_of_x)

    @numba.njit(cache=False)
    def add_transposed_product(X, Y, sign, out):
        """``out += sign X^T Y`` (sign +1 or -1: the same numbers as ``out -= X^T Y``)."""
        for a in range(X.shape[1]):
            for c in range(Y.shape[1]):
                s = 0.0
                for r in range(X.shape[0]):
                    s += X[r, a] * Y[r, c]
                out[a, c] += sign * s

    @numba.njit(cache=False)
    def measurement_update(C, Sk, R, Xb, Pb, Fb, V, L, Z):
        """``Sigma = C P C^T + R = L L^T``, ``Z = L^-1 (S_k - C Xhat)``, ``Y = L^-1 C P``
        (in V); ``F += Z^T Z``, ``Xhat += Y^T Z``, ``P -= Y^T Y``."""
        p, n = C.shape
        m = Z.shape[1]
        for r in range(p):
            for j in range(n):
                s = 0.0
                for i in range(n):
                    s += C[r, i] * Pb[i, j]
                V[r, j] = s
        for r in range(p):  # Cholesky factor of Sigma
            for j in range(r + 1):
                s = R[r, j]
                for i in range(n):
                    s += V[r, i] * C[j, i]
                for i in range(j):
                    s -= L[r, i] * L[j, i]
                L[r, j] = np.sqrt(s) if r == j else s / L[j, j]
        for r in range(p):  # forward substitution
            for j in range(m):
                s = Sk[r, j]
                for i in range(n):
                    s -= C[r, i] * Xb[i, j]
                for i in range(r):
                    s -= L[r, i] * Z[i, j]
                Z[r, j] = s / L[r, r]
            for j in range(n):
                s = V[r, j]
                for i in range(r):
                    s -= L[r, i] * V[i, j]
                V[r, j] = s / L[r, r]
        add_transposed_product(Z, Z, 1.0, Fb)
        add_transposed_product(V, Z, 1.0, Xb)
        add_transposed_product(V, V, -1.0, Pb)

    @numba.njit(cache=False)
    def time_update(A, dt, LLt, Xb, Pb, T):
        """``Xhat <- (I + dt A) Xhat``, ``P <- (I + dt A) P (I + dt A)^T + LLt dt``."""
        n, m = Xb.shape
        for j in range(m):
            for i in range(n):
                s = 0.0
                for a in range(n):
                    s += A[i, a] * Xb[a, j]
                T[i, j] = s
            for i in range(n):
                Xb[i, j] += dt * T[i, j]
        for i in range(n):  # T = (I + dt A) P
            for j in range(n):
                s = 0.0
                for a in range(n):
                    s += A[i, a] * Pb[a, j]
                T[i, j] = Pb[i, j] + dt * s
        for i in range(n):  # P = T (I + dt A)^T + LLt dt
            for j in range(n):
                s = 0.0
                for a in range(n):
                    s += T[i, a] * A[j, a]
                Pb[i, j] = T[i, j] + dt * s + dt * LLt[i, j]
        for i in range(n):  # symmetrised, as the NumPy filter
            for j in range(i):
                s = 0.5 * (Pb[i, j] + Pb[j, i])
                Pb[i, j] = s
                Pb[j, i] = s

    @numba.njit(cache=False)
    def kalman_block(x, Xhat, P, F, S, k0, t, substeps, u, dW, rows, step, LLt, R):
        """Filter the sensitivities S (K, count, p, m) of output samples k0 .. k0+count-1
        and step the linearisation states x (K, n) to the next block, in place."""
        K, count, p, m = S.shape
        n = x.shape[1]
        C, A = np.empty((p, n)), np.empty((n, n))
        V, L, Z = np.empty((p, n)), np.zeros((p, p)), np.empty((p, m))
        T = np.empty((n, max(n, m)))
        xp, fp, fm = np.empty(n), np.empty(n), np.empty(n)
        yp, ym = np.empty(p), np.empty(p)
        last = t.size - 1
        for b in range(K):
            xb, Xb, Pb, Fb = x[b], Xhat[b], P[b], F[b]
            s_all = 0
            for c in range(count):
                k = k0 + c
                jacobian_h(xb, u[k], t[k], step, xp, yp, ym, C)
                measurement_update(C, S[b, c], R, Xb, Pb, Fb, V, L, Z)
                if k == last:
                    break
                dt = (t[k + 1] - t[k]) / substeps
                for sub in range(substeps):
                    ts = t[k] + sub * dt
                    jacobian_f(xb, u[k], ts, step, xp, fp, fm, A)
                    time_update(A, dt, LLt, Xb, Pb, T)
                    f1(xb, u[k], ts, fp)
                    for i in range(n):
                        xb[i] += dt * fp[i]
                    if dW.shape[1] > 0:
                        for a in range(rows.size):
                            xb[rows[a]] += dW[b, s_all, 0, a]
                    s_all += 1

    return kalman_block


def kalman_kernel(f: CompiledDynamics, h: CompiledOutput):
    """The compiled filter of a compiled model (memoised per model):
    ``kern(x, Xhat, P, F, S, k0, t, substeps, u, dW, rows, step, LLt, R)``, with ``u`` one
    row per output time and ``dW`` the linearisation path's increments of the block's
    steps, shape (K, steps, 1, n_active) (empty without noise)."""
    return _kernel("kalman_block", _make_kalman_block, (f.f1, h.h1))
