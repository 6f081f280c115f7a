"""Placement for estimation on the wing: readout, information, estimators, judge seeds."""

import numpy as np
import pytest
import xarray as xr

from stochgram.fisher import gaussian_information
from stochgram.gramian import gramian_from_differences
from stochgram.models.wing import encoder
from stochgram.models.wing.design import (
    EstimationProblem,
    design_layouts,
    random_population,
    stimulus_model,
)
from stochgram.models.wing.judge import (
    _gauss_newton,
    error_stats,
    estimate,
    noise_free_error,
    paired_ratio,
)
from stochgram.models.wing.readout import JUDGE_LABEL, Readout
from stochgram.noise_sources import noise_streams
from stochgram.seeds import job_seed

DT, EPS, C, D = 1e-3, 0.01, 10.0, 0.5


def synthetic_runs(rng, T=60, realisations=400, delta=(0.3, 0.2), nonlinear=0.0):
    """Runs of a 6 x 4 node grid whose 3 output coordinates map linearly to the nodes; the
    stimulus is exactly linear in delta (plus ``nonlinear`` delta_0^2 in coordinate 0),
    the truth has no process noise."""
    xs, ys = np.linspace(-0.005, 0.0, 6), np.linspace(-0.0015, 0.0015, 4)
    X, Y = np.meshgrid(xs, ys)
    matrix = rng.uniform(0.2, 1.0, (X.size, 3))
    t = np.arange(T) * DT
    nominal = np.stack([0.4 + 0.1 * np.sin(90 * t), 0.1 * np.cos(70 * t), 0.05 + 0 * t], -1)
    G = np.stack(
        [np.stack([np.sin(40 * t), 0.5 * t, 0 * t], -1), np.stack([0 * t, np.cos(55 * t), t], -1)]
    )  # (2, T, 3): d coordinates / d delta
    delta = np.asarray(delta)

    def run(offset):
        u = nominal + np.einsum("i,itc->tc", offset, G)
        u[:, 0] += nonlinear * offset[0] ** 2
        return u

    shifted = run(delta)
    step = np.array([2.0, 0.2])
    offsets = ([step[0], 0], [-step[0], 0], [0, step[1]], [0, -step[1]], step)
    stencil = [run(np.array(o, dtype=float)) for o in offsets]
    truth = np.broadcast_to(shifted, (realisations, T, 3))
    ds = xr.Dataset(
        {
            "nominal": (("time", "coord"), nominal),
            "plus": (("state", "time", "coord"), nominal + EPS * G),
            "minus": (("state", "time", "coord"), nominal - EPS * G),
            "shifted": (("time", "coord"), shifted),
            "curvature": (("stencil", "time", "coord"), np.array(stencil)),
            "truth": (("realisation", "time", "coord"), truth.astype(np.float32)),
            "output_matrix": (("node", "coord"), matrix),
            "x": (("node",), X.ravel()),
            "y": (("node",), Y.ravel()),
        },
        attrs={
            "dt": DT,
            "eps": EPS,
            "encoder_c": C,
            "encoder_d": D,
            "delta": list(delta),
            "model_range": [2.0, 0.2],
        },
    )
    ds.attrs["t0"] = 0.0
    return ds


@pytest.fixture
def problem(rng):
    runs = synthetic_runs(rng)
    return EstimationProblem(runs, Readout.from_dataset(runs, 1e-3), spike_bin=2 * DT), runs


def test_gaussian_information_is_the_deterministic_gramian_over_sigma2_dt(problem):
    """F per unit sigma_y^-2 of each candidate equals the Gramian of its +/- eps output
    differences (stochgram.gramian) over dt (stochgram.fisher.gaussian_information), to
    round-off, at every horizon (prefix sums)."""
    p, runs = problem
    pos = p.candidates
    F = p.candidate_information(pos, "probability", [0.02, 0.059])
    rows = p.readout.rows(pos).T
    Dp = encoder.p_fire(runs["plus"].values @ rows, C, D) - encoder.p_fire(
        runs["minus"].values @ rows, C, D
    )  # (2, T, p)
    for h, n in ((0, 21), (1, 60)):
        Dh = np.moveaxis(Dp[:, :n], -1, 0)[:, None, ..., None]  # (p, 1, 2, T, 1)
        W = gramian_from_differences(Dh, np.full(n, DT), EPS)[:, 0]
        Wx = xr.DataArray(W[None], dims=("build", "output", "row", "col"), attrs={"dt": DT})
        np.testing.assert_allclose(F[:, h], gaussian_information(Wx, 1.0).values[0], rtol=1e-12)


def test_a_patch_readout_is_the_patch_mean_of_the_nodal_stimulus(problem, rng):
    """Readout.rows is the patch_weights mean of the nodal rows (the stimulus is linear)."""
    from stochgram.geometry import interpolate_nodes

    p, runs = problem
    u = rng.standard_normal((5, 3))
    pos = p.candidates[:4] + 1e-4
    nodal = u @ runs["output_matrix"].values.T  # (5, nodes)
    x, y = runs["x"].values, runs["y"].values
    np.testing.assert_allclose(
        p.readout.stimulus(u, pos), interpolate_nodes(x, y, nodal, pos, 1e-3), rtol=1e-12
    )


def test_ml_is_unbiased_and_attains_the_cramer_rao_bound_without_process_noise(rng):
    """With data from the model itself (linear stimulus, no process noise), a delta small
    enough for the information at the nominal to be that at the truth, and small
    measurement noise, the ML estimate is unbiased within 3 standard errors and its MSE is
    the CRB sigma^2 [F^-1]_ii within 20 % (400 realisations: the MSE's own relative SE is
    about 7 %); the noise-free errors vanish."""
    runs = synthetic_runs(rng, delta=(0.002, 0.001))
    p = EstimationProblem(runs, Readout.from_dataset(runs, 1e-3), spike_bin=2 * DT)
    pos = p.candidates[[0, 3, 6]]
    sigma = 2e-4
    est = estimate(p, p_truth(p), pos, "probability", 0.059, np.random.default_rng(1), sigma)
    s = error_stats(est["ml"], p.delta)
    F = p.candidate_information(pos, "probability", [0.059])[:, 0].sum(axis=0) / sigma**2
    crb = np.diag(np.linalg.inv(F))
    for i, name in enumerate(("phidot", "omega")):
        assert abs(s[f"bias_{name}"]) < 3 * s[f"bias_{name}_se"]
        assert s[f"mse_{name}"] == pytest.approx(crb[i], rel=0.2)
    np.testing.assert_allclose(noise_free_error(p, pos, 0.059)["ml"], 0.0, atol=1e-9)


def test_each_gauss_newton_estimate_is_its_realisation_fitted_alone(rng):
    """Realisations of small and of large measurement noise converge after different
    numbers of steps; each stops at its own convergence, so the batch's estimates equal
    the realisations fitted one by one (the batch does not couple them)."""
    runs = synthetic_runs(rng, nonlinear=0.5)
    p = EstimationProblem(runs, Readout.from_dataset(runs, 1e-3), spike_bin=2 * DT)
    xi0, G, H = p.model(p.candidates[[0, 3, 6]])
    model = lambda th: stimulus_model(xi0, G, H, th)  # noqa: E731
    truth = np.tile([0.3, 0.2], (8, 1))
    sigma = np.where(np.arange(8) % 2 == 0, 1e-4, 0.05)[:, None, None]
    clean = encoder.p_fire(model(truth)[0], p.c, p.d)
    y = clean + sigma * rng.standard_normal(clean.shape)
    start = np.zeros((8, 2))
    batch = _gauss_newton(y, model, p.c, p.d, start)
    alone = np.vstack(
        [_gauss_newton(y[i : i + 1], model, p.c, p.d, start[i : i + 1]) for i in range(8)]
    )
    np.testing.assert_allclose(batch, alone, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(batch[0::2], truth[0::2], atol=0.01)  # the small-noise ones


@pytest.mark.parametrize("nonlinear", [0.0, 0.5])
def test_least_squares_on_the_linear_sensitivity_is_biased_where_ml_is_not(rng, nonlinear):
    """delta = (0.3, 0.2) moves c xi by O(1): the sigmoid's curvature (and a stimulus
    quadratic in delta) bias least squares on the nominal sensitivity by more than 1 % of
    delta, while ML on the second-order model recovers delta from noise-free data to 1e-8
    (the model is exact for a quadratic stimulus); the model's stated error is 0 then."""
    runs = synthetic_runs(rng, nonlinear=nonlinear)
    p = EstimationProblem(runs, Readout.from_dataset(runs, 1e-3), spike_bin=2 * DT)
    err = noise_free_error(p, p.candidates[[0, 3, 6]], 0.059)
    np.testing.assert_allclose(err["ml"], 0.0, atol=1e-8)
    assert np.max(np.abs(err["ls"]) / p.delta) > 0.01
    lin = p.linearity(p.candidates)
    assert lin["quadratic"] < 1e-10 and (lin["linear"] > 1e-3) == (nonlinear > 0)


def p_truth(p):
    """The truth's coordinates of the fixture (no process noise)."""
    return np.broadcast_to(p.shifted, (400, *p.shifted.shape))


def test_spike_ml_is_unbiased_within_its_monte_carlo_error(problem):
    p, _ = problem
    pos = p.candidates[[0, 2, 5, 7]]
    est = estimate(p, p_truth(p), pos, "spikes", 0.059, np.random.default_rng(2))["ml"]
    s = error_stats(est, p.delta)
    for name in ("phidot", "omega"):
        assert abs(s[f"bias_{name}"]) < 3.5 * s[f"bias_{name}_se"]


def test_bad_inputs_are_refused_by_name(problem):
    p, runs = problem
    pos = p.candidates[:2]
    with pytest.raises(ValueError, match="horizon"):
        p.horizon_samples(1.0)
    with pytest.raises(ValueError, match="sigma_y"):
        estimate(p, p_truth(p), pos, "probability", 0.02, np.random.default_rng(0), 0.0)
    with pytest.raises(ValueError, match="output model"):
        p.candidate_information(pos, "voltage", [0.02])
    with pytest.raises(ValueError, match="spike_bin"):
        EstimationProblem(runs, p.readout, spike_bin=1.5 * DT)


def test_designs_keep_the_spacing_and_the_a_design_is_certified(problem):
    p, _ = problem
    F = p.candidate_information(p.candidates, "probability", [0.059])[:, 0]
    out = design_layouts(F, p.candidates, [1, 2], {"A": "trace_inv"}, 1e-3, certify=("A",))
    for d in out:
        pos = np.asarray(d["positions"])
        assert d["bound"] <= d["cost"] * (1 + 1e-9)
        if d["r"] > 1:
            assert np.linalg.norm(pos[0] - pos[1]) >= 1e-3 * (1 - 1e-9)


def test_random_populations_are_feasible_and_the_root_biased_one_sits_near_the_root(rng):
    bounds = (np.array([-0.05, -0.012]), np.array([-0.0005, 0.012]))
    u = random_population(5, 200, bounds, 1e-3, rng)
    b = random_population(5, 200, bounds, 1e-3, rng, root_scale=0.005)
    for L in (u, b):
        assert L.shape == (200, 5, 2)
        assert np.all(L >= bounds[0]) and np.all(L <= bounds[1])
    assert np.median(b[..., 0]) > np.median(u[..., 0]) + 0.01  # m: much closer to x = 0


def test_paired_ratio_and_its_standard_error(rng):
    b = rng.exponential(1.0, 4000)
    a = 0.5 * b + 0.01 * rng.standard_normal(4000)
    q, se = paired_ratio(a, b)
    assert q == pytest.approx(0.5, abs=4 * se) and se < 0.002


def test_the_judge_shares_no_stream_with_the_training_or_test_ensembles():
    """The held-out realisations come from their own seed label: none of their streams'
    first draws equals one of the ensembles' (training "wing", test "wing-test")."""
    first = {}
    for label in (JUDGE_LABEL, ("wing",), ("wing-test",)):
        streams = noise_streams(job_seed(20240601, *label), 100)
        first[label] = {float(g.random()) for g in streams}
    judge = first[JUDGE_LABEL]
    assert not judge & first[("wing",)] and not judge & first[("wing-test",)]


def test_process_aware_information_is_the_woodbury_form_and_the_greedy_keeps_spacing(rng):
    """F_P from the additive parts equals H^T (sigma^2 I + U U^T)^-1 H formed densely; with
    process noise it is below the measurement-only information; the greedy layouts are
    nested and keep the spacing."""
    from stochgram.models.wing.design import process_greedy, process_information

    runs = synthetic_runs(rng)
    runs["process"] = (
        ("process_build", "time", "coord"),
        runs["nominal"].values + 0.05 * rng.standard_normal((8, *runs["nominal"].shape)),
    )
    p = EstimationProblem(runs, Readout.from_dataset(runs, 1e-3), spike_bin=DT)
    pos = p.candidates[[0, 3, 6]]
    a, b, c = p.process_statistics(pos, 0.059)
    sigma = 0.01
    F = process_information(a.sum(0), b.sum(0), c.sum(0), sigma)
    _, g = p.output_sensitivity(pos)
    H = np.moveaxis(g, 0, -1).reshape(-1, 2)  # (T r, 2), time-major
    P = encoder.p_fire(p.process @ p.readout.rows(pos).T, C, D)  # (K, T, r)
    U = ((P - P.mean(0)) / np.sqrt(P.shape[0] - 1)).reshape(P.shape[0], -1).T
    dense = H.T @ np.linalg.solve(sigma**2 * np.eye(H.shape[0]) + U @ U.T, H)
    np.testing.assert_allclose(F, dense, rtol=1e-9)
    assert np.all(np.linalg.eigvalsh(a.sum(0) / sigma**2 - F) >= -1e-9 * np.abs(F).max())
    out = process_greedy(p.process_statistics(p.candidates, 0.059), p.candidates, 3, sigma, 1e-3)
    assert [d["r"] for d in out] == [1, 2, 3]
    assert out[2]["nodes"][:2] == out[1]["nodes"]
    pts = np.asarray(out[2]["positions"])
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1)[np.triu_indices(3, 1)]
    assert np.all(d >= 1e-3 * (1 - 1e-9))
