"""Summaries of Monte Carlo ensembles of Gramians: tidy measure tables, mean costs, correlation."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ... import measures

__all__ = ["mean_cost", "measures_frame", "pearson"]


def measures_frame(W, builds=None) -> pd.DataFrame:
    """Per-build measures of an ensemble ``W`` of shape ``(K, n, n)``.

    Returns a DataFrame with columns ``build, nu, kappa, det_root, inv_det_root``
    (units: nu and inv_det_root in inverse Gramian units, det_root in Gramian units,
    kappa dimensionless).
    """
    W = np.asarray(W, dtype=float)
    if W.ndim != 3:
        raise ValueError(f"W must be an ensemble of shape (K, n, n), got {W.shape}")
    return pd.DataFrame(
        {
            "build": np.arange(W.shape[0]) if builds is None else np.asarray(builds),
            "nu": measures.unobservability_index(W),
            "kappa": measures.condition_number(W),
            "det_root": measures.det_root(W),
            "inv_det_root": measures.inv_det_root(W),
        }
    )


def mean_cost(W, w_nu: float) -> float:
    """Ensemble-mean cost ``J = (1/K) sum_i kappa(W_i) + w_nu nu(W_i)``."""
    return float(np.mean(measures.combined_cost(W, w_nu)))


def pearson(a, b) -> float:
    """Pearson correlation of two samples (NaN if either has no spread or is non-finite)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape or a.size < 2:
        raise ValueError("pearson needs two samples of equal length >= 2")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))) or a.std() == 0 or b.std() == 0:
        return float("nan")
    return float(np.corrcoef(a, b)[0, 1])
