"""Interior-point refinement of a layout with scipy's ``trust-constr``.

Unlike the paper, which refines the penalised objective, the spacing condition enters as
explicit nonlinear constraints ``d_ij >= d_allowed`` (one per sensor pair) and the wing as
bounds: the penalty is discontinuous, which a gradient-based method cannot follow, while the
constraints are smooth. ``trust-constr`` uses its interior-point (barrier) path for
inequality constraints. The variables are the positions in mm (the wing is 50 x 25 mm) so
that the trust region starts at a sensible size; gradients are forward differences of
1 um evaluated as one batch.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import Bounds, NonlinearConstraint, minimize

from ..geometry import far_enough, min_distance, pairwise_distances
from .objective import PlacementProblem

__all__ = ["refine"]


def refine(
    problem: PlacementProblem, layout: np.ndarray, *, maxiter: int = 100, step: float = 1e-3
) -> dict:
    """Refine ``layout`` (r, 2) in m; return the better of the result and the start.

    Returns
    -------
    dict
        ``layout`` (r, 2), ``cost``, ``start_cost``, ``improved`` (bool), ``status``,
        ``message``, ``iterations``, ``evaluations``.
    """
    layout = np.asarray(layout, dtype=float)
    r = layout.shape[0]
    lb, ub = problem.bounds
    mm = 1e3
    start_cost = float(problem.cost(layout[None], penalised=True)[0])
    evals = [0]

    def fun(z):
        evals[0] += 1
        return float(problem.cost(z.reshape(1, r, 2) / mm, penalised=False)[0])

    def jac(z):
        Z = np.vstack([z[None], z[None, :] + step * np.eye(z.size)])
        fz = problem.cost(Z.reshape(-1, r, 2) / mm, penalised=False)
        evals[0] += z.size + 1
        return (fz[1:] - fz[0]) / step

    constraints = []
    if r > 1:
        i, j = np.triu_indices(r, k=1)

        def dist_jac(z):
            p = z.reshape(r, 2)
            diff = p[i] - p[j]
            d = np.maximum(np.linalg.norm(diff, axis=1), 1e-12)
            J = np.zeros((i.size, r, 2))
            J[np.arange(i.size), i] = diff / d[:, None]
            J[np.arange(i.size), j] = -diff / d[:, None]
            return J.reshape(i.size, 2 * r)

        constraints.append(
            NonlinearConstraint(
                lambda z: pairwise_distances(z.reshape(r, 2)),
                problem.d_allowed * mm,
                np.inf,
                jac=dist_jac,
            )
        )
    res = minimize(
        fun,
        layout.ravel() * mm,
        jac=jac,
        method="trust-constr",
        bounds=Bounds(np.tile(lb, r) * mm, np.tile(ub, r) * mm),
        constraints=constraints,
        options={"maxiter": maxiter, "initial_tr_radius": 0.5, "verbose": 0},
    )
    cand = np.clip(res.x.reshape(r, 2) / mm, lb, ub)
    feasible = r == 1 or bool(far_enough(min_distance(cand[None])[0], problem.d_allowed))
    cost = float(problem.cost(cand[None], penalised=True)[0]) if feasible else np.inf
    improved = bool(cost < start_cost)
    return {
        "layout": cand if improved else layout,
        "cost": cost if improved else start_cost,
        "start_cost": start_cost,
        "improved": improved,
        "feasible": bool(feasible),
        "status": int(res.status),
        "message": str(res.message),
        "iterations": int(res.nit),
        "evaluations": evals[0],
    }
