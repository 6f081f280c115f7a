"""Batched simulation of dx = f(x, u, t) dt + G dW, E[dW dW^T] = Q dt.

All trajectories are stepped together: the state carries arbitrary leading batch
axes, ``x.shape == (*batch, n)``, and ``f`` must be vectorised over them.

Integrators
-----------
``"euler"``
    Euler--Maruyama, ``x <- x + f(x, u, t) h + G dW`` with ``dW ~ N(0, Q h)``.
    With ``Q`` None or zero it is the explicit Euler method.
``"rk4"``
    The classical fourth-order Runge--Kutta method (deterministic runs only).

Time grid
---------
``t`` is the *output* grid (increasing, in the time unit of ``f``). Between two
output samples the integrator takes ``substeps`` equal steps ``h = (t[k+1]-t[k]) /
substeps``. The input ``u`` is held constant over each output interval (zero-order
hold) when given as an array, or evaluated at every step when given as a callable.

Noise
-----
(:mod:`stochgram.noise_sources`; its names are re-exported here.) Noise comes from a
list of ``numpy.random.Generator`` objects, one per index of the
first batch axis (a "stream", e.g. one per Gramian build). Each stream draws its
standard normals in blocks of steps, so a trajectory's noise depends only on its
stream, never on how many other trajectories are batched with it or on the block
size. Memory is bounded by the block, not by the horizon.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import numpy as np

from .checks import integer
from .noise_sources import NOISE_BLOCK, NoiseSource, diffusion_factor, noise_streams

Dynamics = Callable[[np.ndarray, object, float], np.ndarray]

# the noise names are re-exported: users' code imports them from here
__all__ = [
    "NOISE_BLOCK",
    "NoiseSource",
    "array_input",
    "diffusion_factor",
    "iterate",
    "noise_streams",
    "simulate",
]


def array_input(u, t: np.ndarray):
    """``u`` as given when None or callable, else as a float array with one row per output
    time of ``t`` (raises otherwise)."""
    if u is None or callable(u):
        return u
    u = np.asarray(u, dtype=float)
    if u.shape[0] != t.size:
        raise ValueError(f"u must have one row per output time ({t.size}), got {u.shape[0]}")
    return u


def _input_at(u, k: int, tk: float):
    if u is None:
        return None
    if callable(u):
        return u(tk)
    return u[k]


def _check_state(x: np.ndarray, k: int, tk: float) -> None:
    if not np.all(np.isfinite(x)):
        bad = np.argwhere(~np.isfinite(x))[0]
        raise FloatingPointError(
            f"state became non-finite at output step {k} (t = {tk:.6g}), "
            f"trajectory index {tuple(int(i) for i in bad[:-1])}, state component {int(bad[-1])}"
        )


def _validated_grid(t) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 1:
        raise ValueError(f"t must be a 1-D array of output times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t has non-finite entries")
    if t.size > 1 and np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    return t


def _check_f(f: Dynamics, x: np.ndarray, u0, t0: float) -> None:
    dx = np.asarray(f(x, u0, t0))
    if dx.shape != x.shape:
        raise ValueError(
            f"f(x, u, t) must return an array of the state's shape {x.shape}, got {dx.shape}"
        )
    if not np.all(np.isfinite(dx)):
        raise ValueError(f"f(x, u, t) returned non-finite values at t = {t0:.6g}")


def iterate(
    f: Dynamics,
    x0: np.ndarray,
    t,
    *,
    u=None,
    G=None,
    Q=None,
    rngs: Sequence[np.random.Generator] | None = None,
    substeps: int = 1,
    method: str = "euler",
    block: int = NOISE_BLOCK,
    check_finite: bool = True,
    common_noise: bool = False,
) -> Iterator[tuple[int, float, np.ndarray]]:
    """Step a batch of trajectories and yield ``(k, t[k], x(t[k]))`` at every output time.

    Memory does not grow with the horizon. The state is updated in place: the yielded
    array is overwritten by the next step, so copy it to keep it.

    Parameters
    ----------
    f : callable
        ``f(x, u, t) -> dx/dt``, vectorised over the leading axes of ``x``.
    x0 : (*batch, n) array_like
        Initial states (at ``t[0]``).
    t : (N + 1,) array_like
        Output times, strictly increasing.
    u : None, callable ``u(t)`` or array with first axis ``N + 1``
        Input; an array is held constant over each output interval.
    G : (n, q) array_like, optional
        Noise input matrix (identity when None).
    Q : (q, q) array_like, optional
        Wiener covariance rate; None or zero for a deterministic run.
    rngs : sequence of Generator, optional
        One stream per index of the first batch axis; required when noise is on.
    substeps : int
        Integration steps per output interval.
    method : {"euler", "rk4"}
        Integrator; ``"rk4"`` only without noise.
    block : int
        Steps of noise drawn per stream at once.
    check_finite : bool
        Raise ``FloatingPointError`` (naming the step and trajectory) as soon as a state
        becomes non-finite. A caller that checks its own buffers may switch it off.
    common_noise : bool
        All trajectories of a stream share one noise path (see :class:`NoiseSource`).
    """
    t = _validated_grid(t)
    x = np.array(x0, dtype=float)
    if x.ndim < 1:
        raise ValueError("x0 must have a trailing state axis of length n")
    if not np.all(np.isfinite(x)):
        raise ValueError("x0 has non-finite entries")
    substeps = integer(substeps, "substeps", 1)
    if method not in ("euler", "rk4"):
        raise ValueError(f"method must be 'euler' or 'rk4', got {method!r}")
    u = array_input(u, t)
    n = x.shape[-1]
    factor = diffusion_factor(Q, G, n)
    if factor is not None and method == "rk4":
        raise ValueError("method='rk4' is deterministic only; use method='euler' with noise")
    noise = None
    if factor is not None:
        if rngs is None:
            raise ValueError("a noisy simulation needs noise streams (rngs)")
        batch = x.shape[:-1]
        noise = NoiseSource(factor, batch if batch else (1,), rngs, block, common_noise)
    _check_f(f, x, _input_at(u, 0, t[0]), t[0])

    yield 0, t[0], x
    for k in range(t.size - 1):
        uk = None if callable(u) else _input_at(u, k, t[k])
        h = (t[k + 1] - t[k]) / substeps
        for s in range(substeps):
            ts = t[k] + s * h
            us = u(ts) if callable(u) else uk
            if method == "euler":
                x += f(x, us, ts) * h
                if noise is not None:
                    dW = noise(h)
                    x[..., noise.rows] += dW if x.ndim > 1 else dW[0]
            else:
                um = u(ts + 0.5 * h) if callable(u) else uk
                ue = u(ts + h) if callable(u) else uk
                k1 = f(x, us, ts)
                k2 = f(x + 0.5 * h * k1, um, ts + 0.5 * h)
                k3 = f(x + 0.5 * h * k2, um, ts + 0.5 * h)
                k4 = f(x + h * k3, ue, ts + h)
                x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        if check_finite:
            _check_state(x, k + 1, t[k + 1])
        yield k + 1, t[k + 1], x


def simulate(
    f: Dynamics,
    x0: np.ndarray,
    t,
    *,
    u=None,
    G=None,
    Q=None,
    seed=None,
    rngs: Sequence[np.random.Generator] | None = None,
    substeps: int = 1,
    method: str = "euler",
    common_noise: bool = False,
) -> np.ndarray:
    """Simulate a batch of trajectories and return them on the output grid.

    Parameters
    ----------
    f, x0, t, u, G, Q, substeps, method, common_noise
        As in :func:`iterate`.
    seed : int, sequence of int or SeedSequence, optional
        Root seed; one stream per index of the first batch axis is spawned from it
        (ignored when ``rngs`` is given or the run is deterministic).
    rngs : sequence of Generator, optional
        Explicit noise streams.

    Returns
    -------
    ndarray, shape ``(N + 1, *batch, n)``
        States at the output times (memory grows with the horizon; use
        :func:`iterate` to stream instead).
    """
    x0 = np.asarray(x0, dtype=float)
    if rngs is None and Q is not None and np.any(Q):
        rngs = noise_streams(0 if seed is None else seed, x0.shape[0] if x0.ndim > 1 else 1)
    t = _validated_grid(t)
    out = np.empty((t.size, *x0.shape))
    steps = iterate(
        f,
        x0,
        t,
        u=u,
        G=G,
        Q=Q,
        rngs=rngs,
        substeps=substeps,
        method=method,
        common_noise=common_noise,
    )
    for k, _, x in steps:
        out[k] = x
    return out
