"""Estimators and bounds used by the studies: least squares, the Cramer--Rao bound, the EKF.

Least squares on a linearisation
--------------------------------
For data ``y = H delta + n`` with i.i.d. noise ``n ~ N(0, sigma^2)`` the Fisher information is
``H^T H / sigma^2`` and least squares is efficient: its error covariance is the Cramer--Rao
bound ``sigma^2 (H^T H)^-1`` (:func:`crb`). With ``H = Phi / (2 eps)`` from the empirical
Gramian's simulations, ``W = dt H^T H`` on the same samples, so the bound is
``sigma^2 dt W^-1``. :func:`ls_study` is its Monte Carlo.

Extended Kalman filter
----------------------
:func:`ekf` is a plain discrete-time EKF (the UAV study runs it in
:mod:`stochgram.models.uav.estimation`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["crb", "ekf", "ls_study"]


def crb(H: np.ndarray, sigma_y: float) -> np.ndarray:
    """Cramer-Rao bound ``sigma_y^2 (H^T H)^{-1}`` (= sigma_y^2 dt W^{-1})."""
    return sigma_y**2 * np.linalg.inv(H.T @ H)


def ls_study(
    H: np.ndarray, sigma_y: float, delta: np.ndarray, draws: int, rng: np.random.Generator
) -> dict:
    """Monte Carlo of the least-squares estimate over builds and noise draws.

    Parameters
    ----------
    H : (K, m, 2) ndarray
        Per-build linearisations; the estimator uses their mean.
    sigma_y : float
        Measurement noise standard deviation (units of the output).
    delta : (2,) ndarray
        True perturbation.
    draws : int
        Noise draws per build.

    Returns
    -------
    dict
        ``error_second_moment`` (2, 2), ``bias`` (2,), ``rmse`` (2,), ``crb`` (2, 2) of the
        mean linearisation.
    """
    Hm = H.mean(axis=0)
    G = np.linalg.solve(Hm.T @ Hm, Hm.T)  # (2, m)
    clean = H @ delta  # (K, m)
    noise = sigma_y * rng.standard_normal((H.shape[0], draws, H.shape[1]))
    est = np.einsum("jm,kdm->kdj", G, clean[:, None, :] + noise)
    err = (est - delta).reshape(-1, 2)
    second = err.T @ err / err.shape[0]
    return {
        "error_second_moment": second,
        "bias": err.mean(axis=0),
        "rmse": np.sqrt(np.diag(second)),
        "crb": crb(Hm, sigma_y),
    }


def ekf(x0, P0, ys, f, F, h, Hj, Q, R):
    """Discrete extended Kalman filter.

    ``x_{k+1} = f(x_k) + w_k``, ``w ~ N(0, Q)``; ``y_k = h(x_k) + v_k``, ``v ~ N(0, R)``;
    the first measurement is of the state after one step. ``F(x)`` and ``Hj(x)`` are the
    Jacobians. Returns the filtered means (N, n) and covariances (N, n, n).
    """
    x, P = np.asarray(x0, float), np.asarray(P0, float)
    xs, Ps = [], []
    for y in ys:
        Fk = F(x)
        x = f(x)
        P = Fk @ P @ Fk.T + Q
        Hk = Hj(x)
        S = Hk @ P @ Hk.T + R
        Kg = np.linalg.solve(S, Hk @ P).T
        x = x + Kg @ (y - h(x))
        P = (np.eye(x.size) - Kg @ Hk) @ P
        P = 0.5 * (P + P.T)
        xs.append(x.copy())
        Ps.append(P.copy())
    return np.array(xs), np.array(Ps)
