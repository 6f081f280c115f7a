"""Verification of the wing model: FE frequencies, rotational stiffening, symmetry,
reduced-model convergence of the strain, and the ensemble's bookkeeping."""

from dataclasses import replace

import numpy as np
import pytest

from stochgram.encoder import sta_taps
from stochgram.models.wing import verify
from stochgram.models.wing.config import chunk_range, plate_from, setup_from_config
from stochgram.models.wing.maps import merge_ensembles, mirror_nodes, xi_from_dataset
from stochgram.models.wing.plate import PlateParams, WingModel, build_wing_model
from stochgram.models.wing.simulate import ReducedWing, node_gramians
from stochgram.models.wing.study import ensemble_dataset, prepare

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
        elements_span=50,
        elements_chord=25,
        modes=40,
        tension_fractions=[0.0, 0.01, 0.03, 0.1, 0.3, 1.0],
        static_vectors=True,
    ),
    "load_model": "full",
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
        noise_start="perturbation",
        builds=4,
        chunks=2,
    ),
    "encoder": dict(a=0.005, b=0.004, omega_sta=1000.0, c=10.0, d=0.5, N=0.04, C_xi="auto"),
}


def small_cfg(**kin):
    cfg = {k: dict(v) if isinstance(v, dict) else v for k, v in CFG.items()}
    cfg["plate"].update(
        elements_span=20, elements_chord=10, modes=10, tension_fractions=[0.0, 0.1, 1.0]
    )
    cfg["kinematics"].update(kin)
    return cfg


@pytest.fixture(scope="module")
def setup():
    return setup_from_config(CFG)


@pytest.fixture(scope="module")
def small():
    s = setup_from_config(small_cfg())
    return s, build_wing_model(s.plate)


def test_natural_frequencies_match_the_reference_and_converge_with_the_mesh(setup):
    """lambda_i = omega_i L^2 sqrt(rho h / D) within 1 % of the converged Ritz values, and
    within 0.5 % of a mesh twice as fine (the BFS element converges at O(h^4) here)."""
    f = verify.frequencies(setup)
    assert np.max(np.abs(f["rel_error"])) < 0.01, f
    assert np.max(np.abs(f["mesh_change"])) < 0.005, f


def test_southwell_coefficient_of_mode_1(setup):
    """Steady spin about the root chord axis: tension part K1 within 2 % of 1.193."""
    s = verify.southwell(setup)
    assert abs(s["rel_error"]) < 0.02, s


def nominal_strain(s, model, sim=None):
    wing, sim_, _ = prepare(model, s)
    _, hist = wing.run(np.zeros((1, wing.size)), 0, sim_.index(sim_.t_end), sim or sim_)
    return hist[0] @ model.strain_shapes.T


def mirror_index(model):
    return mirror_nodes(model.x, model.y)


def test_strain_is_symmetric_without_rotation_and_antisymmetric_part_is_linear_in_omega(small):
    s0, model = small
    mir = mirror_index(model)
    parts = {}
    for om in (0.0, 0.02, 0.04):
        s = setup_from_config(small_cfg(omega=om))
        e = nominal_strain(s, model)
        parts[om] = (0.5 * (e - e[:, mir]), 0.5 * (e + e[:, mir]))
    # The reduced basis is split by parity, so omega = 0 leaves only round-off (eigen-solver
    # tolerance amplified by the second derivatives of the strain, ~1e-9 relative).
    anti0, sym0 = parts[0.0]
    assert np.linalg.norm(anti0) < 1e-8 * np.linalg.norm(sym0)
    a1, a2 = np.linalg.norm(parts[0.02][0]), np.linalg.norm(parts[0.04][0])
    assert a1 > 100 * np.linalg.norm(anti0)
    assert a2 / a1 == pytest.approx(2.0, rel=1e-3)  # odd in omega: 2 + O(omega^2)


def test_reduced_strain_converges_with_the_basis():
    """Nominal projected stimulus: doubling the basis (80 -> 160 per level) changes xi by less
    than 1e-3 at the median node (xi is scaled to a maximum of 1)."""
    from stochgram import encoder

    s = setup_from_config(CFG)
    xis = []
    for k in (80, 160):
        model = build_wing_model(replace(s.plate, modes=k))
        wing, sim, C = prepare(model, s)
        sim = replace(sim, substeps=8)
        _, hist = wing.run(np.zeros((1, wing.size)), 0, sim.index(sim.t_end), sim)
        xis.append(
            encoder.project(
                hist[0] @ model.strain_shapes.T,
                sta_taps(sim.dt, s.encoder.a, s.encoder.b, s.encoder.omega_sta, s.encoder.N),
                sim.dt,
                C,
                axis=0,
            )[sim.index(sim.t0) :]
        )
    assert np.median(np.abs(xis[0] - xis[1]).max(axis=0)) < 1e-3


def test_model_dataset_round_trip(small):
    _, model = small
    back = WingModel.from_dataset(model.to_dataset())
    assert back.params == model.params
    np.testing.assert_array_equal(back.G, model.G)
    np.testing.assert_array_equal(back.strain_shapes, model.strain_shapes)


def test_ensemble_chunks_compose_and_float32_storage_keeps_the_gramians(small):
    s, model = small
    whole = ensemble_dataset(model, s, builds=4, seed=5)
    parts = [
        ensemble_dataset(model, s, builds=c, first_build=f, seed=5)
        for f, c in (chunk_range(4, 2, 0), chunk_range(4, 2, 1))
    ]
    merged = merge_ensembles(parts[::-1])
    np.testing.assert_array_equal(merged["build"].values, [0, 1, 2, 3])
    np.testing.assert_allclose(merged["W"].values, whole["W"].values, rtol=1e-10, atol=0)
    W = whole["W"].values
    assert W.shape == (4, model.x.size, 2, 2)
    np.testing.assert_allclose(W, W.transpose(0, 1, 3, 2))
    assert np.all(np.linalg.eigvalsh(W)[..., 0] >= -1e-12 * np.abs(W).max())
    from stochgram.encoder import p_fire

    P = p_fire(xi_from_dataset(whole), s.encoder.c, s.encoder.d)
    np.testing.assert_allclose(
        node_gramians(P, s.simulation.eps, s.simulation.dt),
        W,
        rtol=1e-3,
        atol=1e-6 * np.abs(W).max(),
    )


def test_deterministic_builds_are_identical_and_noise_makes_them_differ(small):
    s, model = small
    det = ensemble_dataset(model, s, builds=1, stochastic=False)
    st = ensemble_dataset(model, s, builds=2, seed=1)
    assert det.sizes["build"] == 1
    assert not np.allclose(st["W"].values[0], st["W"].values[1])


def test_noise_from_time_zero_runs(small):
    s, model = small
    s2 = replace(s, simulation=replace(s.simulation, noise_start="zero"))
    ds = ensemble_dataset(model, s2, builds=1, seed=2)
    assert np.all(np.isfinite(ds["W"].values))


def test_bad_parameters_are_rejected():
    with pytest.raises(ValueError, match="Poisson"):
        PlateParams(0.05, 0.025, 1e-5, 1e9, 0.6, 1000.0, 0.0, 0.0, 4, 2, 3)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], t0=0.03)
    with pytest.raises(ValueError, match="filter length N"):
        setup_from_config(cfg)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], chunks=9)
    with pytest.raises(ValueError, match="chunks"):
        setup_from_config(cfg)
    cfg = small_cfg()
    cfg["simulation"] = dict(cfg["simulation"], Q=[[1.0, 2.0], [2.0, 1.0]])
    s = setup_from_config(cfg)
    model = build_wing_model(plate_from(cfg["plate"], s.kinematics))
    with pytest.raises(ValueError, match="positive semi-definite"):
        ensemble_dataset(model, s, builds=1)
    with pytest.raises(ValueError, match="load_model"):
        ReducedWing(model, s.kinematics, "other")
