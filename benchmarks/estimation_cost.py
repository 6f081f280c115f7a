"""Benchmark: the estimation study's simulations batched or one group at a time, and the
judge's estimators per layout.

Run:  python benchmarks/estimation_cost.py [RESULTS] [config/config.yaml]
        [--realisations R] [--process P] [--horizon H] [--layouts N]

One core (BLAS threads pinned to 1). From a default run's ``RESULTS`` (``wing/model.nc``,
``wing/nominal.nc``, ``estimation/runs.nc``, ``placement/layouts/``):

1. the groups of ``readout.estimation_runs`` (the 10 noise-free runs, R truth realisations,
   P process realisations) over a horizon H from t0, stepped as one batch
   (``simulate.histories_batch``) and one group at a time, alternating, two rounds each;
   prints the seconds of each, their ratio and the largest difference of the histories
   relative to their largest value;
2. the held-out judge's estimates (``judge.estimate``) of the first N paper layouts of the
   run at its first horizon, for both output models: seconds per layout.

Writes the figures with the machine, commit and date to ``benchmarks/records/``.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from provenance import write_record  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.design import EstimationProblem  # noqa: E402
from stochgram.models.wing.judge import estimate  # noqa: E402
from stochgram.models.wing.model import WingModel  # noqa: E402
from stochgram.models.wing.readout import (  # noqa: E402
    JUDGE_LABEL,
    PROCESS_LABEL,
    Readout,
    estimation_groups,
)
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.models.wing.simulate import histories_batch  # noqa: E402
from stochgram.models.wing.study import nominal_from_dataset, prepare  # noqa: E402
from stochgram.seeds import job_seed  # noqa: E402


def simulation(results: Path, cfg: dict, R: int, P: int, horizon: float) -> dict:
    setup = setup_from_config(cfg["wing"])
    model = WingModel.from_dataset(read_netcdf(results / "wing/model.nc"))
    nominal = nominal_from_dataset(read_netcdf(results / "wing/nominal.nc"))
    sim = replace(setup.simulation, t1=horizon, t_end=setup.simulation.t0 + horizon)
    wing, sim = prepare(model, replace(setup, simulation=sim))
    est = cfg["estimation"]["placement"]
    groups, _ = estimation_groups(
        setup.Q,
        sim.eps,
        delta=est["delta"],
        realisations=R,
        seed=job_seed(cfg["seed"], *JUDGE_LABEL),
        process_builds=P,
        process_seed=job_seed(cfg["seed"], *PROCESS_LABEL),
        model_range=est["model_range"],
    )
    times = {"batched": [], "one_group_at_a_time": []}
    for _ in range(2):
        start = time.perf_counter()
        together = histories_batch(wing, sim, nominal, groups)
        times["batched"].append(time.perf_counter() - start)
        start = time.perf_counter()
        alone = [histories_batch(wing, sim, nominal, [g])[0] for g in groups]
        times["one_group_at_a_time"].append(time.perf_counter() - start)
    diff = max(
        float(np.max(np.abs(a - b)) / np.max(np.abs(b)))
        for a, b in zip(together, alone, strict=True)
    )
    best = {k: min(v) for k, v in times.items()}
    out = {
        "trajectories": [int(np.prod(q.shape[:2])) for q in together],
        "steps": sim.index(sim.t0 + sim.t1) - sim.index(sim.t0),
        "seconds": best,
        "ratio_one_at_a_time_over_batched": best["one_group_at_a_time"] / best["batched"],
        "largest_relative_difference": diff,
    }
    print(
        f"simulation: groups of {out['trajectories']} trajectories over {out['steps']} steps: "
        f"batched {best['batched']:.1f} s, one group at a time "
        f"{best['one_group_at_a_time']:.1f} s, ratio {out['ratio_one_at_a_time_over_batched']:.2f}"
        f", largest difference {diff:.1e} of the largest value"
    )
    return out


def judge(results: Path, cfg: dict, n_layouts: int) -> dict:
    est = cfg["estimation"]["placement"]
    runs = read_netcdf(results / "estimation/runs.nc")
    problem = EstimationProblem(
        runs, Readout.from_dataset(runs, cfg["placement"]["sensor_size"]), est["spike_bin"]
    )
    truth = runs["truth"].values
    paths = sorted((results / "placement/layouts").glob("*.json"))[:n_layouts]
    layouts = [np.asarray(json.loads(p.read_text())["positions"]) for p in paths]
    h = est["horizons"][0]
    out = {}
    for output, sigma in (("probability", est["sigma_y"][0]), ("spikes", None)):
        rng = np.random.default_rng(0)
        start = time.perf_counter()
        for pos in layouts:
            estimate(problem, truth, pos, output, h, rng, sigma_y=sigma)
        out[output] = (time.perf_counter() - start) / len(layouts)
        print(f"judge, {output}: {out[output]:.2f} s per layout ({len(layouts)} layouts, {h} s)")
    return {"seconds_per_layout": out, "layouts": len(layouts), "horizon_s": h}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", default="results", type=Path)
    ap.add_argument("config", nargs="?", default="config/config.yaml")
    ap.add_argument("--realisations", type=int, default=16)
    ap.add_argument("--process", type=int, default=8)
    ap.add_argument("--horizon", type=float, default=0.04)
    ap.add_argument("--layouts", type=int, default=6)
    args = ap.parse_args(argv)
    cfg = yaml.safe_load(open(args.config))
    payload = {
        "simulation": simulation(args.results, cfg, args.realisations, args.process, args.horizon),
        "judge": judge(args.results, cfg, args.layouts),
    }
    print(f"record: {write_record('estimation_cost', payload)}", file=sys.stderr)


if __name__ == "__main__":
    main()
