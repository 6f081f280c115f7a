"""Neural encoder of a strain-sensitive mechanoreceptor (Pratt et al. 2017; paper Sec. 4.2).

A linear filter, the spike-triggered average (STA), followed by a sigmoid nonlinearity:

    STA(tau) = cos(omega_sta (a - tau)) exp(-(a - tau)^2 / b^2),      tau in [0, N]
    xi(t)    = (1 / C_xi) int_0^N eps(t - tau) STA(tau) dtau           (causal)
    P_fire   = 1 / (1 + exp(-c (xi - d)))

Discretisation: on a uniform grid of step ``dt`` the integral is the rectangle sum
``dt * sum_{j=0}^{J} STA(j dt) eps_{k-j}`` with ``J = round(N / dt)``; samples before the
start of the signal count as zero. Times in s, ``omega_sta`` in rad/s; ``xi`` and
``P_fire`` are dimensionless, ``C_xi`` has the units of strain x time.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import lfilter
from scipy.special import expit

__all__ = ["p_fire", "project", "sta", "sta_taps"]


def sta(tau, a: float, b: float, omega_sta: float) -> np.ndarray:
    """Spike-triggered average ``cos(omega_sta (a - tau)) exp(-(a - tau)^2 / b^2)``.

    Parameters
    ----------
    tau : array_like
        Lags (s).
    a : float
        Delay (s).
    b : float
        Width (s), > 0.
    omega_sta : float
        Angular frequency (rad/s).
    """
    if b <= 0:
        raise ValueError(f"the STA width b must be > 0, got {b}")
    s = a - np.asarray(tau, dtype=float)
    return np.cos(omega_sta * s) * np.exp(-(s**2) / b**2)


def sta_taps(dt: float, a: float, b: float, omega_sta: float, N: float) -> np.ndarray:
    """STA sampled at ``tau = 0, dt, ..., N`` (``round(N / dt) + 1`` taps)."""
    if dt <= 0 or N <= 0:
        raise ValueError(f"dt and N must be > 0, got dt={dt}, N={N}")
    J = int(round(N / dt))
    if not np.isclose(J * dt, N, rtol=1e-9):
        raise ValueError(f"the filter length N = {N} s is not a whole number of steps {dt} s")
    return sta(dt * np.arange(J + 1), a, b, omega_sta)


def project(strain, taps: np.ndarray, dt: float, C_xi: float = 1.0, axis: int = -1):
    """Projected stimulus ``xi`` of a strain history: the causal STA filter, scaled.

    Parameters
    ----------
    strain : array_like
        Strain samples on a uniform grid of step ``dt`` along ``axis`` (dimensionless).
    taps : (J + 1,) ndarray
        :func:`sta_taps`.
    dt : float
        Sample interval (s).
    C_xi : float
        Scale (strain s); must be > 0.
    axis : int
        Time axis.

    Returns
    -------
    ndarray
        ``xi`` on the same grid (dimensionless).
    """
    if not np.isfinite(C_xi) or C_xi <= 0:
        raise ValueError(f"C_xi must be a finite number > 0, got {C_xi}")
    return lfilter(np.asarray(taps) * (dt / C_xi), [1.0], np.asarray(strain, float), axis=axis)


def p_fire(xi, c: float, d: float) -> np.ndarray:
    """Probability of firing ``1 / (1 + exp(-c (xi - d)))`` (overflow-safe)."""
    return expit(c * (np.asarray(xi, dtype=float) - d))
