"""Weber et al.'s claims: the verdicts on constructed data, the protocol's checks, and one
profile's study on a small wing."""

import numpy as np
import pytest
from test_literature import PROTOCOL
from test_wing import small_cfg

from stochgram.models.wing.model import build_wing_model
from stochgram.models.wing.protocols import RotationTrials, WeberProtocol
from stochgram.models.wing.rotation_trials import rotation_trials
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_dataset, nominal_from_dataset
from stochgram.models.wing.weber import profile_study
from stochgram.models.wing.weber_report import weber_report

WEBER = {
    "r": [1, 3, 5],
    "spike_r": 2,
    "horizon": 0.01,
    "realisations": 4,
    "sigma_y": 0.01,
    "random_layouts": 3,
    "bootstrap": 200,
}


def _profile(rng, *, spread: float, accuracy: float, at: float, chance=0.55, R=40, n=15, F=10):
    """Constructed held-out data: the random layouts' errors are ``spread`` times the
    optimal one's (lognormal scatter between layouts and realisations), SSPOC's accuracy is
    ``accuracy`` and its random layouts' about ``chance``; the spiking designs' sensors sit at the
    span fraction ``at``."""
    span = 0.05
    est, cls = {}, {"all": [0.9] * F}
    for r in ("1", "3", "5"):
        base = rng.lognormal(0, 0.2, (R, 2))
        est[r] = {
            "design": {"sq_error": base.tolist()},
            "random": {
                "sq_error": (
                    spread
                    * base[None]
                    * rng.lognormal(0, 0.3, (n, 1, 1))
                    * rng.lognormal(0, 0.1, (n, R, 2))
                ).tolist()
            },
        }
        cls[r] = {
            "sspoc": np.clip(accuracy + 0.02 * rng.standard_normal(F), 0, 0.99).tolist(),
            "random": np.clip(chance + 0.02 * rng.standard_normal((n, F)), 0, 1).tolist(),
            "design": [0.6] * F,
        }
    spikes = {str(r): [[-at * span, 0.0]] * r for r in (1, 2, 3, 4, 5)}
    return {
        "stiffness_orders": 0.0,
        "C_xi": 1.0,
        "delta": [1.0, 0.1],
        "sigma_y": 0.01,
        "horizon_s": 0.08,
        "span_m": span,
        "snr_design": {},
        "estimation": est,
        "classification": cls,
        "spike_designs": spikes,
    }


def test_claims_hold_on_data_built_to_support_them_and_fail_when_reversed():
    rng = np.random.default_rng(0)
    uniform = _profile(rng, spread=10.0, accuracy=0.70, at=0.1)
    graded = _profile(rng, spread=2.0, accuracy=0.80, at=0.95, chance=0.75)
    report = weber_report({"uniform": uniform, "graded": graded}, bootstrap=500, seed=1)
    c = report["claims"]
    for name in ("placement_sensitivity_estimation", "placement_sensitivity_classification"):
        assert c[name]["holds"] == "holds", c[name]
    # the estimation statistic is log(2 / 10) up to the layouts' scatter
    assert c["placement_sensitivity_estimation"]["value"] == pytest.approx(np.log(0.2), abs=0.3)
    assert c["accuracy"]["holds"] == "holds"
    assert c["accuracy"]["value"] == pytest.approx(0.10, abs=0.02)
    assert c["optimal_at_base_or_tip"]["holds"] == "holds"
    assert c["optimal_at_base_or_tip"]["value"] == 1.0
    assert c["single_sensor_above_chance"]["holds"] == "holds"
    assert c["five_sensors_near_peak"]["value"] == pytest.approx(1.0, abs=0.15)

    reversed_ = weber_report({"uniform": graded, "graded": uniform}, bootstrap=500, seed=1)
    for name in ("placement_sensitivity_estimation", "accuracy"):
        claim = reversed_["claims"][name]
        assert (claim["holds"], claim["note"]) == ("does not hold", "contradicted"), claim
    # mid-span sensors: fewer at the base or tip than uniform placement (2/3) puts there
    middle = _profile(rng, spread=10.0, accuracy=0.70, at=0.5)
    mid = weber_report({"uniform": middle, "graded": graded}, bootstrap=200, seed=1)
    assert mid["claims"]["optimal_at_base_or_tip"]["note"] == "contradicted"


def test_report_refuses_a_missing_profile():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="missing \\['graded'\\]"):
        weber_report(
            {"uniform": _profile(rng, spread=1, accuracy=0.6, at=0.1)}, bootstrap=200, seed=0
        )


@pytest.mark.parametrize(
    "change, match",
    [
        ({"r": []}, "literature.weber.r"),
        ({"r": [3, 3]}, "literature.weber.r"),
        ({"spike_r": 0}, "literature.weber.spike_r"),
        ({"horizon": 0.01005}, "literature.weber.horizon"),
        ({"sigma_y": 0.0}, "literature.weber.sigma_y"),
        ({"bootstrap": 10}, "literature.weber.bootstrap"),
    ],
)
def test_protocol_refuses_bad_settings_by_key(change, match):
    with pytest.raises(ValueError, match=match):
        WeberProtocol.from_config({**WEBER, **change}, dt=1e-4)


def test_profile_study_on_a_small_wing_is_paired_and_reproducible():
    """Both runs of one seed agree exactly, another seed draws other random layouts, and
    every error and accuracy is finite and in range."""
    cfg = small_cfg()
    setup = setup_from_config(cfg)
    model = build_wing_model(**setup.model_args)
    nominal = nominal_dataset(model, setup)
    trials_cfg = PROTOCOL
    trials = rotation_trials(
        model,
        setup,
        nominal_from_dataset(nominal),
        RotationTrials.from_config(trials_cfg, setup.simulation.dt, setup.encoder.N),
        seed=3,
    )
    protocol = WeberProtocol.from_config(WEBER, setup.simulation.dt)
    args = dict(
        delta=[1.0, 0.1],
        model_range=[2.0, 0.2],
        spike_bin=1e-3,
        folds=2,
        pca_modes=3,
        sensor_size=2e-3,
        d_allowed=2e-3,
        seed=5,
    )
    nom = nominal_from_dataset(nominal)
    a = profile_study(model, setup, nom, trials, protocol, **args)
    b = profile_study(model, setup, nom, trials, protocol, **args)
    assert a == b
    for r in ("1", "3", "5"):
        e = a["estimation"][r]
        assert np.shape(e["design"]["sq_error"]) == (4, 2)
        assert np.shape(e["random"]["sq_error"]) == (3, 4, 2)
        assert np.all(np.isfinite(e["random"]["sq_error"]))
        assert np.shape(e["random"]["positions"]) == (3, int(r), 2)
        c = a["classification"][r]
        assert np.shape(c["random"]) == (3, 2) and len(c["sspoc"]) == 2
        assert 0 <= np.min(c["random"]) and np.max(c["sspoc"]) <= 1
    assert sorted(a["spike_designs"]) == ["1", "2"]
    other = profile_study(model, setup, nom, trials, protocol, **{**args, "seed": 6})
    assert (
        other["estimation"]["3"]["random"]["positions"]
        != a["estimation"]["3"]["random"]["positions"]
    )
