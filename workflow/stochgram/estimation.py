"""Does a better Gramian measure give a better estimator? (paper Sec. 7, open question)

Wing: least squares on the empirical linearisation
-------------------------------------------------
For a layout, build i's outputs respond to a perturbation ``delta`` of (phidot, omega) as
``y = H_i delta + n`` with ``H_i = [ (P^{+1} - P^{-1}) / (2 eps), (P^{+2} - P^{-2}) / (2 eps) ]``
(all sensors and samples stacked, the empirical linearisation of the Gramian) and i.i.d.
measurement noise ``n ~ N(0, sigma_y^2)`` on every sample. The estimator knows only the
ensemble-mean linearisation ``H = mean_i H_i`` (the process noise of a build is unknown):
``delta_hat = (H^T H)^{-1} H^T y``. Its error therefore has a noise part and a
model-mismatch part; Monte Carlo over builds and noise draws gives its second moment.

Cramer-Rao scaling: the Fisher information of ``y = H delta + n`` is ``H^T H / sigma_y^2``,
and ``W = dt H^T H`` is the Gramian on the same samples (``W = dt / (4 eps^2) sum Phi^T Phi``),
so the bound is ``sigma_y^2 dt W^{-1}``.

UAV: extended Kalman filter
---------------------------
:func:`ekf` is a plain discrete-time EKF; :func:`uav_wind_filter` runs it on the UAV model
(Euler-Maruyama truth, noisy positions) to estimate the wind.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["crb", "ekf", "ls_study", "sensitivity", "uav_wind_filter"]


def sensitivity(P: np.ndarray, eps: float) -> np.ndarray:
    """Empirical linearisations ``H_i`` (K, T * r, 2) from outputs P (K, 4, T, r)."""
    D = (P[:, 0::2] - P[:, 1::2]) / (2.0 * eps)  # (K, 2, T, r)
    return np.moveaxis(D, 1, -1).reshape(P.shape[0], -1, 2)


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


def uav_wind_filter(
    *,
    airspeed: float,
    q: float,
    sigma: float,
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
    standard deviation sigma (m). The filter starts from the true position, the true
    heading with standard deviation ``heading_std`` (rad) and the wind guess with standard
    deviation ``wind_std`` (m/s); the truth's initial heading and wind are drawn from these.

    Returns
    -------
    dict
        ``rmse`` (2,) of the final wind estimates over runs (m/s), ``cov_trace`` the
        filter's final wind covariance trace ((m/s)^2), averaged over runs.
    """
    from .models.uav import model as uav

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
    R = sigma**2 * np.eye(2)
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
            ys.append(x[:2] + sigma * rng.standard_normal(2))
        guess = np.concatenate([start[:3], wind_guess])
        P0 = np.diag([1e-6, 1e-6, heading_std**2, wind_std**2, wind_std**2])
        xs, Ps = ekf(guess, P0, ys, f, F, lambda s: Hm @ s, lambda s: Hm, Qd, R)
        finals.append(xs[-1, 3:] - x[3:])
        traces.append(np.trace(Ps[-1][3:, 3:]))
    finals = np.array(finals)
    return {"rmse": np.sqrt((finals**2).mean(axis=0)), "cov_trace": float(np.mean(traces))}


def wing_layout_study(
    problem,
    layout: np.ndarray,
    *,
    sigma_y: float,
    delta: np.ndarray,
    draws: int,
    rng: np.random.Generator,
) -> dict:
    """:func:`ls_study` for the sensors of ``layout`` (r, 2) on a placement problem."""
    D = problem.differences(np.asarray(layout, float))  # (r, K, 2, T)
    H = np.moveaxis(D, 2, -1).transpose(1, 2, 0, 3).reshape(D.shape[1], -1, 2)
    return ls_study(H / (2.0 * problem.eps), sigma_y, np.asarray(delta, float), draws, rng)


def wing_table(
    problem, cases: list[dict], *, sigma_y: float, delta, draws: int, seed: np.random.SeedSequence
) -> pd.DataFrame:
    """Estimation error of every layout of the placement sweep (one row per layout).

    Columns: ``method, w_nu, r, cost`` (the layout's J at its case's w_nu), ``nu_mean``,
    ``kappa_mean``, ``err_trace`` (trace of the LS error second moment, (rad/s)^2),
    ``crb_trace`` (of the mean linearisation), ``rmse_phidot``, ``rmse_omega`` (rad/s).
    """

    from . import measures

    rows = []
    for c in sorted(cases, key=lambda c: (c["w_nu"], c["r"])):
        designs = {
            "pso_ipm": c["positions"],
            **{k: v["positions"] for k, v in c["baselines"].items()},
        }
        for k, (name, pos) in enumerate(sorted(designs.items())):
            pos = np.asarray(pos, float)
            W = problem.layout_gramians(pos[None])[0]
            ss = np.random.SeedSequence(
                seed.entropy, spawn_key=(*seed.spawn_key, c["r"], int(c["w_nu"] * 1e6), k)
            )
            out = wing_layout_study(
                problem,
                pos,
                sigma_y=sigma_y,
                delta=delta,
                draws=draws,
                rng=np.random.default_rng(ss),
            )
            rows.append(
                {
                    "method": name,
                    "w_nu": c["w_nu"],
                    "r": c["r"],
                    "cost": float(measures.combined_cost(W, c["w_nu"]).mean()),
                    "nu_mean": float(measures.unobservability_index(W).mean()),
                    "kappa_mean": float(measures.condition_number(W).mean()),
                    "err_trace": float(np.trace(out["error_second_moment"])),
                    "crb_trace": float(np.trace(out["crb"])),
                    "rmse_phidot": float(out["rmse"][0]),
                    "rmse_omega": float(out["rmse"][1]),
                }
            )
    return pd.DataFrame(rows)


def ranking_summary(table) -> dict:
    """Spearman rank correlations of the Gramian measures with the estimation error."""
    from scipy.stats import spearmanr

    out = {}
    for w, g in table.groupby("w_nu"):
        out[f"{w:g}"] = {
            "layouts": int(len(g)),
            **{
                f"spearman_{col}_vs_error": float(spearmanr(g[col], g["err_trace"]).statistic)
                for col in ("cost", "nu_mean", "kappa_mean", "crb_trace")
            },
            "error_over_crb_median": float(np.median(g["err_trace"] / g["crb_trace"])),
        }
    return out


def uav_table(
    levels,
    measures_table,
    *,
    airspeed: float,
    x0,
    seed: np.random.SeedSequence,
    sigma: float,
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
            sigma=sigma,
            dt=dt,
            t1=t1,
            x0=np.asarray(x0, float),
            wind_guess=np.asarray(x0, float)[3:],
            wind_std=wind_std,
            heading_std=heading_std,
            runs=runs,
            rng=np.random.default_rng(ss),
        )
        m = measures_table[np.isclose(measures_table["Q"], q)]
        rows.append(
            {
                "Q": q,
                "rmse_Wx": float(out["rmse"][0]),
                "rmse_Wy": float(out["rmse"][1]),
                "cov_trace": out["cov_trace"],
                "nu_mean": float(m["nu"].mean()) if len(m) else float("inf"),
                "inv_det_root_mean": float(m["inv_det_root"].mean()) if len(m) else float("inf"),
            }
        )
    return pd.DataFrame(rows)
