"""Benchmark: loading a wing ensemble into the placement objective, node-major vs build-major.

The ensembles are stored node-major, ``(node, build, state, time)``, so that
``PlacementProblem.from_ensemble`` reads every node's samples as one contiguous row; files
written before 0.3.1 are build-major, ``(build, state, time, node)``, and need a transpose of
the whole field. This times both on the same data (in memory, C-contiguous, best of
``--repeat``), checks that they give the same arrays, and times the merge of chunks that
arrive in order (no reordering) against out of order (``sortby`` copies every field).

Run:  python benchmarks/ensemble_layout.py [results/wing/ensemble.nc ...]
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from timing import best  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.maps import merge_ensembles  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402

FIELDS = ("xi_center", "xi_halfdiff")


def contiguous(ds: xr.Dataset, dims: tuple[str, ...]) -> xr.Dataset:
    """The stimulus fields of ``ds`` laid out in memory in the order ``dims``."""
    out = ds[list(FIELDS) + ["x", "y"]].copy()
    for name in FIELDS:
        out[name] = (dims, np.ascontiguousarray(ds[name].transpose(*dims).values))
    return out


def main() -> None:
    cpu = time.process_time  # CPU time of this process (the loads are single-threaded)
    ap = argparse.ArgumentParser()
    default = ["results/wing/ensemble.nc", "results/wing/ensemble_test.nc"]
    ap.add_argument("ensembles", nargs="*", type=Path, default=[Path(p) for p in default])
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print(
        f"{'file':32s} {'builds':>6s} {'build-major s':>14s} {'node-major s':>13s} {'ratio':>7s}"
    )
    for path in a.ensembles:
        ds = read_netcdf(path, list(FIELDS))
        node = contiguous(ds, ("node", "build", "state", "time"))
        build = contiguous(ds, ("build", "state", "time", "node"))
        p_node, p_build = (
            PlacementProblem.from_ensemble(node),
            PlacementProblem.from_ensemble(build),
        )
        same = all(
            np.array_equal(a, b) for a, b in zip(p_node.grids(), p_build.grids(), strict=True)
        )
        if not same:
            raise SystemExit(f"{path}: the two layouts give different problems")
        t_b = best(lambda b=build: PlacementProblem.from_ensemble(b), a.repeat, clock=cpu)
        t_n = best(lambda n=node: PlacementProblem.from_ensemble(n), a.repeat, clock=cpu)
        print(f"{str(path):32s} {ds.sizes['build']:6d} {t_b:14.3f} {t_n:13.3f} {t_b / t_n:7.1f}")
    # merge: chunks of 20 builds of the last ensemble, in order and reversed
    parts = [node.isel(build=slice(s, s + 20)) for s in range(0, node.sizes["build"], 20)]
    t_in = best(lambda: merge_ensembles(parts), a.repeat, clock=cpu)
    t_out = best(lambda: merge_ensembles(parts[::-1]), a.repeat, clock=cpu)
    print(f"merge of {len(parts)} chunks: in order {t_in:.3f} s, out of order {t_out:.3f} s")


if __name__ == "__main__":
    main()
