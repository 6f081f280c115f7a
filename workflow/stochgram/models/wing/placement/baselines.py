"""Baseline layouts for the placement problem, scored by the same objective.

- ``random_layouts``: the best of many feasible random layouts.
- ``greedy``: add the node that lowers the cost most while keeping the spacing
  (:func:`stochgram.placement.select.greedy` on the nodes).
- ``grid``: the discrete form on the node grid (``W(gamma) = sum gamma_k W_k``) solved by
  greedy construction followed by 1-swap local search to a local optimum
  (:func:`stochgram.placement.select.swap_search`).
- ``qr_ranking``: PySensors' general QR (GQR) with its distance constraint, on the snapshot
  matrix of the perturbation signals (SVD basis).

Each returns a :class:`~stochgram.placement.select.Selection` named by its registry key,
with the positions (m), the ensemble-mean cost and the per-build costs.
"""

from __future__ import annotations

import numpy as np

from ....geometry import SPACING_RTOL, far_enough, min_distance
from ....placement.select import Selection, swap_search
from ....placement.select import greedy as greedy_candidates
from .domain import PlacementProblem

__all__ = [
    "greedy",
    "grid",
    "node_layout",
    "qr_basis",
    "qr_modes",
    "qr_pivots",
    "qr_ranking",
    "random_layouts",
]


def random_layouts(
    problem: PlacementProblem, r: int, n: int, rng: np.random.Generator, batch: int = 256
) -> Selection:
    """Best of ``n`` feasible layouts drawn uniformly (rejection of too-close sensors);
    ``info["evaluated"]`` is the number of layouts scored."""
    lb, ub = problem.bounds
    best, best_cost, drawn = None, np.inf, 0
    tries = 0
    while drawn < n:
        L = lb + rng.random((batch, r, 2)) * (ub - lb)
        L = L[far_enough(min_distance(L), problem.d_allowed)][: n - drawn]
        tries += 1
        if tries > 1000 and drawn == 0:
            raise ValueError(f"cannot draw feasible random layouts of {r} sensors")
        if L.shape[0] == 0:
            continue
        c = problem.cost(L)
        i = int(np.argmin(c))
        if c[i] < best_cost:
            best, best_cost = L[i].copy(), float(c[i])
        drawn += L.shape[0]
    builds = problem.build_costs(best)
    return Selection("random", [], best, best_cost, builds, info={"evaluated": drawn})


def node_layout(
    problem: PlacementProblem,
    nodes: list[int],
    Wn: np.ndarray | None = None,
    method: str = "grid",
) -> Selection:
    """The node design ``nodes`` as the selection of ``method`` (a registry key): positions,
    cost and per-build costs on the node Gramians ``Wn`` if given (else the problem's own)."""
    if Wn is None:
        W = problem.layout_gramians(problem.nodes()[nodes][None])[0]
    else:
        W = Wn[nodes].sum(axis=0)
    builds = problem.objective.build_values(W)
    return Selection(method, list(nodes), problem.nodes()[nodes], float(builds.mean()), builds)


def greedy(problem: PlacementProblem, r: int, Wn: np.ndarray | None = None) -> Selection:
    """Greedy node selection; ``Wn`` are the node Gramians (p, K, 2, 2) if precomputed (or
    another ensemble's, which then also gives the cost)."""
    chosen, _ = greedy_candidates(problem.candidates(Wn), r, problem.objective)
    return node_layout(problem, chosen, Wn, "greedy")


def grid(
    problem: PlacementProblem,
    r: int,
    Wn: np.ndarray | None = None,
    max_passes: int = 20,
    start: list[int] | None = None,
    allow_indefinite: bool = False,
) -> Selection:
    """Discrete form: greedy start (or the nodes ``start``, e.g. :func:`greedy`'s already
    found), then swap a sensor for a better node until none helps (node Gramians ``Wn`` as
    in :func:`greedy`; ``allow_indefinite`` as in :meth:`PlacementProblem.candidates`)."""
    c = problem.candidates(Wn, allow_indefinite)
    chosen, info = swap_search(c, r, problem.objective, start=start, max_passes=max_passes)
    sel = node_layout(problem, chosen, Wn, "grid")
    sel.info.update(info)
    return sel


def qr_modes(problem: PlacementProblem, r: int, modes: int = 20) -> int:
    """Modes of the SVD basis that :func:`qr_ranking` uses for r sensors: ``max(modes, r)``,
    at most the snapshot matrix's rank bound (samples x nodes)."""
    samples = int(np.prod(problem.sample_shape))
    return min(max(modes, r), samples, problem.nodes().shape[0])


def qr_basis(problem: PlacementProblem, n_modes: int) -> np.ndarray:
    """PySensors' SVD basis (nodes x n_modes) of the snapshot matrix of the perturbation
    signals: the output differences of every node (samples x nodes), in float64."""
    import pysensors as ps

    D = problem.node_differences()  # (p, K, 2, T)
    X = D.reshape(D.shape[0], -1).T  # samples x nodes
    basis = ps.basis.SVD(n_basis_modes=n_modes, random_state=0)
    basis.fit(X)
    return basis.matrix_representation()


def qr_pivots(problem: PlacementProblem, basis: np.ndarray) -> np.ndarray:
    """The nodes (n_modes,) that PySensors' general QR (GQR) with its distance constraint
    chooses on ``basis`` (nodes x n_modes), in the order it chooses them.

    The constraint zeroes the column norms of nodes closer than ``d_allowed`` to a chosen
    one; its radius is ``d_allowed (1 - SPACING_RTOL)`` so that it applies the library's
    spacing rule (PySensors tests ``distance < radius``). Its pivots do not depend on the
    number of sensors asked for (the distance constraint does not use it), so the design of
    r sensors is the first r of them, for every r up to the number of modes.
    """
    import pandas as pd
    import pysensors as ps

    nodes = problem.nodes()
    info = pd.DataFrame({"x": nodes[:, 0], "y": nodes[:, 1]})
    gqr = ps.optimizers.GQR().fit(
        basis,
        idx_constrained=[],
        n_const_sensors=0,
        all_sensors=np.arange(nodes.shape[0]),
        n_sensors=basis.shape[1],
        constraint_option="distance",
        info=info,
        X_axis="x",
        Y_axis="y",
        r=problem.d_allowed * (1.0 - SPACING_RTOL),
    )
    return np.asarray(gqr.get_sensors()[: basis.shape[1]], dtype=int)


def qr_ranking(
    problem: PlacementProblem,
    r: int,
    modes: int = 20,
    basis: np.ndarray | None = None,
    pivots: np.ndarray | None = None,
) -> Selection:
    """PySensors' GQR design of r sensors on the perturbation signals (:func:`qr_pivots`).

    The snapshot matrix holds the output differences of every node (samples x nodes); its
    SVD basis (:func:`qr_basis`) has :func:`qr_modes` modes, so that all r pivots are chosen
    by the QR. ``basis`` is that basis and ``pivots`` its :func:`qr_pivots`, if already
    computed (a basis with another number of modes is not used, nor pivots without it). The
    design is checked against the spacing rule.
    """
    nodes = problem.nodes()
    n_modes = qr_modes(problem, r, modes)
    if basis is None or basis.shape != (nodes.shape[0], n_modes):
        basis, pivots = qr_basis(problem, n_modes), None
    if pivots is None or len(pivots) != n_modes:
        pivots = qr_pivots(problem, basis)
    chosen = [int(k) for k in pivots[:r]]
    if len(chosen) < r or not far_enough(min_distance(nodes[chosen][None])[0], problem.d_allowed):
        raise ValueError(f"PySensors' GQR found no {r} nodes that keep the spacing")
    return node_layout(problem, chosen, method="pysensors_qr")
