"""Generic sensor selection on a random linear system: per-output Gramians, every method,
certificates for n = 3."""

import numpy as np
import pytest
from conftest import random_stable_system

import stochgram.placement as placement
from stochgram import Noise, empirical_gramian
from stochgram.placement.pso import SwarmOptions
from stochgram.placement.select import REGISTRY, methods
from stochgram.plotting import METHOD_STYLES, method_style


@pytest.fixture(scope="module")
def gramians():
    rng = np.random.default_rng(7)
    A, C = random_stable_system(rng, n=3, p=8)  # 8 candidate outputs
    t = np.linspace(0.0, 3.0, 61)
    return empirical_gramian(
        lambda x, u, tt: x @ A.T,
        lambda x: x @ C.T,
        np.array([0.4, -0.2, 0.1]),
        t,
        1e-3,
        per_output=True,
        noise=Noise(Q=0.05 * np.eye(3), builds=12, seed=2),
    )


def test_per_output_gramians_sum_to_the_gramian(gramians):
    assert gramians.dims == ("build", "output", "row", "col")
    rng = np.random.default_rng(7)
    A, C = random_stable_system(rng, n=3, p=8)
    t = np.linspace(0.0, 3.0, 61)
    W = empirical_gramian(
        lambda x, u, tt: x @ A.T,
        lambda x: x @ C.T,
        np.array([0.4, -0.2, 0.1]),
        t,
        1e-3,
        noise=Noise(Q=0.05 * np.eye(3), builds=12, seed=2),
    )
    np.testing.assert_allclose(gramians.sum("output").values, W.values, rtol=1e-12)
    floor = np.asarray(gramians.attrs["noise_floor"])
    assert floor.shape == (8, 3)
    np.testing.assert_allclose(floor.sum(axis=0), W.attrs["noise_floor"], rtol=1e-9)


@pytest.mark.parametrize("objective", ["nu", "det_root", "log_det"])
def test_bound_below_optimum_below_relaxation_and_greedy(gramians, objective):
    best = placement.select(gramians, r=3, objective=objective, method="exhaustive")
    rel = placement.select(gramians, r=3, objective=objective, method="relaxation")
    gr = placement.select(gramians, r=3, objective=objective, method="greedy", certify=False)
    tol = 1e-9 * abs(best.cost)
    assert rel.bound <= best.cost + tol <= rel.cost + 2 * tol
    assert gr.cost >= best.cost - tol
    assert best.gap >= -1e-9 and best.bound == pytest.approx(rel.bound)
    assert len(set(rel.outputs)) == 3 and rel.build_costs.shape == (12,)


def test_kappa_and_combined_bounds_lie_below_the_optimum(gramians):
    for kw in ({"objective": "kappa"}, {"w_nu": 0.5}):
        best = placement.select(gramians, r=2, method="exhaustive", **kw)
        assert best.bound <= best.cost * (1 + 1e-9), kw
        assert placement.select(gramians, r=2, method="grid", **kw).cost >= best.cost * (1 - 1e-12)


def test_spacing_and_registry(gramians):
    coords = np.column_stack([np.arange(8.0), np.zeros(8)])
    res = placement.select(
        gramians,
        r=3,
        objective="nu",
        method="exhaustive",
        coords=coords,
        d_allowed=2.0,
        certify=False,
    )
    assert np.all(np.diff(np.sort(res.positions[:, 0])) >= 2.0)
    assert {"greedy", "grid", "exhaustive", "relaxation", "pso_ipm"} <= set(REGISTRY)
    with pytest.raises(ValueError, match="unknown method"):
        placement.select(gramians, r=2, objective="nu", method="annealing")
    with pytest.raises(ValueError, match="no convex relaxation"):
        placement.select(gramians, r=2, objective="kappa", method="relaxation")


def test_continuous_domain_reaches_the_grid_optimum():
    """A sensor at x in [0, 1] reads x1 + x x2 with a noise-dependent gain, so W(x) is rank
    one per build; PSO + interior point on two sensors at least 0.2 apart must reach the
    best pair of a 201-point grid (step 0.005, so within 1e-3 relative of it or below)."""
    gains = np.array([1.0, 0.8, 1.3])[None, :, None, None]  # three builds

    def point_gramians(pts):
        v = np.stack([np.ones(len(pts)), pts[:, 0]], axis=-1)  # (N, 2)
        return gains * (v[:, None, :, None] * v[:, None, None, :])

    domain = placement.Domain(point_gramians, [0.0], [1.0], placement.Objective("nu"), 0.2)
    xs = np.linspace(0.0, 1.0, 201)
    pairs = np.array([(a, b) for a in xs for b in xs if b - a >= 0.2 - 1e-12])[..., None]
    best = float(domain.cost(pairs).min())
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(3).spawn(2)]
    res = placement.pso_ipm(domain, 2, rngs, swarm=SwarmOptions(particles=20, iterations=40))
    assert res.cost <= best * (1 + 1e-3)
    assert np.ptp(res.positions[:, 0]) >= 0.2 * (1 - 1e-9)
    assert res.build_costs.mean() == pytest.approx(res.cost, rel=1e-12)
    with pytest.raises(ValueError, match="continuous domain"):
        placement.select(point_gramians(xs[:, None]), 2, objective="nu", method="pso_ipm")


def test_the_registry_names_every_method_once_and_figures_have_a_style_for_each():
    """Figures and tables take their method lists from the registry: every key has a style,
    intermediate stages (PSO before its refinement) are left out unless asked for, and a
    method someone else registers still gets a colour."""
    assert set(REGISTRY) <= set(METHOD_STYLES)
    assert "pso" not in methods() and "pso" in methods(stages=True)
    assert methods(["grid", "greedy", "not_a_method"]) == ["greedy", "grid"]
    assert methods() == [k for k, m in REGISTRY.items() if m.stage_of is None]
    colour, marker = method_style("a_users_method")
    assert colour.startswith("C") and marker == "."
    assert not hasattr(REGISTRY["greedy"], "color")  # styles live in stochgram.plotting


def test_with_a_spacing_the_relaxation_reports_the_certificate_of_every_other_method():
    """The relaxation method relaxes the spacing-constrained problem (its cliques), as the
    certificate does: its bound is the one greedy's certificate reports, not the looser bound
    of the unconstrained relaxation (to the solver's tolerance, 1e-6 relative)."""
    rng = np.random.default_rng(4)
    p, n = 30, 3
    coords = np.linspace(0.0, 1.0, p)[:, None]
    A = rng.standard_normal((p, 6, n, 2))  # 6 builds of rank-2 Gramians per candidate
    A[10:16] *= 3.0  # the best candidates crowd together, closer than the spacing
    W = np.einsum("pbik,pbjk->pbij", A, A)
    kw = dict(
        r=4,
        objective="log_det",
        coords=coords,
        d_allowed=0.1,
        dims=("candidate", "build", "row", "col"),
    )
    relaxed = placement.select(W, method="relaxation", **kw)
    greedy = placement.select(W, method="greedy", **kw)
    assert relaxed.bound == pytest.approx(greedy.bound, rel=1e-6)
    unconstrained = placement.select(W, method="relaxation", **{**kw, "d_allowed": 0.0})
    assert unconstrained.bound < relaxed.bound - 1e-6 * abs(relaxed.bound)
