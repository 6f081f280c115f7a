"""Sensor Gramians on the wing: interpolation, firing difference and Gramian sums.

The placement objective spends its time here: every layout of every PSO iteration asks for
the Gramians of its sensors, each from ``K x 2 x T`` firing differences of an interpolated
stimulus. :func:`sensor_gramians` computes them: the stimulus read at each sensor, a
weighted sum of nodal rows (bilinear at a point, the exact mean over a patch; float32, as
stored), the difference of the firing probabilities of the +/- simulations
(:func:`firing_difference`, float32) and the sums of its products (float64), i.e.
:func:`stochgram.gramian.gramian_from_differences` of
:meth:`.domain.PlacementProblem.differences` to float32 round-off.

The difference needs ``exp`` and ``expm1`` of nonpositive arguments. They are evaluated
here (:func:`exp_reduce`: a reduction by ln 2 and a degree-7 Taylor polynomial; the power
of two written into the exponent bits), within 2 ulp of float32 (``tests/test_placement.py``).

Two implementations of the same IEEE operations in the same order, hence the same bits
(tested): NumPy, and one compiled loop (numba, cached on disk) that keeps everything in
cache and that the compiler vectorises, where NumPy's passes and calls of libm would not
be (``python benchmarks/sigmoid.py``). :func:`exp_reduce` and :func:`firing_difference`
are plain arithmetic shared by both. numba is optional; like
:func:`stochgram.measures.eigenvalues`, the compiled loop is used where numba is already
loaded or the call is large enough to pay for loading it (:data:`JIT_SAMPLES`). With no
multiply-add contraction (NumPy's and numba's default) the results do not depend on the
CPU's instruction set.
"""

from __future__ import annotations

import sys

import numpy as np

__all__ = [
    "JIT_SAMPLES",
    "exp_reduce",
    "exp_split",
    "firing_difference",
    "interpolate_rows",
    "sensor_gramians",
]

_ONE, _TWO = np.float32(1.0), np.float32(2.0)
_ZERO = np.float32(0.0)
# float32 exp: x = k ln 2 + r, |r| <= ln(2) / 2, exp(x) = 2^k (1 + expm1(r))
_LN2_HI = np.float32(0.693145751953125)  # ln 2 to 16 bits: k ln2_hi is exact for |k| < 2^8
_LN2_LO = np.float32(1.428606765330187e-06)  # ln 2 - ln2_hi
_LOG2E = np.float32(1.4426950408889634)
_SHIFT = np.float32(12582912.0)  # 1.5 * 2^23: (x + shift) - shift rounds x to an integer
_LOWEST = np.float32(-87.0)  # exp(-87) = 1.6e-38 is still normal; below it exp is taken as 0
_C7, _C6, _C5, _C4, _C3, _C2 = (np.float32(1.0 / f) for f in (5040, 720, 120, 24, 6, 2))
_BIAS, _MANTISSA = np.int32(127), np.int32(23)

JIT_SAMPLES = 1 << 24
"""Samples (points x builds x 2 x T) from which :func:`sensor_gramians` loads numba itself
(about 0.6 s with its first call; NumPy takes that for some 2e7 samples); below, it uses
the compiled loop only if numba is loaded."""


def firing_difference(E, q):
    """``|P(b + a) - P(b - a)| = sinh|a| / (cosh b + cosh a)`` of the logistic function P
    from ``E = exp(-|b|)`` and ``q = expm1(-|a|)``: ``-2 E q (2 + q) / (2 (1 + E^2) (1 + q)
    + E ((2 + q)^2 + q^2))``, every term of one sign (no cancellation); 0 where E is.

    Plain arithmetic in the inputs' dtype (arrays, or scalars in compiled code).
    """
    p = _TWO + q
    return -_TWO * E * q * p / (_TWO * (_ONE + E * E) * (_ONE + q) + E * (p * p + q * q))


def exp_reduce(x):
    """``(k, q)`` of float32 x <= 0: ``x = k ln 2 + r`` (x clamped at -87) and ``q =
    expm1(r)`` to r^7 (remainder below 1.5e-8 ``|r|``), so that with ``s = 2^k``: ``exp(x) = s
    + s q`` and ``expm1(x) = s q + (s - 1)``, each one rounding after exact scalings.

    Plain arithmetic (arrays, or scalars in compiled code).
    """
    y = np.maximum(x, _LOWEST)
    k = (y * _LOG2E + _SHIFT) - _SHIFT
    r = (y - k * _LN2_HI) - k * _LN2_LO
    return k, r + r * (r * (_C2 + r * (_C3 + r * (_C4 + r * (_C5 + r * (_C6 + r * _C7))))))


def _exp_expm1(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(exp(x), expm1(x))`` of a float32 array x <= 0 (exp 0 below -87), by NumPy."""
    k, q = exp_reduce(x)
    s = ((k.astype(np.int32) + _BIAS) << _MANTISSA).view(np.float32)
    return np.where(x >= _LOWEST, s + s * q, _ZERO), s * q + (s - _ONE)


def exp_split(x) -> tuple[np.ndarray, np.ndarray]:
    """``(exp(x), expm1(x))`` of x <= 0 (float32) as :func:`sensor_gramians` computes them."""
    x = np.ascontiguousarray(x, dtype=np.float32)
    if np.any(x > 0):
        raise ValueError("exp_split takes arguments <= 0")
    return _exp_expm1(x)


def sensor_gramians(
    fc: np.ndarray,
    fh: np.ndarray,
    idx: np.ndarray,
    w: np.ndarray,
    c: np.float32,
    d: np.float32,
    scale: float,
    builds: int,
    compiled: bool | None = None,
) -> np.ndarray:
    """Gramians (N, K, 2, 2) of sensors at N points (float64).

    Parameters
    ----------
    fc, fh : (p, K * 2 * T) float32 ndarray
        Stimulus centre and half-difference per node, ordered (build, state, time).
    idx, w : (N, C) ndarray
        The nodes (int64) and weights (float32) of each sensor's reading:
        :func:`stochgram.geometry.bilinear_weights` (C = 4) for a point,
        :func:`stochgram.geometry.patch_weights` for a patch.
    c, d : numpy.float32
        The encoder's slope (1 / unit of the stimulus) and half-maximum (unit of the
        stimulus).
    scale : float
        ``dt / (4 eps^2)``: the quadrature weight over the perturbation squared
        (s / (rad/s)^2 on the wing).
    builds : int
        K.
    compiled : bool or None
        The compiled loop (True; NumPy where numba is not installed) or NumPy (False);
        None: by size (:data:`JIT_SAMPLES`). Either gives the same bits.
    """
    out = np.empty((idx.shape[0], builds, 2, 2))
    if compiled is None:
        compiled = "numba" in sys.modules or out.shape[0] * fc.shape[1] >= JIT_SAMPLES
    loop = _compiled_loop() if compiled else None
    if loop is not None:
        loop(fc, fh, idx, w, c, d, scale, out)
    else:
        _numpy_gramians(fc, fh, idx, w, c, d, scale, out)
    return out


def _numpy_gramians(fc, fh, idx, w, c, d, scale, out, batch: int = 32) -> None:
    """:func:`sensor_gramians` by NumPy, ``batch`` points at a time."""
    K = out.shape[1]
    for s in range(0, idx.shape[0], batch):
        ii, ww = idx[s : s + batch], w[s : s + batch]
        h, z = (interpolate_rows(f, ii, ww) for f in (fh, fc))
        a = c * h
        E = _exp_expm1(-np.abs(c * (z - d)))[0]
        v = firing_difference(E, _exp_expm1(-np.abs(a))[1])
        D = np.where(a >= _ZERO, v, -v).astype(np.float64).reshape(ii.shape[0], K, 2, -1)
        g = np.zeros((3, ii.shape[0], K))
        for t in range(D.shape[-1]):  # summed in time order, as the compiled loop
            x0, x1 = D[..., 0, t], D[..., 1, t]
            g[0] += x0 * x0
            g[1] += x0 * x1
            g[2] += x1 * x1
        out[s : s + batch, :, 0, 0] = scale * g[0]
        out[s : s + batch, :, 0, 1] = scale * g[1]
        out[s : s + batch, :, 1, 0] = scale * g[1]
        out[s : s + batch, :, 1, 1] = scale * g[2]


def interpolate_rows(flat: np.ndarray, idx: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Rows ``sum_c w[:, c] flat[idx[:, c]]``, added in corner order (float32); corners of
    weight 0 in every row are skipped (adding them would add +0)."""
    out = w[:, 0, None] * flat[idx[:, 0]]
    for c in range(1, w.shape[1]):
        if np.any(w[:, c]):
            out += w[:, c, None] * flat[idx[:, c]]
    return out


_LOOP: list = []  # [the compiled loop, or None without numba], built on first use
_jit_exp_reduce = _jit_firing_difference = None  # their compiled forms, set with the loop


def _compiled_loop():
    """:func:`_loop` compiled by numba (cached on disk), or None without numba."""
    global _jit_exp_reduce, _jit_firing_difference
    if not _LOOP:
        try:
            import numba
        except ImportError:  # pragma: no cover - depends on the environment
            _LOOP.append(None)
        else:
            inline = numba.njit(inline="always", error_model="numpy")
            _jit_exp_reduce, _jit_firing_difference = inline(exp_reduce), inline(firing_difference)
            _LOOP.append(numba.njit(cache=True, error_model="numpy")(_loop))
    return _LOOP[0]


def _loop(fc, fh, idx, w, c, d, scale, out):  # pragma: no cover - runs compiled
    """:func:`_numpy_gramians` one (point, build) at a time: the same operations in the
    same order. The exponent bits go through int32 buffers viewed as float32 (a scalar
    reinterpretation would stop the vectorisation)."""
    N, K = out.shape[0], out.shape[1]
    M = fc.shape[1] // K  # 2 T: both states of one build
    T = M // 2
    D = np.empty(M, dtype=np.float32)  # c h, then the firing difference
    nb, na = np.empty(M, dtype=np.float32), np.empty(M, dtype=np.float32)  # -|b|, -|a|
    qb, qa = np.empty(M, dtype=np.float32), np.empty(M, dtype=np.float32)
    kb, ka = np.empty(M, dtype=np.int32), np.empty(M, dtype=np.int32)
    sb, sa = kb.view(np.float32), ka.view(np.float32)
    C = idx.shape[1]
    h, z = np.empty(M, dtype=np.float32), np.empty(M, dtype=np.float32)  # interpolated rows
    for n in range(N):
        for k in range(K):
            s = slice(k * M, (k + 1) * M)  # the rows of one build: unit-stride loops
            i0, w0 = idx[n, 0], w[n, 0]
            for j in range(M):
                h[j] = w0 * fh[i0, k * M + j]
                z[j] = w0 * fc[i0, k * M + j]
            for cc in range(1, C):  # the other corners, in order (a weight 0 adds +0)
                ic, wc = idx[n, cc], w[n, cc]
                if wc == _ZERO:
                    continue
                hc, zc = fh[ic, s], fc[ic, s]
                for j in range(M):
                    h[j] += wc * hc[j]
                    z[j] += wc * zc[j]
            for j in range(M):
                D[j] = c * h[j]
                na[j] = -abs(D[j])
                nb[j] = -abs(c * (z[j] - d))
            for j in range(M):
                e, qb[j] = _jit_exp_reduce(nb[j])
                kb[j] = (np.int32(e) + _BIAS) << _MANTISSA
                e, qa[j] = _jit_exp_reduce(na[j])
                ka[j] = (np.int32(e) + _BIAS) << _MANTISSA
            for j in range(M):
                E = sb[j] + sb[j] * qb[j] if nb[j] >= _LOWEST else _ZERO
                v = _jit_firing_difference(E, sa[j] * qa[j] + (sa[j] - _ONE))
                D[j] = v if D[j] >= _ZERO else -v
            g00, g01, g11 = 0.0, 0.0, 0.0
            for t in range(T):
                x0, x1 = np.float64(D[t]), np.float64(D[T + t])
                g00 += x0 * x0
                g01 += x0 * x1
                g11 += x1 * x1
            out[n, k, 0, 0] = scale * g00
            out[n, k, 0, 1] = scale * g01
            out[n, k, 1, 0] = scale * g01
            out[n, k, 1, 1] = scale * g11
