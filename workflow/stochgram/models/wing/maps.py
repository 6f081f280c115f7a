"""Post-processing of wing ensembles: merging chunks, reconstructing xi, per-node maps."""

from __future__ import annotations

import numpy as np
import xarray as xr

from ... import measures

__all__ = ["maps_dataset", "merge_ensembles", "xi_from_dataset"]


def merge_ensembles(parts: list[xr.Dataset]) -> xr.Dataset:
    """Concatenate chunk datasets along ``build`` (sorted by build index)."""
    ds = xr.concat(
        parts,
        dim="build",
        data_vars="minimal",
        coords="minimal",
        compat="override",
        join="override",
    )
    if np.any(np.diff(ds["build"].values) < 0):  # sortby copies every field: only if needed
        ds = ds.sortby("build")
    if len(np.unique(ds["build"].values)) != ds.sizes["build"]:
        raise ValueError("the chunks overlap: a build index occurs twice")
    return ds


def xi_from_dataset(ds: xr.Dataset) -> np.ndarray:
    """Reconstruct ``xi`` (K, 4, T, nodes) in float64 from centre and half-difference."""
    dims = ("build", "state", "time", "node")
    c = ds["xi_center"].transpose(*dims).values.astype(float)
    h = ds["xi_halfdiff"].transpose(*dims).values.astype(float)
    xi = np.empty((c.shape[0], 4, *c.shape[2:]))
    xi[:, 0::2] = c + h
    xi[:, 1::2] = c - h
    return xi


def maps_dataset(ensemble: xr.Dataset, deterministic: xr.Dataset) -> xr.Dataset:
    """Per-node ensemble statistics of nu and kappa and the noise-free values."""
    W = ensemble["W"].values
    nu, kappa = measures.unobservability_index(W), measures.condition_number(W)
    Wd = deterministic["W"].values[0]
    data = {}
    for name, v, unit in (("nu", nu, "(rad/s)^2 / s"), ("kappa", kappa, "1")):
        data[f"{name}_mean"] = (("node",), v.mean(axis=0), {"units": unit})
        data[f"{name}_std"] = (
            ("node",),
            v.std(axis=0, ddof=1) if v.shape[0] > 1 else np.zeros(v.shape[1]),
            {"units": unit},
        )
        data[f"{name}_median"] = (("node",), np.median(v, axis=0), {"units": unit})
    data["nu_deterministic"] = (
        ("node",),
        measures.unobservability_index(Wd),
        {"units": "(rad/s)^2 / s"},
    )
    data["kappa_deterministic"] = (("node",), measures.condition_number(Wd), {"units": "1"})
    data["energy_mean"] = (
        ("node",),
        np.trace(W, axis1=-2, axis2=-1).mean(axis=0),
        {"long_name": "mean output energy, trace of the node Gramian", "units": "s / (rad/s)^2"},
    )
    data["x"] = ensemble["x"]
    data["y"] = ensemble["y"]
    ds = xr.Dataset(data, coords={"node": ensemble["node"].values})
    ds.attrs.update({"builds": int(W.shape[0])})
    return ds
