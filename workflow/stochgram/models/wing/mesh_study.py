"""Mesh convergence of the quantities the results use (results/wing/mesh_convergence.json).

Every mesh is compared on the same common points (by default the nodes of the paper's 1 mm
grid, which every mesh of the study contains): the nominal stimulus, the mean nu and mean
kappa maps of an ensemble with the same noise on every mesh, and the cost of given sensor
layouts. Values at a point come from the stimulus read as a sensor of the placement problem
reads it: averaged over a patch of side ``sensor_size`` (clipped to the wing at its edges),
or interpolated bilinearly in the point's element for point sensors (``sensor_size = 0``).
The layouts' costs are given for both readings (``layout_cost`` and ``layout_cost_point``):
the point value at the clamped root corners does not converge, the patch mean does.
"""

from __future__ import annotations

import json
import time
from dataclasses import replace

import numpy as np
import xarray as xr

from ... import measures
from ...geometry import interpolate_nodes
from ...io import read_netcdf
from .model import WingModel, build_wing_model
from .placement.domain import PlacementProblem
from .setup import WingSetup
from .study import ensemble_dataset, nominal_dataset, nominal_from_dataset

__all__ = [
    "common_points",
    "compare_meshes",
    "mesh_variant",
    "refined",
    "reused_runs",
    "weighted_layouts",
]


def refined(setup: WingSetup, factor: int) -> WingSetup:
    """The setup on a mesh with ``factor`` times the elements along span and chord (the
    root grading keeps its number of bisections, so its smallest element shrinks too)."""
    p = setup.plate
    plate = replace(
        p, elements_span=factor * p.elements_span, elements_chord=factor * p.elements_chord
    )
    return replace(setup, plate=plate)


def common_points(span: float, chord: float, spacing: float = 1e-3) -> np.ndarray:
    """Points (P, 2) of a uniform grid of the given spacing over the wing (m)."""
    nx, ny = int(round(span / spacing)), int(round(chord / spacing))
    X, Y = np.meshgrid(np.linspace(-span, 0.0, nx + 1), np.linspace(-chord / 2, chord / 2, ny + 1))
    return np.column_stack([X.ravel(), Y.ravel()])


def weighted_layouts(case_files) -> dict[str, list]:
    """The layouts of placement case files, labelled ``"w<w_nu>"`` as :func:`mesh_variant`
    reads them (positions in m)."""
    layouts = {}
    for path in case_files:
        case = json.loads(open(path).read())
        layouts[f"w{case['w_nu']:g}"] = case["positions"]
    return layouts


def reused_runs(inputs) -> dict:
    """The workflow's own runs a variant reuses, as keyword arguments of
    :func:`mesh_variant`: its ``model`` if ``inputs`` (a rule's named inputs) has one, and
    its ``nominal`` run and ``ensemble`` if it has an ensemble."""
    given = {}
    if "model" in inputs.keys():
        given["model"] = WingModel.from_dataset(read_netcdf(inputs.model))
    if "ensemble" in inputs.keys():
        given["nominal"] = read_netcdf(inputs.nominal)
        given["ensemble"] = read_netcdf(inputs.ensemble)
    return given


def mesh_variant(
    setup: WingSetup,
    *,
    builds: int,
    seed,
    layouts: dict[str, np.ndarray],
    sensor_size: float = 0.0,
    model: WingModel | None = None,
    ensemble: xr.Dataset | None = None,
    nominal: xr.Dataset | None = None,
) -> xr.Dataset:
    """Results of one mesh at the common points.

    Builds the model (unless given with its ``nominal`` run and ``ensemble``, e.g. those of
    the workflow), runs ``builds`` builds and evaluates at the common points.

    Parameters
    ----------
    setup : WingSetup
        The study on this mesh.
    builds : int
        Ensemble size K (builds 0..K-1 of ``seed``'s streams).
    layouts : dict
        ``{label: (r, 2) positions in m}``; label ``"w<w_nu>"`` sets the weight of its cost.
    sensor_size : float
        Side of the sensors' patches (m); 0 for point sensors.

    Returns
    -------
    xarray.Dataset
        ``xi`` (time, point) nominal stimulus, ``nu``/``kappa`` (build, point), ``layout_cost``
        (layout), ``layout_build_cost`` (layout, build) and ``layout_cost_point`` (layout,
        the same layouts read by point sensors); attributes: dofs, Ritz vectors,
        C_xi, build and run times (s).
    """
    start = time.perf_counter()
    if model is None:
        model = build_wing_model(**setup.model_args)
    built = time.perf_counter() - start
    if nominal is None:
        nominal = nominal_dataset(model, setup)
    nom = nominal_from_dataset(nominal)
    if ensemble is None:
        ensemble = ensemble_dataset(model, setup, nom, builds=builds, seed=seed)
    ensemble = ensemble.isel(build=slice(0, builds))
    pts = common_points(setup.plate.span, setup.plate.chord)
    problem = PlacementProblem.from_ensemble(ensemble, sensor_size=sensor_size)
    W = problem.point_gramians(pts)  # (P, K, 2, 2)
    xi = interpolate_nodes(model.x, model.y, nom.xi, pts, sensor_size)  # (T, P)
    names = list(layouts)
    costs, point = [], []
    for name in names:
        w_nu = float(name[1:]) if name.startswith("w") else 0.0
        layout = np.asarray(layouts[name])
        costs.append(replace(problem, w_nu=w_nu).build_costs(layout))
        point.append(replace(problem, w_nu=w_nu, sensor_size=0.0).build_costs(layout).mean())
    costs = np.array(costs).reshape(len(names), -1)
    return xr.Dataset(
        {
            "xi": (("time", "point"), xi),
            "nu": (("build", "point"), measures.unobservability_index(W).T),
            "kappa": (("build", "point"), measures.condition_number(W).T),
            "layout_build_cost": (("layout", "build"), costs),
            "layout_cost": (("layout",), costs.mean(axis=1)),
            "layout_cost_point": (("layout",), np.array(point, dtype=float)),
            "px": (("point",), pts[:, 0], {"units": "m"}),
            "py": (("point",), pts[:, 1], {"units": "m"}),
        },
        coords={"layout": names},
        attrs={
            "elements_span": setup.plate.elements_span,
            "elements_chord": setup.plate.elements_chord,
            "root_refinement": setup.plate.root_refinement,
            "sensor_size": float(sensor_size),
            "nodes": int(model.x.size),
            "ritz_vectors": int(model.dim),
            "C_xi": float(nom.C_xi),
            "model_build_s": built,
            "runtime_s": time.perf_counter() - start,
        },
    )


def _median_change(a, b, sel=None):
    r = np.abs(np.asarray(a) / np.asarray(b) - 1)
    return float(np.median(r if sel is None else r[..., sel]))


def compare_meshes(coarse: xr.Dataset, fine: xr.Dataset, root: float = 5e-3) -> dict:
    """Changes from ``coarse`` to ``fine`` (relative to the fine values)."""
    near = np.abs(coarse["px"].values) < root
    nu_c, nu_f = coarse["nu"].mean("build").values, fine["nu"].mean("build").values
    ka_c, ka_f = coarse["kappa"].mean("build").values, fine["kappa"].mean("build").values
    return {
        "nominal_stimulus_max_abs_diff": float(np.abs(coarse["xi"] - fine["xi"]).max()),
        "nu_map_median_change": _median_change(nu_c, nu_f),
        "kappa_map_median_change": _median_change(ka_c, ka_f),
        "root_region_nu_change": _median_change(nu_c, nu_f, near),
        "root_region_kappa_change": _median_change(ka_c, ka_f, near),
        "layout_cost_change": {
            str(k): float(
                coarse["layout_cost"].sel(layout=k) / fine["layout_cost"].sel(layout=k) - 1
            )
            for k in coarse["layout"].values
        },
        "layout_cost_change_point_sensors": {
            str(k): float(
                coarse["layout_cost_point"].sel(layout=k) / fine["layout_cost_point"].sel(layout=k)
                - 1
            )
            for k in coarse["layout"].values
        },
        "C_xi_change": coarse.attrs["C_xi"] / fine.attrs["C_xi"] - 1,
    }


def variant_maps(ds: xr.Dataset) -> xr.Dataset:
    """Mean maps of a variant at its common points, in the layout :func:`.verify.claims`
    reads (``x``, ``y``, ``nu_mean``, ``kappa_mean``)."""
    return xr.Dataset(
        {
            "nu_mean": ("node", ds["nu"].mean("build").values),
            "kappa_mean": ("node", ds["kappa"].mean("build").values),
            "x": ("node", ds["px"].values),
            "y": ("node", ds["py"].values),
        }
    )


def mesh_report(variants: dict[str, xr.Dataset], *, default: str, refine: int) -> dict:
    """The mesh study as numbers: each mesh against its refinement, the workflow's mesh
    under ``default_vs_refined``, every mesh against the finest one, and the paper's
    claims on Fig. 4 on each mesh."""
    from .verify import claims

    names = sorted({k.rsplit("_x", 1)[0] for k in variants if "-" not in k})
    finest = variants[f"{default}_x{refine}"]
    out = {
        "meshes": {k: dict(v.attrs) for k, v in variants.items()},
        "common_points": int(finest.sizes["point"]),
        "builds": int(finest.sizes["build"]),
        "vs_refined": {
            n: compare_meshes(variants[f"{n}_x1"], variants[f"{n}_x{refine}"]) for n in names
        },
        "vs_finest": {
            k: compare_meshes(v, finest) for k, v in variants.items() if v is not finest
        },
        "claims": {k: claims(variant_maps(v)) for k, v in variants.items()},
    }
    out["default_vs_refined"] = out["vs_refined"][default]
    bending = variants.get(f"{default}-bending_x1")
    if bending is not None:  # the old output (bending strain only) against the new one
        out["bending_vs_total_strain"] = compare_meshes(bending, variants[f"{default}_x1"])
    return out
