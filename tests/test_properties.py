"""Property-based tests (hypothesis) of the public API's invariants.

Each property is checked on random small linear systems, grids, ensembles and candidate
sets; the counterexamples hypothesis found while these were written are kept as regular
tests in test_api_checks.py. ``HYPOTHESIS_EXAMPLES=500 pytest tests/test_properties.py``
searches harder than the suite's default of 25 examples per property.
"""

import os

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import stochgram.placement as placement
from stochgram import Noise, empirical_gramian
from stochgram.geometry import far_enough
from stochgram.geometry import min_distance as pairwise_min_distance

SETTINGS = settings(
    max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 25)),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
DIMS = ("candidate", "build", "row", "col")


@st.composite
def linear_systems(draw):
    """A stable linear system x' = A x, y = C x (n, p <= 3), a grid, x0, eps and Q."""
    n = draw(st.integers(1, 3))
    p = draw(st.integers(1, 3))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    M = rng.standard_normal((n, n))
    A = M - (np.max(np.linalg.eigvals(M).real) + 0.5) * np.eye(n)
    C = rng.standard_normal((p, n))
    samples = draw(st.integers(2, 30))
    dt = draw(st.sampled_from([0.01, 0.05, 0.1]))
    t = np.arange(samples) * dt
    x0 = rng.uniform(-1, 1, n)
    eps = draw(st.sampled_from([1e-3, 1e-2]))
    q = draw(st.sampled_from([0.0, 1e-3, 0.1]))
    return A, C, t, x0, eps, q, seed


def gramian(system, per_output: bool = False, **noise):
    """The system's Gramian; ``noise``: further fields of its :class:`stochgram.Noise`."""
    A, C, t, x0, eps, q, seed = system
    return empirical_gramian(
        lambda x, u, tt: x @ A.T,
        lambda x: x @ C.T,
        x0,
        t,
        eps,
        noise=Noise(Q=q * np.eye(len(x0)) if q else None, seed=seed, **noise),
        per_output=per_output,
    )


@SETTINGS
@given(linear_systems(), st.integers(1, 4), st.sampled_from(["independent", "common"]))
def test_every_build_is_symmetric_positive_semidefinite(system, builds, noise):
    W = gramian(system, builds=builds, paths=noise).values
    np.testing.assert_array_equal(W, np.swapaxes(W, -1, -2))
    lam = np.linalg.eigvalsh(W)
    scale = np.abs(lam).max(axis=-1, keepdims=True)
    assert np.all(lam >= -1e-12 * np.maximum(scale, 1e-300))


@SETTINGS
@given(linear_systems(), st.integers(2, 6), st.data())
def test_builds_do_not_depend_on_chunking(system, builds, data):
    """Build b draws from child b of the seed: any split into chunks gives the same builds,
    bit for bit (what makes the workflow's results independent of -j and job order)."""
    assume(system[5] > 0)
    whole = gramian(system, builds=builds).values
    cut = data.draw(st.integers(1, builds - 1))
    parts = [
        gramian(system, builds=cut).values,
        gramian(system, builds=builds - cut, first_build=cut).values,
    ]
    np.testing.assert_array_equal(np.concatenate(parts), whole)


@SETTINGS
@given(linear_systems(), st.integers(1, 3))
def test_per_output_gramians_sum_to_the_gramian(system, builds):
    W = gramian(system, builds=builds)
    Wo = gramian(system, builds=builds, per_output=True)
    assert Wo.dims == ("build", "output", "row", "col")
    scale = np.abs(W.values).max()
    np.testing.assert_allclose(Wo.sum("output").values, W.values, rtol=1e-12, atol=1e-14 * scale)


@st.composite
def candidate_sets(draw):
    """p PSD 2 x 2 candidate Gramians over K builds, with coordinates in the unit square."""
    p = draw(st.integers(2, 7))
    K = draw(st.integers(1, 3))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    V = rng.standard_normal((p, K, 2, 3))
    W = V @ np.swapaxes(V, -1, -2)  # rank <= 2, PSD
    coords = rng.uniform(0, 1, (p, 2))
    r = draw(st.integers(1, min(p, 4)))
    d = draw(st.sampled_from([0.0, 0.1, 0.3]))
    return W, coords, r, d


@SETTINGS
@given(candidate_sets(), st.sampled_from(["nu", "kappa", "det_root"]))
def test_select_returns_feasible_layouts_no_better_than_the_optimum(cands, objective):
    W, coords, r, d = cands
    kw = dict(objective=objective, coords=coords, d_allowed=d, dims=DIMS)
    try:
        best = placement.select(W, r, method="exhaustive", certify=False, **kw)
    except ValueError as err:
        assert "no feasible layout" in str(err)
        return
    for method in ("greedy", "grid", "exhaustive"):
        try:
            res = placement.select(W, r, method=method, certify=objective == "kappa", **kw)
        except ValueError as err:  # greedy can paint itself into a corner; it must say so
            assert method != "exhaustive" and "feasible" in str(err), err
            continue
        assert len(res.outputs) == r == len(set(res.outputs))
        assert all(0 <= k < W.shape[0] for k in res.outputs)
        if r > 1 and d > 0:
            assert far_enough(pairwise_min_distance(coords[res.outputs]), d)
        # the same layout summed in another order differs by round-off: 1e-12 relative
        assert res.cost >= best.cost - 1e-12 * abs(best.cost) or res.cost == best.cost
        if res.bound is not None:
            assert res.bound <= res.cost + 1e-9 * abs(res.cost)


@SETTINGS
@given(candidate_sets())
def test_relaxation_bound_lies_below_every_layout(cands):
    pytest.importorskip("cvxpy")
    W, _, r, _ = cands
    best = placement.select(W, r, objective="nu", method="exhaustive", dims=DIMS)
    assume(np.isfinite(best.cost))
    assert best.bound <= best.cost + 1e-7 * abs(best.cost)  # the solver's tolerance


@SETTINGS
@given(
    st.one_of(
        st.integers(-3, 0),
        st.integers(8, 12),
        st.floats(allow_nan=True, allow_infinity=True),
    )
)
def test_bad_r_is_refused_by_name(r):
    W = np.tile(np.eye(2), (7, 2, 1, 1))
    with pytest.raises((TypeError, ValueError), match="r must be"):
        placement.select(W, r, objective="nu", method="greedy", dims=DIMS, certify=False)


@SETTINGS
@given(st.floats(allow_nan=True, allow_infinity=True).filter(lambda x: not 0 <= x < np.inf))
def test_bad_min_distance_is_refused_by_name(d):
    W = np.tile(np.eye(2), (3, 1, 1, 1))
    with pytest.raises(ValueError, match="d_allowed must be"):
        placement.select(
            W,
            1,
            objective="nu",
            coords=np.zeros((3, 2)),
            d_allowed=d,
            dims=DIMS,
            certify=False,
        )
