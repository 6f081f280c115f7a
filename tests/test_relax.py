"""Convex relaxations: bounds below every design, and against brute force on a tiny case."""

import itertools

import numpy as np
import pytest

from stochgram.placement import kappa
from stochgram.placement.candidates import Candidates
from stochgram.placement.kappa import kappa_bounds
from stochgram.placement.objectives import Objective
from stochgram.placement.relax import linearised_bound, relax
from stochgram.placement.select import round_relaxed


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
    """The bound lies below the kappa of every node design (it is verified in floating point,
    so only the round-off of np.linalg.cond, 1e-12, is allowed) and is exact (1e-6, the
    golden-section resolution) when the only design is all nodes."""
    Wn = tiny(rng)
    bounds, everything = kappa_bounds(Wn, 2), kappa_bounds(Wn, 9)
    for build in range(Wn.shape[1]):
        kb = bounds[build]
        kappas = [
            np.linalg.cond(Wn[list(c), build].sum(axis=0))
            for c in itertools.combinations(range(9), 2)
        ]
        assert 1.0 <= kb <= min(kappas) * (1 + 1e-12)
        assert everything[build] == pytest.approx(
            np.linalg.cond(Wn[:, build].sum(axis=0)), rel=1e-6
        )


def test_spacing_is_kept_when_rounding(rng):
    Wn = tiny(rng)
    coords = np.column_stack([np.arange(9.0), np.zeros(9)])
    rel = relax(Wn, 3, "nu")
    nodes, _ = round_relaxed(Candidates(Wn, coords, 2.0), rel["gamma"], 3, Objective("nu"))
    x = np.sort(coords[nodes, 0])
    assert np.all(np.diff(x) >= 2.0)
    assert design_cost(Wn, nodes, "nu") >= rel["bound"]


def test_kappa_bound_equals_the_homogenised_cone_program(rng):
    """Against an independent formulation: min ||(a - c, 2b)|| at a + c = 1 over the
    homogenised designs, solved by Clarabel (tolerance 1e-8; 1e-6 relative in kappa)."""
    import cvxpy as cp

    Wn = tiny(rng, p=30, K=4)
    r = 4
    for build, kb in enumerate(kappa_bounds(Wn, r)):
        a, b, c = Wn[:, build, 0, 0], Wn[:, build, 0, 1], Wn[:, build, 1, 1]
        g, tau = cp.Variable(30), cp.Variable(nonneg=True)
        cons = [g >= 0, g <= tau, cp.sum(g) == r * tau, (a + c) @ g == 1]
        prob = cp.Problem(cp.Minimize(cp.norm(cp.hstack([(a - c) @ g, 2 * b @ g]))), cons)
        prob.solve(solver="CLARABEL")
        rho = prob.value
        assert kb == pytest.approx((1 + rho) / (1 - rho), rel=1e-6)


@pytest.mark.parametrize("objective", ["nu", "det_root", "log_det"])
def test_linearised_bound_at_any_design_is_below_every_design(rng, objective):
    """Convexity: the Frank-Wolfe bound at a random design lies below every vertex."""
    Wn = tiny(rng)
    gamma = rng.random(9)
    lb = linearised_bound(Wn, gamma, 3, objective)
    best = min(design_cost(Wn, c, objective) for c in itertools.combinations(range(9), 3))
    assert lb["bound"] <= best
    assert lb["value"] == pytest.approx(
        float(Objective(objective)(np.einsum("p,pkij->kij", gamma, Wn)))
    )


@pytest.mark.parametrize("objective", ["nu", "det_root", "log_det"])
def test_working_set_reaches_the_full_relaxation(rng, objective):
    """A working set of 8 of 120 candidates grows until its bound is within tol = 1e-5 of
    its value, and then agrees with the full relaxation (solved on all candidates at once)
    to that tolerance; the full solve's own bound is as tight."""
    Wn = tiny(rng, p=120, K=5)
    full = relax(Wn, 3, objective, start_size=120)
    ws = relax(Wn, 3, objective, start_size=8)
    assert full["working_set"] == 120 and ws["working_set"] < 120
    assert ws["bound"] == pytest.approx(full["bound"], rel=1e-5)
    assert full["value"] - full["bound"] <= 1e-5 * abs(full["value"])


@pytest.mark.parametrize("r", [1, 3, 7, 40])
def test_compiled_dinkelbach_matches_numpy(rng, r):
    """The compiled Dinkelbach loop (numba) and the NumPy one give the same verified bounds on
    every (build, direction), to round-off: the sums of the r chosen entries are added in
    another order (1e-13 relative); for r = 1 the bound lies below the exact minimum, the
    smallest q / s of one node."""
    pytest.importorskip("numba")
    p, K, M = 40, 6, 16
    Wn = tiny(rng, p=p, K=K)
    a, b, c = Wn[:, :, 0, 0].T, Wn[:, :, 0, 1].T, Wn[:, :, 1, 1].T
    u, v, s = a - c, 2 * b, a + c
    theta = rng.uniform(0, 2 * np.pi, (K, M))
    plain = kappa._phi_numpy(u, v, s, theta, r)
    compiled = kappa._phi_compiled(kappa._dinkelbach_kernel(), u, v, s, theta, r)
    assert np.all(np.isfinite(plain))
    np.testing.assert_allclose(compiled, plain, rtol=1e-13, atol=1e-15)
    if r == 1:  # phi is the smallest q / s of a single node
        q = np.cos(theta)[..., None] * u[:, None] + np.sin(theta)[..., None] * v[:, None]
        assert np.all(compiled <= (q / s[:, None]).min(axis=-1))


def test_spacing_cliques_tighten_the_bound_and_it_stays_below_every_feasible_layout(rng):
    """The clique-constrained bound (Candidates.cliques) lies between the plain relaxation's
    and the best layout that keeps the spacing (exhaustive search), on random 2-D grids of
    candidates whose informative ones crowd together; on the first it is strictly tighter
    (a line of candidates 0.4 apart, spacing 1: 2.085 against 2.016, optimum 3.472)."""
    import itertools

    x = 0.4 * np.arange(12.0)
    Wn = np.zeros((12, 1, 2, 2))
    for k in range(12):
        u = np.array([np.cos(0.3 * k), np.sin(0.3 * k)])
        Wn[k, 0] = (3.0 if k in (4, 5, 6) else 0.3) * np.outer(u, u) + 0.01 * np.eye(2)
    cases = [(Wn, x[:, None], 2)]
    for _ in range(4):
        X, Y = np.meshgrid(0.5 * np.arange(4.0), 0.5 * np.arange(3.0))
        coords = np.column_stack([X.ravel(), Y.ravel()])
        A = rng.standard_normal((12, 1, 2, 3))
        W = A @ np.swapaxes(A, -1, -2) * np.where(coords[:, :1] < 0.6, 5.0, 0.5)[:, :, None, None]
        cases.append((W, coords, 3))
    for k, (W, coords, r) in enumerate(cases):
        c = Candidates(W, coords, 1.0)
        best = min(
            np.trace(np.linalg.inv(W[list(s)].sum(axis=0)[0]))
            for s in itertools.combinations(range(len(W)), r)
            if all(
                np.linalg.norm(coords[i] - coords[j]) >= 1.0
                for i, j in itertools.combinations(s, 2)
            )
        )
        loose = relax(W, r, "trace_inv")["bound"]
        tight = relax(W, r, "trace_inv", cliques=c.cliques())["bound"]
        assert loose * (1 - 1e-9) <= tight <= best * (1 + 1e-9)
        if k == 0:
            assert tight > loose * 1.03
