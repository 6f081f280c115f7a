"""Rotation classification from sparse sensors, as in Mohren et al. 2018 (PNAS 115:10564).

Each sample is the vector of the sensors' readings at one time of a trial
(:mod:`.rotation_trials`): their firing probability ``P_fire`` (``encoded``: the STA filter
and the sigmoid of :mod:`.encoder`) or their strain (``raw``). A linear
discriminant (:func:`lda_fit`, scikit-learn's rule batched over layouts) learns the class
from the training trials' samples and labels every sample of the held-out trials; the
accuracy is the fraction labelled right. The same discriminant judges every method's
layouts.

Cross-validation is by trial: each class's trials are dealt in turn to ``folds`` folds and
every fold is held out once, so that no sample of a held-out trial is trained on (samples of
one trial are strongly correlated; Mohren held out the last 10 % of each class's time
series). Everything that chooses sensors (SSPOC) sees the training trials only. Accuracy is
the mean over folds, with the standard error over folds.

Methods:

- ``all``: every candidate (the 1 mm grid of :func:`.mesh_study.common_points`: 26 x 51
  points, as Mohren's);
- ``sspoc``: PySensors' SSPOC (PCA basis of ``pca_modes`` modes, LDA, then the sparse
  vector s with Psi^T s = w; PySensors 0.4 solves it for two classes by orthogonal
  matching pursuit, where Mohren used an elastic net); the r candidates of largest ``|s|``,
  with the LDA refit on them;
- ``random``: ``draws`` random r-subsets of the candidates per r (the same in every fold),
  the accuracy averaged over them;
- any named layouts (positions in m per r): this project's placements, read by the same
  sensors (patches of ``sensor_size``).
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from sklearn.discriminant_analysis import LinearDiscriminantAnalysis

from . import encoder
from .mesh_study import common_points
from .readout import Readout

__all__ = ["STRAINS", "TrialFeatures", "mohren_benchmark", "trial_folds"]

#: The sensors' readings a classifier sees.
STRAINS = ("encoded", "raw")


def trial_folds(label: np.ndarray, folds: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``(train, test)`` trial indices of each fold: every class's trials dealt in turn to
    the folds, so each fold holds out about 1/folds of every class."""
    label = np.asarray(label)
    counts = np.unique(label, return_counts=True)[1]
    if counts.size < 2 or folds < 2 or folds > counts.min():
        raise ValueError(
            f"folds must be between 2 and the trials of the smallest class ({counts.min()}), "
            f"got {folds}"
        )
    fold = np.empty(label.size, dtype=int)
    for c in np.unique(label):
        members = np.flatnonzero(label == c)
        fold[members] = np.arange(members.size) % folds
    trials = np.arange(label.size)
    return [(trials[fold != f], trials[fold == f]) for f in range(folds)]


class TrialFeatures:
    """The readings of sensors at given positions over the trials.

    Parameters
    ----------
    trials : xarray.Dataset
        :func:`.rotation_trials.rotation_trials`.
    sensor_size : float
        Side of the sensors' patches (m); 0 for point sensors.
    """

    def __init__(self, trials, sensor_size: float):
        self.ds = trials
        self.readout = Readout.from_dataset(trials, sensor_size)
        self.label = trials["label"].values
        self.c, self.d = float(trials.attrs["encoder_c"]), float(trials.attrs["encoder_d"])

    def values(self, positions, strain: str, rows: np.ndarray | None = None) -> np.ndarray:
        """Readings (trial, time, r) of sensors at positions (r, 2) (m); ``rows``, if given,
        are the positions' :meth:`.readout.Readout.rows` (computed once for both strains)."""
        if strain not in STRAINS:
            raise ValueError(f"strain must be one of {STRAINS}, got {strain!r}")
        rows = self.readout.rows(positions) if rows is None else rows
        data = self.ds["u" if strain == "encoded" else "raw"].values
        xi = (data @ rows.T.astype(data.dtype)).astype(float)
        return encoder.p_fire(xi, self.c, self.d) if strain == "encoded" else xi


def _samples(values: np.ndarray, label: np.ndarray, trials: np.ndarray):
    """Samples (..., n, r) and labels (n,) of the given trials from readings
    (..., trial, time, r)."""
    v = values[..., trials, :, :]
    return v.reshape(*v.shape[:-3], -1, v.shape[-1]), np.repeat(label[trials], v.shape[-2])


#: Eigenvalues of the within-class correlation matrix at or below this are dropped (the
#: square of scikit-learn's default ``tol`` on the singular values of the scaled data).
LDA_TOL = 1e-8


def lda_fit(X: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two-class linear discriminant, batched over leading dimensions.

    The rule of scikit-learn's ``LinearDiscriminantAnalysis`` (pooled within-class
    covariance, class priors from y), computed on the within-class-standardised readings,
    whose correlation matrix is inverted on its eigenvalues above :data:`LDA_TOL` (constant
    readings carry no weight).

    Parameters
    ----------
    X : (..., n, q) ndarray
        Training samples.
    y : (n,) ndarray of 0/1
        Their classes.

    Returns
    -------
    coef : (..., q) ndarray
    intercept : (...) ndarray
        Class 1 where ``x @ coef + intercept > 0``.
    """
    y = np.asarray(y)
    one = y == 1
    n1, n = int(one.sum()), y.size
    if not 0 < n1 < n:
        raise ValueError("lda_fit needs samples of both classes")
    X0, X1 = X[..., ~one, :], X[..., one, :]
    m0, m1 = X0.mean(axis=-2), X1.mean(axis=-2)
    scatter = np.zeros((*X.shape[:-2], X.shape[-1], X.shape[-1]))
    for Xk, mk in ((X0, m0), (X1, m1)):  # within-class scatter, centred in one product
        Dk = Xk - mk[..., None, :]
        scatter += np.swapaxes(Dk, -1, -2) @ Dk
    cov = scatter / (n - 2)
    sd = np.sqrt(np.diagonal(cov, axis1=-2, axis2=-1))
    sd = np.where(sd > 0, sd, np.inf)  # a constant reading gets no weight
    lam, vec = np.linalg.eigh(cov / sd[..., :, None] / sd[..., None, :])
    lam_inv = np.where(lam > LDA_TOL, 1.0 / np.where(lam > LDA_TOL, lam, 1.0), 0.0)
    diff = (m1 - m0) / sd
    w = (vec @ (lam_inv * (np.swapaxes(vec, -1, -2) @ diff[..., None])[..., 0])[..., None])[..., 0]
    coef = w / sd
    intercept = -np.einsum("...i,...i->...", coef, 0.5 * (m0 + m1)) + np.log(n1 / (n - n1))
    return coef, intercept


def fixed_accuracy(values, label, folds) -> np.ndarray:
    """Accuracy (..., fold) of the LDA on the readings values (..., trial, time, r): leading
    dimensions are independent layouts of the same size."""
    label = np.asarray(label)
    out = []
    for train, test in folds:
        Xtr, ytr = _samples(values, label, train)
        Xte, yte = _samples(values, label, test)
        coef, b = lda_fit(Xtr, ytr)
        pred = (np.einsum("...nq,...q->...n", Xte, coef) + b[..., None]) > 0
        out.append((pred == (yte == 1)).mean(axis=-1))
    return np.stack(out, axis=-1)


def _sspoc(Xtr, ytr, pca_modes: int, svd_seed: int):
    """PySensors' SSPOC fitted to training samples (its warnings silenced); its PCA is a
    randomized truncated SVD, seeded with ``svd_seed``."""
    from pysensors.basis import SVD
    from pysensors.classification import SSPOC

    basis = SVD(n_basis_modes=pca_modes, random_state=svd_seed)
    model = SSPOC(basis=basis, classifier=LinearDiscriminantAnalysis())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return model.fit(Xtr, ytr, quiet=True)


def _select(model, r: int, Xtr, ytr) -> np.ndarray:
    """The r candidates of largest ``|s|``, with the model's LDA refit on them."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model.update_sensors(n_sensors=int(r), xy=(Xtr, ytr), quiet=True)
    return np.asarray(model.selected_sensors)


def sspoc_accuracy(values, label, folds, rs, pca_modes: int, svd_seed: int) -> np.ndarray:
    """Accuracy (fold, r) of SSPOC chosen and trained on each fold's training trials."""
    acc = np.empty((len(folds), len(rs)))
    for f, (train, test) in enumerate(folds):
        Xtr, ytr = _samples(values, label, train)
        model = _sspoc(Xtr, ytr, pca_modes, svd_seed)
        for k, r in enumerate(rs):
            idx = _select(model, r, Xtr, ytr)
            acc[f, k] = fixed_accuracy(values[..., idx], label, [(train, test)])[0]
    return acc


def sspoc_layouts(values, label, rs, pca_modes: int, svd_seed: int) -> dict[int, np.ndarray]:
    """The candidates SSPOC chooses per r from every trial (the layouts a user would fit)."""
    X, y = _samples(values, label, np.arange(label.size))
    model = _sspoc(X, y, pca_modes, svd_seed)
    return {int(r): _select(model, r, X, y) for r in rs}


def _summary(rows, method, strain, r, acc):
    acc = np.asarray(acc, dtype=float)
    rows.append(
        {
            "method": method,
            "strain": strain,
            "r": int(r),
            "accuracy": float(acc.mean()),
            "accuracy_se": float(acc.std(ddof=1) / np.sqrt(acc.size)),
            "folds": int(acc.size),
        }
    )


def mohren_benchmark(
    trials,
    layouts: dict[str, dict[int, np.ndarray]],
    *,
    sensor_size: float,
    folds: int,
    pca_modes: int,
    max_sensors: int,
    random_layouts: int,
    seed,
) -> tuple[pd.DataFrame, dict]:
    """The benchmark's accuracies (module docstring).

    Parameters
    ----------
    trials : xarray.Dataset
        :func:`.rotation_trials.rotation_trials`.
    layouts : dict
        ``{method: {r: (r, 2) positions in m}}``, this project's layouts.
    sensor_size : float
        Side of every sensor's patch (m).
    folds, pca_modes, max_sensors, random_layouts
        Cross-validation folds, SSPOC's PCA modes, the largest r of SSPOC and random
        layouts, random layouts per r.
    seed : SeedSequence or int
        The random layouts.

    Returns
    -------
    table : pandas.DataFrame
        ``method, strain, r, accuracy, accuracy_se, folds``.
    chosen : dict
        Positions (m) per method and r: SSPOC fitted on every trial (per strain), the
        random draws, the given layouts.
    """
    if max_sensors < 1 or random_layouts < 1 or pca_modes < 1:
        raise ValueError("max_sensors, random_layouts and pca_modes must be >= 1")
    feats = TrialFeatures(trials, sensor_size)
    label = feats.label
    split = trial_folds(label, folds)
    cand = common_points(float(np.ptp(trials["x"].values)), float(np.ptp(trials["y"].values)))
    rs = list(range(1, max_sensors + 1))
    rng = np.random.default_rng(seed)
    svd_seed = int(rng.integers(2**31 - 1))
    draws = {
        r: [rng.choice(len(cand), r, replace=False) for _ in range(random_layouts)] for r in rs
    }
    read = {"candidates": feats.readout.rows(cand)}
    read.update(
        {(m, r): feats.readout.rows(p) for m, by_r in layouts.items() for r, p in by_r.items()}
    )
    rows, chosen = [], {"candidates": cand.tolist(), "sspoc": {}}
    for strain in STRAINS:
        V = feats.values(cand, strain, read["candidates"])
        _summary(rows, "all", strain, len(cand), fixed_accuracy(V, label, split))
        acc = sspoc_accuracy(V, label, split, rs, pca_modes, svd_seed)
        for k, r in enumerate(rs):
            _summary(rows, "sspoc", strain, r, acc[:, k])
        for r in rs:
            per_draw = fixed_accuracy(np.stack([V[..., i] for i in draws[r]]), label, split)
            _summary(rows, "random", strain, r, per_draw.mean(axis=0))
        for method, by_r in layouts.items():
            for r, pos in sorted(by_r.items()):
                values = feats.values(pos, strain, read[method, r])
                _summary(rows, method, strain, r, fixed_accuracy(values, label, split))
        full = sspoc_layouts(V, label, rs, pca_modes, svd_seed)
        chosen["sspoc"][strain] = {str(r): cand[full[r]].tolist() for r in rs}
    chosen["random"] = {str(r): [cand[i].tolist() for i in draws[r]] for r in rs}
    for method, by_r in layouts.items():
        chosen[method] = {str(r): np.asarray(p).tolist() for r, p in sorted(by_r.items())}
    return pd.DataFrame(rows), chosen
