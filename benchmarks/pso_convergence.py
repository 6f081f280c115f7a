"""Benchmark: how much PSO and refinement budget the wing's placement cases need.

For a sample of cases (r, w_nu) it runs the workflow's PSO runs with the workflow's seeds
(run 0 seeded with the grid layout, as `placement_case`), records each run's best cost
after every iteration, and refines the seeded run's best at several iteration counts and
with several refinement budgets. It prints, per case, the final cost of each budget
relative to the former default budget (3 runs x 100 iterations, refinement maxiter 100),
the iteration after which the seeded run no longer improves by more than 1e-6 relative,
where a seeded run with early stopping (``patience``) would stop and what it loses, and the
CPU time of each part. The PSO budget in config/config.yaml (``runs``, ``patience``) is set
from this table and from the histories of a full sweep (``pso_history`` in the case files).

Run:  python benchmarks/pso_convergence.py [results/wing/ensemble.nc] [--cases 2:0,12:0.1]
      python benchmarks/pso_convergence.py --histories results/placement  (replay only)
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement.baselines import grid  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402
from stochgram.models.wing.placement.sweep import case_seeds  # noqa: E402
from stochgram.placement.pso import pso  # noqa: E402
from stochgram.placement.refine import refine  # noqa: E402

RUNS = 3  # the former default: run 0 seeded with the grid layout, two from random swarms
ITERATIONS = (0, 10, 25, 50, 100)  # PSO iterations of the seeded run before refinement
MAXITER = (30, 50, 100)  # refinement budgets tried on the 100-iteration result
PATIENCE = (10, 20, 30)  # early stops of the seeded run (iterations without improvement)


def settle(history, rtol=1e-6):
    """First iteration after which the best cost improves by less than rtol (relative)."""
    h = np.asarray(history)
    later = np.abs(h - h[-1]) > rtol * abs(h[-1])
    return int(np.nonzero(later)[0][-1] + 1) if later.any() else 0


def early_stop(history, patience):
    """Iteration at which a run with ``patience`` stops, and its best cost (the prefix of
    the full run's history, as :func:`stochgram.placement.pso.pso` stops)."""
    stale = 0
    for it in range(1, len(history)):
        stale = stale + 1 if history[it] >= history[it - 1] else 0
        if stale >= patience:
            return it, history[it]
    return len(history) - 1, history[-1]


def case(problem, r, seed, cfg):
    p = cfg["placement"]["pso"]
    opts = {k: p[k] for k in ("particles", "inertia", "c1", "c2", "vmax")}
    dom = problem.domain()
    lb, ub = dom.bounds

    def f(X):
        return dom.cost(X.reshape(X.shape[0], r, 2))

    t = time.process_time()
    init = grid(problem, r, problem.node_gramians()).positions
    t_grid = time.process_time() - t
    rngs = case_seeds(seed, r, problem.w_nu)[0].spawn(RUNS)
    runs, t = [], time.process_time()
    for k in range(RUNS):
        runs.append(
            pso(
                f,
                np.tile(lb, r),
                np.tile(ub, r),
                iterations=100,
                rng=np.random.default_rng(rngs[k]),
                init=init.ravel()[None] if k == 0 else None,
                **opts,
            )
        )
    t_pso = (time.process_time() - t) / RUNS
    out = {
        "r": r,
        "w_nu": problem.w_nu,
        "grid": float(dom.cost(init[None])[0]),
        "run_costs": [x.cost for x in runs],
        "seeded_settles_at": settle(runs[0].history),
        "patience": {
            P: dict(zip(("stops_at", "cost"), early_stop(runs[0].history, P), strict=True))
            for P in PATIENCE
        },
        "cpu_grid_s": t_grid,
        "cpu_pso_run_s": t_pso,
        "refined": {},
    }
    best = min(runs, key=lambda x: x.cost)
    t = time.process_time()
    ref = refine(dom, best.x.reshape(r, 2), maxiter=100)
    out["cpu_refine100_s"] = time.process_time() - t
    out["refined"]["3 runs x 100, maxiter 100 (default)"] = ref["cost"]
    for it in ITERATIONS:
        res = pso(
            f,
            np.tile(lb, r),
            np.tile(ub, r),
            iterations=max(it, 1),
            rng=np.random.default_rng(rngs[0]),
            init=init.ravel()[None],
            **opts,
        )
        x = init if it == 0 else res.x.reshape(r, 2)
        for m in MAXITER if it == 100 else (100,):
            out["refined"][f"1 run x {it}, maxiter {m}"] = refine(dom, x, maxiter=m)["cost"]
    return out


def sweep_patience(directory: str, patience=(10, 20, 30, 40, 50)) -> None:
    """Early stopping replayed on a finished sweep's PSO histories (``pso_history`` of
    ``<directory>/train/r*_w*.json``): per patience, the share of the sweep's PSO iterations
    it would save and the cases whose PSO result it would make worse, by how much."""
    cases = [
        json.loads(p.read_text()) for p in sorted(Path(directory, "train").glob("r*_w*.json"))
    ]
    total = sum(len(c["pso_history"]) - 1 for c in cases)
    print(f"{len(cases)} cases of {directory}, {total} PSO iterations in all")
    for P in patience:
        saved, worse = 0, []
        for c in cases:
            h = c["pso_history"]
            stop, cost = early_stop(h, P)
            saved += len(h) - 1 - stop
            if cost > h[-1]:
                worse.append((c["r"], c["w_nu"], (cost - h[-1]) / h[-1]))
        top = max((x[2] for x in worse), default=0.0)
        print(
            f"  patience {P:3d}: saves {saved / total:5.1%} of the iterations; worse PSO result "
            f"in {len(worse)} cases, by up to {top:.1e} relative"
            + "".join(f"\n      r = {r}, w_nu = {w:g}: {d:+.1e}" for r, w, d in worse)
        )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ensemble", nargs="?", default="results/wing/ensemble.nc")
    ap.add_argument("--cases", default="1:0,3:0,12:0,20:0,1:0.1,3:0.1,12:0.1,20:0.1")
    ap.add_argument("--json", default=None, help="also write the table to this file")
    ap.add_argument(
        "--histories",
        default=None,
        metavar="DIR",
        help="only replay early stopping on the PSO histories of a finished sweep "
        "(e.g. results/placement) instead of running cases",
    )
    a = ap.parse_args()
    if a.histories:
        sweep_patience(a.histories)
        return
    cfg = yaml.safe_load(open("config/config.yaml"))
    ens = read_netcdf(a.ensemble, variables=["xi_center", "xi_halfdiff"])
    rows = []
    for spec in a.cases.split(","):
        r, w = spec.split(":")
        problem = PlacementProblem.from_ensemble(
            ens,
            w_nu=float(w),
            d_allowed=cfg["placement"]["d_allowed"],
            penalty=cfg["placement"]["penalty"],
            compiled=True,
        )
        row = case(problem, int(r), cfg["seed"], cfg)
        rows.append(row)
        ref = row["refined"]["3 runs x 100, maxiter 100 (default)"]
        print(
            f"r={row['r']:2d} w_nu={row['w_nu']:g}: grid {row['grid']:.6g}, PSO runs "
            f"{', '.join(f'{c:.6g}' for c in row['run_costs'])}; seeded run settles at "
            f"iteration {row['seeded_settles_at']}; CPU-s grid {row['cpu_grid_s']:.1f}, "
            f"PSO run {row['cpu_pso_run_s']:.1f}, refinement {row['cpu_refine100_s']:.1f}"
        )
        final = row["run_costs"][0]
        for P, v in row["patience"].items():
            print(
                f"    seeded run with patience {P}: stops at iteration {v['stops_at']}, best "
                f"{v['cost']:.8g} ({(v['cost'] - final) / final:+.2e} relative to 100 iterations)"
            )
        for k, v in row["refined"].items():
            print(f"    {k:36s} {v:.8g}  ({(v - ref) / ref:+.2e} relative to the default)")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=1)


if __name__ == "__main__":
    main()
