"""The UAV noise study: what each Gramian variant says, per noise level and scenario.

Variants of the Gramian of one level (K builds each, noise from the level's seed):

- ``deterministic``: no noise (one build);
- ``independent``: the paper's 2n-simulation method (each simulation its own noise);
- ``corrected``: the independent builds minus the ensemble's noise floor (unbiased for the
  noise-free Gramian of a linear system; single builds can be indefinite), and
  ``corrected_mean``, their mean (one Gramian per level);
- ``common``: the 2n simulations of a build share one noise path;
- ``fisher``: the Fisher information about the initial states of interest with the process
  noise and a measurement noise R, whitened by a Kalman filter, linearised about the nominal
  motion (units 1/state^2: its nu is a variance bound, not comparable in size with a
  Gramian's); ``fisher_common``: linearised along each build's noisy trajectory.

Scenarios: ``positions`` (the paper's: noise on x_E, y_N only, which with u = 0 does not
change the trajectory's sensitivity) and ``heading`` (noise also on the heading, so that it
changes the trajectory).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ... import measures
from ...fisher import fisher_information
from ...noise import bias_corrected
from ...options import Integration, Noise
from .model import (
    STATE_NAMES,
    compiled_model,
    dynamics,
    gramian_ensemble,
    initial_state,
    noise_model,
    output,
    output_grid,
)

__all__ = ["VARIANTS", "level_measures", "variant_summary"]

VARIANTS = (
    "deterministic",
    "independent",
    "corrected",
    "corrected_mean",
    "common",
    "fisher",
    "fisher_common",
)


def _frame(W: np.ndarray, variant: str, q: float) -> pd.DataFrame:
    with np.errstate(divide="ignore", invalid="ignore"):
        return pd.DataFrame(
            {
                "variant": variant,
                "q": q,
                "build": np.arange(W.shape[0]),
                "nu": measures.unobservability_index(W),
                "kappa": measures.condition_number(W),
                "det_root": measures.det_root(W),
                "inv_det_root": measures.inv_det_root(W),
                "trace": measures.trace(W),
            }
        )


def level_measures(
    q: float,
    uav: dict,
    *,
    heading_noise: float,
    sigma_position: float,
    seed,
    independent=None,
) -> pd.DataFrame:
    """Per-build measures of every variant at noise level q (m^2/s).

    Parameters
    ----------
    q : float
        Position noise rate (m^2/s).
    uav : dict
        The ``uav`` config values the Gramians use (airspeed, eps, dt, substeps, t1,
        builds, x0, states_of_interest; ``compiled`` (optional) steps the model and its
        Fisher information with :func:`compiled_model`).
    heading_noise : float
        Heading noise rate (rad^2/s); 0 for the paper's scenario.
    sigma_position : float
        Standard deviation of the position measurements for the Fisher information (m).
    seed : SeedSequence
        The level's seed (the same noise for the independent builds as the main study).
    independent : xarray.DataArray, optional
        The level's independent ensemble if already computed.
    """
    p = dict(uav)
    if independent is None:
        independent = gramian_ensemble(q, seed=seed, heading_noise=heading_noise, **p)
    common = gramian_ensemble(q, seed=seed, heading_noise=heading_noise, noise="common", **p)
    det = gramian_ensemble(None, seed=seed, **p)
    Gm, Qm = noise_model(q, heading_noise)
    f, h = (
        compiled_model(p["airspeed"]) if p.get("compiled") else (dynamics(p["airspeed"]), output)
    )
    fisher = {
        sens: fisher_information(
            f,
            h,
            initial_state(p["x0"]),
            output_grid(p["dt"], p["t1"]),
            p["eps"],
            R=sigma_position**2 * np.eye(2),
            states=list(p["states_of_interest"]),
            state_names=STATE_NAMES,
            sensitivity=sens,
            noise=Noise(Q=Qm, G=Gm, builds=p["builds"], seed=seed),
            integration=Integration(substeps=p["substeps"]),
        )
        for sens in ("deterministic", "common")
    }
    corrected = bias_corrected(independent).values
    parts = [
        _frame(det.values[:1], "deterministic", q),
        _frame(independent.values, "independent", q),
        _frame(corrected, "corrected", q),
        _frame(corrected.mean(axis=0, keepdims=True), "corrected_mean", q),
        _frame(common.values, "common", q),
        _frame(fisher["deterministic"].values, "fisher", q),
        _frame(fisher["common"].values, "fisher_common", q),
    ]
    out = pd.concat(parts, ignore_index=True)
    share = np.asarray(independent.attrs["noise_share"], dtype=float)
    out.attrs["noise_share"] = share.tolist()
    return out


def variant_summary(table: pd.DataFrame, w_nu) -> dict:
    """Per variant and level: mean nu, mean kappa, the paper's cost for each w_nu and the share
    of positive-definite builds (the others have nu = kappa = inf)."""
    out: dict = {}
    for (variant, q), g in table.groupby(["variant", "q"], sort=True):
        finite = np.isfinite(g["nu"])
        row = {
            "builds": int(len(g)),
            "positive_definite_share": float(finite.mean()),
            "nu_mean": float(g["nu"].mean()),
            "kappa_mean": float(g["kappa"].mean()),
            "det_root_mean": float(g["det_root"].mean()),
            "inv_det_root_mean": float(g["inv_det_root"].mean()),
        }
        row["cost"] = {
            f"{w:g}": float(measures.cost_from_measures(g["kappa"], g["nu"], w).mean())
            for w in w_nu
        }
        out.setdefault(variant, {})[f"{q:g}"] = row
    return out
