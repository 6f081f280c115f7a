"""Benchmark: how the costly stages grow with the Monte Carlo size K and the sensor count r.

Measures on one core, from a finished run's results (``snakemake -j2`` first):
- the UAV Gramian ensemble of one noise level against its builds K;
- one wing chunk (the stochastic FE builds) against its builds;
- the placement objective (one swarm of 40 layouts) against K (the first K of the 100 test
  builds, for timing only; the exponent taken between K = 40 and 100) and against r;
and fits each as ``a K^b``. It then scales the run's own per-rule job seconds (the wall
time of its single-threaded jobs, ``results/benchmarks`` as ``workflow_cost.py`` sums them;
exact, where Snakemake's sampled ``cpu_time`` undercounts jobs longer than 15 s) to a 10x
Monte Carlo: K = 400 wing builds (training ensemble) and 50 UAV noise levels. A stage is
scaled by the measured exponent of the quantity it depends on (the placement cases and
certificates by the objective's exponent in K, the wing chunks and merges linearly in their
builds, the UAV levels linearly in their number); the stages that do not depend on K stay.

Run:  python benchmarks/scaling.py [results] [--json out.json]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from timing import best  # noqa: E402
from workflow_cost import rule_costs  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.uav import model as uav  # noqa: E402
from stochgram.models.wing.model import WingModel  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.models.wing.study import ensemble_dataset, nominal_from_dataset  # noqa: E402

#: How each rule's cost grows with the training builds K ("K"), the UAV levels ("levels").
DEPENDS = {
    "wing_chunk": "K",
    "wing_merge": "K",
    "wing_maps": "K",
    "placement_case": "objective",
    "placement_evaluate": "objective",
    "placement_layouts": "K",  # the GQR layout's cost on every build
    "placement_qr_basis": "K",  # the GQR snapshot matrix holds every build
    "placement_node_gramians": "K",
    "uav_gramians": "levels",
    "noise_study_uav": "levels",
}


def fit_power(x, y) -> tuple[float, float]:
    """``(a, b)`` of the least-squares fit ``log y = log a + b log x``."""
    b, loga = np.polyfit(np.log(x), np.log(y), 1)
    return float(np.exp(loga)), float(b)


def uav_scaling(cfg: dict) -> dict:
    u = cfg["uav"]
    p = dict(
        airspeed=u["airspeed"],
        eps=u["eps"],
        dt=u["dt"],
        t1=u["t1"],
        x0=u["x0"],
        states_of_interest=u["states_of_interest"],
    )
    Ks = [25, 50, 100, 200]
    secs = [best(lambda K=K: uav.gramian_ensemble(0.1, builds=K, seed=1, **p), 2) for K in Ks]
    return {"K": Ks, "seconds": secs}


def wing_scaling(cfg: dict, results: Path) -> dict:
    setup = setup_from_config(cfg["wing"])
    model = WingModel.from_dataset(read_netcdf(results / "wing/model.nc"))
    nominal = nominal_from_dataset(read_netcdf(results / "wing/nominal.nc"))
    Ks = [2, 5, 10]
    secs = [
        best(lambda K=K: ensemble_dataset(model, setup, nominal, builds=K, seed=1), 1) for K in Ks
    ]
    return {"K": Ks, "seconds": secs}


def objective_scaling(results: Path) -> dict:
    """Seconds per swarm of 40 layouts against K, on the first K builds of the 100 test
    builds (timing only; the same stimulus layout as the training ensemble)."""
    ens = read_netcdf(results / "wing/ensemble_test.nc", variables=["xi_center", "xi_halfdiff"])
    full = PlacementProblem.from_ensemble(ens, w_nu=0.1, compiled=True)
    rng = np.random.default_rng(0)
    lb, ub = full.bounds
    out = {"K": [], "r": [], "seconds_per_swarm": []}
    for K in (10, 20, 40, 100):
        sub = PlacementProblem.from_ensemble(ens.isel(build=slice(0, K)), w_nu=0.1, compiled=True)
        for r in (4, 12, 20):
            X = lb + (ub - lb) * rng.random((40, r, 2))
            out["K"].append(K)
            out["r"].append(r)
            out["seconds_per_swarm"].append(best(lambda s=sub, X=X: s.cost(X), 3))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", default="results", type=Path)
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--json", type=Path, help="also write the figures as JSON")
    args = ap.parse_args()
    cfg = yaml.safe_load(open(args.config))
    res = {
        "uav": uav_scaling(cfg),
        "wing_chunk": wing_scaling(cfg, args.results),
        "objective": objective_scaling(args.results),
    }
    a_u, b_u = fit_power(res["uav"]["K"], res["uav"]["seconds"])
    a_w, b_w = fit_power(res["wing_chunk"]["K"], res["wing_chunk"]["seconds"])
    o = res["objective"]
    # the exponent between the workflow's K = 40 and 100, where the per-call overheads no
    # longer hide the linear growth: the one the 10x estimate extrapolates with
    at12 = [i for i, r in enumerate(o["r"]) if r == 12 and o["K"][i] >= 40]
    _, b_oK = fit_power([o["K"][i] for i in at12], [o["seconds_per_swarm"][i] for i in at12])
    at40 = [i for i, K in enumerate(o["K"]) if K == 40]
    _, b_or = fit_power([o["r"][i] for i in at40], [o["seconds_per_swarm"][i] for i in at40])
    res["fits"] = {
        "uav_level_exponent_K": b_u,
        "uav_level_seconds_per_build": a_u * 100**b_u / 100,
        "wing_chunk_exponent_K": b_w,
        "wing_seconds_per_build": a_w * 10**b_w / 10,
        "objective_exponent_K": b_oK,
        "objective_exponent_r": b_or,
    }
    print("stage                          K or r      seconds")
    for K, s in zip(res["uav"]["K"], res["uav"]["seconds"], strict=True):
        print(f"UAV level (builds)             K={K:<8d} {s:8.3f}")
    for K, s in zip(res["wing_chunk"]["K"], res["wing_chunk"]["seconds"], strict=True):
        print(f"wing chunk (builds)            K={K:<8d} {s:8.3f}")
    for K, r, s in zip(o["K"], o["r"], o["seconds_per_swarm"], strict=True):
        print(f"objective, 40 layouts          K={K:<3d} r={r:<3d} {s:8.4f}")
    for k, v in res["fits"].items():
        print(f"{k:40s} {v:.4g}")

    costs = rule_costs(args.results / "benchmarks")
    K0 = cfg["wing"]["simulation"]["builds"]
    L0 = len(cfg["uav"]["noise_levels"])
    factor = {"K": 400 / K0, "objective": (400 / K0) ** b_oK, "levels": 50 / L0}
    scaled = {}
    for rule, row in costs.iterrows():
        dep = DEPENDS.get(rule)
        scaled[rule] = {
            "job_s": float(row.wall_s),
            "depends_on": dep or "-",
            "job_s_10x": float(row.wall_s * (factor[dep] if dep else 1.0)),
            "jobs": int(row.jobs),
        }
    total, total10 = (sum(v[k] for v in scaled.values()) for k in ("job_s", "job_s_10x"))
    res["ten_x"] = {"rules": scaled, "job_s": total, "job_s_10x": total10, "factors": factor}
    print(f"\n{'rule':28s} {'grows with':>10s} {'job s':>9s} {'10x MC':>9s}")
    for rule, v in sorted(scaled.items(), key=lambda kv: -kv[1]["job_s_10x"]):
        print(f"{rule:28s} {v['depends_on']:>10s} {v['job_s']:9.0f} {v['job_s_10x']:9.0f}")
    print(
        f"{'total':28s} {'':>10s} {total:9.0f} {total10:9.0f}  "
        f"(one 2-core machine: about {total10 / 2 / 60:.0f} min of ideal -j2 wall)"
    )
    if args.json:
        args.json.write_text(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
