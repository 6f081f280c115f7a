"""Verification of the wing model: FE frequencies, rotational stiffening, membrane strain,
symmetry, the reduced model against the full-order one, and the ensemble's bookkeeping."""

from dataclasses import replace

import numpy as np
import pytest
from skfem import LinearForm, asm

from stochgram.geometry import mirror_nodes
from stochgram.models.wing import verify
from stochgram.models.wing.encoder import p_fire
from stochgram.models.wing.fe import (
    PlateParams,
    build_plate,
    span_coordinates,
    youngs_modulus_field,
)
from stochgram.models.wing.full_order import compare_full_order, full_order_ensemble
from stochgram.models.wing.kinematics import frame_rates, load_scalars
from stochgram.models.wing.maps import merge_ensembles, xi_from_dataset
from stochgram.models.wing.membrane import DeflectionMembrane, membrane_fields
from stochgram.models.wing.model import WingModel, build_wing_model
from stochgram.models.wing.readout import estimation_runs
from stochgram.models.wing.setup import chunk_range, model_params, setup_from_config
from stochgram.models.wing.simulate import (
    Runs,
    histories,
    histories_batch,
    node_gramians,
    output_matrix,
)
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
    "loads": "first_order",
    "nonlinear": "linear",  # the tests of linear theory; second order: test_wing_second_order
    "second_order": {"pod_modes": 6, "stress_tolerance": 1e-4},
    "stiffness": "uniform",
    "stiffness_gradient": {"orders": 2.0, "chord_share": 0.5},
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
    model = build_wing_model(s.plate, s.basis, s.loads)
    return s, model, nominal_from_dataset(nominal_dataset(model, s))


@pytest.mark.parametrize("mesh", ["paper", "graded"])
def test_natural_frequencies_match_the_reference_and_converge_with_the_mesh(mesh):
    """lambda_i = omega_i L^2 sqrt(rho h / D) within 1 % of the converged Ritz values, and
    within 0.5 % of a mesh twice as fine (the BFS element converges at O(h^4) here); the
    root grading must not spoil either."""
    plate, _, _ = model_params(CFG, mesh)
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
    membrane = np.hstack([model.membrane_strain, model.deflection_strain])
    np.testing.assert_array_equal(total[:, model.dim :], membrane)
    assert model.deflection_strain.shape == (model.x.size, 2 * model.dim)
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


def reduced_against_full_order(s, substeps: int):
    """The reduced model of setup s and its full order on the same noise (one noisy build
    and the noise-free one): (model, nominal, full-order results, reduced Gramians, report
    of :func:`compare_full_order`)."""
    model = build_wing_model(s.plate, s.basis, s.loads)
    nom = nominal_from_dataset(nominal_dataset(model, s))
    seed = np.random.SeedSequence(3)
    ens = ensemble_dataset(model, s, nom, builds=1, seed=seed)
    det = ensemble_dataset(model, s, nom, builds=1, stochastic=False)
    full = full_order_ensemble(s, nom, builds=1, seed=seed, substeps=substeps)
    W = np.concatenate([det["W"].values, ens["W"].values])
    return model, nom, full, W, compare_full_order(full, W, nom.xi, model.x)


def test_reduced_model_matches_the_full_order_model_on_a_short_window():
    """Reduced (RK4 on the Ritz basis) against full order (BDF2 on every DOF), same noise.

    On this 20 x 10 mesh a basis of about a third of the 880 DOFs reproduces the full
    model. Tolerances: the issue's targets for the workflow's mesh, 2 % at the median and
    10 % at the 95th percentile of the per-node Gramian differences, and 5e-3 for the
    stimulus (scale 1). The reference's own time error at 8 BDF2 steps per dt, measured
    against 16 on this case, is 0.5 % at the median and 3 % at the 95th percentile."""
    s = setup_from_config(short_window_cfg())
    model, nom, full, W, report = reduced_against_full_order(s, substeps=8)
    assert report["stimulus_max_abs_diff"] < 5e-3, report
    for part in (report, report["deterministic"]):
        assert part["gramian_rel_diff_median"] < 0.02, report
        assert part["gramian_rel_diff_p95"] < 0.10, report
    # the full order differs from a poor reduced basis: the check can fail
    s_poor = replace(s, basis=replace(s.basis, modes_per_level=10, krylov_order=0))
    poor = build_wing_model(s_poor.plate, s_poor.basis, s_poor.loads)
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
    from stochgram.models.wing.encoder import project, sta_taps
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


@pytest.mark.parametrize("noise_start", ["perturbation", "zero"])
def test_groups_stepped_as_one_batch_are_the_groups_alone(small, noise_start):
    """A deterministic group, a common-noise group and an independent-noise group with its
    own seed, stepped as one batch, each equal their own runs to round-off (the batch
    changes only the matrix products' blocking): the noise comes from each group's own
    streams, with noise from t0 or from t = 0."""
    s, model, nom = small
    s = replace(s, simulation=replace(s.simulation, noise_start=noise_start))
    wing, sim = prepare(model, s)
    groups = [
        Runs(np.array([[0.0, 0.0], [0.01, 0.0]])),
        Runs(np.array([[0.1, 0.01]]), Q=s.Q, builds=3, seed=5, noise="common"),
        Runs(np.zeros((2, 2)), Q=s.Q, builds=2, seed=7, first_build=1),
    ]
    together = histories_batch(wing, sim, nom, groups)
    for g, q in zip(groups, together, strict=True):
        alone = histories(
            wing,
            sim,
            nom,
            g.offsets,
            **{k: getattr(g, k) for k in ("Q", "builds", "seed", "first_build", "noise")},
        )
        assert q.shape == alone.shape
        np.testing.assert_allclose(q, alone, rtol=1e-12, atol=1e-12 * np.abs(alone).max())
    assert not np.allclose(together[2][0], together[2][1])  # the builds' noise differs


def test_estimation_runs_refuse_a_nominal_run_of_another_setup(small):
    """A nominal run whose filter history does not fit the encoder is refused by name."""
    s, model, nom = small
    short = replace(nom, before=nom.before[1:])
    with pytest.raises(ValueError, match="nominal must be the nominal run"):
        estimation_runs(
            model, s, horizon=0.01, delta=[0.1, 0.01], realisations=1, nominal=short, seed=0
        )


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


# --- first-order in-plane loads (Coriolis, Euler, centripetal of the deflection) ----------


def test_coriolis_load_of_a_translating_plate_matches_the_closed_form():
    """A plate translating at w' = V in a frame spinning at Omega about the chord axis y
    (the flapping axis): the Coriolis load is rho h k1 V = -2 rho h Omega V along the span,
    uniform. With nu = 0 the membrane is a bar (u = u(x) is exact and quadratic, so the FE
    solution is exact to round-off): N' = -b, N(-L) = 0, eps_xx = -rho k1 V (x + L) / E.
    About the span axis x the load is k3 V = 2 Omega V across the chord, uniform: the same
    membrane solution as the closed-form uniform field (0, 2 Omega V)."""
    p = PlateParams(0.05, 0.025, 12.7e-6, 0.3e9, 0.0, 1180.0, 500.0, 0.0, 20, 10)
    plate = build_plate(p)
    dm = DeflectionMembrane(plate)
    ones = np.zeros(plate.basis.N)
    ones[plate.basis.nodal_dofs[0]] = 1.0  # w = 1 everywhere (the BFS value DOFs)
    ones = ones[plate.free]
    V, Om = 0.7, 150.0
    k1 = load_scalars(*frame_rates(0.0, Om, 0.0, 0.0, 0.0))[7]
    assert k1 == -2 * Om
    eps = dm.strain(k1 * V * ones, None)
    x = plate.mesh.p[0]
    exact = -k1 * V * p.density * (x + p.span) / p.youngs_modulus
    # the clamped root holds w = 0, so the field falls to 0 in the root element; a bar's
    # N(x) is the load between the tip and x, so the nodes off the root element (whose
    # strain averages the corners of elements beside it) see the uniform load
    off = x < -1.5 * p.span / p.elements_span
    np.testing.assert_allclose(eps[off], exact[off], rtol=1e-9, atol=1e-12 * exact.max())
    k3 = load_scalars(np.array([Om, 0.0, 0.0]), np.zeros(3))[9]
    assert k3 == 2 * Om
    mem = dm.membrane
    f = dm.coupling[1] @ (k3 * V * ones)  # consistent y loads on the free membrane DOFs

    @LinearForm
    def uniform(v, w):
        return p.areal_density * k3 * V * v[1]

    closed = asm(uniform, mem.basis)[mem.free]
    away = mem.basis.doflocs[0][mem.free] < -p.span / p.elements_span - 1e-9
    np.testing.assert_allclose(
        f[away], closed[away], rtol=1e-12, atol=1e-15 * np.abs(closed).max()
    )


def test_first_order_loads_change_the_membrane_strain_only(small):
    """loads = undeformed is the model without the deflection coordinates; the deflection
    loads leave the modal dynamics alone (they enter the output only) and change the
    nominal strain by more than round-off."""
    s, model, _ = small
    s0 = replace(s, loads="undeformed")
    model0 = build_wing_model(s0.plate, s0.basis, s0.loads)
    assert model0.deflection_strain.shape == (model.x.size, 0)
    np.testing.assert_array_equal(model0.strain_shapes, model.strain_shapes)
    (wing, sim), (wing0, _) = prepare(model, s), prepare(model0, s0)
    z, q, _ = wing.run(np.zeros((1, wing.size)), 0, 200, sim)
    z0, q0, _ = wing0.run(np.zeros((1, wing0.size)), 0, 200, sim)
    np.testing.assert_array_equal(z, z0)
    np.testing.assert_array_equal(q[..., : q0.shape[-1]], q0)
    e1, e0 = q[0] @ output_matrix(model).T, q0[0] @ output_matrix(model0).T
    diff = np.abs(e1 - e0).max() / np.abs(e0).max()
    assert 1e-3 < diff < 1.0, diff


# --- graded stiffness (Weber et al. 2023) --------------------------------------------------


def test_beam_reference_matches_the_uniform_cantilever_closed_form():
    """beta_n L of a clamped-free beam: 1.8751, 4.6941, 7.8548 (roots of cos cosh = -1),
    to 1e-6 (spectral collocation on 29 nodes)."""
    L, EI, rho_a = 0.05, 2.0, 0.5
    omega = verify.beam_frequencies(lambda s: EI + 0 * s, lambda s: rho_a + 0 * s, L, 3)
    beta_l = np.array([1.875104068711961, 4.694091132974175, 7.854757438237613])
    np.testing.assert_allclose(omega, beta_l**2 * np.sqrt(EI / (rho_a * L**4)), rtol=1e-6)


def test_graded_strip_frequencies_match_the_beam_ode():
    """The verification stage's check (`verify.graded_strip_check` of the wing's plate: a
    c/5 strip, nu = 0, so w = w(x) is an exact solution), uniform and graded by two orders
    of magnitude along the span: its three lowest bending frequencies within 0.5 % of the
    1-D ODE (measured: 1e-6 and 3e-6), and the gradient moves them (mode 1 up 16 %) so the
    check sees it."""
    check = verify.graded_strip_check(model_params(CFG, "paper")[0])
    uniform, graded = check["uniform"], check["graded"]
    assert graded["stiffness_orders"] == 2.0 and uniform["stiffness_orders"] == 0.0
    for f in (uniform, graded):
        assert np.max(np.abs(f["rel_error"])) < 5e-3, f
    assert graded["fe_hz"][0] / uniform["fe_hz"][0] - 1 > 0.1


def test_graded_modulus_keeps_its_mean_and_falls_from_root_leading_edge_to_tip_trailing_edge():
    p = PlateParams(
        0.05,
        0.025,
        12.7e-6,
        0.3e9,
        0.35,
        1180.0,
        500.0,
        0.0,
        20,
        10,
        stiffness_orders=2.0,
        stiffness_chord_share=0.5,
    )
    u, v = np.polynomial.legendre.leggauss(40)
    X, Y = np.meshgrid(-p.span * (u + 1) / 2, p.chord * u / 2)
    W = np.outer(v, v) / 4
    E = youngs_modulus_field(p, np.stack([X, Y]))
    assert np.sum(W * E) == pytest.approx(p.youngs_modulus, rel=1e-12)
    corners = youngs_modulus_field(p, np.array([[0.0, -p.span], [p.chord / 2, -p.chord / 2]]))
    assert corners[0] / corners[1] == pytest.approx(100.0, rel=1e-12)
    assert not build_plate(p).params.mirror_symmetric


def test_a_gradient_that_makes_the_modulus_vanish_is_refused_by_its_key():
    cfg = small_cfg()
    cfg["stiffness"] = "graded"
    cfg["stiffness_gradient"] = {"orders": 400.0, "chord_share": 0.5}
    with pytest.raises(ValueError, match="wing.stiffness_gradient"):
        setup_from_config(cfg)
    cfg["stiffness"] = "stiff"
    with pytest.raises(ValueError, match="wing.stiffness"):
        setup_from_config(cfg)
    cfg["stiffness"], cfg["loads"] = "uniform", "deformed"
    with pytest.raises(ValueError, match="wing.loads"):
        setup_from_config(cfg)


def test_graded_reduced_model_matches_its_full_order_model():
    """The graded wing (two orders of magnitude, half along the chord: no mirror symmetry,
    so no parity split) through both models: the reduced basis and the full order assemble
    the same graded matrices. Its stiffer root makes the reference's own time error larger
    (nominal stimulus, 8 against 16 BDF2 steps per dt: 0.0064, uniform wing 0.0013), so the
    reference takes 16 steps. Targets of the uniform check for the Gramians, 2 % / 10 %
    (measured 0.92 % / 7.4 %, noise-free 1.85 % / 9.8 %); the stimulus within 1e-2
    (measured 0.0074; uniform < 5e-3)."""
    cfg = short_window_cfg()
    cfg["stiffness"] = "graded"
    s = setup_from_config(cfg)
    assert not s.plate.mirror_symmetric
    report = reduced_against_full_order(s, substeps=16)[-1]
    assert report["stimulus_max_abs_diff"] < 1e-2, report
    for part in (report, report["deterministic"]):
        assert part["gramian_rel_diff_median"] < 0.02, report
        assert part["gramian_rel_diff_p95"] < 0.10, report
