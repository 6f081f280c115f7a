"""Benchmark: the 2 x 2 eigenvalues of the measures, NumPy against the compiled loop.

``stochgram.measures.eigenvalues`` computes 2 x 2 eigenvalues in closed form; where numba is
loaded it runs the same operations as one compiled loop (``_eig2_loop``). This times both on
the arrays a rounding's swap search evaluates (every node's Gramian plus those of 19 other
sensors, on the held-out builds: 2520 x 100 matrices), checks that they agree bit for bit,
and times NumPy's ``hypot`` (the closed form's costly step) against ``sqrt(x^2 + y^2)``.
The NumPy form makes about ten temporaries of 2 MB, so its time depends on the allocator's
state (see ``malloc.py``): it is timed in four blocks, each on a fresh copy of the array.

Run:  python benchmarks/measures.py [results/placement/nodes/ensemble_test.nc]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402

import numpy as np  # noqa: E402
from timing import best  # noqa: E402

from stochgram import measures  # noqa: E402
from stochgram.io import read_netcdf  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("nodes", nargs="?", default="results/placement/nodes/ensemble_test.nc")
    args = ap.parse_args()
    G = np.asarray(read_netcdf(args.nodes, ["W"])["W"].values)
    rest = np.random.default_rng(0).choice(G.shape[0], 19, replace=False)
    W = G[rest].sum(axis=0)[None] + G
    m = W.shape[0] * W.shape[1]
    blocks = []
    for _ in range(4):
        copy = W.copy()
        blocks.append(best(lambda copy=copy: measures._eig2_numpy(copy), 10, warmup=True))
    plain = min(blocks)
    measures._eig2_kernel(measures.JIT_MATRICES)  # load numba and compile (or read the cache)
    compiled = best(lambda: measures.eigenvalues(W), 20, warmup=True)
    same = np.array_equal(
        measures._eig2_numpy(W).view(np.int64), measures.eigenvalues(W).view(np.int64)
    )
    print(
        f"{m} matrices (2 x 2): NumPy {plain * 1e3:.2f} ms (best of each block: "
        + ", ".join(f"{b * 1e3:.2f}" for b in blocks)
        + f" ms), compiled {compiled * 1e3:.2f} ms"
    )
    print(f"ratio NumPy / compiled = {plain / compiled:.2f}; bit for bit equal: {same}")
    x, y = 0.5 * (W[..., 0, 0] - W[..., 1, 1]), W[..., 0, 1]
    x, y = np.ascontiguousarray(x), np.ascontiguousarray(y)
    hyp = best(lambda: np.hypot(x, y), 20, warmup=True)
    root = best(lambda: np.sqrt(x * x + y * y), 20, warmup=True)
    print(
        f"np.hypot {hyp / m * 1e9:.1f} ns per element, sqrt(x^2 + y^2) {root / m * 1e9:.1f} ns "
        f"(not the same numbers); hypot is {hyp / plain:.0%} of the NumPy form"
    )


if __name__ == "__main__":
    main()
