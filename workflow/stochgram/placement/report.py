"""Aggregates of the placement sweep: the tidy summary and the paper's claims as numbers."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

__all__ = ["claims", "summary_frame"]

METHODS = ("pso_ipm", "pso", "random", "greedy", "grid", "pysensors_qr")


def summary_frame(cases: list[dict]) -> pd.DataFrame:
    """Tidy ``method, w_nu, r, cost, runtime_s`` (runtime of the whole case job)."""
    rows = []
    for c in cases:
        costs = {
            "pso_ipm": c["cost"],
            "pso": c["pso_cost"],
            **{k: v["cost"] for k, v in c["baselines"].items()},
        }
        for m in METHODS:
            rows.append(
                {
                    "method": m,
                    "w_nu": c["w_nu"],
                    "r": c["r"],
                    "cost": costs[m],
                    "runtime_s": c["runtime_s"],
                }
            )
    return pd.DataFrame(rows).sort_values(["w_nu", "method", "r"]).reset_index(drop=True)


def _edges(pos: np.ndarray, lb, ub, tol: float) -> dict[str, bool]:
    return {
        "root (x = 0)": bool(np.any(pos[:, 0] >= ub[0] - tol)),
        "tip (x = -L)": bool(np.any(pos[:, 0] <= lb[0] + tol)),
        "edge y = +c/2": bool(np.any(pos[:, 1] >= ub[1] - tol)),
        "edge y = -c/2": bool(np.any(pos[:, 1] <= lb[1] + tol)),
    }


def claims(
    cases: list[dict],
    maps: xr.Dataset,
    layout_r: int,
    edge_tol: float = 5e-4,
    energy_quantile: float = 0.9,
) -> dict:
    """The paper's claims on Fig. 5, as numbers.

    - costs converge with r: relative cost decrease from r-1 to r over the last five r;
    - with w_nu > 0 at ``layout_r`` at least one sensor lies on each edge (within
      ``edge_tol``);
    - with w_nu = 0 no sensor sits where the output energy (mean trace of the node
      Gramians) is in its top ``1 - energy_quantile``.
    """
    df = summary_frame(cases)
    x, y = maps["x"].values, maps["y"].values
    lb, ub = np.array([x.min(), y.min()]), np.array([x.max(), y.max()])
    energy = maps["energy_mean"].values
    high = energy >= np.quantile(energy, energy_quantile)
    out: dict = {"convergence": {}, "layouts": {}, "pso_ipm_vs_baselines": {}}
    for w, g in df.groupby("w_nu"):
        ours = g[g.method == "pso_ipm"].set_index("r")["cost"].sort_index()
        rel = (-(ours.diff() / ours.shift(1))).dropna()
        out["convergence"][f"{w:g}"] = {
            "last5_relative_decrease": rel.tail(5).round(6).tolist(),
            "cost_at_r": ours.round(6).to_dict(),
        }
        worst = {}
        for m in ("random", "greedy", "grid", "pysensors_qr"):
            b = g[g.method == m].set_index("r")["cost"].reindex(ours.index)
            worst[m] = float(((ours - b) / b).max())  # > 0: ours worse somewhere
        out["pso_ipm_vs_baselines"][f"{w:g}"] = {"max_relative_excess": worst}
    for c in cases:
        if c["r"] != layout_r:
            continue
        pos = np.asarray(c["positions"])
        nearest = np.argmin((x[None] - pos[:, :1]) ** 2 + (y[None] - pos[:, 1:]) ** 2, axis=1)
        out["layouts"][f"{c['w_nu']:g}"] = {
            "edges_occupied": _edges(pos, lb, ub, edge_tol),
            "sensors_in_top_energy_region": int(high[nearest].sum()),
            "mean_x_mm": float(pos[:, 0].mean() * 1e3),
        }
    return out
