"""Interior-point refinement of a layout with scipy's ``trust-constr``.

Unlike the paper, which refines the penalised objective, the spacing condition enters as
explicit nonlinear constraints ``d_ij >= d_allowed`` (one per sensor pair) and the wing as
bounds: the penalty is discontinuous, which a gradient-based method cannot follow, while the
constraints are smooth. ``trust-constr`` uses its interior-point (barrier) path for
inequality constraints. The variables are the positions in units of ``unit`` (by default the
spacing ``d_allowed``; 1 mm on the wing, which is 50 x 25 mm) so that the trust region starts
at a sensible size; gradients are forward differences of ``step`` units evaluated as one
batch.

Any problem with the attributes of :class:`ContinuousProblem` can be refined (the wing's is
:class:`stochgram.models.wing.placement.PlacementProblem`). A problem whose coordinates are
parameters (an ``embed`` attribute, :class:`~.continuous.Domain`) has its spacing measured
on the embedded positions, with finite-difference constraint gradients.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ..geometry import far_enough, min_distance, pairwise_distances

__all__ = ["ContinuousProblem", "refine"]


class ContinuousProblem(Protocol):
    """Sensors anywhere in a box: what :func:`refine` needs of a placement problem."""

    d_allowed: float  # smallest allowed spacing (length)

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper corners (d,) of the box."""

    def cost(self, layouts: np.ndarray, penalised: bool = True) -> np.ndarray:
        """Mean cost (P,) of layouts (P, r, d); with ``penalised`` a penalty where sensors
        are closer than ``d_allowed``."""


def refine(
    problem: ContinuousProblem,
    layout: np.ndarray,
    *,
    maxiter: int = 100,
    step: float = 1e-3,
    unit: float | None = None,
) -> dict:
    """Refine ``layout`` (r, d); return the better of the result and the start.

    Parameters
    ----------
    problem : ContinuousProblem
    layout : (r, d) ndarray
        Start (length units of the problem, e.g. m).
    maxiter : int
        Iterations of ``trust-constr``.
    step : float
        Forward-difference step, in ``unit``.
    unit : float, optional
        Length of one optimisation variable unit; default ``d_allowed`` (or a fiftieth of
        the box's largest side without a spacing).

    Returns
    -------
    dict
        ``layout`` (r, d), ``cost``, ``start_cost``, ``improved`` (bool), ``status``,
        ``message``, ``iterations``, ``evaluations``.
    """
    # imported here: SciPy's optimize takes 0.4 s to import, for the jobs that never refine
    from scipy.optimize import Bounds, NonlinearConstraint, minimize

    layout = np.asarray(layout, dtype=float)
    r, dim = layout.shape
    lb, ub = problem.bounds
    if unit is None:
        unit = problem.d_allowed if problem.d_allowed > 0 else float(np.max(ub - lb)) / 50
    if not unit > 0:
        raise ValueError(f"unit must be > 0, got {unit}")
    scale = 1.0 / unit  # variables per length
    start_cost = float(problem.cost(layout[None], penalised=True)[0])
    evals = [0]

    def fun(z):
        evals[0] += 1
        return float(problem.cost(z.reshape(1, r, dim) / scale, penalised=False)[0])

    def jac(z):
        Z = np.vstack([z[None], z[None, :] + step * np.eye(z.size)])
        fz = problem.cost(Z.reshape(-1, r, dim) / scale, penalised=False)
        evals[0] += z.size + 1
        return (fz[1:] - fz[0]) / step

    embed = getattr(problem, "embed", None)
    constraints = []
    if r > 1 and embed is not None:  # the spacing of the positions the parameters map to
        constraints.append(
            NonlinearConstraint(
                lambda z: pairwise_distances(embed(z.reshape(r, dim) / scale)) * scale,
                problem.d_allowed * scale,
                np.inf,
                jac="2-point",
            )
        )
    elif r > 1:
        i, j = np.triu_indices(r, k=1)

        def dist_jac(z):
            p = z.reshape(r, dim)
            diff = p[i] - p[j]
            d = np.maximum(np.linalg.norm(diff, axis=1), 1e-12)
            J = np.zeros((i.size, r, dim))
            J[np.arange(i.size), i] = diff / d[:, None]
            J[np.arange(i.size), j] = -diff / d[:, None]
            return J.reshape(i.size, dim * r)

        constraints.append(
            NonlinearConstraint(
                lambda z: pairwise_distances(z.reshape(r, dim)),
                problem.d_allowed * scale,
                np.inf,
                jac=dist_jac,
            )
        )
    res = minimize(
        fun,
        layout.ravel() * scale,
        jac=jac,
        method="trust-constr",
        bounds=Bounds(np.tile(lb, r) * scale, np.tile(ub, r) * scale),
        constraints=constraints,
        options={"maxiter": maxiter, "initial_tr_radius": 0.5, "verbose": 0},
    )
    cand = np.clip(res.x.reshape(r, dim) / scale, lb, ub)
    placed = cand if embed is None else embed(cand)
    feasible = r == 1 or bool(far_enough(min_distance(placed[None])[0], problem.d_allowed))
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
