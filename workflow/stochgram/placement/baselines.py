"""Baseline layouts for the placement problem, scored by the same objective.

- ``random_layouts``: the best of many feasible random layouts.
- ``greedy``: add the node that lowers the cost most while keeping the spacing.
- ``grid``: the discrete form on the node grid (``W(gamma) = sum gamma_k W_k``) solved by
  greedy construction followed by 1-swap local search to a local optimum.
- ``qr_ranking``: PySensors' pivoted-QR ranking of the nodes on the snapshot matrix of the
  perturbation signals (SVD basis), taken in rank order while keeping the spacing.
"""

from __future__ import annotations

import numpy as np

from .objective import PlacementProblem, layout_cost, min_distance, spacing_mask

__all__ = ["greedy", "grid", "qr_ranking", "random_layouts"]


def random_layouts(
    problem: PlacementProblem, r: int, n: int, rng: np.random.Generator, batch: int = 256
) -> dict:
    """Best of ``n`` feasible layouts drawn uniformly (rejection of too-close sensors)."""
    lb, ub = problem.bounds
    best, best_cost, drawn = None, np.inf, 0
    tries = 0
    while drawn < n:
        L = lb + rng.random((batch, r, 2)) * (ub - lb)
        L = L[min_distance(L) >= problem.d_allowed][: n - drawn]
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
    return {"layout": best, "cost": best_cost, "evaluated": drawn}


def greedy(problem: PlacementProblem, r: int, Wn: np.ndarray | None = None) -> dict:
    """Greedy node selection; ``Wn`` are the node Gramians (p, K, 2, 2) if precomputed."""
    nodes = problem.nodes()
    Wn = problem.node_gramians() if Wn is None else Wn
    chosen: list[int] = []
    W = np.zeros(Wn.shape[1:])
    for _ in range(r):
        ok = spacing_mask(nodes, chosen, problem.d_allowed)
        if not ok.any():
            raise ValueError(f"no feasible node left for sensor {len(chosen) + 1} of {r}")
        cand = np.flatnonzero(ok)
        c = layout_cost(W[None] + Wn[cand], problem.w_nu)
        k = int(cand[np.argmin(c)])
        chosen.append(k)
        W = W + Wn[k]
    return {"nodes": chosen, "layout": nodes[chosen], "cost": float(layout_cost(W, problem.w_nu))}


def grid(
    problem: PlacementProblem, r: int, Wn: np.ndarray | None = None, max_passes: int = 20
) -> dict:
    """Discrete form: greedy start, then swap a sensor for a better node until none helps."""
    nodes = problem.nodes()
    Wn = problem.node_gramians() if Wn is None else Wn
    start = greedy(problem, r, Wn)
    chosen, cost = list(start["nodes"]), start["cost"]
    for _ in range(max_passes):
        improved = False
        for i in range(r):
            rest = chosen[:i] + chosen[i + 1 :]
            W_rest = Wn[rest].sum(axis=0) if rest else np.zeros(Wn.shape[1:])
            cand = np.flatnonzero(spacing_mask(nodes, rest, problem.d_allowed))
            c = layout_cost(W_rest[None] + Wn[cand], problem.w_nu)
            j = int(np.argmin(c))
            if c[j] < cost * (1 - 1e-12) and cand[j] not in chosen:
                chosen[i], cost, improved = int(cand[j]), float(c[j]), True
        if not improved:
            break
    return {"nodes": chosen, "layout": nodes[chosen], "cost": cost}


def qr_ranking(problem: PlacementProblem, r: int, modes: int = 20) -> dict:
    """PySensors QR ranking of nodes on the snapshot matrix of the perturbation signals."""
    import pysensors as ps

    nodes = problem.nodes()
    D = problem.differences(nodes)  # (p, K, 2, T)
    X = D.reshape(D.shape[0], -1).T  # samples x nodes
    model = ps.SSPOR(
        basis=ps.basis.SVD(n_basis_modes=min(modes, X.shape[0])),
        optimizer=ps.optimizers.QR(),
        n_sensors=nodes.shape[0],
    )
    model.fit(X, quiet=True, seed=0)
    ranking = np.asarray(model.get_all_sensors())
    chosen: list[int] = []
    free = np.ones(nodes.shape[0], dtype=bool)
    for k in ranking:
        if len(chosen) == r:
            break
        if free[k]:
            chosen.append(int(k))
            free &= spacing_mask(nodes, [k], problem.d_allowed)
    if len(chosen) < r:
        raise ValueError(f"the QR ranking holds fewer than {r} feasible nodes")
    W = problem.layout_gramians(nodes[chosen][None])[0]
    return {"nodes": chosen, "layout": nodes[chosen], "cost": float(layout_cost(W, problem.w_nu))}
