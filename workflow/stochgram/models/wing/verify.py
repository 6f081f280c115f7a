"""Verification of the wing model against closed-form and literature values, and checks of
the paper's qualitative claims on the maps (results/wing/verification.json)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr
from scipy.stats import spearmanr

from ...geometry import mirror_nodes, tensor_grid
from .fe import PlateParams, build_plate, geometric_stiffness, membrane_fields
from .modes import natural_modes

__all__ = [
    "REFERENCE_LAMBDA",
    "SOUTHWELL_K1",
    "claims",
    "frequencies",
    "southwell",
]

#: Nondimensional frequencies omega L^2 sqrt(rho h / D) of a clamped-free-free-free plate of
#: aspect ratio span/chord = 2, nu = 0.35 (converged Ritz solution).
REFERENCE_LAMBDA = (3.409, 14.34, 21.20, 46.88, 59.52)
#: First-mode Southwell coefficient of a uniform cantilever spinning about its root.
SOUTHWELL_K1 = 1.193


def _lambda(plate, k=5):
    p = plate.params
    omega, _ = natural_modes(plate, k)
    return omega * p.span**2 * np.sqrt(p.areal_density / p.flexural_rigidity)


def frequencies(p: PlateParams, refine: int = 2) -> dict:
    """Nondimensional frequencies vs the reference, and their change on a ``refine``x mesh."""
    lam = _lambda(build_plate(p))
    fine = replace(
        p, elements_span=refine * p.elements_span, elements_chord=refine * p.elements_chord
    )
    lam_fine = _lambda(build_plate(fine))
    ref = np.array(REFERENCE_LAMBDA)
    return {
        "lambda": lam.tolist(),
        "reference": ref.tolist(),
        "rel_error": (lam / ref - 1).tolist(),
        "lambda_refined_mesh": lam_fine.tolist(),
        "mesh_change": (lam / lam_fine - 1).tolist(),
        "frequency_hz": (
            lam / p.span**2 * np.sqrt(p.flexural_rigidity / p.areal_density) / (2 * np.pi)
        ).tolist(),
    }


def southwell(p: PlateParams) -> dict:
    """First-order frequency shift of mode 1 under a steady spin about the root chord axis.

    For Omega = Omega e_y the load scalars are s1 = s5 = Omega^2, the rest zero, so
    d(omega_1^2)/d(Omega^2) = phi_1^T K_G^(1) phi_1 - 1 (mass-normalised phi_1): the
    tension part is the Southwell coefficient K1, the -1 the centrifugal softening of a
    deflection normal to the spin axis.
    """
    plate = build_plate(p)
    _, X = natural_modes(plate, 1)
    N1 = membrane_fields(plate)[0]["s1"]
    KG1 = plate.restrict(geometric_stiffness(plate, N1))
    k1 = float(X[:, 0] @ (KG1 @ X[:, 0]))
    return {
        "K1": k1,
        "reference": SOUTHWELL_K1,
        "rel_error": k1 / SOUTHWELL_K1 - 1,
        "net_shift_coefficient": k1 - 1.0,
    }


def claims(maps: xr.Dataset) -> dict:
    """The paper's qualitative claims on Fig. 4, as numbers.

    - nu grows almost monotonically from root to tip: Spearman correlation of the
      chord-averaged log mean nu with the distance from the root, and the fraction of
      spanwise steps in which it grows.
    - kappa has two separate regions of more balanced eigenvalues: the number of separate
      spanwise intervals where the chord-averaged mean kappa is in its lowest quartile.
    - the maps are asymmetric about the x axis: ||v(y) - v(-y)|| / ||v(y) + v(-y)|| of log10
      of each map.
    """
    x, y = maps["x"].values, maps["y"].values
    xs, _, col, _ = tensor_grid(x, y)

    def chord_mean(v):
        return np.array([np.mean(v[col == j]) for j in range(xs.size)])

    lognu = chord_mean(np.log10(maps["nu_mean"].values))
    dist = -xs  # distance from the root
    order = np.argsort(dist)
    steps = np.diff(lognu[order])
    kap = chord_mean(maps["kappa_mean"].values)[order]
    low = kap <= np.percentile(kap, 25)
    regions = int(np.sum(np.diff(np.concatenate([[0], low.astype(int)])) == 1))
    mirror = mirror_nodes(x, y)
    asym = {}
    for name in ("nu_mean", "kappa_mean", "nu_deterministic", "kappa_deterministic"):
        if name not in maps:
            continue
        v = np.log10(maps[name].values)
        asym[name] = float(np.linalg.norm(v - v[mirror]) / np.linalg.norm(v + v[mirror]))
    return {
        "nu_root_to_tip_spearman": float(spearmanr(dist, lognu).statistic),
        "nu_root_to_tip_increasing_fraction": float(np.mean(steps > 0)),
        "kappa_low_quartile_regions": regions,
        "kappa_low_quartile_x_cm": (xs[order][low] * 100).round(2).tolist(),
        "asymmetry_log10": asym,
    }
