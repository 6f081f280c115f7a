"""Aggregates of the placement sweep: the tidy summary and the paper's claims as numbers."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from ....placement.select import REGISTRY, methods
from .score import paired_difference

__all__ = ["claims", "summary_frame", "versus_baselines"]

#: The sweep's own method; every other registered method in a case is a baseline.
OURS = "pso_ipm"


def summary_frame(cases: list[dict]) -> pd.DataFrame:
    """Tidy ``method, w_nu, r, cost_train, cost_test, cost_test_se, runtime_s`` of scored
    cases (runtime of the whole case job)."""
    rows = []
    for c in cases:
        unknown = sorted(set(c["scores"]) - set(REGISTRY))
        if unknown:
            raise ValueError(f"r={c['r']}: methods {unknown} are not registry keys")
        for m in methods(c["scores"], stages=True):
            s = c["scores"][m]
            rows.append(
                {
                    "method": m,
                    "w_nu": c["w_nu"],
                    "r": c["r"],
                    "cost_train": s["cost_train"],
                    "cost_test": s["cost_test"],
                    "cost_test_se": s["cost_test_se"],
                    "runtime_s": c["runtime_s"],
                }
            )
    return pd.DataFrame(rows).sort_values(["w_nu", "method", "r"]).reset_index(drop=True)


def versus_baselines(cases: list[dict], z: float = 2.0) -> dict:
    """PSO + IPM against every baseline on the test builds, per weight and r.

    For each baseline: the paired mean difference of the test costs (ours - baseline), its
    standard error, and whether ours is within ``z`` standard errors of it or better
    (``difference <= z se``).
    """
    out: dict = {}
    for c in sorted(cases, key=lambda c: (c["w_nu"], c["r"])):
        ours = c["scores"][OURS]["build_costs_test"]
        per = {}
        for m in (m for m in methods(c["scores"]) if m != OURS):
            d, se = paired_difference(ours, c["scores"][m]["build_costs_test"])
            per[m] = {"difference": d, "se": se, "within": bool(d <= z * se)}
        out.setdefault(f"{c['w_nu']:g}", {})[str(c["r"])] = per
    summary = {}
    for w, by_r in out.items():
        fails = [(r, m) for r, per in by_r.items() for m, v in per.items() if not v["within"]]
        summary[w] = {"all_within": not fails, "not_within": [f"r={r} {m}" for r, m in fails]}
    return {"z": z, "per_case": out, "summary": summary}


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

    All costs are the held-out test costs.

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
    out: dict = {"convergence": {}, "layouts": {}, "cost": "test (held-out builds)"}
    for w, g in df.groupby("w_nu"):
        ours = g[g.method == OURS].set_index("r")["cost_test"].sort_index()
        rel = (-(ours.diff() / ours.shift(1))).dropna()
        out["convergence"][f"{w:g}"] = {
            "last5_relative_decrease": rel.tail(5).round(6).tolist(),
            "cost_at_r": ours.round(6).to_dict(),
        }
    out["pso_ipm_vs_baselines"] = versus_baselines(cases)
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
