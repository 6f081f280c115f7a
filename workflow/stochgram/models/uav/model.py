"""Planar nonholonomic aircraft in a constant wind (Hinson & Morgansen; paper Sec. 3).

State ``x = [x_E, y_N, theta, W_x, W_y]`` (m, m, rad, m/s, m/s), input ``u`` = turn
rate (rad/s), output ``y = [x_E, y_N]`` (m):

    x_E' = V cos(theta) + W_x + w_1
    y_N' = V sin(theta) + W_y + w_2
    theta' = u,   W_x' = 0,   W_y' = 0

with the airspeed ``V`` (m/s) constant and white process noise ``w`` of covariance
rate ``Q`` (m^2/s) on the two positions. With ``u = 0`` and no noise the heading and
the wind are not separately observable (the deterministic Gramian is singular).
"""

from __future__ import annotations

import functools

import numpy as np

STATE_NAMES = ("x_E", "y_N", "theta", "W_x", "W_y")
STATE_UNITS = ("m", "m", "rad", "m/s", "m/s")
OUTPUT_NAMES = ("x_E", "y_N")
#: Noise input matrix: the two noise components drive the two positions.
G = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]])
#: With a third component on the heading (the noise study's "heading" scenario).
G_HEADING = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [0, 0, 0], [0, 0, 0]])

__all__ = [
    "G",
    "G_HEADING",
    "OUTPUT_NAMES",
    "compiled_model",
    "STATE_NAMES",
    "STATE_UNITS",
    "dynamics",
    "gramian_ensemble",
    "initial_state",
    "noise_model",
    "output",
    "output_grid",
]


def _airspeed(V) -> float:
    V = float(V)
    if not np.isfinite(V) or V < 0:
        raise ValueError(f"the airspeed V must be a finite number >= 0, got {V}")
    return V


def dynamics(V: float):
    """Return the drift ``f(x, u, t)`` for airspeed ``V`` (m/s), vectorised over x[..., :].

    ``u`` is the turn rate (rad/s): None (zero), a scalar, or an array broadcastable to
    ``x.shape[:-1]``.
    """
    V = _airspeed(V)

    def f(x: np.ndarray, u=None, t: float = 0.0) -> np.ndarray:
        dx = np.zeros_like(x)
        th = x[..., 2]
        dx[..., 0] = np.cos(th)
        dx[..., 0] *= V
        dx[..., 0] += x[..., 3]
        dx[..., 1] = np.sin(th)
        dx[..., 1] *= V
        dx[..., 1] += x[..., 4]
        if u is not None:
            dx[..., 2] = u
        return dx

    return f


@functools.lru_cache(maxsize=8)
def compiled_model(V: float):
    """``(f, h)`` of the model compiled with numba (opt-in, :mod:`stochgram.compiled`).

    The same arithmetic as :func:`dynamics` and :func:`output`, for one trajectory; with
    them :func:`stochgram.empirical_gramian` steps whole blocks in compiled code.
    Memoised per airspeed: the first call compiles (a few seconds).
    """
    from ...compiled import core as compiled

    numba = compiled._numba()
    V = _airspeed(V)
    sincos = compiled.sincos()

    @numba.njit
    def f1(x, u, t, dx):
        sincos(x[2], dx, 1, 0)  # dx[1] = sin(theta), dx[0] = cos(theta)
        dx[0] = dx[0] * V + x[3]
        dx[1] = dx[1] * V + x[4]
        dx[2] = u[0] if u.size else 0.0
        dx[3] = 0.0
        dx[4] = 0.0

    @numba.njit
    def h1(x, y):
        y[0] = x[0]
        y[1] = x[1]

    return compiled.dynamics(f1), compiled.output(h1, 2)


def output(x: np.ndarray) -> np.ndarray:
    """Measured positions ``[x_E, y_N]`` (m), shape ``(..., 2)``."""
    return x[..., :2]


def initial_state(x0: dict) -> np.ndarray:
    """Initial state vector from a mapping of state names to values (config form)."""
    missing = [s for s in STATE_NAMES if s not in x0]
    if missing:
        raise ValueError(f"x0 lacks the state(s) {missing}; expected {list(STATE_NAMES)}")
    return np.array([float(x0[s]) for s in STATE_NAMES])


def noise_model(q: float | None, heading: float = 0.0):
    """``(G, Q)`` of position noise ``q`` (m^2/s) and heading noise ``heading`` (rad^2/s);
    ``(None, None)`` without noise."""
    if q is not None and (not np.isfinite(q) or q < 0):
        raise ValueError(f"the noise level q must be >= 0, got {q}")
    if not np.isfinite(heading) or heading < 0:
        raise ValueError(f"the heading noise must be >= 0, got {heading}")
    q = float(q or 0.0)
    if q == 0 and heading == 0:
        return None, None
    if heading:
        return G_HEADING, np.diag([q, q, heading])
    return G, q * np.eye(2)


def noise_floor_theory(q: float, dt: float, t1: float, eps) -> np.ndarray:
    """The expected noise floor of the independent-noise Gramian of position noise ``q``.

    The outputs are the positions and the noise enters them as a Wiener process of rate q
    (m^2/s) per axis, stepped by Euler--Maruyama with variance ``q dt`` per output interval.
    Each difference ``y^{+i} - y^{-i}`` then carries two independent noise paths, of
    variance ``2 q t_k`` per axis at ``t_k = k dt``, and the rectangle rule sums them:
    ``beta_i = dt / (4 eps_i^2) sum_k 2 axes * 2 q k dt = q dt^2 N (N + 1) / (2 eps_i^2)``
    with ``N = t1 / dt``, the same for every state of interest (m^2 s / state^2). The floor
    adds to the diagonal only: E[W] = W_deterministic + diag(beta).
    """
    N = output_grid(dt, t1).size - 1
    eps = np.asarray(eps, dtype=float)
    return q * dt**2 * N * (N + 1) / (2.0 * eps**2)


def output_grid(dt: float, t1: float) -> np.ndarray:
    """Output times ``0, dt, ..., t1`` (s)."""
    if dt <= 0 or t1 <= 0:
        raise ValueError(f"dt and t1 must be > 0, got dt={dt}, t1={t1}")
    nsteps = int(round(t1 / dt))
    if not np.isclose(nsteps * dt, t1, rtol=1e-9):
        raise ValueError(f"t1 = {t1} s is not a whole number of steps dt = {dt} s")
    return dt * np.arange(nsteps + 1)


def gramian_ensemble(
    q: float | None,
    *,
    airspeed: float,
    eps: float,
    dt: float,
    t1: float,
    builds: int,
    x0: dict,
    states_of_interest,
    substeps: int = 1,
    seed=0,
    noise: str = "independent",
    heading_noise: float = 0.0,
    compiled: bool = False,
):
    """Stochastic empirical Gramians of the UAV model with ``Q = q I_2`` (m^2/s).

    ``q`` None (or 0, without heading noise) gives the deterministic Gramian (one build).
    ``heading_noise`` (rad^2/s) adds noise on the heading, so that the noise changes the
    trajectory. The output grid is ``t = 0, dt, ..., t1`` (s); see
    :func:`stochgram.empirical_gramian` for the rest (``noise``: independent or common).
    ``compiled`` uses :func:`compiled_model` (numba): the same builds, several times faster.

    Returns
    -------
    xarray.DataArray
        Dims ``(build, row, col)``.
    """
    from ...gramian import empirical_gramian
    from ...options import Integration, Noise

    Gm, Qm = noise_model(q, heading_noise)
    noisy = Qm is not None
    f, h = compiled_model(airspeed) if compiled else (dynamics(airspeed), output)
    W = empirical_gramian(
        f,
        h,
        initial_state(x0),
        output_grid(dt, t1),
        eps,
        states=list(states_of_interest),
        state_names=STATE_NAMES,
        noise=Noise(Q=Qm, G=Gm, builds=builds if noisy else 1, seed=seed, paths=noise),
        integration=Integration(substeps=substeps),
    )
    W.attrs.update(
        {"q": float(q or 0.0), "heading_noise": float(heading_noise), "airspeed": float(airspeed)}
    )
    return W
