"""Held-out scoring: the cost of every layout of a case on builds no optimiser has seen.

A layout is fitted on the training ensemble; its cost there is in-sample. The test
ensemble (independent builds with their own seed label) is read only here: each layout's
per-build costs on it give the held-out mean cost and its Monte Carlo standard error
``std / sqrt(K_test)``. Methods are compared on the same test builds, so the standard error
of a difference is that of the per-build differences (paired).
"""

from __future__ import annotations

import numpy as np

from .domain import PlacementProblem

__all__ = ["case_layouts", "paired_difference", "score_case"]


def case_layouts(case: dict) -> dict[str, np.ndarray]:
    """Every layout of a case file: ``pso_ipm``, ``pso`` and the baselines (positions, m)."""
    out = {"pso_ipm": np.asarray(case["positions"]), "pso": np.asarray(case["pso_positions"])}
    out.update({k: np.asarray(v["positions"]) for k, v in case["baselines"].items()})
    return out


def _mean_se(v: np.ndarray) -> tuple[float, float]:
    return float(v.mean()), float(v.std(ddof=1) / np.sqrt(v.size))


def score_case(case: dict, train: PlacementProblem, test: PlacementProblem) -> dict:
    """The case with every method's training and test costs added.

    Adds ``scores``: ``{method: {cost_train, cost_train_se, cost_test, cost_test_se,
    build_costs_test}}`` (``cost_train`` recomputed on the training ensemble, which equals
    the cost the optimiser reported), and ``test_builds``.
    """
    if train.w_nu != case["w_nu"] or test.w_nu != case["w_nu"]:
        raise ValueError("the problems' w_nu differs from the case's")
    scores = {}
    for name, layout in case_layouts(case).items():
        tr = train.build_costs(layout)
        te = test.build_costs(layout)
        scores[name] = {
            **dict(zip(("cost_train", "cost_train_se"), _mean_se(tr), strict=True)),
            **dict(zip(("cost_test", "cost_test_se"), _mean_se(te), strict=True)),
            "build_costs_test": te.tolist(),
        }
    return {**case, "scores": scores, "test_builds": int(test.builds)}


def paired_difference(a: list[float], b: list[float]) -> tuple[float, float]:
    """Mean and standard error of the per-build differences ``a - b``."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return _mean_se(d)
