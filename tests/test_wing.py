"""Verification of the wing model: FE frequencies, rotational stiffening, membrane strain,
symmetry, the reduced model against the full-order one, and the ensemble's bookkeeping."""

from dataclasses import replace

import numpy as np
import pytest

from stochgram.encoder import p_fire
from stochgram.geometry import mirror_nodes
from stochgram.models.wing import verify
from stochgram.models.wing.fe import PlateParams, build_plate, membrane_fields, span_coordinates
from stochgram.models.wing.full_order import compare_full_order, full_order_ensemble
from stochgram.models.wing.maps import merge_ensembles, xi_from_dataset
from stochgram.models.wing.model import WingModel, build_wing_model
from stochgram.models.wing.setup import chunk_range, model_params, setup_from_config
from stochgram.models.wing.simulate import node_gramians, output_matrix
from stochgram.models.wing.study import (
    ensemble_dataset,
    nominal_dataset,
    nominal_from_dataset,
    prepare,
)

CFG = {
    "plate": dict(
        span=0.05,
        chord=0.025,
        thickness=12.7e-6,
        youngs_modulus=0.3e9,
        poisson=0.35,
        density=1180.0,
        alpha=500.0,
        beta=0.0,
    ),
    "mesh": "graded",
    "meshes": {
        "paper": dict(
            elements_span=50, elements_chord=25, root_refinement=0, root_zone=0, edge_zone=0
        ),
        "graded": dict(
            elements_span=50, elements_chord=25, root_refinement=3, root_zone=5, edge_zone=2
        ),
    },
    "basis": dict(
        modes_per_level=40,
        tension_fractions=[0.0, 0.01, 0.03, 0.1, 0.3, 1.0],
        static_vectors=True,
        krylov_order=1,
    ),
    "strain": "total",
    "kinematics": dict(
        amplitude=np.pi / 6,
        f1=25.0,
        f2=50.0,
        harmonic_ratio=0.2,
        omega=0.02,
        ramp_start=0.04,
        ramp_end=0.08,
    ),
    "simulation": dict(
        dt=5e-4,
        substeps=2,
        t_end=0.2,
        t0=0.16,
        t1=0.04,
        eps=0.01,
        Q=[[1.0, 0.0], [0.0, 1e-4]],
        Q_units="rate",
        noise="independent",
        noise_start="perturbation",
        builds=4,
        chunks=2,
    ),
    "encoder": dict(a=0.005, b=0.004, omega_sta=1000.0, c=10.0, d=0.5, N=0.04, C_xi="auto"),
}


def small_cfg(**kin):
    """A 20 x 10 mesh with a small basis (seconds to build)."""
    cfg = {k: dict(v) if isinstance(v, dict) else v for k, v in CFG.items()}
    cfg["meshes"] = {
        "small": dict(
            elements_span=20, elements_chord=10, root_refinement=0, root_zone=0, edge_zone=0
        )
    }
    cfg["mesh"] = "small"
    cfg["basis"] = dict(cfg["basis"], modes_per_level=10, tension_fractions=[0.0, 0.1, 1.0])
    cfg["kinematics"] = dict(cfg["kinematics"], **kin)
    return cfg


@pytest.fixture(scope="module")
def small():
    s = setup_from_config(small_cfg())
    model = build_wing_model(s.plate, s.basis)
    return s, model, nominal_from_dataset(nominal_dataset(model, s))


@pytest.mark.parametrize("mesh", ["paper", "graded"])
def test_natural_frequencies_match_the_reference_and_converge_with_the_mesh(mesh):
    """lambda_i = omega_i L^2 sqrt(rho h / D) within 1 % of the converged Ritz values, and
    within 0.5 % of a mesh twice as fine (the BFS element converges at O(h^4) here); the
    root grading must not spoil either."""
    plate, _ = model_params(CFG, mesh)
    f = verify.frequencies(plate)
    assert np.max(np.abs(f["rel_error"])) < 0.01, f
    assert np.max(np.abs(f["mesh_change"])) < 0.005, f


@pytest.mark.parametrize("mesh", ["paper", "graded"])
def test_southwell_coefficient_of_mode_1(mesh):
    """Steady spin about the root chord axis: tension part K1 within 2 % of 1.193."""
    s = verify.southwell(model_params(CFG, mesh)[0])
    assert abs(s["rel_error"]) < 0.02, s


def test_graded_mesh_keeps_the_uniform_nodes():
    xs = span_coordinates(0.05, 50, 3, 5)
    uniform = np.linspace(-0.05, 0, 51)
    assert np.all(np.min(np.abs(xs[:, None] - uniform[None]), axis=0) < 1e-15)
    sizes = np.diff(xs) * 1e3  # mm, from the tip to the root
    np.testing.assert_allclose(sizes[-14:], [1.0] + [0.5] * 9 + [0.25, 0.125, 0.0625, 0.0625])


def test_membrane_strain_under_a_uniform_spanwise_load_matches_the_bar_solution():
    """Body force b per unit rho h towards the tip, root clamped, other edges free: away from
    the root the plate is a bar, N_xx = rho h b (x + L), eps_xx = rho b (x + L) / E (a
    linear N_xx satisfies compatibility, so with free lateral edges N_yy = N_xy = 0 exactly).
    The clamped root's end effect decays over about a chord (Saint-Venant); 35 mm from the
    root it is below 0.3 % (measured; 0.8 % at 30 mm), so 0.5 % is the tolerance there."""
    p = PlateParams(0.05, 0.025, 12.7e-6, 0.3e9, 0.35, 1180.0, 500.0, 0.0, 40, 10)
    plate = build_plate(p)
    _, eps = membrane_fields(plate, {"uniform": lambda x: (-1.0 + 0 * x[0], 0 * x[0])})
    x = plate.mesh.p[0]
    exact = p.density * (x + p.span) / p.youngs_modulus
    far = x < -0.035
    assert np.abs(eps[far, 0] - exact[far]).max() < 5e-3 * np.abs(exact[far]).max()


def test_output_matrix_holds_the_membrane_part_only_for_total_strain(small):
    _, model, _ = small
    total, bending = output_matrix(model, "total"), output_matrix(model, "bending")
    np.testing.assert_array_equal(total[:, : model.dim], bending[:, : model.dim])
    assert not np.any(bending[:, model.dim :])
    np.testing.assert_array_equal(total[:, model.dim :], model.membrane_strain)
    with pytest.raises(ValueError, match="strain"):
        output_matrix(model, "membrane")


def nominal_strain(s, model):
    wing, sim = prepare(model, s)
    _, q, _ = wing.run(np.zeros((1, wing.size)), 0, sim.index(sim.t_end), sim)
    return q[0] @ output_matrix(model, s.strain).T


def test_strain_is_symmetric_without_rotation_and_antisymmetric_part_is_linear_in_omega(small):
    """Total strain (bending + membrane). The basis is split by parity and the membrane
    fields of s1, s2 are symmetric, so omega = 0 leaves only round-off (eigen-solver
    tolerance amplified by the second derivatives of the strain, ~1e-9 relative)."""
    _, model, _ = small
    mir = mirror_nodes(model.x, model.y)
    parts = {}
    for om in (0.0, 0.02, 0.04):
        e = nominal_strain(setup_from_config(small_cfg(omega=om)), model)
        parts[om] = (0.5 * (e - e[:, mir]), 0.5 * (e + e[:, mir]))
    anti0, sym0 = parts[0.0]
    assert np.linalg.norm(anti0) < 1e-8 * np.linalg.norm(sym0)
    a1, a2 = np.linalg.norm(parts[0.02][0]), np.linalg.norm(parts[0.04][0])
    assert a1 > 100 * np.linalg.norm(anti0)
    assert a2 / a1 == pytest.approx(2.0, rel=1e-3)  # odd in omega: 2 + O(omega^2)


def short_window_cfg():
    """The small mesh with a basis that resolves it, and the window moved early in the run."""
    cfg = small_cfg()
    cfg["basis"] = dict(cfg["basis"], modes_per_level=120, krylov_order=1)
    cfg["simulation"] = dict(cfg["simulation"], t0=0.1, t1=0.04, t_end=0.14)
    return cfg


def test_reduced_model_matches_the_full_order_model_on_a_short_window():
    """Reduced (RK4 on the Ritz basis) against full order (BDF2 on every DOF), same noise.

    On this 20 x 10 mesh a basis of about a third of the 880 DOFs reproduces the full
    model. Tolerances: the issue's targets for the workflow's mesh, 2 % at the median and
    10 % at the 95th percentile of the per-node Gramian differences, and 5e-3 for the
    stimulus (scale 1). The reference's own time error at 8 BDF2 steps per dt, measured
    against 16 on this case, is 0.5 % at the median and 3 % at the 95th percentile."""
    s = setup_from_config(short_window_cfg())
    model = build_wing_model(s.plate, s.basis)
    nom = nominal_from_dataset(nominal_dataset(model, s))
    seed = np.random.SeedSequence(3)
    ens = ensemble_dataset(model, s, nom, builds=1, seed=seed)
    det = ensemble_dataset(model, s, nom, builds=1, stochastic=False)
    full = full_order_ensemble(s, nom, builds=1, seed=seed, substeps=8)
    W = np.concatenate([det["W"].values, ens["W"].values])
    report = compare_full_order(full, W, nom.xi, model.x)
    assert report["stimulus_max_abs_diff"] < 5e-3, report
    for part in (report, report["deterministic"]):
        assert part["gramian_rel_diff_median"] < 0.02, report
        assert part["gramian_rel_diff_p95"] < 0.10, report
    # the full order differs from a poor reduced basis: the check can fail
    s_poor = replace(s, basis=replace(s.basis, modes_per_level=10, krylov_order=0))
    poor = build_wing_model(s_poor.plate, s_poor.basis)
    nom_poor = nominal_from_dataset(nominal_dataset(poor, s_poor))
    det_poor = ensemble_dataset(poor, s_poor, nom_poor, builds=1, stochastic=False)["W"].values
    assert (
        compare_full_order(full, np.concatenate([det_poor, W[1:]]), nom.xi, model.x)[
            "deterministic"
        ]["gramian_rel_diff_median"]
        > 0.05
    )


def test_full_order_time_stepping_converges_at_second_order():
    """BDF2: halving h divides the error of the nominal stimulus by about 4 (the trapezoidal
    rule, by comparison, converges at first order here: the tensioned plate is stiff)."""
    from stochgram.encoder import project, sta_taps
    from stochgram.models.wing.full_order import FullOrderWing

    s = setup_from_config(short_window_cfg())
    sim, enc = s.simulation, s.encoder
    taps = sta_taps(sim.dt, enc.a, enc.b, enc.omega_sta, enc.N)
    xi = {}
    for n in (2, 4, 8):
        wing = FullOrderWing(s, n)
        _, strain, _ = wing.run(wing.rest(1), sim.index(0.04), sim.index(0.1), sim.dt)
        xi[n] = project(strain[0], taps, sim.dt, 1.0, axis=0)
    e1, e2 = np.abs(xi[2] - xi[8]).max(), np.abs(xi[4] - xi[8]).max()
    # e(h) - e(h/4) over e(h/2) - e(h/4) is (1 - 1/16) / (1/4 - 1/16) = 5 at second order
    assert 3.5 < e1 / e2 < 6.5, (e1, e2)


def test_full_order_extrapolated_guess_saves_iterations_and_not_accuracy():
    """CG from w extrapolated along the BDF2 history reaches the same strain (to 1e-6 of its
    largest value: the solves stop at rtol 1e-12 of |w|, and the strain differentiates w
    twice) in fewer iterations than CG from the last step's w."""
    from stochgram.models.wing.full_order import FullOrderWing

    s = setup_from_config(short_window_cfg())
    sim = s.simulation
    strain, iterations = {}, {}
    for extrapolate in (True, False):
        wing = FullOrderWing(s, 4, extrapolate=extrapolate)
        _, strain[extrapolate], _ = wing.run(
            wing.rest(1), sim.index(0.04), sim.index(0.07), sim.dt
        )
        iterations[extrapolate] = sum(wing.iterations)
    scale = np.abs(strain[False]).max()
    assert np.abs(strain[True] - strain[False]).max() < 1e-6 * scale
    assert iterations[True] < 0.9 * iterations[False], iterations


def test_model_dataset_round_trip(small):
    _, model, _ = small
    back = WingModel.from_dataset(model.to_dataset())
    assert back.plate == model.plate and back.basis == model.basis
    np.testing.assert_array_equal(back.geometric, model.geometric)
    np.testing.assert_array_equal(back.strain_shapes, model.strain_shapes)
    np.testing.assert_array_equal(back.membrane_strain, model.membrane_strain)


def test_ensemble_chunks_compose_and_float32_storage_keeps_the_gramians(small):
    s, model, nom = small
    whole = ensemble_dataset(model, s, nom, builds=4, seed=5)
    parts = [
        ensemble_dataset(model, s, nom, builds=c, first_build=f, seed=5)
        for f, c in (chunk_range(4, 2, 0), chunk_range(4, 2, 1))
    ]
    merged = merge_ensembles(parts[::-1])
    np.testing.assert_array_equal(merged["build"].values, [0, 1, 2, 3])
    np.testing.assert_allclose(merged["W"].values, whole["W"].values, rtol=1e-10, atol=0)
    in_order = merge_ensembles(parts)  # already sorted: no reordering copy, same dataset
    for v in merged.data_vars:
        np.testing.assert_array_equal(in_order[v].values, merged[v].values)
    for v in ("xi_center", "xi_halfdiff"):  # the builds do not depend on the chunking
        np.testing.assert_array_equal(merged[v].values, whole[v].values)
    W = whole["W"].values
    assert W.shape == (4, model.x.size, 2, 2)
    np.testing.assert_allclose(W, W.transpose(0, 1, 3, 2))
    assert np.all(np.linalg.eigvalsh(W)[..., 0] >= -1e-12 * np.abs(W).max())
    P = p_fire(xi_from_dataset(whole), s.encoder.c, s.encoder.d)
    np.testing.assert_allclose(
        node_gramians(P, s.simulation.eps, s.simulation.dt),
        W,
        rtol=1e-3,
        atol=1e-6 * np.abs(W).max(),
    )


def test_deterministic_builds_are_identical_and_noise_makes_them_differ(small):
    s, model, nom = small
    det = ensemble_dataset(model, s, nom, builds=1, stochastic=False)
    st = ensemble_dataset(model, s, nom, builds=2, seed=1)
    assert det.sizes["build"] == 1
    assert not np.allclose(st["W"].values[0], st["W"].values[1])


def test_noise_from_time_zero_runs(small):
    s, model, nom = small
    s2 = replace(s, simulation=replace(s.simulation, noise_start="zero"))
    ds = ensemble_dataset(model, s2, nom, builds=1, seed=2)
    assert np.all(np.isfinite(ds["W"].values))


def test_bad_parameters_are_rejected(small):
    with pytest.raises(ValueError, match="Poisson"):
        PlateParams(0.05, 0.025, 1e-5, 1e9, 0.6, 1000.0, 0.0, 0.0, 4, 2)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], t0=0.03)
    with pytest.raises(ValueError, match="filter length N"):
        setup_from_config(cfg)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], chunks=9)
    with pytest.raises(ValueError, match="chunks"):
        setup_from_config(cfg)
    cfg = small_cfg()
    cfg["mesh"] = "fine"
    with pytest.raises(ValueError, match="unknown mesh 'fine'"):
        setup_from_config(cfg)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], Q=[[1.0, 2.0], [2.0, 1.0]])
    s = setup_from_config(cfg)
    _, model, nom = small
    with pytest.raises(ValueError, match="positive semi-definite"):
        ensemble_dataset(model, s, nom, builds=1)


def test_common_noise_removes_the_floor_and_per_step_reading_scales_q(small):
    """Independent noise on the wing: the floor dominates both diagonals (the issue measured
    ~70x); common noise keeps the Gramian near the noise-free one. The per-step reading of
    Q is the rate Q / dt."""
    s, model, nom = small
    det = ensemble_dataset(model, s, nom, builds=1, stochastic=False)["W"].values[0]
    indep = ensemble_dataset(model, s, nom, builds=4, seed=2)["W"].values
    common = ensemble_dataset(model, replace(s, noise="common"), nom, builds=4, seed=2)
    diag = np.diagonal  # (..., nodes, 2, 2) -> (..., nodes, 2)
    ratio_indep = np.median(
        diag(indep, axis1=-2, axis2=-1).mean(axis=0) / diag(det, axis1=-2, axis2=-1), axis=0
    )
    ratio_common = np.median(
        diag(common["W"].values, axis1=-2, axis2=-1).mean(axis=0) / diag(det, axis1=-2, axis2=-1),
        axis=0,
    )
    assert np.all(ratio_indep > 5), ratio_indep
    assert np.all((ratio_common > 0.5) & (ratio_common < 2)), ratio_common
    assert common.attrs["noise"] == "common"
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], Q_units="per_step")
    np.testing.assert_allclose(setup_from_config(cfg).Q, s.Q / s.simulation.dt)
