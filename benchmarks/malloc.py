"""Benchmark: glibc's malloc thresholds and the placement evaluation.

glibc returns a freed allocation above its (dynamic) mmap threshold to the system and
page-faults the next one back in; NumPy code that makes many temporaries of a few MB (the
evaluation's swap searches on 2520 x 100 Gramians) can spend much of its time there. This
runs what one evaluation job computes for r sensors (``score_case`` of both weights and
``certify.certificates`` on the stored node Gramians of a finished run), each in a fresh
process, alternating the default thresholds and ``GLIBC_TUNABLES`` with a fixed mmap
threshold of 64 MiB and a trim threshold of 256 MiB (what the workflow sets for its jobs,
``workflow/rules/common.smk``), and prints each time, the means and their ratio.

Run:  python benchmarks/malloc.py [results] [--r 16] [--pairs 4]
"""

import argparse
import os
import subprocess
import sys
import time

TUNABLES = "glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456"

WORKLOAD = """
import json, sys, time
from stochgram.io import read_netcdf
from stochgram.models.wing.placement.certify import certificates
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.score import score_case
res, r = sys.argv[1], int(sys.argv[2])
start = time.perf_counter()
paths = {"train": "ensemble", "test": "ensemble_test"}
problems = {
    k: PlacementProblem.from_ensemble(
        read_netcdf(f"{res}/wing/{v}.nc", ["xi_center", "xi_halfdiff"]), d_allowed=1e-3
    )
    for k, v in paths.items()
}
nodes = {
    k: problems[k].stored_node_gramians(read_netcdf(f"{res}/placement/nodes/{v}.nc", ["W"])["W"])
    for k, v in paths.items()
}
cases = []
for w in ("0", "0.1"):
    c = json.load(open(f"{res}/placement/layouts/r{r}_w{w}.json"))
    q = {k: p.with_weight(c["w_nu"]) for k, p in problems.items()}
    cases.append(score_case(c, q["train"], q["test"]))
certificates(problems, r, cases, nodes)
print(time.perf_counter() - start)
"""


def run(results: str, r: int, tunables: bool) -> float:
    env = {k: v for k, v in os.environ.items() if k != "GLIBC_TUNABLES"}
    env.setdefault("OMP_NUM_THREADS", "1")
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    if tunables:
        env["GLIBC_TUNABLES"] = TUNABLES
    out = subprocess.run(
        [sys.executable, "-c", WORKLOAD, results, str(r)],
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    return float(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", nargs="?", default="results")
    ap.add_argument("--r", type=int, default=16, help="sensor count of the evaluation job")
    ap.add_argument("--pairs", type=int, default=4, help="alternating pairs of runs")
    args = ap.parse_args()
    print(f"evaluation workload of r = {args.r} (module imports excluded), one process per run")
    times = {False: [], True: []}
    t0 = time.perf_counter()
    for i in range(args.pairs):
        for tun in (False, True):
            times[tun].append(run(args.results, args.r, tun))
            label = "GLIBC_TUNABLES" if tun else "default      "
            print(f"pair {i + 1}: {label} {times[tun][-1]:.2f} s")
    mean = {k: sum(v) / len(v) for k, v in times.items()}
    print(
        f"mean: default {mean[False]:.2f} s, tunables {mean[True]:.2f} s; "
        f"ratio {mean[False] / mean[True]:.2f} ({time.perf_counter() - t0:.0f} s in all)"
    )


if __name__ == "__main__":
    main()
