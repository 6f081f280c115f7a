"""Benchmark: which placement strategy generalises to held-out builds (prints test costs).

Run:  python benchmarks/placement_generalisation.py [results] [r ...]
Needs a finished workflow run (``results/wing/ensemble.nc``, ``ensemble_test.nc`` and the
sweep's case files). For each r and w_nu it prints the held-out test cost (mean +- standard
error over the test builds) of:

- the sweep's layouts (PSO + interior point fitted on all K training builds, and the grid
  and greedy baselines), as stored;
- a validation split: the same optimiser fitted on the first half of the training builds,
  the final layout chosen on the second half among the PSO runs, the refined best run and
  the grid layout (all of them fitted on the first half).

No step of either strategy reads the test builds; only the scoring does.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement.baselines import grid  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402
from stochgram.placement.pso import pso  # noqa: E402
from stochgram.placement.refine import refine  # noqa: E402

VARIABLES = ["xi_center", "xi_halfdiff"]


def pso_runs(problem, r, seed, init, runs=3, particles=40, iterations=100):
    lb, ub = problem.bounds

    def f(X):
        return problem.cost(X.reshape(X.shape[0], r, 2))

    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(runs)]
    return [
        pso(
            f,
            np.tile(lb, r),
            np.tile(ub, r),
            particles=particles,
            iterations=iterations,
            rng=rngs[k],
            init=init if k == 0 else None,
        ).x.reshape(r, 2)
        for k in range(runs)
    ]


def main(results: str = "results", *rs: str) -> None:
    res = Path(results)
    ds = read_netcdf(res / "wing/ensemble.nc", VARIABLES)
    K = ds.sizes["build"]
    fit = PlacementProblem.from_ensemble(ds.isel(build=slice(0, K // 2)), compiled=True)
    val = PlacementProblem.from_ensemble(ds.isel(build=slice(K // 2, K)), compiled=True)
    test = PlacementProblem.from_ensemble(read_netcdf(res / "wing/ensemble_test.nc", VARIABLES))
    print(
        f"training builds {K} (validation split {K // 2} + {K - K // 2}), test builds "
        f"{test.builds}; test cost: mean +- standard error"
    )
    for r in map(int, rs or ("3", "12")):
        for w in (0.0, 0.1):
            case = json.loads((res / f"placement/train/r{r}_w{w:g}.json").read_text())
            tw, fw, vw = (p.with_weight(w) for p in (test, fit, val))

            def score(layout, tw=tw):
                c = tw.build_costs(np.asarray(layout))
                return f"{c.mean():.4g} +- {c.std(ddof=1) / np.sqrt(c.size):.2g}"

            start = time.perf_counter()
            g = grid(fw, r)
            cands = pso_runs(fw, r, 11, g.positions.ravel()[None])
            best = min(cands, key=lambda L: fw.cost(L[None])[0])
            cands += [refine(fw, best)["layout"], g.positions]
            choice = cands[int(np.argmin([vw.cost(L[None])[0] for L in cands]))]
            print(f"r = {r:2d}, w_nu = {w:g} ({time.perf_counter() - start:.0f} s)")
            print(f"  {'sweep: PSO + IPM on all training builds':48s} {score(case['positions'])}")
            for m in ("grid", "greedy"):
                print(f"  {'sweep: ' + m:48s} {score(case['baselines'][m]['positions'])}")
            print(f"  {'validation split: chosen layout':48s} {score(choice)}")
            print(f"  {'validation split: refined best on half':48s} {score(cands[-2])}")


if __name__ == "__main__":
    main(*sys.argv[1:])
