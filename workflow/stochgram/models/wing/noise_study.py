"""The wing noise study: the maps and the sensor layouts of each Gramian variant.

Variants (the same K builds, i.e. seeds, where there is noise):

- ``deterministic``: no noise;
- ``common``: the 4 simulations of a build share one noise path;
- ``independent``: the paper's method, each simulation its own path;
- ``corrected``: the independent ensemble's mean Gramian minus its noise floor, per node
  (one Gramian per node: single corrected builds can be indefinite);
- ``per_step``: independent, with the paper's Q read as the variance of one output step
  (the rate Q / dt) instead of a rate.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ... import measures
from .placement.baselines import grid
from .placement.domain import PlacementProblem

__all__ = ["VARIANTS", "variant_node_gramians", "variant_report"]

VARIANTS = ("deterministic", "common", "independent", "corrected", "per_step")


def variant_node_gramians(problems: dict[str, PlacementProblem]) -> dict[str, np.ndarray]:
    """Node Gramians (p, K, 2, 2) of every variant, in the problems' node order.

    ``problems`` holds the deterministic, common, independent and per_step ensembles; the
    corrected variant is derived from the independent one.
    """
    out = {name: problems[name].node_gramians() for name in VARIANTS if name != "corrected"}
    ind = problems["independent"]
    floor = ind.point_noise_floor(ind.nodes())  # (p, 2)
    out["corrected"] = (out["independent"].mean(axis=1) - floor[..., None] * np.eye(2))[:, None]
    return out


def variant_report(
    problems: dict[str, PlacementProblem], *, r: int, w_nu
) -> tuple[xr.Dataset, dict]:
    """Maps (variant, node) of mean nu and mean kappa, and the r-sensor node layouts of each
    variant and weight (greedy + 1-swap on the variant's node Gramians).

    Returns
    -------
    maps : xarray.Dataset
        ``nu_mean``, ``kappa_mean`` (variant, node) with ``x``, ``y`` (node) in m, and
        ``noise_share`` (node, state): the independent ensemble's noise floor over its mean
        diagonal.
    summary : dict
        Per variant: the median over nodes of both maps and the layouts.
    """
    Wn = variant_node_gramians(problems)
    ref = problems["independent"]
    nodes = ref.nodes()
    nu, kappa, summary = [], [], {}
    for name in VARIANTS:
        with np.errstate(divide="ignore", invalid="ignore"):
            v_nu = measures.unobservability_index(Wn[name]).mean(axis=1)
            v_ka = measures.condition_number(Wn[name]).mean(axis=1)
        nu.append(v_nu)
        kappa.append(v_ka)
        layouts = {}
        for w in w_nu:
            # the bias-corrected Gramians are not PSD (W minus an estimated floor)
            res = grid(ref.with_weight(w), r, Wn[name], allow_indefinite=name == "corrected")
            layouts[f"{w:g}"] = {"positions": res.positions.tolist(), "cost": res.cost}
        summary[name] = {
            "nu_map_median": float(np.median(v_nu)),
            "kappa_map_median": float(np.median(v_ka)),
            "finite_share": float(np.mean(np.isfinite(v_nu))),
            "layouts": layouts,
        }
    ind = Wn["independent"]
    floor = ref.point_noise_floor(nodes)
    share = floor / ind.diagonal(axis1=-2, axis2=-1).mean(axis=1)
    summary["independent"]["noise_share_median"] = np.median(share, axis=0).tolist()
    det = Wn["deterministic"][:, 0].diagonal(axis1=-2, axis2=-1)
    ratio = ind.diagonal(axis1=-2, axis2=-1).mean(axis=1) / det
    summary["independent"]["diagonal_over_deterministic_median"] = np.median(
        ratio, axis=0
    ).tolist()
    maps = xr.Dataset(
        {
            "nu_mean": (("variant", "node"), np.array(nu)),
            "kappa_mean": (("variant", "node"), np.array(kappa)),
            "noise_share": (("node", "state"), share),
            "x": (("node",), nodes[:, 0], {"units": "m"}),
            "y": (("node",), nodes[:, 1], {"units": "m"}),
        },
        coords={"variant": list(VARIANTS), "state": ["phidot", "omega"]},
        attrs={"layout_r": r},
    )
    return maps, summary
