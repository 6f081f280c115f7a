"""Opt-in compiled models: numba-jitted drift and output for fast Gramian ensembles.

A plain-NumPy ``f(x, u, t)`` is stepped by :func:`stochgram.simulate.iterate`, one Python
iteration per step for the whole batch. For small models most of that time is NumPy call
overhead. Here the user writes the model for *one* trajectory as numba ``@njit``
functions and wraps them:

.. code-block:: python

    import math, numba
    from stochgram import compiled, empirical_gramian

    @numba.njit
    def f1(x, u, t, dx):  # writes dx/dt of one trajectory into dx (n,)
        dx[0] = x[1]
        dx[1] = -math.sin(x[0])

    @numba.njit
    def h1(x, y):  # writes the outputs of one trajectory into y (p,)
        y[0] = x[0]

    f, h = compiled.dynamics(f1), compiled.output(h1, 1)
    W = empirical_gramian(f, h, x0, t, eps, noise=Noise(Q=Q, G=G, builds=100))  # as before

``f`` and ``h`` remain ordinary vectorised callables (everything that accepts a NumPy
model accepts them). :func:`stochgram.gramian.empirical_gramian` with
Euler--Maruyama (the default :class:`stochgram.Integration`) and ``u`` None or an array
then steps whole blocks of output samples in
one compiled call. The noise comes from the same per-build streams, in the same order
(:meth:`stochgram.noise_sources.NoiseSource.take`), so builds and chunking behave exactly as in
the plain path. The input ``u`` reaches ``f1`` as a 1-D float array (empty without
input), shared by every trajectory.

numba is an optional dependency (``pip install numba``); this module imports it on first
use.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import numpy as np

from ..noise_sources import NoiseSource, diffusion_factor
from ..simulate import _check_f, array_input
from . import normals

__all__ = [
    "CompiledDynamics",
    "CompiledOutput",
    "dynamics",
    "euler_differences",
    "fused",
    "gramian_differences",
    "output",
    "sincos",
]

_KERNELS: dict = {}


def _numba():
    try:
        import numba
    except ImportError as err:  # pragma: no cover - depends on the environment
        raise ImportError(
            "stochgram.compiled needs numba (pip install numba); the plain-NumPy path "
            "needs nothing extra"
        ) from err
    return numba


def _as_input(u) -> np.ndarray:
    if u is None:
        return np.zeros(0)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    if u.ndim != 1:
        raise ValueError(
            f"a compiled model takes one input vector shared by all trajectories, got shape "
            f"{u.shape}"
        )
    return u


class CompiledDynamics:
    """Drift ``f1(x, u, t, dx)`` of one trajectory (numba-jitted), vectorised as ``f``."""

    def __init__(self, f1):
        if not hasattr(f1, "py_func"):
            raise TypeError("compiled.dynamics needs a numba @njit function f1(x, u, t, dx)")
        self.f1 = f1
        self._apply = _kernel("apply_f", _make_apply_f, f1)

    def __call__(self, x: np.ndarray, u=None, t: float = 0.0) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        flat = np.ascontiguousarray(x.reshape(-1, x.shape[-1]))
        out = np.empty_like(flat)
        self._apply(flat, _as_input(u), float(t), out)
        return out.reshape(x.shape)


class CompiledOutput:
    """Output map ``h1(x, y)`` of one trajectory (numba-jitted) with ``p`` outputs."""

    def __init__(self, h1, p: int):
        if not hasattr(h1, "py_func"):
            raise TypeError("compiled.output needs a numba @njit function h1(x, y)")
        if int(p) < 1:
            raise ValueError(f"the number of outputs p must be >= 1, got {p}")
        self.h1, self.p = h1, int(p)
        self._apply = _kernel("apply_h", _make_apply_h, h1)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        flat = np.ascontiguousarray(x.reshape(-1, x.shape[-1]))
        out = np.empty((flat.shape[0], self.p))
        self._apply(flat, out)
        return out.reshape(*x.shape[:-1], self.p)


def dynamics(f1) -> CompiledDynamics:
    """Wrap a jitted one-trajectory drift ``f1(x, u, t, dx)`` (writes ``dx``, returns None)."""
    return CompiledDynamics(f1)


def output(h1, p: int) -> CompiledOutput:
    """Wrap a jitted one-trajectory output ``h1(x, y)`` (writes ``y`` of length ``p``)."""
    return CompiledOutput(h1, p)


def sincos():
    """A jitted ``sincos(x, out, i, j)`` that writes ``sin x`` to ``out[i]`` and ``cos x`` to
    ``out[j]`` (a float64 array), for models that need both of one angle.

    The C library's ``sincos`` (one argument reduction for both; on an AMD EPYC 12.1 ns
    against 18.9 for ``math.sin`` and ``math.cos``, ``python
    benchmarks/uav_throughput.py``), used only where it gives the same bits
    as ``math.sin`` and ``math.cos`` on a sample of arguments; otherwise those two. Either
    way the values are those of ``math.sin`` and ``math.cos``. It writes into an array the
    caller has (a model's ``dx``, say) because an array allocated per call would cost more
    than the two functions.
    """
    if "sincos" not in _KERNELS:
        _KERNELS["sincos"] = _make_sincos(_numba())
    return _KERNELS["sincos"]


def _make_sincos(numba):
    import ctypes
    import ctypes.util
    import math

    @numba.njit(cache=False)
    def separate(x, out, i, j):
        out[i] = math.sin(x)
        out[j] = math.cos(x)

    name = ctypes.util.find_library("m")
    libm = ctypes.CDLL(name) if name else None
    c_sincos = getattr(libm, "sincos", None) or getattr(libm, "__sincos", None)
    if c_sincos is None:
        return separate
    c_sincos.restype = None
    c_sincos.argtypes = [ctypes.c_double, ctypes.c_void_p, ctypes.c_void_p]

    @numba.njit(cache=False)
    def joint(x, out, i, j):
        if i < 0 or j < 0 or i >= out.size or j >= out.size:
            raise IndexError("sincos: index out of range")
        address = out.ctypes.data
        c_sincos(x, address + 8 * i, address + 8 * j)

    s, c = ctypes.c_double(), ctypes.c_double()  # the check in Python: nothing to compile

    def same(x: float) -> bool:
        c_sincos(x, ctypes.byref(s), ctypes.byref(c))
        return s.value == math.sin(x) and c.value == math.cos(x)

    sample = np.concatenate(
        [np.linspace(-7.0, 7.0, 4001), np.random.default_rng(0).uniform(-1e6, 1e6, 4000)]
    )
    return joint if all(same(float(x)) for x in sample) else separate


def _kernel(name: str, make: Callable, fn):
    key = (name, fn)
    if key not in _KERNELS:
        _KERNELS[key] = make(_numba(), fn)
    return _KERNELS[key]


def _make_apply_f(numba, f1):
    @numba.njit(cache=False)
    def apply_f(x, u, t, out):
        for i in range(x.shape[0]):
            f1(x[i], u, t, out[i])

    return apply_f


def _make_apply_h(numba, h1):
    @numba.njit(cache=False)
    def apply_h(x, out):
        for i in range(x.shape[0]):
            h1(x[i], out[i])

    return apply_h


def _make_euler_block(numba, pair):
    f1, h1 = pair

    @numba.njit(cache=False)
    def euler_block(x, t, k0, count, substeps, u, dW, rows, y):
        """Step every trajectory of x (K, J, n) through output samples k0 .. k0+count-1
        (sample 0 is not stepped) and write their outputs into y (K, J, count, p).

        A build's J trajectories advance together, step by step: their arithmetic is
        independent, so the processor overlaps it (one trajectory alone is a chain of
        dependent libm calls); each trajectory's operations are those of the plain path."""
        K, J, n = x.shape
        dx = np.empty((J, n))
        noisy = dW.shape[1] > 0
        common = dW.shape[2] == 1
        for b in range(K):
            xb = x[b]
            s_all = 0
            for c in range(count):
                k = k0 + c
                if k > 0:
                    h = (t[k] - t[k - 1]) / substeps
                    uk = u[k - 1]
                    for s in range(substeps):
                        ts = t[k - 1] + s * h
                        for j in range(J):
                            f1(xb[j], uk, ts, dx[j])
                        for j in range(J):
                            jn = 0 if common else j
                            for i in range(n):
                                xb[j, i] += dx[j, i] * h
                            if noisy:
                                for a in range(rows.size):
                                    xb[j, rows[a]] += dW[b, s_all, jn, a]
                        s_all += 1
                for j in range(J):
                    h1(xb[j], y[b, j, c])

    return euler_block


def euler_differences(
    f: CompiledDynamics,
    h: CompiledOutput,
    X0: np.ndarray,
    t: np.ndarray,
    *,
    u,
    substeps: int,
    noise,
    block: int,
) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Euler--Maruyama of the 2m perturbed trajectories of each build, in compiled blocks.

    Yields ``(k, D)`` as :func:`stochgram.gramian.output_differences`: sample indices
    (count,) and ``D`` (K, m, count, p) with ``D[b, i] = y^{+i} - y^{-i}``.

    Parameters
    ----------
    f, h : CompiledDynamics, CompiledOutput
        The model.
    X0 : (K, 2m, n) ndarray
        Initial states (copied).
    t : (N + 1,) ndarray
        Output grid.
    u : None or array with first axis N + 1
        Input, held over each output interval.
    substeps : int
        Euler steps per output interval.
    noise : NoiseSource or None
        The builds' noise streams.
    block : int
        Output samples per compiled call.
    """
    kern = _kernel("euler_block", _make_euler_block, (f.f1, h.h1))
    x = np.array(X0, dtype=float, order="C")
    K, J, _ = x.shape
    if u is None:
        U = np.zeros((t.size, 0))
    else:
        U = np.asarray(u, dtype=float).reshape(t.size, -1)
    if noise is None:
        rows, empty = np.zeros(0, dtype=np.int64), np.zeros((K, 0, 1, 0))
    else:
        rows = np.arange(x.shape[-1], dtype=np.int64)[noise.rows]
    y = np.empty((K, J, block, h.p))
    dW_buffer = None if noise is None else np.empty(K * block * substeps * J * rows.size)
    for k0 in range(0, t.size, block):
        count = min(block, t.size - k0)
        first = max(k0, 1)  # sample 0 is the initial state: no step, no noise
        steps = (k0 + count - first) * substeps
        if noise is None:
            dW = empty
        else:
            hs = np.repeat(np.diff(t[first - 1 : k0 + count]) / substeps, substeps)
            dW = noise.take(hs, out=dW_buffer).reshape(K, steps, -1, rows.size)
        kern(x, t, k0, count, substeps, U, dW, rows, y)
        yc = y[:, :, :count]
        with np.errstate(invalid="ignore"):  # inf - inf: the caller names the build
            D = yc[:, 0::2] - yc[:, 1::2]
        yield np.arange(k0, k0 + count), D


def fused(f, h, method: str, u) -> bool:
    """Whether :func:`gramian_differences` applies: a compiled model, Euler, array input."""
    return (
        isinstance(f, CompiledDynamics)
        and isinstance(h, CompiledOutput)
        and method == "euler"
        and not callable(u)
    )


def gramian_differences(f, h, plan, X0, u, G, Q, rngs, substeps: int, block: int, noise: str):
    """The compiled counterpart of the stepping in :func:`stochgram.gramian.output_differences`:
    the same checks and noise source (blocks of ``NOISE_BLOCK`` steps per stream, as
    ``iterate``), its normals drawn by :mod:`stochgram.compiled.normals` (NumPy's numbers)."""
    t = plan.t
    u = array_input(u, t)
    _check_f(f, X0, None if u is None else u[0], t[0])
    factor = diffusion_factor(Q, G, X0.shape[-1])
    source = None
    if factor is not None:
        fill = normals.filler(rngs)
        source = NoiseSource(factor, X0.shape[:-1], rngs, common=noise == "common", fill=fill)
    return euler_differences(f, h, X0, t, u=u, substeps=substeps, noise=source, block=block)
