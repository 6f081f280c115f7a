"""What the first-order in-plane loads change: two workflow result trees side by side.

Run:  python benchmarks/compare_loads.py OLD NEW [r [sensor_size]]

OLD and NEW are the working directories of two default runs (``results/`` inside), e.g. one
with ``wing.loads: undeformed`` (or the 0.4 release) and one with ``first_order``. Prints a
JSON report: the medians of the mean nu and kappa maps over the wing and the root region
(|x| < 5 mm), C_xi, the r-sensor layouts of every w_nu (cost on the training and held-out
builds, mean sensor distance from the root), each old layout's training cost under the new
model, and the full-order check of both.
"""

import json
import sys
from pathlib import Path

import numpy as np

from stochgram.io import read_netcdf
from stochgram.models.wing.placement.domain import PlacementProblem

ROOT = 5e-3


def maps_summary(results: Path) -> dict:
    maps = read_netcdf(results / "wing/maps.nc")
    near = np.abs(maps["x"].values) < ROOT
    out = {}
    for name in ("nu_mean", "kappa_mean", "nu_deterministic", "kappa_deterministic"):
        v = maps[name].values
        out[f"{name}_median"] = float(np.median(v))
        out[f"{name}_root_median"] = float(np.median(v[near]))
    out["C_xi"] = float(read_netcdf(results / "wing/nominal.nc").attrs["C_xi"])
    return out


def layouts(results: Path, r: int) -> dict:
    out = {}
    for path in sorted((results / "placement").glob(f"r{r}_w*.json")):
        case = json.loads(path.read_text())
        pos = np.asarray(case["positions"])
        out[f"w{case['w_nu']:g}"] = {
            "cost_train": case["cost"],
            "cost_test": case["scores"]["pso_ipm"]["cost_test"],
            "cost_test_se": case["scores"]["pso_ipm"]["cost_test_se"],
            "mean_distance_from_root_mm": float(np.mean(-pos[:, 0]) * 1e3),
            "positions": case["positions"],
        }
    return out


def main(old: Path, new: Path, r: int = 12, size: float = 2e-3) -> dict:
    """The report; ``size`` is the sensors' patch side (m) of both runs (the config's
    ``placement.sensor_size``)."""
    report = {"old": str(old), "new": str(new), "r": r}
    a, b = maps_summary(old / "results"), maps_summary(new / "results")
    report["maps"] = {"old": a, "new": b, "new_over_old": {k: b[k] / a[k] for k in a}}
    la, lb = layouts(old / "results", r), layouts(new / "results", r)
    report["layouts"] = {"old": la, "new": lb}
    problem = PlacementProblem.from_file(new / "results/wing/ensemble.nc", sensor_size=size)
    report["old_layouts_under_new_model"] = {
        k: {
            "cost_train": float(
                problem.with_weight(float(k[1:])).build_costs(np.asarray(v["positions"])).mean()
            ),
            "new_layout_cost_train": lb[k]["cost_train"],
        }
        for k, v in la.items()
        if k in lb
    }
    report["full_order"] = {
        name: json.loads((root / "results/wing/full_order.json").read_text())
        for name, root in (("old", old), ("new", new))
    }
    return report


if __name__ == "__main__":
    args = sys.argv[1:]
    extra = [int(args[2])] if len(args) > 2 else []
    extra += [float(args[3])] if len(args) > 3 else []
    print(json.dumps(main(Path(args[0]), Path(args[1]), *extra), indent=1))
