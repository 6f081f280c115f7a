"""Benchmark: sparse LU of the wing's plate stiffness, SuperLU orderings compared.

The stressed-mode solves of the reduction basis (ARPACK shift-invert, hundreds of solves
per tension level) are most of a wing model's build. For the workflow's mesh and its
refinements it prints, per ordering, the factorisation time, the time of one solve, the
fill (nonzeros of L + U) and the relative residual of a solve, and the ratio of the
library's choice (:func:`stochgram.models.wing.fe.factorise`: minimum degree on A^T + A,
symmetric mode) to SuperLU's default (COLAMD).

Run:  python benchmarks/wing_factorisation.py [--refine 1 2]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import scipy.sparse.linalg as sla  # noqa: E402
import yaml  # noqa: E402

from stochgram.models.wing.fe import build_plate, factorise  # noqa: E402
from stochgram.models.wing.mesh_study import refined  # noqa: E402
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.pipeline.config import validate_config  # noqa: E402

SOLVES = 20


def measure(name, make, A, b):
    t = time.perf_counter()
    lu = make(A)
    factor = time.perf_counter() - t
    t = time.perf_counter()
    for j in range(SOLVES):
        x = lu.solve(b[:, j])
    solve = (time.perf_counter() - t) / SOLVES
    residual = np.linalg.norm(A @ x - b[:, SOLVES - 1]) / np.linalg.norm(b[:, SOLVES - 1])
    fill = lu.L.nnz + lu.U.nnz
    print(
        f"  {name:34s} factor {factor:6.2f} s, solve {solve * 1e3:6.1f} ms, "
        f"fill {fill / 1e6:5.1f} M, residual {residual:.1e}"
    )
    return solve


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--refine", type=int, nargs="+", default=[1, 2])
    a = ap.parse_args()
    cfg = validate_config(
        yaml.safe_load(open("config/config.yaml")), "workflow/schemas/config.schema.yaml"
    )
    base = setup_from_config(cfg["wing"])
    for f in a.refine:
        plate = build_plate((refined(base, f) if f > 1 else base).plate)
        A = plate.restrict(plate.K).tocsc()
        b = np.random.default_rng(0).standard_normal((A.shape[0], SOLVES))
        print(f"mesh {cfg['wing']['mesh']} x{f}: {A.shape[0]} free DOFs, {A.nnz} nonzeros")
        default = measure("SuperLU default (COLAMD)", sla.splu, A, b)
        ours = measure("factorise (MMD on A^T+A, symmetric)", factorise, A, b)
        print(f"  solve time ratio default / factorise: {default / ours:.1f}")


if __name__ == "__main__":
    main()
