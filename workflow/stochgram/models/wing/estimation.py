"""Does a better Gramian measure give a better estimator? The wing, with simulated data.

The truth (:func:`.study.truth_dataset`) is the wing simulated as the world would produce
it: the perturbation delta of (phidot, omega) applied at t0, the process noise of its own
realisation (the SDE of the Gramians), read at a layout's sensors through the encoder, plus
measurement noise of standard deviation sigma_y on every P_fire sample. No realisation
builds a Gramian.

The estimator is least squares on the deterministic (noise-free) sensitivity H of the
layout's outputs, ``delta_hat = (H^T H)^-1 H^T (y - P_nominal)``; its errors over the
realisations are set against the layout's candidate measures:

- kappa, nu and det^(1/2) of its Gramians in every noise variant (deterministic, common,
  independent, and corrected: the mean independent Gramian minus its noise floor);
- the Cramer--Rao bound ``sigma_y^2 tr (H^T H)^-1`` of the measurement noise alone;
- the Fisher information with the process noise, ``F = H^T (sigma_y^2 I + Sigma)^-1 H``,
  Sigma the covariance of the process-noise response of the outputs, estimated from the
  common-noise ensemble (rank K - 1, applied through the Woodbury identity, never formed).
"""

from __future__ import annotations

import hashlib

import numpy as np
import pandas as pd
from scipy.stats import spearmanr

from ... import measures
from ...geometry import interpolate_nodes
from . import encoder
from .placement.domain import PlacementProblem

__all__ = [
    "LayoutEstimation",
    "layout_id",
    "layout_measures",
    "layout_table",
    "spearman_summary",
]


class LayoutEstimation:
    """Least-squares estimation of delta from simulated measurements of a layout's sensors.

    Parameters
    ----------
    truth : xarray.Dataset
        :func:`truth_dataset`.
    nominal_xi : (T, nodes) ndarray
        The nominal stimulus over the window.
    deterministic : PlacementProblem
        The noise-free ensemble (its +/- differences give the sensitivity H).
    c, d : float
        Encoder sigmoid.
    sigma_y : float
        Measurement noise on every P_fire sample.
    """

    def __init__(self, truth, nominal_xi, deterministic: PlacementProblem, c, d, sigma_y):
        self.x, self.y = truth["x"].values, truth["y"].values
        self.xi = truth["xi"].values.astype(float)
        self.delta = np.asarray(truth.attrs["delta"], dtype=float)
        self.nominal_xi = np.asarray(nominal_xi, dtype=float)
        self.det, self.c, self.d, self.sigma_y = deterministic, c, d, float(sigma_y)

    def sensitivity(self, pos: np.ndarray) -> np.ndarray:
        """Deterministic sensitivity H (T r, 2) of the sensors at pos (r, 2)."""
        D = self.det.differences(pos)[:, 0]  # (r, 2, T)
        return (np.moveaxis(D, 1, -1).transpose(1, 0, 2).reshape(-1, 2)) / (2 * self.det.eps)

    def outputs(self, xi_nodes: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """P_fire (..., T r) at the sensors from a nodal stimulus (..., T, nodes)."""
        xi = interpolate_nodes(self.x, self.y, xi_nodes, pos, self.det.sensor_size)  # (..., T, r)
        return encoder.p_fire(xi, self.c, self.d).reshape(*xi.shape[:-2], -1)

    def errors(self, pos: np.ndarray, rng: np.random.Generator) -> dict:
        """Error statistics of the estimate over the realisations."""
        pos = np.asarray(pos, dtype=float)
        H = self.sensitivity(pos)
        y = self.outputs(self.xi, pos)
        y = y + self.sigma_y * rng.standard_normal(y.shape)
        z = y - self.outputs(self.nominal_xi, pos)
        est = np.linalg.lstsq(H, z.T, rcond=None)[0].T  # (R, 2)
        err = est - self.delta
        second = err.T @ err / err.shape[0]
        return {
            "err_trace": float(np.trace(second)),
            "rmse_phidot": float(np.sqrt(second[0, 0])),
            "rmse_omega": float(np.sqrt(second[1, 1])),
            "bias_phidot": float(err[:, 0].mean()),
            "bias_omega": float(err[:, 1].mean()),
            "crb_trace": float(self.sigma_y**2 * np.trace(np.linalg.inv(H.T @ H))),
        }

    def process_noise_fisher(self, pos: np.ndarray, common: PlacementProblem) -> np.ndarray:
        """``F = H^T (sigma_y^2 I + Sigma)^-1 H`` with Sigma from the common-noise builds.

        A build's four simulations share one noise path, so their mean output is the
        noisy unperturbed output up to O(eps^2); its deviations across builds sample the
        process-noise response.
        """
        H = self.sensitivity(pos)
        center, _ = common.stimulus(pos)  # (r, K, 2, T): centres of the +/- pairs
        P = encoder.p_fire(center.astype(float), self.c, self.d).mean(axis=2)  # (r, K, T)
        D = np.moveaxis(P, 1, 0).transpose(0, 2, 1).reshape(P.shape[1], -1)  # (K, T r)
        U = (D - D.mean(axis=0)).T / np.sqrt(D.shape[0] - 1)  # (T r, K)
        s2 = self.sigma_y**2
        HU = H.T @ U
        inner = np.linalg.solve(s2 * np.eye(U.shape[1]) + U.T @ U, HU.T)
        return (H.T @ H - HU @ inner) / s2


def layout_measures(problems: dict[str, PlacementProblem], pos: np.ndarray) -> dict:
    """kappa, nu and det^(1/2) of the layout's Gramians in each variant (ensemble means;
    for ``corrected`` the measures of the mean independent Gramian minus its noise floor)."""
    out = {}
    pos = np.asarray(pos, dtype=float)
    for name, problem in problems.items():
        W = problem.layout_gramians(pos[None])[0]  # (K, 2, 2)
        if name == "corrected":
            floor = problem.point_noise_floor(pos).sum(axis=0)
            W = (W.mean(axis=0) - np.diag(floor))[None]
        with np.errstate(divide="ignore", invalid="ignore"):
            out[f"{name}/kappa"] = float(measures.condition_number(W).mean())
            out[f"{name}/nu"] = float(measures.unobservability_index(W).mean())
            out[f"{name}/det_root"] = float(measures.det_root(W).mean())
    return out


def spearman_summary(table: pd.DataFrame, measure_columns: list[str]) -> dict:
    """Spearman rank correlation of the estimation error with each measure, over the
    distinct layouts (a layout that two methods found counts once: the first row of each
    ``layout_id``) with a finite value of the measure.

    Returns
    -------
    dict
        ``rho`` (measure -> rho or None), ``rows`` (measure -> the number of layouts it
        used), ``distinct_layouts`` and ``table_rows``.
    """
    distinct = table.drop_duplicates("layout_id")
    rho, rows = {}, {}
    for col in measure_columns:
        v = distinct[col].to_numpy(dtype=float)
        ok = np.isfinite(v)
        rows[col] = int(ok.sum())
        r = (
            spearmanr(v[ok], distinct["err_trace"].to_numpy()[ok]).statistic
            if ok.sum() > 2
            else None
        )
        rho[col] = None if r is None or not np.isfinite(r) else float(r)
    return {
        "rho": rho,
        "rows": rows,
        "distinct_layouts": int(len(distinct)),
        "table_rows": int(len(table)),
    }


def layout_id(positions) -> str:
    """A name of a layout that does not depend on the order of its sensors: a hash of the
    positions (m) rounded to 1 nm and sorted."""
    pos = np.round(np.asarray(positions, dtype=float).reshape(-1, 2), 9) + 0.0  # no -0.0
    pos = pos[np.lexsort(pos.T[::-1])]
    return hashlib.blake2b(pos.tobytes(), digest_size=8).hexdigest()


def layout_table(
    study: LayoutEstimation,
    problems: dict[str, PlacementProblem],
    cases: list[dict],
    *,
    seed: np.random.SeedSequence,
) -> pd.DataFrame:
    """One row per layout of the sweep: its estimation errors and every candidate measure."""
    from .placement.score import case_layouts

    rows = []
    for c in sorted(cases, key=lambda c: (c["w_nu"], c["r"])):
        for k, (name, pos) in enumerate(sorted(case_layouts(c).items())):
            if name == "pso":
                continue
            ss = np.random.SeedSequence(
                seed.entropy, spawn_key=(*seed.spawn_key, c["r"], int(round(c["w_nu"] * 1e6)), k)
            )
            row = {"method": name, "w_nu": c["w_nu"], "r": c["r"], "layout_id": layout_id(pos)}
            row.update(study.errors(pos, np.random.default_rng(ss)))
            F = study.process_noise_fisher(pos, problems["common"])
            row["fisher/trace_inv"] = float(np.trace(np.linalg.inv(F)))
            row["fisher/nu"] = float(1.0 / np.linalg.eigvalsh(F)[0])
            row.update(layout_measures(problems, pos))
            rows.append(row)
    return pd.DataFrame(rows)
