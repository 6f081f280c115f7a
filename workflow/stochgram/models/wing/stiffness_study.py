"""Uniform against graded stiffness (Weber et al. 2023): maps and r-sensor layouts.

Each stiffness profile is a variant of the workflow's wing (the same mesh, basis, loads,
kinematics, noise streams and sensors; only E(x, y) differs, :func:`.fe.youngs_modulus_field`).
A variant runs ``builds`` builds, reads the mean nu and kappa maps at the common points of
the mesh study (:func:`.mesh_study.mesh_variant`, patch sensors) and optimises the
``r``-sensor layouts of the paper's objectives (:func:`.placement.sweep.run_case`, PSO +
interior point). :func:`stiffness_report` compares the profiles
(``results/wing/stiffness.json``).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .mesh_study import mesh_variant
from .model import WingModel, build_wing_model
from .placement.domain import PlacementProblem
from .placement.sweep import CaseOptions, case_seeds, run_case
from .setup import WingSetup
from .study import ensemble_dataset, nominal_dataset, nominal_from_dataset

__all__ = ["ROOT_REGION", "stiffness_report", "stiffness_variant"]

#: Half-width of the root region ``|x| < ROOT_REGION`` (m), as in the mesh study.
ROOT_REGION = 5e-3


def stiffness_variant(
    setup: WingSetup,
    *,
    builds: int,
    seed,
    case_seed,
    r: int,
    weights: list[float],
    options: CaseOptions,
    sensor_size: float,
    d_allowed: float,
    penalty: float,
    model: WingModel | None = None,
    nominal: xr.Dataset | None = None,
    ensemble: xr.Dataset | None = None,
) -> tuple[xr.Dataset, list[dict]]:
    """Maps and optimal layouts of one stiffness profile.

    Parameters
    ----------
    setup : WingSetup
        The wing with this profile.
    builds : int
        Builds 0..K-1 of ``seed``'s streams (the training ensemble's).
    case_seed : int or SeedSequence
        The config's seed: case (r, w) draws from :func:`.placement.sweep.case_seeds`.
    r : int
        Sensors per layout.
    weights : list of float
        w_nu of the cost j = kappa + w_nu nu, one layout each.
    options : CaseOptions
        :class:`.placement.sweep.CaseOptions`.
    sensor_size, d_allowed, penalty : float
        As in :class:`.placement.domain.PlacementProblem` (m, m, -).
    model, nominal, ensemble : optional
        The workflow's own, to reuse (the ensemble is cut to ``builds``).

    Returns
    -------
    maps : xarray.Dataset
        :func:`.mesh_study.mesh_variant` of the variant with its layouts.
    cases : list of dict
        :func:`.placement.sweep.run_case` per weight.
    """
    if model is None:
        model = build_wing_model(**setup.model_args)
    if nominal is None:
        nominal = nominal_dataset(model, setup)
    if ensemble is None:
        nom = nominal_from_dataset(nominal)
        ensemble = ensemble_dataset(model, setup, nom, builds=builds, seed=seed)
    ensemble = ensemble.isel(build=slice(0, builds))
    problem = PlacementProblem.from_ensemble(
        ensemble, sensor_size=sensor_size, d_allowed=d_allowed, penalty=penalty
    )
    cases = []
    for w in weights:
        pso_seed, random_seed = case_seeds(case_seed, r, w)
        cases.append(
            run_case(
                problem.with_weight(w), r, seed=pso_seed, random_seed=random_seed, options=options
            )
        )
    layouts = {f"w{c['w_nu']:g}": np.asarray(c["positions"]) for c in cases}
    maps = mesh_variant(
        setup,
        builds=builds,
        seed=seed,
        layouts=layouts,
        sensor_size=sensor_size,
        model=model,
        nominal=nominal,
        ensemble=ensemble,
    )
    maps.attrs["stiffness_orders"] = setup.plate.stiffness_orders
    maps.attrs["stiffness_chord_share"] = setup.plate.stiffness_chord_share
    return maps, cases


def _where(pos: np.ndarray, span: float, chord: float) -> dict:
    """Where a layout's sensors sit: fraction in the root third, the tip third, and on the
    leading-edge half (y > 0)."""
    s = -pos[:, 0] / span
    return {
        "root_third": float(np.mean(s < 1 / 3)),
        "tip_third": float(np.mean(s > 2 / 3)),
        "leading_half": float(np.mean(pos[:, 1] > 0)),
        "mean_distance_from_root_m": float(np.mean(-pos[:, 0])),
        "chord_m": chord,
    }


def stiffness_report(variants: dict[str, tuple[xr.Dataset, list[dict]]], span: float) -> dict:
    """The profiles side by side.

    Per profile: the median of the mean nu and kappa maps over the common points and over
    the root region, the layouts (positions in m), their training costs and where their
    sensors sit. ``graded_vs_uniform``: ratios of the medians and of the layouts' costs.
    """
    out = {}
    for name, (maps, cases) in variants.items():
        nu, ka = maps["nu"].mean("build").values, maps["kappa"].mean("build").values
        near = np.abs(maps["px"].values) < ROOT_REGION
        chord = 2 * float(np.abs(maps["py"].values).max())
        out[name] = {
            "stiffness_orders": maps.attrs["stiffness_orders"],
            "stiffness_chord_share": maps.attrs["stiffness_chord_share"],
            "nu_median": float(np.median(nu)),
            "kappa_median": float(np.median(ka)),
            "root_region_nu_median": float(np.median(nu[near])),
            "root_region_kappa_median": float(np.median(ka[near])),
            "C_xi": maps.attrs["C_xi"],
            "layouts": {
                f"w{c['w_nu']:g}": {
                    "r": c["r"],
                    "cost": c["cost"],
                    "positions": c["positions"],
                    "where": _where(np.asarray(c["positions"]), span, chord),
                }
                for c in cases
            },
        }
    if {"uniform", "graded"} <= out.keys():
        u, g = out["uniform"], out["graded"]
        out["graded_vs_uniform"] = {
            key: g[key] / u[key]
            for key in ("nu_median", "kappa_median", "root_region_nu_median", "C_xi")
        } | {f"cost_{k}": g["layouts"][k]["cost"] / u["layouts"][k]["cost"] for k in u["layouts"]}
    return out
