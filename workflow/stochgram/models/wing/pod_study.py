"""Convergence of the second-order terms in their POD size r (results/wing/pod_convergence.json).

The second-order terms (:mod:`.second_order`) act through r POD vectors of the deflection
and r (r + 1) / 2 shortening fields. This study rebuilds the model on the workflow's mesh
with other r, runs builds with the same noise for every r, and compares what the results
use, as the mesh study does for the mesh (:func:`.mesh_study.compare_meshes`): the mean nu
and kappa maps at the common points, the nominal stimulus, C_xi, and the costs of the
workflow's r-sensor layouts (their own sensors' Gramians, patch and point readings), each
against the largest r. A cost change comes with the standard error of its paired build
differences.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr

from .mesh_study import compare_meshes
from .setup import WingSetup

__all__ = ["pod_report", "pod_setup"]

#: The largest change of a layout's cost from the workflow's r to the largest one at which
#: the terms count as converged in r (the mesh study's target).
COST_TOLERANCE = 0.02


def pod_setup(setup: WingSetup, pod_modes: int) -> WingSetup:
    """The setup with ``pod_modes`` POD vectors in its second-order terms."""
    if setup.second_order is None:
        raise ValueError("the POD study needs wing.nonlinear: second_order")
    if int(pod_modes) < 1:
        raise ValueError(f"wing.pod_study.pod_modes must be >= 1, got {pod_modes}")
    spec = setup.second_order
    params = replace(spec.params, pod_modes=int(pod_modes))
    return replace(setup, second_order=replace(spec, params=params))


def _paired_change(a: xr.DataArray, b: xr.DataArray) -> dict:
    """mean(a) / mean(b) - 1 and its standard error from the paired build differences."""
    d = (a - b).values
    k = d.size
    return {
        "change": float(a.mean() / b.mean() - 1),
        "se": float(d.std(ddof=1) / np.sqrt(k) / b.mean()) if k > 1 else float("nan"),
    }


def pod_report(variants: dict[int, xr.Dataset], *, default: int) -> dict:
    """The POD study as numbers.

    Parameters
    ----------
    variants : dict
        ``{r: dataset of :func:`.mesh_study.mesh_variant`}`` on the workflow's mesh, the
        workflow's own ``default`` r among them and a larger one.
    default : int
        The workflow's r (``wing.second_order.pod_modes``).

    Returns
    -------
    dict
        ``reference_r`` (the largest), per r its ``vs_reference`` changes (maps, stimulus,
        layout costs, C_xi), ``layout_cost`` per layout (mean and SE over builds) and
        ``layout_cost_change`` with paired SE (below the reference); ``default_vs_reference``
        and ``converged`` (every layout's patch cost within :data:`COST_TOLERANCE` of the
        reference at the workflow's r).
    """
    if default not in variants:
        raise ValueError(
            f"the workflow's r = {default} is not among the variants {sorted(variants)}"
        )
    rs = sorted(variants)
    if rs[-1] <= default:
        raise ValueError(f"the POD study needs an r above the workflow's {default}, got {rs}")
    ref = variants[rs[-1]]
    per_r = {}
    for r in rs:
        ds = variants[r]
        cost = ds["layout_build_cost"]
        k = cost.sizes["build"]
        entry = {
            "attrs": dict(ds.attrs),
            "layout_cost": {
                str(lay): {
                    "mean": float(cost.sel(layout=lay).mean()),
                    "se": float(cost.sel(layout=lay).std(ddof=1) / np.sqrt(k)) if k > 1 else None,
                }
                for lay in ds["layout"].values
            },
        }
        if r != rs[-1]:
            entry["vs_reference"] = compare_meshes(ds, ref)
            entry["layout_cost_change"] = {
                str(lay): _paired_change(
                    cost.sel(layout=lay), ref["layout_build_cost"].sel(layout=lay)
                )
                for lay in ds["layout"].values
            }
        per_r[str(r)] = entry
    out = {"reference_r": rs[-1], "default_r": int(default), "pod_sizes": per_r}
    d = per_r[str(default)]
    out["default_vs_reference"] = d["vs_reference"]
    out["converged"] = bool(
        all(abs(v["change"]) < COST_TOLERANCE for v in d["layout_cost_change"].values())
    )
    out["cost_tolerance"] = COST_TOLERANCE
    return out
