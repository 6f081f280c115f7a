"""Sensors anywhere in a box: a continuous domain and its method, PSO + interior point.

A :class:`Domain` is given by an interpolating callback, the Gramians (N, K, n, n) of
sensors at any points (N, d) (e.g. a field interpolated from the nodes of a mesh, as on the
wing), the box, the minimum spacing and an objective. A layout of r sensors is a point
(r, d); its Gramian is the sum over its sensors and its cost the objective's ensemble mean,
or ``penalty`` where two sensors are closer than the spacing. The paper's sigma is a
finite penalty, which works only while it exceeds every feasible cost (on the wing with
patch sensors the w_nu = 0.1 costs reach 1e6, above its 1e5: the optimiser then returns a
layout that violates the spacing); the default is infinite, so a feasible layout always
beats an infeasible one (the swarm's seeded layouts are feasible).

:func:`pso_ipm` is the registry's ``pso_ipm`` method: the best of several PSO runs (the
penalised cost), refined by an interior-point method with the spacing as explicit
constraints (:func:`~.refine.refine`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..geometry import far_enough, min_distance
from .objectives import Objective
from .pso import SwarmOptions, pso
from .refine import refine
from .select import Selection

__all__ = ["Domain", "pso_ipm"]


@dataclass
class Domain:
    """A box of candidate sensor positions with per-point Gramian ensembles.

    Attributes
    ----------
    point_gramians : callable
        ``point_gramians(points (N, d)) -> (N, K, n, n)``: the Gramians of single sensors.
    lower, upper : (d,) ndarray
        Corners of the box (length units of the points).
    objective : Objective
        The cost of a layout's Gramians.
    d_allowed : float
        Smallest allowed spacing between sensors.
    penalty : float
        Cost of a layout that violates ``d_allowed`` (infinite by default).
    embed : callable, optional
        ``embed(layouts (..., r, d)) -> (..., r, q)``: the sensors' positions in the space
        where the spacing is measured, when a layout's coordinates are parameters (a
        :class:`~.curves.CurveNetwork`'s arc length); None: the coordinates themselves.
    """

    point_gramians: Callable[[np.ndarray], np.ndarray]
    lower: np.ndarray
    upper: np.ndarray
    objective: Objective
    d_allowed: float = 0.0
    penalty: float = np.inf
    embed: Callable[[np.ndarray], np.ndarray] | None = None

    def __post_init__(self):
        self.lower = np.asarray(self.lower, dtype=float)
        self.upper = np.asarray(self.upper, dtype=float)
        if self.lower.shape != self.upper.shape or np.any(self.upper <= self.lower):
            raise ValueError(f"the box {self.lower} .. {self.upper} is empty")
        if not self.d_allowed >= 0:
            raise ValueError(f"d_allowed must be >= 0, got {self.d_allowed}")
        if not self.penalty > 0:
            raise ValueError(f"penalty must be > 0 (inf: feasibility first), got {self.penalty}")

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self.lower, self.upper

    def positions(self, layouts: np.ndarray) -> np.ndarray:
        """The sensors' positions (..., r, q) of layouts (..., r, d) (:attr:`embed`)."""
        layouts = np.asarray(layouts, dtype=float)
        return layouts if self.embed is None else self.embed(layouts)

    def layout_gramians(self, layouts: np.ndarray) -> np.ndarray:
        """Layout Gramians (P, K, n, n) of layouts (P, r, d): the sum over sensors.

        Each distinct point is evaluated once (the layouts of a finite-difference gradient
        share all sensors but one), so ``point_gramians`` must give a point the same
        Gramian whatever else is in its batch (true of the wing's, bit for bit).
        """
        layouts = np.asarray(layouts, dtype=float)
        P, r, d = layouts.shape
        points, inverse = np.unique(layouts.reshape(-1, d), axis=0, return_inverse=True)
        W = self.point_gramians(points)[inverse.ravel()]
        return W.reshape(P, r, *W.shape[1:]).sum(axis=1)

    def cost(self, layouts: np.ndarray, penalised: bool = True) -> np.ndarray:
        """Mean cost (P,) of layouts (P, r, d); ``penalty`` where sensors are too close."""
        layouts = np.asarray(layouts, dtype=float)
        J = self.objective(self.layout_gramians(layouts))
        if penalised:
            spaced = far_enough(min_distance(self.positions(layouts)), self.d_allowed)
            J = np.where(spaced, J, self.penalty)
        return J

    def build_costs(self, layout: np.ndarray) -> np.ndarray:
        """Per-build costs (K,) of one layout (r, d)."""
        return self.objective.build_values(self.layout_gramians(np.asarray(layout)[None])[0])


def pso_ipm(
    domain: Domain,
    r: int,
    rngs: Sequence[np.random.Generator],
    *,
    swarm: SwarmOptions | None = None,
    init: np.ndarray | None = None,
    refine_maxiter: int = 100,
    log: Callable[[str], None] | None = None,
) -> Selection:
    """One PSO run per generator in ``rngs``, the best refined by :func:`~.refine.refine`.

    Parameters
    ----------
    domain : Domain
    r : int
        Number of sensors.
    rngs : sequence of numpy.random.Generator
        One per PSO run (seeded by the caller, e.g. from ``SeedSequence.spawn``).
    swarm : SwarmOptions, optional
        The settings of each PSO run (swarm size, iterations, coefficients, patience);
        :class:`~.pso.SwarmOptions`' defaults if None.
    init : (r, d) or (k, r, d) ndarray, optional
        Layouts placed in the first run's swarm (e.g. the best node design).
    refine_maxiter : int
        Iterations of the interior-point refinement.
    log : callable, optional
        Receives progress messages.

    Returns
    -------
    Selection
        ``positions`` (r, q) (:meth:`Domain.positions`), the refined cost and per-build
        costs; ``info`` holds every run's cost, the best run's history and layout, the
        evaluations, the refinement and the layout's own coordinates (``layout``).
    """
    if r < 1 or not rngs:
        raise ValueError("need r >= 1 and at least one generator")
    say = log or (lambda _msg: None)
    lb, ub = domain.bounds
    d = lb.size

    def f(X):
        return domain.cost(X.reshape(X.shape[0], r, d))

    runs = []
    for k, rng in enumerate(rngs):
        start = np.asarray(init).reshape(-1, r * d) if (init is not None and k == 0) else None
        res = pso(
            f,
            np.tile(lb, r),
            np.tile(ub, r),
            rng=rng,
            init=start,
            callback=lambda it, c, k=k: (
                it % 25 == 0 and say(f"r={r} run {k} iteration {it} best {c:.6g}")
            ),
            **(swarm or SwarmOptions()).kwargs(),
        )
        runs.append(res)
        say(f"r={r} PSO run {k}: {res.cost:.6g} ({res.evaluations} evaluations)")
    best = min(runs, key=lambda res: res.cost)
    ref = refine(domain, best.x.reshape(r, d), maxiter=refine_maxiter)
    say(f"r={r} refinement: {ref['start_cost']:.6g} -> {ref['cost']:.6g} ({ref['message']})")
    layout = ref["layout"]
    build = domain.build_costs(layout)
    info = {
        "pso_cost": best.cost,
        "pso_positions": best.x.reshape(r, d),
        "pso_run_costs": [res.cost for res in runs],
        "pso_history": best.history,
        "pso_evaluations": sum(res.evaluations for res in runs),
        "refinement": {
            k: ref[k]
            for k in ("status", "message", "iterations", "evaluations", "improved", "start_cost")
        },
        "layout": layout,
    }
    return Selection("pso_ipm", [], domain.positions(layout), ref["cost"], build, info=info)
