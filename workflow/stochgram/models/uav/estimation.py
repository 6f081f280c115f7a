"""The UAV's estimation study: an extended Kalman filter of the wind from noisy positions."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...estimation import ekf
from . import model as uav

__all__ = ["uav_table", "uav_wind_filter"]


def uav_wind_filter(
    *,
    airspeed: float,
    q: float,
    sigma_position: float,
    dt: float,
    t1: float,
    x0: np.ndarray,
    wind_guess: np.ndarray,
    wind_std: float,
    heading_std: float,
    runs: int,
    rng: np.random.Generator,
) -> dict:
    """EKF estimates of the wind (W_x, W_y) from noisy positions, Monte Carlo over runs.

    The truth is the UAV model with u = 0 and process noise of covariance rate q I_2 on
    the positions (Euler-Maruyama, step dt); positions are measured every dt with
    standard deviation sigma_position (m). The filter starts from the true position, the true
    heading with standard deviation ``heading_std`` (rad) and the wind guess with standard
    deviation ``wind_std`` (m/s); the truth's initial heading and wind are drawn from these.

    Returns
    -------
    dict
        ``rmse`` (2,) of the final wind estimates over runs (m/s), ``cov_trace`` the
        filter's final wind covariance trace ((m/s)^2), averaged over runs.
    """
    n_steps = int(round(t1 / dt))
    V = float(airspeed)

    def f(x):
        return x + dt * np.array([V * np.cos(x[2]) + x[3], V * np.sin(x[2]) + x[4], 0, 0, 0])

    def F(x):
        J = np.eye(5)
        J[0, 2], J[0, 3] = -dt * V * np.sin(x[2]), dt
        J[1, 2], J[1, 4] = dt * V * np.cos(x[2]), dt
        return J

    Hm = np.zeros((2, 5))
    Hm[0, 0] = Hm[1, 1] = 1.0
    Qd = np.zeros((5, 5))
    Qd[0, 0] = Qd[1, 1] = q * dt
    R = sigma_position**2 * np.eye(2)
    finals, traces = [], []
    drift = uav.dynamics(V)
    for _ in range(runs):
        x = np.asarray(x0, float).copy()
        start = x.copy()
        x[2] += heading_std * rng.standard_normal()
        x[3:] = wind_guess + wind_std * rng.standard_normal(2)
        ys = []
        for _ in range(n_steps):
            x = x + dt * drift(x[None])[0]
            x[:2] += np.sqrt(q * dt) * rng.standard_normal(2)
            ys.append(x[:2] + sigma_position * rng.standard_normal(2))
        guess = np.concatenate([start[:3], wind_guess])
        P0 = np.diag([1e-6, 1e-6, heading_std**2, wind_std**2, wind_std**2])
        xs, Ps = ekf(guess, P0, ys, f, F, lambda s: Hm @ s, lambda s: Hm, Qd, R)
        finals.append(xs[-1, 3:] - x[3:])
        traces.append(np.trace(Ps[-1][3:, 3:]))
    finals = np.array(finals)
    return {"rmse": np.sqrt((finals**2).mean(axis=0)), "cov_trace": float(np.mean(traces))}


def uav_table(
    levels,
    measures_table,
    *,
    airspeed: float,
    x0,
    seed: np.random.SeedSequence,
    sigma_position: float,
    dt: float,
    t1: float,
    runs: int,
    wind_std: float,
    heading_std: float,
) -> pd.DataFrame:
    """EKF wind errors per noise level, with the Gramian measures of the same level."""

    rows = []
    for q in [0.0, *levels]:
        ss = np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, int(q * 1e6)))
        out = uav_wind_filter(
            airspeed=airspeed,
            q=q,
            sigma_position=sigma_position,
            dt=dt,
            t1=t1,
            x0=np.asarray(x0, float),
            wind_guess=np.asarray(x0, float)[3:],
            wind_std=wind_std,
            heading_std=heading_std,
            runs=runs,
            rng=np.random.default_rng(ss),
        )
        m = measures_table[np.isclose(measures_table["q"], q)]
        rows.append(
            {
                "q": q,
                "rmse_Wx": float(out["rmse"][0]),
                "rmse_Wy": float(out["rmse"][1]),
                "cov_trace": out["cov_trace"],
                "nu_mean": float(m["nu"].mean()) if len(m) else float("inf"),
                "inv_det_root_mean": float(m["inv_det_root"].mean()) if len(m) else float("inf"),
            }
        )
    return pd.DataFrame(rows)
