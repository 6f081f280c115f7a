"""Optimality certificates of the placement sweep: relaxation bounds and the gaps of every
method's design, per objective and ensemble (``results/placement/certificates.csv``)."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd

from ....placement.kappa import kappa_bounds
from ....placement.objectives import Objective
from ....placement.relax import relax
from ....placement.select import REGISTRY, round_relaxed
from .domain import PlacementProblem
from .score import case_layouts

__all__ = ["certificates"]
log = logging.getLogger(__name__)

OBJECTIVES = ("nu", "det_root", "log_det", "kappa")


def _bound(Wn: np.ndarray, r: int, objective: str):
    """(bound, relaxed design or None), or (None, reason) when no solver proved a bound."""
    if objective == "kappa":
        try:
            return float(np.mean(kappa_bounds(Wn, r))), None
        except RuntimeError as exc:
            return None, str(exc)
    rel = relax(Wn, r, objective)
    if rel["bound"] is None:
        return None, f"the {objective} relaxation ended {rel['status']}"
    return rel["bound"], rel["gamma"]


def certificates(
    problems: dict[str, PlacementProblem],
    r: int,
    cases: list[dict],
    node_gramians: dict[str, np.ndarray] | None = None,
) -> pd.DataFrame:
    """Bounds and gaps for r sensors on each ensemble.

    Parameters
    ----------
    problems : dict
        ``{"train": ..., "test": ...}``: the objective on each ensemble (its weight w_nu is
        not used). Each ensemble gets its own bound (from its own node Gramians), against
        which the designs' costs on the same ensemble are compared.
    r : int
        Number of sensors.
    cases : list of dict
        The sweep's case files for this r (one per w_nu); every design in them is scored
        on each objective.
    node_gramians : dict, optional
        The node Gramians (p, K, 2, 2) of each ensemble, if already computed.

    Returns
    -------
    DataFrame
        ``ensemble, objective, r, bound, method, w_nu, cost, gap, node_design``: ``method``
        is a registry key (:data:`stochgram.placement.REGISTRY`) and ``w_nu`` the weight of
        the case whose design it is (NaN for ``relaxation``, the rounded relaxation of the
        row's own objective); ``gap = (cost - bound) / |bound|``. A bound is the NumPy
        certificate of a solve that ended optimal (:func:`stochgram.placement.relax.relax`)
        or the verified kappa bound; where there is none the rows are dropped and the reason
        logged. The bound holds for every node design
        (``node_design``); designs at continuous positions see interpolated stimuli, which
        are not convex combinations of node Gramians (the sigmoid is nonlinear), so for
        them it is a reference only.
    """
    designs = {
        (name, float(c["w_nu"])): pos
        for c in cases
        for name, pos in case_layouts(c).items()
        if REGISTRY[name].stage_of is None
    }
    rows = []
    for ensemble, problem in problems.items():
        cand = problem.candidates((node_gramians or {}).get(ensemble))
        nodes = cand.coords
        # the kappa bound first: its compiled kernel loads numba, whose 2 x 2 eigenvalues
        # (measures.eigenvalues) then also serve the roundings' swap searches
        order = sorted(OBJECTIVES, key=lambda obj: obj != "kappa")
        bounds = {obj: _bound(cand.gramians, r, obj) for obj in order}
        for obj in OBJECTIVES:
            bound, extra = bounds[obj]
            if bound is None:
                log.warning("r=%d %s %s: no certified bound (%s)", r, ensemble, obj, extra)
                continue
            entries = dict(designs)
            if extra is not None:
                own, _ = round_relaxed(cand, extra, r, Objective(obj))
                entries["relaxation", np.nan] = nodes[own]
            for (name, w_nu), pos in entries.items():
                W = problem.layout_gramians(pos[None])[0]
                cost = float(Objective(obj)(W))
                dist = np.min(np.linalg.norm(pos[:, None] - nodes[None], axis=-1), axis=1)
                rows.append(
                    {
                        "ensemble": ensemble,
                        "objective": obj,
                        "r": r,
                        "bound": bound,
                        "method": name,
                        "w_nu": w_nu,
                        "cost": cost,
                        "gap": (cost - bound) / abs(bound),
                        "node_design": bool(np.all(dist < 1e-9)),
                    }
                )
    return pd.DataFrame(rows)
