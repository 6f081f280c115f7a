"""Benchmark: placement objective throughput (batched vs per-layout loop) and our PSO vs
pymoo's PSO at the same evaluation budget.

Run:  python benchmarks/placement.py [results/wing/ensemble.nc]
pymoo is optional (pip install pymoo); without it only our PSO is measured.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402
from stochgram.placement.pso import pso  # noqa: E402

R, PARTICLES, ITERATIONS, SEEDS = 12, 40, 100, (1, 2, 3)


def throughput(problem: PlacementProblem) -> None:
    rng = np.random.default_rng(0)
    lb, ub = problem.bounds
    L = lb + rng.random((400, R, 2)) * (ub - lb)
    problem.cost(L[:10])
    t = time.perf_counter()
    problem.cost(L)
    batched = L.shape[0] / (time.perf_counter() - t)
    t = time.perf_counter()
    for layout in L[:40]:
        problem.cost(layout[None])
    loop = 40 / (time.perf_counter() - t)
    print(
        f"objective, r = {R}, K = {problem.builds}: {batched:.0f} layouts/s batched, "
        f"{loop:.0f} layouts/s one at a time, ratio {batched / loop:.1f}"
    )


def ours(problem, seed):
    lb, ub = problem.bounds
    res = pso(
        lambda X: problem.cost(X.reshape(-1, R, 2)),
        np.tile(lb, R),
        np.tile(ub, R),
        particles=PARTICLES,
        iterations=ITERATIONS,
        rng=np.random.default_rng(seed),
    )
    return res.cost


def pymoo_pso(problem, seed):
    from pymoo.algorithms.soo.nonconvex.pso import PSO
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    lb, ub = problem.bounds

    class P(Problem):
        def __init__(self):
            super().__init__(n_var=2 * R, n_obj=1, xl=np.tile(lb, R), xu=np.tile(ub, R))

        def _evaluate(self, X, out, *args, **kwargs):
            out["F"] = problem.cost(X.reshape(-1, R, 2))

    res = minimize(
        P(), PSO(pop_size=PARTICLES), ("n_gen", ITERATIONS + 1), seed=seed, verbose=False
    )
    return float(res.F[0])


def main(path="results/wing/ensemble.nc"):
    ens = read_netcdf(path, variables=["xi_center", "xi_halfdiff"])
    for w in (0.0, 0.1):
        problem = PlacementProblem.from_ensemble(ens, w_nu=w, compiled=True)
        if w == 0.0:
            throughput(problem)
        for name, fn in (("ours", ours), ("pymoo", pymoo_pso)):
            try:
                t = time.perf_counter()
                costs = [fn(problem, s) for s in SEEDS]
                dt = (time.perf_counter() - t) / len(SEEDS)
            except ImportError:
                print(f"{name}: not installed")
                continue
            print(
                f"w_nu = {w:g}, r = {R}, {PARTICLES} particles x {ITERATIONS} iterations, "
                f"{name:5s}: best {min(costs):.6g}, mean {np.mean(costs):.6g}, "
                f"{dt:.1f} s per run"
            )


if __name__ == "__main__":
    main(*sys.argv[1:])
