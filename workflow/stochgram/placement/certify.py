"""Optimality certificates of the placement sweep: relaxation bounds and the gaps of every
method's design, per objective (``results/placement/certificates.csv``)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .objective import PlacementProblem
from .relax import _values, kappa_bound, relax, round_design

__all__ = ["certificates"]

OBJECTIVES = ("nu", "det_root", "log_det", "kappa")


def certificates(
    problem: PlacementProblem, r: int, cases: list[dict], kappa_rtol: float = 1e-3
) -> pd.DataFrame:
    """Bounds and gaps for r sensors.

    Parameters
    ----------
    problem : PlacementProblem
        The wing's objective (its weight w_nu is not used).
    r : int
        Number of sensors.
    cases : list of dict
        The sweep's case files for this r (one per w_nu); every design in them
        (``pso_ipm`` and the baselines) is scored on each objective.

    Returns
    -------
    DataFrame
        ``objective, r, bound, method, cost, gap, node_design``: ``gap = (cost - bound) /
        |bound|``. The bound holds for every node design (``node_design``); designs at
        continuous positions see interpolated stimuli, which are not convex combinations of
        node Gramians (the sigmoid is nonlinear), so for them it is a reference only.
    """
    Wn = problem.node_gramians()
    nodes = problem.nodes()
    designs = {}
    for c in cases:
        w = f"{c['w_nu']:g}"
        designs[f"pso_ipm_w{w}"] = np.asarray(c["positions"])
        for name, b in c["baselines"].items():
            designs[f"{name}_w{w}"] = np.asarray(b["positions"])
    rows = []
    K = Wn.shape[1]
    for obj in OBJECTIVES:
        if obj == "kappa":
            bound = float(np.mean([kappa_bound(Wn, r, b, kappa_rtol) for b in range(K)]))
            own = None
        else:
            rel = relax(Wn, r, obj)
            bound = rel["bound"]
            own = round_design(Wn, rel["gamma"], r, obj, nodes, problem.d_allowed)
        entries = dict(designs)
        if own is not None:
            entries["relax_round"] = nodes[own["nodes"]]
        for name, pos in entries.items():
            W = problem.layout_gramians(pos[None])[0]
            cost = float(_values(W, obj))
            on_nodes = bool(
                np.all(np.min(np.linalg.norm(pos[:, None] - nodes[None], axis=-1), axis=1) < 1e-9)
            )
            rows.append(
                {
                    "objective": obj,
                    "r": r,
                    "bound": bound,
                    "method": name,
                    "cost": cost,
                    "gap": (cost - bound) / abs(bound),
                    "node_design": on_nodes,
                }
            )
    return pd.DataFrame(rows)
