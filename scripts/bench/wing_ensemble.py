"""Benchmark: wing model build, ensemble throughput and peak memory (prints figures).

Run:  python scripts/bench/wing_ensemble.py [config/config.yaml]
Uses the config's wing section; one core (BLAS threads pinned to 1).
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import sys  # noqa: E402
import time  # noqa: E402

import yaml  # noqa: E402

from stochgram.models.wing.config import setup_from_config  # noqa: E402
from stochgram.models.wing.plate import build_wing_model  # noqa: E402
from stochgram.models.wing.study import ensemble_dataset, prepare  # noqa: E402


def vm_hwm_mib() -> float:
    with open("/proc/self/status") as fh:
        return next(int(line.split()[1]) for line in fh if line.startswith("VmHWM")) / 1024


def main(path: str = "config/config.yaml") -> None:
    cfg = yaml.safe_load(open(path))["wing"]
    setup = setup_from_config(cfg)
    t = time.perf_counter()
    model = build_wing_model(setup.plate)
    t_build = time.perf_counter() - t
    t = time.perf_counter()
    _, sim, _ = prepare(model, setup)
    t_prepare = time.perf_counter() - t
    per_chunk = -(-setup.builds // setup.chunks)
    t = time.perf_counter()
    ensemble_dataset(model, setup, builds=per_chunk, seed=1)
    t_chunk = time.perf_counter() - t
    trajectories = 4 * per_chunk
    steps = sim.index(sim.t1)
    print(f"{'Ritz vectors m':45s} {model.modes}")
    print(f"{'RK4 substeps per dt':45s} {sim.substeps}")
    print(f"{'model build (assembly, modes, membrane) s':45s} {t_build:.2f}")
    print(f"{'nominal run for C_xi and substeps s':45s} {t_prepare:.2f}")
    print(f"{'one chunk of ' + str(per_chunk) + ' builds s':45s} {t_chunk:.2f}")
    print(f"{'trajectory-steps/s in a chunk':45s} {trajectories * steps / t_chunk:.3g}")
    est = t_build + (setup.chunks / 2) * t_chunk + t_chunk / per_chunk
    print(f"{'estimated K-ensemble wall with -j2 s':45s} {est:.1f}")
    print(f"{'peak RSS MiB':45s} {vm_hwm_mib():.0f}")


if __name__ == "__main__":
    main(*sys.argv[1:])
