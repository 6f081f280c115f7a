"""Benchmark: the reduced wing model's step with and without its second-order terms.

Run:  python benchmarks/second_order_cost.py [results/wing/model.nc] [config/config.yaml]
One core (BLAS threads pinned to 1). From the model of a run (``wing.nonlinear:
second_order``), one RK4 output step of a batch of B trajectories at the nominal state at
t0, linear theory and second order alternating, three rounds each; prints ms per step per
trajectory, their ratio and the stable substeps of each.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.model import WingModel  # noqa: E402
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.models.wing.study import nominal_dataset, nominal_from_dataset, prepare  # noqa: E402


def per_step(wing, sim, z, seconds: float = 2.0) -> float:
    """Seconds per output step per trajectory of a batch z."""
    rates = np.zeros((z.shape[0], 2))
    start, n = time.perf_counter(), 0
    while time.perf_counter() - start < seconds:
        wing.advance(z, sim.t0, sim.dt, sim.substeps, rates)
        n += 1
    return (time.perf_counter() - start) / n / z.shape[0]


def main(model_path="results/wing/model.nc", config="config/config.yaml"):
    setup = setup_from_config(yaml.safe_load(open(config))["wing"])
    model = WingModel.from_dataset(read_netcdf(model_path))
    if model.second_order is None:
        raise SystemExit(f"{model_path} has no second-order terms (wing.nonlinear: linear)")
    nominal = nominal_from_dataset(nominal_dataset(model, setup))
    runs = {"linear": prepare(model.linear(), setup), "second_order": prepare(model, setup)}
    so = model.second_order
    print(f"m = {model.dim}, r = {so.r}, stress fields {so.g1.shape[0]} + {so.g2.shape[0]}")
    for name, (_, sim) in runs.items():
        print(f"{name}: {sim.substeps} RK4 substeps per dt")
    for B in (4, 44, 160):
        z = np.repeat(nominal.z0[None], B, axis=0)
        times = {name: [] for name in runs}
        for _ in range(3):
            for name, (wing, sim) in runs.items():
                times[name].append(per_step(wing, sim, z))
        lin, sec = (np.median(times[k]) * 1e3 for k in runs)
        print(
            f"B = {B:3d}: linear {lin:.3f} ms, second order {sec:.3f} ms per step and "
            f"trajectory, ratio {sec / lin:.2f}"
        )


if __name__ == "__main__":
    main(*sys.argv[1:])
