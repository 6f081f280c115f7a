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

import numpy as np

STATE_NAMES = ("x_E", "y_N", "theta", "W_x", "W_y")
STATE_UNITS = ("m", "m", "rad", "m/s", "m/s")
OUTPUT_NAMES = ("x_E", "y_N")
#: Noise input matrix: the two noise components drive the two positions.
G = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]])

__all__ = ["G", "OUTPUT_NAMES", "STATE_NAMES", "STATE_UNITS", "dynamics", "output"]


def dynamics(V: float):
    """Return the drift ``f(x, u, t)`` for airspeed ``V`` (m/s), vectorised over x[..., :].

    ``u`` is the turn rate (rad/s): None (zero), a scalar, or an array broadcastable to
    ``x.shape[:-1]``.
    """
    V = float(V)
    if not np.isfinite(V) or V < 0:
        raise ValueError(f"the airspeed V must be a finite number >= 0, got {V}")

    def f(x: np.ndarray, u=None, t: float = 0.0) -> np.ndarray:
        dx = np.zeros_like(x)
        th = x[..., 2]
        np.multiply(np.cos(th), V, out=dx[..., 0])
        dx[..., 0] += x[..., 3]
        np.multiply(np.sin(th), V, out=dx[..., 1])
        dx[..., 1] += x[..., 4]
        if u is not None:
            dx[..., 2] = u
        return dx

    return f


def output(x: np.ndarray) -> np.ndarray:
    """Measured positions ``[x_E, y_N]`` (m), shape ``(..., 2)``."""
    return x[..., :2]
