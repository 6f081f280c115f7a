"""Compiled sensor Gramians on the wing (numba): interpolation, firing difference and
Gramian sums in one pass.

The placement objective spends its time here: every layout of every PSO iteration asks for
the Gramians of its sensors, each from ``K x 2 x T`` firing differences of an interpolated
stimulus. :func:`sensor_gramians` computes them without temporaries: the stimulus
interpolated bilinearly (float32, as stored), the difference of the firing probabilities
of the +/- simulations by :func:`firing_difference` (float32) and the sums of its
products (float64): the numbers of :func:`stochgram.gramian.gramian_from_differences` of
:meth:`.domain.PlacementProblem.differences` to float32 round-off.

The difference needs ``exp`` and ``expm1`` of nonpositive arguments. They are evaluated
here (:func:`_exp_parts`: a reduction by ln 2, a degree-7 Taylor polynomial and the power
of two written into the exponent bits), within 2 ulp of float32
(``tests/test_placement.py``), in a form the compiler vectorises where calls of libm
would not be. With no multiply-add contraction
(numba's default) the results do not depend on the CPU's instruction set. Compiled once
and cached on disk; ``python scripts/bench/sigmoid.py`` prints the times and the errors.
"""

import numba
import numpy as np

__all__ = ["exp_split", "firing_difference", "sensor_gramians"]

_ONE, _TWO = np.float32(1.0), np.float32(2.0)


def firing_difference(E, q):
    """``|P(b + a) - P(b - a)| = sinh|a| / (cosh b + cosh a)`` of the logistic function P
    from ``E = exp(-|b|)`` and ``q = expm1(-|a|)``: ``-2 E q (2 + q) / (2 (1 + E^2) (1 + q)
    + E ((2 + q)^2 + q^2))``, every term of one sign (no cancellation); 0 where E is.

    Plain arithmetic in the inputs' dtype: NumPy arrays (:func:`.domain.sigmoid_difference`)
    or compiled scalars (:func:`sensor_gramians`).
    """
    p = _TWO + q
    return -_TWO * E * q * p / (_TWO * (_ONE + E * E) * (_ONE + q) + E * (p * p + q * q))


_difference = numba.njit(inline="always", error_model="numpy")(firing_difference)

# float32 exp: x = k ln 2 + r, |r| <= ln(2) / 2, exp(x) = 2^k (1 + expm1(r))
_LN2_HI = np.float32(0.693145751953125)  # ln 2 to 16 bits: k ln2_hi is exact for |k| < 2^8
_LN2_LO = np.float32(1.428606765330187e-06)  # ln 2 - ln2_hi
_LOG2E = np.float32(1.4426950408889634)
_SHIFT = np.float32(12582912.0)  # 1.5 * 2^23: (x + shift) - shift rounds x to an integer
_LOWEST = np.float32(-87.0)  # exp(-87) = 1.6e-38 is still normal; below it exp is taken as 0
_C7, _C6, _C5, _C4, _C3, _C2 = (np.float32(1.0 / f) for f in (5040, 720, 120, 24, 6, 2))
_BIAS, _MANTISSA = np.int32(127), np.int32(23)
_ZERO = np.float32(0.0)


@numba.njit(inline="always", error_model="numpy")
def _exp_parts(x, q, bits):  # pragma: no cover - compiled
    """For float32 x <= 0: ``x = k ln 2 + r``, ``q = expm1(r)`` (Taylor to r^7, remainder
    below 1.5e-8 |r|) and the bits of the float32 ``s = 2^k``, so that ``exp(x) = s + s q``
    and ``expm1(x) = s q + (s - 1)`` (:func:`_exp`, :func:`_expm1`). Writing the exponent
    bits (not a table of 2^k) lets the loop vectorise."""
    for j in range(x.size):
        y = max(x[j], _LOWEST)
        k = (y * _LOG2E + _SHIFT) - _SHIFT
        r = (y - k * _LN2_HI) - k * _LN2_LO
        q[j] = r + r * (r * (_C2 + r * (_C3 + r * (_C4 + r * (_C5 + r * (_C6 + r * _C7))))))
        bits[j] = (np.int32(k) + _BIAS) << _MANTISSA


@numba.njit(inline="always", error_model="numpy")
def _exp(x, s, q):  # pragma: no cover - compiled
    """exp(x) from :func:`_exp_parts` (one rounding after an exact scaling; 0 below -87)."""
    return s + s * q if x >= _LOWEST else _ZERO


@numba.njit(inline="always", error_model="numpy")
def _expm1(s, q):  # pragma: no cover - compiled
    """expm1(x) from :func:`_exp_parts` (``s - 1`` is exact; for k = 0 it is 0)."""
    return s * q + (s - _ONE)


@numba.njit(cache=True, error_model="numpy")
def _exp_split_array(x, e, m):  # pragma: no cover - compiled
    q, bits = np.empty_like(x), np.empty(x.size, dtype=np.int32)
    s = bits.view(np.float32)
    _exp_parts(x, q, bits)
    for j in range(x.size):
        e[j] = _exp(x[j], s[j], q[j])
        m[j] = _expm1(s[j], q[j])


def exp_split(x) -> tuple[np.ndarray, np.ndarray]:
    """``(exp(x), expm1(x))`` of x <= 0 as :func:`sensor_gramians` computes them (float32)."""
    x = np.ascontiguousarray(x, dtype=np.float32).ravel()
    if np.any(x > 0):
        raise ValueError("exp_split takes arguments <= 0")
    e, m = np.empty_like(x), np.empty_like(x)
    _exp_split_array(x, e, m)
    return e, m


@numba.njit(cache=True, error_model="numpy")
def sensor_gramians(fc, fh, idx, w, c, d, scale, out):  # pragma: no cover - compiled
    """Fill ``out`` (N, K, 2, 2) float64 with the Gramians of sensors at N points.

    ``fc, fh`` (p, K * 2 * T) float32: the stimulus centre and half-difference per node,
    ordered (build, state, time); ``idx, w`` (N, 4) int64 and float32: the points' corner
    nodes and bilinear weights (:func:`stochgram.geometry.bilinear_weights`); ``c, d``
    float32: the encoder's slope and half-maximum; ``scale = dt / (4 eps^2)`` (float64).
    """
    N, K = out.shape[0], out.shape[1]
    M = fc.shape[1] // K  # 2 T: both states of one build
    T = M // 2
    D = np.empty(M, dtype=np.float32)  # c h (for its sign), then the firing difference
    nb, na = np.empty(M, dtype=np.float32), np.empty(M, dtype=np.float32)  # -|b|, -|a|
    qb, qa = np.empty(M, dtype=np.float32), np.empty(M, dtype=np.float32)
    bb, ba = np.empty(M, dtype=np.int32), np.empty(M, dtype=np.int32)
    sb, sa = bb.view(np.float32), ba.view(np.float32)
    for n in range(N):
        i0, i1, i2, i3 = idx[n, 0], idx[n, 1], idx[n, 2], idx[n, 3]
        w0, w1, w2, w3 = w[n, 0], w[n, 1], w[n, 2], w[n, 3]
        for k in range(K):
            s = slice(k * M, (k + 1) * M)  # the rows of one build: unit-stride loops vectorise
            c0, c1, c2, c3 = fc[i0, s], fc[i1, s], fc[i2, s], fc[i3, s]
            h0, h1, h2, h3 = fh[i0, s], fh[i1, s], fh[i2, s], fh[i3, s]
            for j in range(M):
                D[j] = c * (((w0 * h0[j] + w1 * h1[j]) + w2 * h2[j]) + w3 * h3[j])
                z = ((w0 * c0[j] + w1 * c1[j]) + w2 * c2[j]) + w3 * c3[j]
                na[j] = -abs(D[j])
                nb[j] = -abs(c * (z - d))
            _exp_parts(nb, qb, bb)
            _exp_parts(na, qa, ba)
            for j in range(M):
                v = _difference(_exp(nb[j], sb[j], qb[j]), _expm1(sa[j], qa[j]))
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
