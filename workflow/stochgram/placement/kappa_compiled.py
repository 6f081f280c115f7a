"""Compiled Dinkelbach iterations of the kappa bounds (:mod:`.kappa`), for numba.

Imported by :func:`stochgram.placement.kappa._phi` when numba is installed (numba is an
optional dependency; without it the NumPy form runs). ``dinkelbach_rows(u, v, s, cos_t,
sin_t, r, out)`` fills ``out`` (K, M) with the verified bounds of every build and direction,
``u, v, s`` (K, p) as in :func:`stochgram.placement.kappa._phi` and ``cos_t, sin_t`` (K, M)
the directions' cosines and sines. Compiled once and cached on disk.
"""

import numba
import numpy as np

__all__ = ["dinkelbach_rows"]


@numba.njit(cache=True)
def dinkelbach_rows(u, v, s, cos_t, sin_t, r, out):  # pragma: no cover - compiled
    """:func:`stochgram.placement.kappa._phi_numpy` one (build, direction) row at a time:
    the start at the r largest traces, Dinkelbach steps while the r smallest entries of
    ``q - lambda s`` sum below -1e-14, and the same verification of ``lambda`` lowered by
    1e-10 relative. The r smallest entries are kept in a max-heap (one pass over the nodes
    per step)."""
    K, p = s.shape
    q = np.empty(p)
    vals = np.empty(p)
    idx = np.empty(r, dtype=np.int64)
    for b in range(K):
        for m in range(cos_t.shape[1]):
            c, sn = cos_t[b, m], sin_t[b, m]
            for k in range(p):
                q[k] = c * u[b, k] + sn * v[b, k]
                vals[k] = -s[b, k]
            _r_smallest(vals, r, idx)
            lam = _ratio(q, s[b], idx)
            for _ in range(100):
                if not _smallest_sum(q, s[b], lam, r, vals, idx) < -1e-14:
                    break
                lam = _ratio(q, s[b], idx)
            low = lam - 1e-10 * max(1.0, abs(lam))
            out[b, m] = low if _smallest_sum(q, s[b], low, r, vals, idx) >= 0 else -np.inf


@numba.njit(cache=True)
def _smallest_sum(q, s, lam, r, vals, idx):  # pragma: no cover - compiled
    """Sum of the r smallest entries of ``q - lam s`` (into vals); their indices in idx."""
    for k in range(q.size):
        vals[k] = q[k] - lam * s[k]
    _r_smallest(vals, r, idx)
    total = 0.0
    for i in range(r):
        total += vals[idx[i]]
    return total


@numba.njit(cache=True)
def _ratio(q, s, idx):  # pragma: no cover - compiled
    """``sum q[idx] / sum s[idx]``."""
    num = 0.0
    den = 0.0
    for i in range(idx.size):
        num += q[idx[i]]
        den += s[idx[i]]
    return num / den


@numba.njit(cache=True)
def _r_smallest(x, r, idx):  # pragma: no cover - compiled
    """Indices of the r smallest entries of x into idx (any order), by a max-heap of r."""
    for i in range(r):  # heapify the first r
        idx[i] = i
        j = i
        while j > 0:
            parent = (j - 1) // 2
            if x[idx[parent]] < x[idx[j]]:
                idx[parent], idx[j] = idx[j], idx[parent]
                j = parent
            else:
                break
    for k in range(r, x.size):
        if x[k] < x[idx[0]]:  # replace the largest kept entry and sift it down
            idx[0] = k
            j = 0
            while True:
                left, right, top = 2 * j + 1, 2 * j + 2, j
                if left < r and x[idx[left]] > x[idx[top]]:
                    top = left
                if right < r and x[idx[right]] > x[idx[top]]:
                    top = right
                if top == j:
                    break
                idx[j], idx[top] = idx[top], idx[j]
                j = top
