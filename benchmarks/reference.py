"""Write a release's reference figures: ``benchmarks/reference/<version>.json``.

The one benchmark file that lives on main, one per release. It holds the machine (CPU
model, core count, instruction-set flags), the commit, the date, the machine's speed probe,
and the figures the docs' Performance page shows (rendered from this file by
:func:`stochgram.pipeline.docs.performance_markdown`):

- ``workflow``: a default run's cost from its job benchmarks (``workflow_cost.rule_costs``)
  with the run's wall and CPU time as ``/usr/bin/time`` measured them, and the commit that
  ran it (passed in: a run takes longer than this script and is made by the user);
- ``suite``: every entry of ``benchmarks/suite.py`` (asv-style ``time_*``/``track_*``),
  measured now, on one core.

Run (after ``/usr/bin/time -f "%e s wall %U user" snakemake -j2`` in RUN):
  python benchmarks/reference.py RUN/results/benchmarks --wall-s W --user-s U \
      --run-commit SHA --run-probe-s P [--out benchmarks/reference/VERSION.json]
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
from pathlib import Path  # noqa: E402

import suite  # noqa: E402
from provenance import ROOT, provenance, version  # noqa: E402
from workflow_cost import rule_costs  # noqa: E402

from stochgram.io import write_json  # noqa: E402

#: The budget of the full default run with -j2 (developers' guide).
BUDGET = {"wall_s": 600.0, "job_wall_s": 1000.0}


def workflow_figures(folder: Path, wall_s: float, user_s: float, commit: str, probe_s: float):
    """The run's totals and per-rule job seconds (wall: exact; the jobs are single-threaded)."""
    table = rule_costs(folder)
    rules = {
        rule: {
            "jobs": int(row.jobs),
            "job_wall_s": round(float(row.wall_s), 1),
            "max_rss_mb": round(float(row.max_rss_mb), 1),
        }
        for rule, row in table.sort_values("wall_s", ascending=False).iterrows()
    }
    return {
        "config": "config/config.yaml",
        "cores": 2,
        "commit": commit,
        "speed_probe_s": probe_s,
        "wall_s": wall_s,
        "user_cpu_s": user_s,
        "jobs": int(table.jobs.sum()),
        "job_wall_s": round(float(table.wall_s.sum()), 1),
        "budget": BUDGET,
        "rules": rules,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("benchmarks", type=Path, help="a default run's results/benchmarks")
    ap.add_argument("--wall-s", type=float, required=True, help="the run's wall time [s]")
    ap.add_argument("--user-s", type=float, required=True, help="the run's user CPU time [s]")
    ap.add_argument("--run-commit", required=True, help="the commit the run ran")
    ap.add_argument(
        "--run-probe-s",
        type=float,
        required=True,
        help="provenance.speed_probe_s measured in the run's session [s]",
    )
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    out = args.out or ROOT / "benchmarks" / "reference" / f"{version()}.json"
    ref = {
        **provenance(),
        "workflow": workflow_figures(
            args.benchmarks, args.wall_s, args.user_s, args.run_commit, args.run_probe_s
        ),
        "suite": suite.run(),
    }
    write_json(ref, out)  # atomic; makes the folder
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
