"""Placement: interpolation, objective, optimiser and baselines on synthetic problems with
known optima, and the objective on a real (small) wing ensemble."""

import numpy as np
import pytest

from stochgram.geometry import min_distance
from stochgram.models.wing.encoder import p_fire
from stochgram.models.wing.placement.baselines import (
    greedy,
    grid,
    node_layout,
    qr_basis,
    qr_modes,
    qr_pivots,
    qr_ranking,
    random_layouts,
)
from stochgram.models.wing.placement.domain import PlacementProblem, sigmoid_difference
from stochgram.models.wing.placement.sweep import (
    CaseOptions,
    add_baseline,
    check_feasible,
    run_case,
)
from stochgram.placement.pso import SwarmOptions, pso
from stochgram.placement.refine import refine

T = 40


def synthetic(good, amp=0.05, floor=1e-3, w_nu=0.1, d_allowed=0.6):
    """A 9 x 5 node grid on [0, 8] x [0, 4] (m) with strong, balanced signals at ``good``.

    ``xi_center = d`` everywhere, so a sensor's signal is tanh(c h / 2) of the interpolated
    half-difference h; at the good nodes both states carry orthogonal patterns of amplitude
    ``amp`` (a well-conditioned, large Gramian), elsewhere a weak ``floor``.
    """
    xs, ys = np.arange(9.0), np.arange(5.0)
    K = 2
    t = np.linspace(0, 2 * np.pi, T, endpoint=False)
    pattern = np.stack([np.sin(t), np.cos(t)])  # (2, T)
    half = np.full((5, 9, K, 2, T), floor, dtype=np.float32) * pattern
    for gx, gy in good:
        half[gy, gx] = amp * pattern
    center = np.full_like(half, 0.5)
    return PlacementProblem(
        xs,
        ys,
        center,
        half.astype(np.float32),
        c=10.0,
        d=0.5,
        eps=0.01,
        dt=0.01,
        w_nu=w_nu,
        d_allowed=d_allowed,
    )


def test_interpolation_is_exact_at_nodes_and_continuous_across_edges(rng):
    q = synthetic([(3, 2)])
    half = rng.standard_normal(q.half.shape).astype(np.float32)
    p = PlacementProblem(q.xs, q.ys, q.center, half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    nodes = p.nodes()
    _, h = p.stimulus(nodes)
    np.testing.assert_array_equal(h, p.half.reshape(-1, *p.half.shape[2:]))
    for edge in ([4.0, 1.3], [2.7, 3.0]):
        a, b = np.array(edge), np.array(edge)
        axis = 0 if edge[0] == int(edge[0]) else 1
        a[axis] -= 1e-7
        b[axis] += 1e-7
        ha, hb = p.stimulus(np.array([a, b]))[1]
        np.testing.assert_allclose(ha, hb, atol=1e-5)


def test_one_sensor_finds_the_best_node():
    p = synthetic([(6, 1)])
    lb, ub = p.bounds
    res = pso(
        lambda X: p.cost(X.reshape(-1, 1, 2)),
        lb,
        ub,
        particles=20,
        iterations=60,
        rng=np.random.default_rng(0),
    )
    ref = refine(p, res.x.reshape(1, 2))
    assert ref["cost"] <= res.cost
    np.testing.assert_allclose(ref["layout"][0], [6.0, 1.0], atol=0.05)


def test_two_sensors_find_both_good_nodes_and_keep_their_spacing():
    p = synthetic([(1, 3), (7, 1)])
    out = run_case(
        p,
        2,
        seed=np.random.SeedSequence(3),
        random_seed=np.random.SeedSequence(4),
        options=CaseOptions(
            SwarmOptions(particles=30, iterations=60),
            runs=2,
            seed_with_grid=False,
            seed_with_random=False,
            refine_maxiter=50,
            random_count=200,
        ),
    )
    pos = np.asarray(out["positions"])
    found = sorted(map(tuple, np.round(pos).astype(int)))
    assert found == [(1, 3), (7, 1)]
    assert min_distance(pos[None])[0] >= p.d_allowed
    lb, ub = p.bounds
    assert np.all(pos >= lb) and np.all(pos <= ub)
    assert out["cost"] <= out["pso_cost"]
    # the optimum sits on nodes, where the interpolated objective has a kink: the
    # gradient-based refinement ends within micrometres of it, node-based baselines on it
    for name, b in out["baselines"].items():
        assert out["cost"] <= b["cost"] * (1 + 1e-5), name
    g = greedy(p, 2)
    assert g.method == "greedy" and g.cost == pytest.approx(g.build_costs.mean(), rel=1e-15)
    assert sorted(map(tuple, g.positions.astype(int))) == [(1, 3), (7, 1)]
    assert grid(p, 2).cost <= g.cost + 1e-12
    # started from the greedy layout already found (as the sweep does): the same search
    q = synthetic([(1, 3), (7, 1), (4, 2)])
    for r in (2, 4):
        a, b = grid(q, r, start=greedy(q, r).outputs), grid(q, r)
        assert a.outputs == b.outputs and a.cost == b.cost


def test_refinement_never_returns_a_worse_layout_and_respects_constraints(rng):
    p = synthetic([(2, 2), (5, 2)], d_allowed=1.5)
    for _ in range(3):
        start = np.array([[2.2, 2.1], [3.5, 2.4], [6.0, 3.0]]) + 0.1 * rng.standard_normal((3, 2))
        before = p.cost(start[None])[0]
        out = refine(p, start, maxiter=30)
        assert out["cost"] <= before
        assert min_distance(out["layout"][None])[0] >= p.d_allowed
        lb, ub = p.bounds
        assert np.all(out["layout"] >= lb) and np.all(out["layout"] <= ub)


def test_penalty_for_close_sensors_and_random_layouts_are_feasible():
    p = synthetic([(1, 1)])
    close = np.array([[[1.0, 1.0], [1.2, 1.0]]])
    assert p.cost(close)[0] == p.penalty
    best = random_layouts(p, 4, 100, np.random.default_rng(1))
    assert best.method == "random" and best.info["evaluated"] == 100
    assert min_distance(best.positions[None])[0] >= p.d_allowed
    assert best.cost == pytest.approx(best.build_costs.mean(), rel=1e-12)


def test_infeasible_requests_are_rejected_before_any_work():
    p = synthetic([(1, 1)], d_allowed=3.0)
    with pytest.raises(ValueError, match="cannot place 40 sensors"):
        check_feasible(p, 40)
    with pytest.raises(ValueError, match=">= 1"):
        check_feasible(p, 0)
    with pytest.raises(ValueError, match="exceeds the 45 candidate nodes"):
        check_feasible(synthetic([(1, 1)], d_allowed=1e-3), 46)


def test_pso_is_deterministic_and_solves_a_quadratic():
    def f(X):
        return ((X - 0.3) ** 2).sum(axis=1)

    a = pso(f, -np.ones(4), np.ones(4), particles=20, iterations=80, rng=np.random.default_rng(5))
    b = pso(f, -np.ones(4), np.ones(4), particles=20, iterations=80, rng=np.random.default_rng(5))
    assert a.cost == b.cost and a.cost < 1e-6
    assert np.all(np.diff(a.history) <= 0)


def test_node_gramians_reproduce_the_wing_ensemble(tmp_path):
    from test_wing import small_cfg

    from stochgram.models.wing.model import build_wing_model
    from stochgram.models.wing.setup import setup_from_config
    from stochgram.models.wing.study import ensemble_dataset, nominal_dataset, nominal_from_dataset

    s = setup_from_config(small_cfg())
    model = build_wing_model(s.plate, s.basis, s.loads)
    nom = nominal_from_dataset(nominal_dataset(model, s))
    ds = ensemble_dataset(model, s, nom, builds=2, seed=3)
    p = PlacementProblem.from_ensemble(ds)
    Wn = p.node_gramians()  # row-major over (y, x)
    x, y = ds["x"].values, ds["y"].values
    idx = [int(np.argmin((x - a) ** 2 + (y - b) ** 2)) for a, b in p.nodes()]
    W = np.moveaxis(ds["W"].values, 1, 0)[idx]
    np.testing.assert_allclose(Wn, W, rtol=1e-4, atol=1e-6 * np.abs(W).max())
    # the files are node-major; a build-major dataset (older files) gives the same problem
    assert ds["xi_center"].dims[0] == "node"
    q = PlacementProblem.from_ensemble(ds.transpose("build", "state", "time", "node", ...))
    for a, b in zip(q.grids(), p.grids(), strict=True):
        np.testing.assert_array_equal(a, b)
    # read from the file, memory-mapped without xarray: the same problem
    from stochgram.io import write_netcdf

    write_netcdf(ds, tmp_path / "ensemble.nc", compress=False)
    m = PlacementProblem.from_file(tmp_path / "ensemble.nc", w_nu=0.1)
    base = m.center
    while base is not None and not isinstance(base, np.memmap):
        base = base.base
    assert base is not None  # a view of the file's mapping, not a copy
    for a, b in zip(m.grids(), p.grids(), strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(m.node_gramians(), Wn)
    # the node-major rows used in place and the same data as grids: the same Gramians
    g = PlacementProblem(p.xs, p.ys, *p.grids(), p.c, p.d, p.eps, p.dt)
    pts = p.nodes()[::7] + 1e-4
    np.testing.assert_array_equal(g.point_gramians(pts), p.point_gramians(pts))
    np.testing.assert_array_equal(g.node_differences(), p.node_differences())
    with pytest.raises(ValueError, match="must be grids"):  # node rows without their order
        PlacementProblem(p.xs, p.ys, p.center, p.half, p.c, p.d, p.eps, p.dt)


def test_qr_baseline_picks_the_signal_nodes_and_is_added_once_per_weight():
    """GQR on a field whose only strong signals sit at two nodes picks those nodes; the
    weight-independent layout joins each case with that case's training cost."""
    good = [(1, 3), (7, 1)]
    p = synthetic(good)
    t = np.linspace(0, 2 * np.pi, T, endpoint=False)
    p.half[3, 1] = 0.05 * np.stack([np.sin(2 * t), np.cos(2 * t)])  # unlike every other node
    p = PlacementProblem(p.xs, p.ys, p.center, p.half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    nodes = qr_ranking(p, 2, modes=2).outputs
    found = sorted(tuple(int(v) for v in xy) for xy in p.nodes()[nodes])
    assert found == sorted(good)
    # the workflow's shared basis (placement_qr_basis) gives the same nodes; a basis with
    # another number of modes is not used
    basis = qr_basis(p, qr_modes(p, 2, 2))
    assert basis.shape == (p.nodes().shape[0], 2)
    assert qr_ranking(p, 2, modes=2, basis=basis).outputs == nodes
    assert qr_ranking(p, 2, modes=2, basis=np.zeros((basis.shape[0], 3))).outputs == nodes
    assert qr_modes(p, 30, 2) == 30 and qr_modes(p, 90, 2) == p.nodes().shape[0]
    # stored pivots give the same design without a fit; pivots of another basis are not used
    pivots = qr_pivots(p, basis)
    assert qr_ranking(p, 2, modes=2, basis=basis, pivots=pivots).outputs == nodes
    assert qr_ranking(p, 2, modes=2, basis=basis, pivots=pivots[:1]).outputs == nodes
    case = {"r": 2, "baselines": {}}
    for w in (0.0, 0.1):
        q = p.with_weight(w)
        out = add_baseline(case, node_layout(q, nodes, method="pysensors_qr"))
        entry = out["baselines"]["pysensors_qr"]
        assert entry["cost"] == pytest.approx(float(q.cost(np.array(entry["positions"])[None])[0]))
    assert case["baselines"] == {}  # the case itself is not modified
    with pytest.raises(ValueError, match="3 sensors, not 2"):
        add_baseline(case, node_layout(p, [0, 1, 2]))
    with pytest.raises(ValueError, match="'mine' is not a registered method"):
        add_baseline(case, node_layout(p, [0, 1], method="mine"))


def test_pso_patience_truncates_the_full_run_where_the_best_stalls():
    """With patience the run is the full run's prefix: the same history up to the stop, the
    same result whenever the best would not improve later."""

    def f(X):
        return np.sum(X**2, axis=1)

    args = dict(particles=20, iterations=80, rng=None)
    full = pso(f, -np.ones(2), np.ones(2), **{**args, "rng": np.random.default_rng(1)})
    early = pso(
        f, -np.ones(2), np.ones(2), patience=3, **{**args, "rng": np.random.default_rng(1)}
    )
    n = len(early.history)
    assert n < len(full.history)
    assert early.history == full.history[:n]
    assert early.history[-4] <= early.history[-1]  # 3 iterations without improvement
    assert early.evaluations == 20 * n
    # a flat objective never improves: the run stops after `patience` iterations
    flat = pso(
        lambda X: np.zeros(len(X)),
        -np.ones(2),
        np.ones(2),
        patience=5,
        **{**args, "rng": np.random.default_rng(1)},
    )
    assert len(flat.history) == 6
    with pytest.raises(ValueError, match="patience"):
        pso(f, -np.ones(2), np.ones(2), patience=0, **{**args, "rng": np.random.default_rng(1)})


def test_layouts_sharing_sensors_evaluate_each_point_once_with_identical_costs():
    """A finite-difference batch (layouts differing in one coordinate of one sensor) asks
    for each distinct point once, and its Gramians equal those of layout-by-layout
    evaluation bit for bit."""
    p = synthetic([(1, 3), (7, 1)])
    base = np.array([[1.2, 2.9], [6.6, 1.4], [3.3, 0.7]])
    batch = np.stack([base] + [base + 1e-3 * np.eye(6)[i].reshape(3, 2) for i in range(6)])
    dom = p.domain()
    asked = []
    inner = dom.point_gramians
    dom.point_gramians = lambda pts: (asked.append(len(pts)), inner(pts))[1]
    W = dom.layout_gramians(batch)
    assert asked == [3 + 6]  # the 3 sensors and the 6 displaced ones
    one_by_one = np.stack([p.domain().layout_gramians(L[None])[0] for L in batch])
    np.testing.assert_array_equal(W, one_by_one)


def test_node_differences_equal_the_interpolated_ones_at_the_nodes(rng):
    q = synthetic([(3, 2)])
    half = rng.standard_normal(q.half.shape).astype(np.float32)
    center = rng.standard_normal(q.half.shape).astype(np.float32)
    p = PlacementProblem(q.xs, q.ys, center, half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    np.testing.assert_array_equal(p.node_differences(), p.differences(p.nodes()))


def test_sigmoid_difference_is_the_difference_of_the_firing_probabilities(rng):
    c, d = 10.0, 0.5
    center = rng.uniform(-2.0, 3.0, 4000)
    half = rng.uniform(-0.3, 0.3, 4000)
    D = sigmoid_difference(center, half, c, d)
    # the closed form without its cancellation-free rewriting: 1e-12, round-off of a few
    # operations in float64 on values of order 1
    exact = np.sinh(c * half) / (np.cosh(c * (center - d)) + np.cosh(c * half))
    np.testing.assert_allclose(D, exact, rtol=1e-12, atol=0)
    # the plain difference of P_fire loses digits to cancellation where |h| is small:
    # absolute 1e-14 (a few ulp of probabilities <= 1)
    plain = p_fire(center + half, c, d) - p_fire(center - half, c, d)
    np.testing.assert_allclose(D, plain, rtol=0, atol=1e-14)
    assert D.dtype == np.float64
    # odd in h exactly, zero at h = 0, and finite (tending to 0) far from d
    np.testing.assert_array_equal(sigmoid_difference(center, -half, c, d), -D)
    assert np.all(sigmoid_difference(center, 0.0 * half, c, d) == 0.0)
    far = sigmoid_difference(np.array([-1e3, 1e3], dtype=np.float32), np.float32(0.1), c, d)
    assert np.all(np.isfinite(far)) and np.all(far == 0.0)


def test_compiled_exp_is_within_two_ulp_of_float32_and_zero_below_its_range():
    """The kernel's exp and expm1 of x <= 0 (point_kernel.exp_split) against NumPy's in
    float64, in units of float32 spacing: measured 1.006 and 0.85 ulp; 2 ulp allows the one
    rounding of each of the last two operations."""
    from stochgram.models.wing.placement.point_kernel import exp_split

    rng = np.random.default_rng(3)
    x = -np.concatenate([np.geomspace(1e-30, 87.0, 200_000), rng.random(100_000) * 20.0])
    x = x.astype(np.float32)
    e, m = exp_split(x)
    assert e.dtype == m.dtype == np.float32
    x64 = x.astype(float)
    for got, ref in ((e, np.exp(x64)), (m, np.expm1(x64))):
        ulp = np.abs(np.spacing(ref.astype(np.float32))).astype(float)
        assert np.max(np.abs(got - ref) / ulp) <= 2.0
    e, m = exp_split(np.array([-87.5, -1e4, -np.inf], dtype=np.float32))
    np.testing.assert_array_equal(e, 0.0)
    np.testing.assert_array_equal(m, -1.0)
    with pytest.raises(ValueError, match="<= 0"):
        exp_split([0.5])


def test_compiled_gramians_equal_the_gramians_of_the_float64_differences(rng):
    """point_gramians (compiled, float32 differences) against gramian_from_differences of
    the float64 differences at the same points: 1e-5 of each Gramian's largest entry (float32
    round-off of about 20 operations; measured 5e-7 on the wing ensemble), symmetric, and
    each point's Gramian independent of the other points in its batch, bit for bit."""
    from stochgram.gramian import gramian_from_differences

    q = synthetic([(3, 2), (6, 1)])
    half = 0.02 * rng.standard_normal(q.half.shape)
    center = 0.5 + 0.3 * rng.standard_normal(q.half.shape)
    p = PlacementProblem(q.xs, q.ys, center, half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    lb, ub = p.bounds
    pts = lb + rng.random((50, 2)) * (ub - lb)
    W = p.point_gramians(pts)
    T = p.center.shape[-1]
    ref = gramian_from_differences(p.differences(pts)[..., None], np.full(T, p.dt), p.eps)
    scale = np.abs(ref).max(axis=(-1, -2), keepdims=True)
    assert np.max(np.abs(W - ref) / scale) < 1e-5
    np.testing.assert_array_equal(W, np.swapaxes(W, -1, -2))
    np.testing.assert_array_equal(p.point_gramians(pts[7:9]), W[7:9])


def test_compiled_and_numpy_sensor_gramians_are_the_same_bits(rng):
    """The compiled loop and NumPy perform the same IEEE operations in the same order: equal
    bit for bit (also exp_split against the loop's exp through a point at one node), on a
    stimulus that spans the sigmoid, the underflow of exp and both signs of h."""
    q = synthetic([(3, 2)])
    half = 0.05 * rng.standard_normal(q.half.shape)
    center = 0.5 + 3.0 * rng.standard_normal(q.half.shape)
    center.flat[:50] = 40.0  # |c (z - d)| > 87: exp underflows to 0
    p = PlacementProblem(q.xs, q.ys, center, half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    lb, ub = p.bounds
    pts = np.vstack([lb + rng.random((40, 2)) * (ub - lb), p.nodes()[:5]])
    compiled = p.point_gramians(pts, compiled=True)
    np.testing.assert_array_equal(compiled, p.point_gramians(pts, compiled=False))
    assert np.all(np.isfinite(compiled))


def test_stored_node_gramians_are_the_computed_ones_and_must_match_the_ensemble(tmp_path):
    """The workflow computes the node Gramians once (placement_node_gramians) and the cases
    and the evaluation read them: the NetCDF round trip is exact, and Gramians of another
    grid or another number of builds are refused."""
    from dataclasses import replace

    from stochgram.io import read_netcdf, write_netcdf

    p = synthetic([(1, 3), (7, 1)])
    write_netcdf(p.node_gramian_array(), tmp_path / "nodes.nc", compress=False)
    W = read_netcdf(tmp_path / "nodes.nc", ["W"])["W"]
    np.testing.assert_array_equal(p.stored_node_gramians(W), p.node_gramians())
    np.testing.assert_array_equal(p.read_node_gramians(tmp_path / "nodes.nc"), p.node_gramians())
    with pytest.raises(ValueError, match="other nodes"):
        replace(p, xs=p.xs + 0.5).stored_node_gramians(W)
    with pytest.raises(ValueError, match="shape"):
        replace(p, center=p.center[:, :, :1], half=p.half[:, :, :1]).stored_node_gramians(W)


def test_gqr_pivots_are_the_designs_of_every_r():
    """PySensors' GQR with the distance constraint asked for r sensors chooses the first r
    of the pivots it chooses when asked for all of them (what placement_qr_basis stores):
    the distance constraint does not use the number of sensors."""
    import pandas as pd
    import pysensors as ps

    from stochgram.geometry import SPACING_RTOL

    rng = np.random.default_rng(3)
    p = synthetic([(1, 3), (7, 1)], d_allowed=1.5)  # excludes the 8 neighbours of a node
    p.half[...] += 0.02 * rng.standard_normal(p.half.shape).astype(p.half.dtype)
    basis = qr_basis(p, 5)
    pivots = qr_pivots(p, basis)
    nodes = p.nodes()
    gaps = np.linalg.norm(nodes[pivots][:, None] - nodes[pivots][None], axis=-1)
    assert gaps[np.triu_indices(5, 1)].min() >= 1.5  # the constraint acted
    for r in range(1, 6):
        gqr = ps.optimizers.GQR().fit(
            basis,
            idx_constrained=[],
            n_const_sensors=0,
            all_sensors=np.arange(nodes.shape[0]),
            n_sensors=r,
            constraint_option="distance",
            info=pd.DataFrame({"x": nodes[:, 0], "y": nodes[:, 1]}),
            X_axis="x",
            Y_axis="y",
            r=p.d_allowed * (1.0 - SPACING_RTOL),
        )
        assert gqr.get_sensors()[:r].tolist() == pivots[:r].tolist()


def test_case_options_from_the_config_read_every_pso_key_and_refuse_a_missing_one():
    """The workflow's job and the benches build run_case's options from the config with
    CaseOptions.from_config: every key of placement.pso is read (none is left unused, so
    none is spelled anywhere else), and a section without one is refused by name."""
    from dataclasses import fields
    from pathlib import Path

    import yaml

    from stochgram.models.wing.placement.sweep import case_seeds

    cfg = yaml.safe_load(open(Path(__file__).parents[1] / "config/config.yaml"))
    p = cfg["placement"]
    opts = CaseOptions.from_config(p["pso"], p["refine"], p["baselines"]["random_layouts"])
    read = {f.name for f in fields(SwarmOptions)} | {"runs", "seed_with_grid", "seed_with_random"}
    assert read == set(p["pso"])
    assert opts.swarm.patience is None and opts.random_count == p["baselines"]["random_layouts"]
    with pytest.raises(KeyError, match="vmax"):
        SwarmOptions.from_config({k: v for k, v in p["pso"].items() if k != "vmax"})
    a, b = case_seeds(cfg["seed"], 12, 0.1)
    assert a.spawn_key != b.spawn_key or a.entropy != b.entropy
    assert case_seeds(cfg["seed"], 12, 0.1)[0].generate_state(4).tolist() == (
        a.generate_state(4).tolist()
    )


def test_case_weight_reads_the_workflow_case_names():
    """The case jobs recover w_nu from their output names, which the workflow writes with
    ``f"{w:g}"``: the round trip gives the configured weight back."""
    from stochgram.models.wing.placement.sweep import case_weight

    for w in (0.0, 0.1, 5.0e8, 1e-5):
        assert case_weight(f"results/placement/train/r12_w{w:g}.json") == w


def test_patch_sensors_read_the_mean_over_the_patch_with_the_same_bits_compiled(rng):
    """A patch sensor's stimulus is the mean of the bilinear interpolant over its square
    (checked against a 201 x 201 midpoint rule of the point readings, 1e-5: the rule's
    error on a piecewise-bilinear field with 8 x 4 cells is below 1e-6 of its range); its
    Gramians equal gramian_from_differences of its float64 differences to float32
    round-off, the compiled loop and NumPy give the same bits, and every candidate's patch
    lies on the wing."""
    from dataclasses import replace

    from stochgram.gramian import gramian_from_differences

    q = synthetic([(3, 2), (6, 1)])
    half = 0.02 * rng.standard_normal(q.half.shape)
    center = 0.5 + 0.3 * rng.standard_normal(q.half.shape)
    point = PlacementProblem(q.xs, q.ys, center, half, c=10.0, d=0.5, eps=0.01, dt=0.01)
    p = replace(point, sensor_size=1.5)
    lb, ub = p.bounds
    np.testing.assert_allclose(lb, [0.75, 0.75])
    np.testing.assert_allclose(ub, [7.25, 3.25])
    nodes = p.nodes()
    # the grid lines clamped into the box: 1..7 and its edges 0.75, 7.25 in x; 1..3 and
    # 0.75, 3.25 in y
    assert nodes.shape[0] == 9 * 5 and np.all(nodes >= lb) and np.all(nodes <= ub)
    assert {0.75, 7.25} <= set(nodes[:, 0]) and {0.75, 3.25} <= set(nodes[:, 1])
    pts = lb + rng.random((6, 2)) * (ub - lb)
    u = (np.arange(201) + 0.5) / 201 - 0.5  # midpoints over [-1/2, 1/2]
    for pt, h in zip(pts, p.stimulus(pts)[1], strict=True):
        grid = pt + 1.5 * np.stack(np.meshgrid(u, u), -1).reshape(-1, 2)
        mean = point.stimulus(grid)[1].astype(float).mean(axis=0)
        np.testing.assert_allclose(h, mean, atol=1e-5 * np.abs(half).max())
    W = p.point_gramians(pts, compiled=True)
    np.testing.assert_array_equal(W, p.point_gramians(pts, compiled=False))
    T = p.center.shape[-1]
    ref = gramian_from_differences(p.differences(pts)[..., None], np.full(T, p.dt), p.eps)
    assert np.max(np.abs(W - ref) / np.abs(ref).max(axis=(-1, -2), keepdims=True)) < 1e-5
    assert p.node_differences().shape[0] == nodes.shape[0]


@pytest.mark.parametrize("size", [-1e-3, 4.0, np.nan])
def test_a_sensor_size_below_zero_or_not_below_the_chord_is_refused(size):
    q = synthetic([(3, 2)])
    with pytest.raises(ValueError, match="sensor_size"):
        PlacementProblem(q.xs, q.ys, q.center, q.half, 10.0, 0.5, 0.01, 0.01, sensor_size=size)


def test_a_penalty_below_the_feasible_costs_is_refused_not_returned():
    """The paper's finite sigma: where it is below every feasible cost the swarm prefers
    layouts that violate the spacing (0.4 returned them for w_nu = 0.1 from r = 3 on). The
    sweep refuses such a result, naming the key; the default infinite penalty finds a
    feasible layout on the same problem."""
    from dataclasses import replace as dc_replace

    p = synthetic([(1, 3), (7, 1)])
    opts = CaseOptions(
        SwarmOptions(particles=20, iterations=30),
        runs=1,
        seed_with_grid=True,
        seed_with_random=False,
        refine_maxiter=20,
        random_count=50,
    )
    seeds = dict(seed=np.random.SeedSequence(3), random_seed=np.random.SeedSequence(4))
    feasible = run_case(p, 3, **seeds, options=opts)
    assert min_distance(np.asarray(feasible["positions"])[None])[0] >= p.d_allowed
    low = dc_replace(p, penalty=1e-3 * feasible["baselines"]["greedy"]["cost"])
    with pytest.raises(ValueError, match="placement.penalty"):
        run_case(low, 3, **seeds, options=opts)
