"""Benchmark: the full-order check's CG first guess, extrapolated or the last step's w.

Runs the workflow's full-order check (:func:`stochgram.models.wing.full_order.full_order_ensemble`
with the config's builds and substeps, on the workflow's nominal run) twice: with CG starting
from w extrapolated along the BDF2 history (the library's default) and from w itself (0.3.4).
Prints the CG iterations in all, the largest per step and the CPU time of each, their ratio,
and how far the two results are apart: the stimuli relative to their largest magnitude and
the per-node Gramians (largest entry difference relative to the node's largest entry).

Run:  python benchmarks/full_order_guess.py [results/wing/nominal.nc]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.full_order import full_order_ensemble  # noqa: E402
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.models.wing.study import nominal_from_dataset  # noqa: E402
from stochgram.pipeline.config import validate_config  # noqa: E402
from stochgram.seeds import job_seed  # noqa: E402


def main(path: str = "results/wing/nominal.nc") -> None:
    cfg = validate_config(
        yaml.safe_load(open("config/config.yaml")), "workflow/schemas/config.schema.yaml"
    )
    setup = setup_from_config(cfg["wing"])
    fo = cfg["wing"]["full_order"]
    nominal = nominal_from_dataset(read_netcdf(path))
    out = {}
    for extrapolate in (True, False):
        start = time.process_time()
        full = full_order_ensemble(
            setup,
            nominal,
            builds=int(fo["builds"]),
            seed=job_seed(cfg["seed"], "wing"),
            substeps=int(fo["substeps"]),
            extrapolate=extrapolate,
        )
        cpu = time.process_time() - start
        out[extrapolate] = full
        it = full["iterations"]
        label = "extrapolated guess" if extrapolate else "guess w (0.3.4)"
        print(
            f"{label:20s}: {it.sum()} CG iterations, at most {it.max()} per step, {cpu:.1f} CPU-s"
        )
        out[extrapolate]["cpu"] = cpu
    new, old = out[True], out[False]
    print(f"CPU ratio w / extrapolated: {old['cpu'] / new['cpu']:.2f}")
    xi = np.abs(new["xi"] - old["xi"]).max() / np.abs(old["xi"]).max()
    xin = np.abs(new["xi_nominal"] - old["xi_nominal"]).max() / np.abs(old["xi_nominal"]).max()
    W = np.abs(new["W"] - old["W"]).max(axis=(-1, -2)) / np.abs(old["W"]).max(axis=(-1, -2))
    print(
        f"difference: stimuli {xi:.1e}, nominal stimulus {xin:.1e} (of the largest); "
        f"Gramians median {np.median(W):.1e}, largest {W.max():.1e} (of each node's largest entry)"
    )


if __name__ == "__main__":
    main(*sys.argv[1:2])
