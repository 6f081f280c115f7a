"""Benchmark: wing model build, nominal run, ensemble throughput, full-order stage, memory.

Run:  python benchmarks/wing_ensemble.py [config/config.yaml] [--full-order]
Uses the config's wing section on one core (BLAS threads pinned to 1). With
``--full-order`` it also times the full-order stage and checks its time step: the same
stage at twice the configured BDF2 steps per dt, and the differences between the two
(the reference's own discretisation error).
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from stochgram.models.wing.full_order import (  # noqa: E402
    compare_full_order,
    full_order_ensemble,
)
from stochgram.models.wing.model import build_wing_model  # noqa: E402
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.models.wing.study import (  # noqa: E402
    ensemble_dataset,
    nominal_dataset,
    nominal_from_dataset,
    prepare,
)


def vm_hwm_mib() -> float:
    with open("/proc/self/status") as fh:
        return next(int(line.split()[1]) for line in fh if line.startswith("VmHWM")) / 1024


def row(label: str, value) -> None:
    print(f"{label:55s} {value}")


def main(path: str = "config/config.yaml", *flags: str) -> None:
    cfg = yaml.safe_load(open(path))["wing"]
    setup = setup_from_config(cfg)
    t = time.perf_counter()
    model = build_wing_model(**setup.model_args)
    t_build = time.perf_counter() - t
    t = time.perf_counter()
    nominal = nominal_from_dataset(nominal_dataset(model, setup))
    t_nominal = time.perf_counter() - t
    _, sim = prepare(model, setup)
    per_chunk = -(-setup.builds // setup.chunks)
    t = time.perf_counter()
    ensemble_dataset(model, setup, nominal, builds=per_chunk, seed=1)
    t_chunk = time.perf_counter() - t
    row("mesh nodes / Ritz vectors m", f"{model.x.size} / {model.dim}")
    row("RK4 substeps per dt", sim.substeps)
    row("model build (assembly, membrane, basis) s", f"{t_build:.2f}")
    row("nominal run (C_xi, state at t0), once per workflow s", f"{t_nominal:.2f}")
    row(f"one chunk of {per_chunk} builds s", f"{t_chunk:.2f}")
    row("trajectory-steps/s in a chunk", f"{4 * per_chunk * sim.index(sim.t1) / t_chunk:.3g}")
    est = t_build + t_nominal + (setup.chunks / 2) * t_chunk
    row(f"estimated K = {setup.builds} ensemble wall with -j2 s", f"{est:.1f}")
    if "--full-order" in flags:
        fo = cfg["full_order"]
        seed = np.random.SeedSequence(1)
        runs = {}
        for n in (fo["substeps"], 2 * fo["substeps"]):
            runs[n] = full_order_ensemble(
                setup, nominal, builds=fo["builds"], seed=seed, substeps=n
            )
            row(f"full-order stage, {n} BDF2 steps per dt, s", f"{runs[n]['runtime_s']:.1f}")
        a, b = runs[fo["substeps"]], runs[2 * fo["substeps"]]
        check = compare_full_order(a, b["W"], b["xi_nominal"], model.x)
        row(
            "full order, n vs 2n steps: nominal stimulus max diff",
            f"{check['stimulus_max_abs_diff']:.2e}",
        )
        for key in ("gramian_rel_diff_median", "gramian_rel_diff_p95"):
            row(f"full order, n vs 2n steps: {key} (noisy)", f"{check[key]:.4f}")
            row(
                f"full order, n vs 2n steps: {key} (noise-free)",
                f"{check['deterministic'][key]:.4f}",
            )
    row("peak RSS MiB", f"{vm_hwm_mib():.0f}")


if __name__ == "__main__":
    main(*sys.argv[1:])
