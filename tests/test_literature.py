"""The rotation-classification benchmark of Mohren et al. 2018: trials, folds, the
discriminant, SSPOC and the benchmark's reproducibility."""

import numpy as np
import pandas as pd
import pytest
from sklearn.discriminant_analysis import LinearDiscriminantAnalysis
from test_wing import small_cfg

from stochgram.models.wing.classification import (
    TrialFeatures,
    fixed_accuracy,
    lda_fit,
    mohren_benchmark,
    sspoc_layouts,
    trial_folds,
)
from stochgram.models.wing.literature import comparison, project_layouts
from stochgram.models.wing.model import build_wing_model
from stochgram.models.wing.rotation_trials import RotationTrials, band_limited, rotation_trials
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_dataset, nominal_from_dataset

PROTOCOL = {
    "rotation": 10.0,
    "disturbance": [0.312, 0.1],
    "disturbance_band": [1.0, 10.0],
    "disturbance_frequencies": 15,
    "trials": 4,
    "settle": 0.04,
    "window": 0.01,
    "sample_dt": 1e-3,
}


def test_folds_hold_out_every_trial_once_and_never_train_on_it():
    label = np.repeat([0, 1], 7)
    folds = trial_folds(label, 3)
    held = np.concatenate([test for _, test in folds])
    assert sorted(held) == list(range(14))
    for train, test in folds:
        assert not set(train) & set(test)
        assert set(label[test]) == {0, 1}  # stratified
    with pytest.raises(ValueError, match="folds must be between 2 and the trials"):
        trial_folds(label, 8)


def test_cross_validation_by_trial_cannot_memorise_trials():
    """Each trial's samples share a random fingerprint and its class is random: a split of
    samples would learn the fingerprints (near-perfect), a split of trials cannot."""
    rng = np.random.default_rng(0)
    T, S, q = 40, 50, 60  # q > T: a linear rule can memorise every trial
    label = np.repeat([0, 1], T // 2)
    values = rng.standard_normal((T, 1, q)) + 0.01 * rng.standard_normal((T, S, q))
    by_trial = fixed_accuracy(values, label, trial_folds(label, 10)).mean()
    # the leaky alternative: each trial's samples split between train and test
    leaky = []
    for half in (slice(0, S // 2), slice(S // 2, S)):
        other = slice(S // 2, S) if half.start == 0 else slice(0, S // 2)
        coef, b = lda_fit(values[:, half].reshape(-1, q), np.repeat(label, S // 2))
        pred = values[:, other].reshape(-1, q) @ coef + b > 0
        leaky.append(np.mean(pred == np.repeat(label, S // 2).astype(bool)))
    assert by_trial < 0.75 and np.mean(leaky) > 0.95


def test_lda_fit_is_scikit_learns_rule():
    rng = np.random.default_rng(1)
    n, q = 3000, 6
    y = (rng.random(n) < 0.4).astype(int)
    X = rng.standard_normal((n, q)) @ rng.standard_normal((q, q)) + 0.4 * y[:, None]
    X[:, 2] = 0.7  # a constant reading: no weight, no failure
    Xt = rng.standard_normal((4000, q)) * 2
    sk = LinearDiscriminantAnalysis().fit(X, y)
    coef, b = lda_fit(X, y)
    assert np.mean(sk.predict(Xt) == (Xt @ coef + b > 0)) > 0.999
    # the same direction to 0.5 % (the libraries normalise the covariance differently)
    np.testing.assert_allclose(coef, sk.coef_[0], rtol=5e-3, atol=1e-9 * np.abs(coef).max())
    batched, _ = lda_fit(np.stack([X, 2 * X]), y)  # layouts batched: each its own fit
    np.testing.assert_allclose(batched[1], coef / 2, rtol=1e-10)


def test_sspoc_picks_the_sensor_that_separates_the_classes():
    rng = np.random.default_rng(2)
    T, S, P, k = 20, 30, 40, 17
    label = np.repeat([0, 1], T // 2)
    values = rng.standard_normal((T, S, P))
    values[:, :, k] += 1.5 * label[:, None]
    assert list(sspoc_layouts(values, label, [1], pca_modes=10, svd_seed=0)[1]) == [k]


def test_band_limited_disturbance_has_its_standard_deviation():
    t = np.linspace(0.0, 20.0, 4001)
    rngs = [np.random.default_rng(i) for i in range(300)]
    d = np.array([band_limited(g, t, 0.312, (1.0, 10.0), 15) for g in rngs])
    assert d.std() == pytest.approx(0.312, rel=0.05)
    spectrum = np.abs(np.fft.rfft(d, axis=1)) ** 2
    f = np.fft.rfftfreq(t.size, t[1] - t[0])
    assert spectrum[:, (f < 0.9) | (f > 10.5)].sum() < 0.05 * spectrum.sum()


@pytest.mark.parametrize(
    "key, value, match",
    [
        ("settle", 0.01, "settle: 0.01 s is shorter than the encoder's filter"),
        ("window", 0.0102, "window: 0.0102 s is not a positive multiple"),
        ("disturbance_band", [5.0, 1.0], "disturbance_band must be"),
        ("trials", 1, "trials >= 2"),
    ],
)
def test_bad_protocol_is_refused_naming_the_key(key, value, match):
    with pytest.raises(ValueError, match=match):
        RotationTrials.from_config({**PROTOCOL, key: value}, dt=5e-4, filter_length=0.04)


def test_unknown_design_is_refused():
    table = pd.DataFrame(
        {
            "objective": ["A"],
            "output_model": ["probability"],
            "horizon_s": [0.2],
            "r": [1],
            "layout_id": ["x"],
        }
    )
    with pytest.raises(ValueError, match="unknown design 'Z'"):
        project_layouts([], table, {}, designs=["Z"], output_model="probability", horizon=0.2)
    with pytest.raises(ValueError, match="no A design for output model 'spikes'"):
        project_layouts([], table, {}, designs=["A"], output_model="spikes", horizon=0.2)


@pytest.fixture(scope="module")
def small_trials():
    setup = setup_from_config(small_cfg())
    model = build_wing_model(**setup.model_args)
    nominal = nominal_from_dataset(nominal_dataset(model, setup))
    protocol = RotationTrials.from_config(PROTOCOL, setup.simulation.dt, setup.encoder.N)
    runs = [rotation_trials(model, setup, nominal, protocol, seed=7) for _ in range(2)]
    return runs


def test_trials_and_benchmark_are_reproducible_from_the_seed(small_trials):
    a, b = small_trials
    assert a.sizes["trial"] == 8 and a.sizes["time"] == 10
    np.testing.assert_array_equal(a["u"].values, b["u"].values)
    assert np.all(np.isfinite(a["u"].values)) and set(a["label"].values) == {0, 1}
    args = dict(sensor_size=2e-3, folds=2, pca_modes=4, max_sensors=2, random_layouts=2, seed=3)
    t1, chosen = mohren_benchmark(a, {}, **args)
    t2, _ = mohren_benchmark(b, {}, **args)
    pd.testing.assert_frame_equal(t1, t2)
    full = t1[(t1["method"] == "all") & (t1["strain"] == "encoded")]
    assert int(full["r"].iloc[0]) == 26 * 51 and 0.0 <= full["accuracy"].iloc[0] <= 1.0
    assert set(t1["method"]) == {"all", "sspoc", "random"}
    assert len(chosen["sspoc"]["encoded"]["2"]) == 2
    side = comparison(t1)
    assert {"mohren2018", "ours", "ours_se"} <= set(side.columns)


def test_features_read_the_rotation_class(small_trials):
    """With the rotation the readings change: the class means of the raw strain differ by
    much more than the disturbance alone moves them within a class."""
    ds = small_trials[0]
    feats = TrialFeatures(ds, 2e-3)
    v = feats.values(np.array([[-0.01, 0.005], [-0.03, -0.005]]), "raw")
    label = ds["label"].values
    gap = np.abs(v[label == 1].mean(axis=0) - v[label == 0].mean(axis=0)).max()
    spread = np.abs(v[label == 0] - v[label == 0].mean(axis=0)).max()
    assert gap > 3 * spread
    with pytest.raises(ValueError, match="strain must be one of"):
        feats.values(np.zeros((1, 2)), "filtered")
