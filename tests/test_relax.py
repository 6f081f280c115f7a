"""Convex relaxations: bounds below every design, and against brute force on a tiny case."""

import itertools

import numpy as np
import pytest

from stochgram.placement.objectives import Objective
from stochgram.placement.relax import kappa_bound, relax
from stochgram.placement.select import Candidates, round_relaxed


def design_cost(Wn, nodes, objective):
    return float(Objective(objective)(Wn[list(nodes)].sum(axis=0)))


def tiny(rng, p=9, K=3):
    """Random PSD 2 x 2 node Gramians (p, K, 2, 2) of rank 1 (one scalar output each)."""
    v = rng.standard_normal((p, K, 2, 6))
    return np.einsum("pkit,pkjt->pkij", v, v) / 6


@pytest.mark.parametrize("objective", ["nu", "det_root", "log_det"])
@pytest.mark.parametrize("r", [2, 3])
def test_bound_below_optimum_below_rounding(rng, objective, r):
    Wn = tiny(rng)
    costs = [design_cost(Wn, c, objective) for c in itertools.combinations(range(9), r)]
    best = min(costs)
    rel = relax(Wn, r, objective)
    nodes, _ = round_relaxed(Candidates(Wn), rel["gamma"], r, Objective(objective))
    assert rel["bound"] <= best + 1e-9 * abs(best)
    assert design_cost(Wn, nodes, objective) >= best - 1e-9 * abs(best)
    assert len(set(nodes)) == r


def test_kappa_bound_is_below_every_design_of_that_build(rng):
    """The SOCP bound lies below the kappa of every node design (solver tolerance 1e-7 in
    rho, so 1e-6 relative in kappa) and is exact when the only design is all nodes."""
    Wn = tiny(rng)
    for build in range(Wn.shape[1]):
        kb = kappa_bound(Wn, 2, build)
        kappas = [
            np.linalg.cond(Wn[list(c), build].sum(axis=0))
            for c in itertools.combinations(range(9), 2)
        ]
        assert 1.0 <= kb <= min(kappas) * (1 + 1e-6)
        everything = np.linalg.cond(Wn[:, build].sum(axis=0))
        assert kappa_bound(Wn, 9, build) == pytest.approx(everything, rel=1e-5)


def test_spacing_is_kept_when_rounding(rng):
    Wn = tiny(rng)
    coords = np.column_stack([np.arange(9.0), np.zeros(9)])
    rel = relax(Wn, 3, "nu")
    nodes, _ = round_relaxed(Candidates(Wn, coords, 2.0), rel["gamma"], 3, Objective("nu"))
    x = np.sort(coords[nodes, 0])
    assert np.all(np.diff(x) >= 2.0)
    assert design_cost(Wn, nodes, "nu") >= rel["bound"]
