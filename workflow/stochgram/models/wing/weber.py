"""Weber et al.'s claims on this wing: one stiffness profile's held-out data.

Weber, Babaei, Mamo, Brunton, Daniel & Bergbreiter 2021 (PLoS Comput Biol,
doi:10.1371/journal.pcbi.1009195) and Weber et al. 2023 (J R Soc Interface 20:20220765)
claim that with spiking sensors the optimal sites sit at the base or the tip, that one
sensor is well above chance and about five come near the peak accuracy, and that a wing
stiffest at the base and the leading edge is more accurate and less sensitive to where the
sensors go. :func:`profile_study` gathers, for one stiffness profile (``wing.stiffness``),
the held-out data those claims are judged on; :mod:`.weber_report` judges them.

Two judges, each on data no optimiser saw:

- **estimation** of delta = (phidot, omega) at t0 (:mod:`.judge`: the ML estimator of the
  ``probability`` output, Gaussian noise sigma_y): the squared errors per realisation of
  the A-optimal design (:func:`.design.design_layouts` on the noise-free sensitivity) and of
  ``random_layouts`` uniform random layouts per r;
- **classification** of the body rotation (:mod:`.classification`, Mohren's protocol on the
  trials of :mod:`.rotation_trials`, encoded strain): the accuracy per fold of SSPOC's
  layouts (the classification optimiser, chosen on each fold's training trials), of random
  candidate subsets and of the A-optimal design.

The spiking output's A-optimal layouts for r = 1..spike_r tell where the optimal spiking
sensors sit. Every draw is the same in both profiles (same seed labels, same wing outline),
so the profiles' comparisons are paired over realisations, layouts and folds. Each profile's
encoder is scaled by its own nominal stimulus (its own C_xi), as a wing's neurons would be.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ...seeds import job_seed
from .classification import TrialFeatures, fixed_accuracy, sspoc_accuracy, trial_folds
from .design import DESIGN_OBJECTIVES, EstimationProblem, design_layouts, random_population
from .judge import estimate
from .mesh_study import common_points
from .model import WingModel
from .protocols import WeberProtocol
from .readout import Readout, estimation_runs
from .setup import WingSetup
from .simulate import NominalRun

__all__ = ["SEED_LABEL", "profile_study"]

#: Every draw of the study descends from the config seed under this label.
SEED_LABEL = ("literature", "weber")


def _estimation(
    problem: EstimationProblem,
    truth: np.ndarray,
    protocol: WeberProtocol,
    d_allowed: float,
    seed: int,
) -> tuple[dict, dict]:
    """Squared errors (realisation, state) of the A design and the random layouts per r,
    and the spiking output's A designs for r = 1..spike_r."""
    h, cand = protocol.horizon, problem.candidates
    a_design = {"A": DESIGN_OBJECTIVES["A"]}
    info = problem.candidate_information(cand, "probability", [h])[:, 0]
    designs = {d["r"]: d for d in design_layouts(info, cand, protocol.r, a_design, d_allowed)}
    spikes = problem.candidate_information(cand, "spikes", [h])[:, 0]
    spike_designs = design_layouts(
        spikes, cand, range(1, protocol.spike_r + 1), a_design, d_allowed
    )

    def squared_error(pos, *label):
        rng = np.random.default_rng(job_seed(seed, *SEED_LABEL, "noise", *label))
        est = estimate(problem, truth, pos, "probability", h, rng, sigma_y=protocol.sigma_y)
        return ((est["ml"] - problem.delta) ** 2).tolist()

    out = {}
    for r in protocol.r:
        rng = np.random.default_rng(job_seed(seed, *SEED_LABEL, "random", r))
        layouts = random_population(
            r, protocol.random_layouts, (problem.lo, problem.hi), d_allowed, rng
        )
        pos = np.asarray(designs[r]["positions"])
        out[str(r)] = {
            "design": {"positions": pos.tolist(), "sq_error": squared_error(pos, r, "design")},
            "random": {
                "positions": layouts.tolist(),
                "sq_error": [squared_error(p, r, "random", i) for i, p in enumerate(layouts)],
            },
        }
    where = {str(d["r"]): d["positions"] for d in spike_designs}
    return out, where


def _classification(
    trials: xr.Dataset,
    designs: dict,
    protocol: WeberProtocol,
    *,
    folds: int,
    pca_modes: int,
    sensor_size: float,
    seed: int,
) -> dict:
    """Accuracy per fold of SSPOC, random candidate subsets and the A design, per r, and of
    every candidate."""
    feats = TrialFeatures(trials, sensor_size)
    split = trial_folds(feats.label, folds)
    cand = common_points(float(np.ptp(trials["x"].values)), float(np.ptp(trials["y"].values)))
    rng = np.random.default_rng(job_seed(seed, *SEED_LABEL, "classification"))
    svd_seed = int(rng.integers(2**31 - 1))
    V = feats.values(cand, "encoded")
    sspoc = sspoc_accuracy(V, feats.label, split, list(protocol.r), pca_modes, svd_seed)
    out = {"all": fixed_accuracy(V, feats.label, split).tolist(), "candidates": len(cand)}
    for k, r in enumerate(protocol.r):
        draws = [rng.choice(len(cand), r, replace=False) for _ in range(protocol.random_layouts)]
        design = feats.values(np.asarray(designs[str(r)]["design"]["positions"]), "encoded")
        out[str(r)] = {
            "sspoc": sspoc[:, k].tolist(),
            "random": fixed_accuracy(
                np.stack([V[..., i] for i in draws]), feats.label, split
            ).tolist(),
            "design": fixed_accuracy(design, feats.label, split).tolist(),
        }
    return out


def profile_study(
    model: WingModel,
    setup: WingSetup,
    nominal: NominalRun,
    trials: xr.Dataset,
    protocol: WeberProtocol,
    *,
    delta,
    model_range,
    spike_bin: float,
    folds: int,
    pca_modes: int,
    sensor_size: float,
    d_allowed: float,
    seed: int,
) -> dict:
    """The held-out data of one stiffness profile (module docstring).

    Parameters
    ----------
    model, setup
        The wing with this profile.
    nominal : NominalRun
        Its nominal run (state at t0, filter history, stimulus scale C_xi).
    trials : xarray.Dataset
        Its rotation trials (:func:`.rotation_trials.rotation_trials`).
    protocol : WeberProtocol
    delta, model_range : (2,) array_like
        True delta at t0 and the ML model's steps (rad/s), as in the estimation study.
    spike_bin : float
        Spike bin width (s).
    folds, pca_modes : int
        Cross-validation folds by trial and SSPOC's PCA modes.
    sensor_size, d_allowed : float
        Sensor patch side and minimum spacing (m).
    seed : int
        The config seed.

    Returns
    -------
    dict
        ``estimation`` (per r: positions and squared errors (realisation, state) in
        (rad/s)^2 of the A design and the random layouts), ``spike_designs`` (per r:
        positions, m), ``classification`` (per r: accuracy per fold of ``sspoc``,
        ``design`` and per random layout), ``delta``, ``snr`` of the A designs.
    """
    runs = estimation_runs(
        model,
        setup,
        horizon=protocol.horizon,
        delta=delta,
        realisations=protocol.realisations,
        nominal=nominal,
        seed=job_seed(seed, *SEED_LABEL, "truth"),
        model_range=model_range,
    )
    problem = EstimationProblem(runs, Readout.from_dataset(runs, sensor_size), spike_bin)
    estimation, spike_designs = _estimation(
        problem, runs["truth"].values, protocol, d_allowed, seed
    )
    snr = {
        r: (np.abs(problem.delta) / np.sqrt(np.mean(e["design"]["sq_error"], axis=0))).tolist()
        for r, e in estimation.items()
    }
    classification = _classification(
        trials,
        estimation,
        protocol,
        folds=folds,
        pca_modes=pca_modes,
        sensor_size=sensor_size,
        seed=seed,
    )
    return {
        "stiffness_orders": setup.plate.stiffness_orders,
        "C_xi": float(nominal.C_xi),
        "delta": problem.delta.tolist(),
        "sigma_y": protocol.sigma_y,
        "horizon_s": protocol.horizon,
        "span_m": float(np.ptp(trials["x"].values)),
        "estimation": estimation,
        "snr_design": snr,
        "spike_designs": spike_designs,
        "classification": classification,
    }
