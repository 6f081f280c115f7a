"""The UAV study's tables and headline numbers, side by side with the paper's."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ... import measures
from .ensemble import mean_cost, pearson

__all__ = ["cost_frame", "noise_shares", "uav_summary"]


def cost_frame(ensembles: dict[float, np.ndarray], weights) -> pd.DataFrame:
    """Tidy table ``q, w_nu, cost`` of :func:`mean_cost` for each ensemble and weight."""
    rows = [
        {"q": q, "w_nu": float(w), "cost": mean_cost(W, float(w))}
        for q, W in ensembles.items()
        for w in weights
    ]
    return pd.DataFrame(rows, columns=["q", "w_nu", "cost"])


def _strictly_decreasing(values) -> bool:
    v = np.asarray(values, dtype=float)
    return bool(np.all(np.diff(v) < 0))


def noise_shares(W_deterministic: np.ndarray, ensembles: dict) -> dict:
    """The noise floor's share of the mean diagonal per level: its closed form
    (:func:`.model.noise_floor_theory` over W_deterministic's diagonal plus the floor) and the
    ensemble's estimate (its ``noise_share`` attribute).

    Parameters
    ----------
    W_deterministic : (n, n) ndarray
        The noise-free Gramian.
    ensembles : dict
        q -> the level's ``xarray.DataArray`` of Gramians (attributes dt, t1, eps,
        noise_share).
    """
    from .model import noise_floor_theory

    diag = np.diag(W_deterministic)
    theory, estimate = {}, {}
    for q, W in sorted(ensembles.items()):
        a = W.attrs
        beta = noise_floor_theory(q, float(a["dt"]), float(a["t1"]), a["eps"])
        theory[f"{q:g}"] = (beta / (diag + beta)).tolist()
        estimate[f"{q:g}"] = np.asarray(a["noise_share"], dtype=float).tolist()
    values = np.array(list(theory.values()))
    return {
        "theory": theory,
        "estimated": estimate,
        "theory_range": [float(values.min()), float(values.max())],
    }


def uav_summary(
    table: pd.DataFrame,
    costs: pd.DataFrame,
    W_deterministic: np.ndarray,
    paper: dict | None = None,
) -> dict:
    """Summary of the UAV study (paper Sec. 6.1).

    Parameters
    ----------
    table : DataFrame
        Tidy per-build measures ``q, build, nu, kappa, det_root, inv_det_root``.
    costs : DataFrame
        Tidy ``q, w_nu, cost``.
    W_deterministic : (n, n) ndarray
        The noise-free Gramian.
    paper : dict, optional
        The paper's values: ``noise_levels``, ``kappa_mean`` (J at w_nu = 0),
        ``cost_weighted`` (J at the largest w_nu) and ``corr_nu_invdet``.

    Returns
    -------
    dict
        JSON-serialisable summary (see the keys' names; ratios are ours / paper's).
    """
    lam = measures.eigenvalues(W_deterministic)
    levels = sorted(table["q"].unique())
    by = table.groupby("q")
    finite = np.isfinite(table["nu"]) & np.isfinite(table["inv_det_root"])
    per_level_corr = {
        f"{q:g}": pearson(g["nu"], g["inv_det_root"]) if np.isfinite(g["nu"]).all() else None
        for q, g in by
    }
    nu_mean = by["nu"].mean().reindex(levels)
    nu_std = by["nu"].std(ddof=1).reindex(levels)
    out = {
        "noise_levels": [float(q) for q in levels],
        "builds_per_level": int(by.size().iloc[0]),
        "deterministic_eigenvalues": lam.tolist(),
        "deterministic_eig_ratio": float(lam[0] / lam[-1]),
        "deterministic_rank": int(measures.numerical_rank(W_deterministic)),
        "all_stochastic_nonsingular": bool(np.isfinite(table["nu"]).all()),
        "nonsingular_per_level": {f"{q:g}": bool(np.isfinite(g["nu"]).all()) for q, g in by},
        "nu_mean": nu_mean.tolist(),
        "nu_std": nu_std.tolist(),
        "nu_mean_decreasing": _strictly_decreasing(nu_mean),
        "nu_std_decreasing": _strictly_decreasing(nu_std),
        "kappa_mean": by["kappa"].mean().reindex(levels).tolist(),
        "pooled_corr_nu_invdet": pearson(
            table.loc[finite, "nu"], table.loc[finite, "inv_det_root"]
        ),
        "per_level_corr_nu_invdet": per_level_corr,
        "cost": {
            f"{w:g}": costs[costs["w_nu"] == w].set_index("q")["cost"].reindex(levels).tolist()
            for w in sorted(costs["w_nu"].unique())
        },
    }
    if paper:
        weights = sorted(costs["w_nu"].unique())
        w_lo, w_hi = weights[0], weights[-1]
        ref = dict(zip(paper["noise_levels"], range(len(paper["noise_levels"])), strict=True))
        comp = []
        for q in levels:
            if q not in ref:
                continue
            i = ref[q]
            ours_lo = float(costs[(costs.q == q) & (costs.w_nu == w_lo)]["cost"].iloc[0])
            ours_hi = float(costs[(costs.q == q) & (costs.w_nu == w_hi)]["cost"].iloc[0])
            p_lo, p_hi = paper["kappa_mean"][i], paper["cost_weighted"][i]
            comp.append(
                {
                    "q": float(q),
                    "cost_w0": ours_lo,
                    "paper_cost_w0": p_lo,
                    "ratio_w0": ours_lo / p_lo,
                    "cost_w": ours_hi,
                    "paper_cost_w": p_hi,
                    "weighted_nu_term": ours_hi - ours_lo,
                    "paper_weighted_nu_term": p_hi - p_lo,
                    "ratio_weighted_nu_term": (ours_hi - ours_lo) / (p_hi - p_lo),
                }
            )
        out["paper_comparison"] = {
            "w_nu": [float(w_lo), float(w_hi)],
            "per_level": comp,
            "corr_nu_invdet": paper["corr_nu_invdet"],
            "corr_difference": out["pooled_corr_nu_invdet"] - paper["corr_nu_invdet"],
        }
    return out
