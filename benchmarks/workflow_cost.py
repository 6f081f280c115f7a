"""Benchmark: where the workflow's time goes, from the job benchmarks of a run.

Reads every ``results/benchmarks/<rule>/<job>.tsv`` (Snakemake's ``benchmark:`` files:
wall seconds ``s``, ``cpu_time`` in CPU-seconds, ``max_rss`` in MB) and prints, per rule,
the number of jobs, the summed wall and CPU seconds, the largest job and the peak memory,
with the totals, and writes them with the machine, commit and date to the git-ignored
``benchmarks/records/`` (``provenance.write_record``); ``--json`` also writes them there.

``cpu_time`` undercounts long jobs. Snakemake samples a job's CPU time every 0.5 s for its
first 15 s and then every 30 s, and records the last sample, so a job that runs longer
than 15 s loses the CPU time since its last sample (up to 30 s). ``cpu_s`` is therefore a
lower bound; ``wall_s`` is exact and, for these single-threaded jobs on a core each, an
upper bound. ``long_jobs`` counts the jobs of a rule that ran past the 15 s. The exact CPU
time of a whole run is the user + system time of ``/usr/bin/time snakemake`` (Snakemake's
own process included).

Run:  python benchmarks/workflow_cost.py [results/benchmarks] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd
from provenance import write_record

#: Snakemake samples a benchmarked job every 0.5 s for 30 samples, then every 30 s.
DENSE_SAMPLING_S = 15.0


def rule_costs(folder: Path) -> pd.DataFrame:
    """Per-rule ``jobs, wall_s, cpu_s, largest_cpu_s, long_jobs, max_rss_mb`` of a benchmarks
    folder (``long_jobs``: wall time above :data:`DENSE_SAMPLING_S`, whose ``cpu_s`` is low)."""
    rows = []
    for f in sorted(folder.glob("*/*.tsv")):
        b = pd.read_csv(f, sep="\t")
        rows.append(
            {
                "rule": f.parent.name,
                "job": f.stem,
                "wall_s": float(b["s"].iloc[-1]),
                "cpu_s": float(b["cpu_time"].iloc[-1]),
                "max_rss_mb": float(pd.to_numeric(b["max_rss"], errors="coerce").iloc[-1]),
            }
        )
    if not rows:
        raise SystemExit(f"no benchmark files under {folder}")
    jobs = pd.DataFrame(rows)
    g = jobs.groupby("rule")
    out = pd.DataFrame(
        {
            "jobs": g.size(),
            "wall_s": g["wall_s"].sum(),
            "cpu_s": g["cpu_s"].sum(),
            "largest_cpu_s": g["cpu_s"].max(),
            "long_jobs": g["wall_s"].agg(lambda w: int((w > DENSE_SAMPLING_S).sum())),
            "max_rss_mb": g["max_rss_mb"].max(),
        }
    )
    return out.sort_values("cpu_s", ascending=False)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?", default="results/benchmarks", type=Path)
    ap.add_argument("--json", type=Path, help="also write the table as JSON")
    args = ap.parse_args()
    table = rule_costs(args.folder)
    with pd.option_context("display.width", 120, "display.max_rows", 100):
        print(table.round(1).to_string())
    total = table[["jobs", "wall_s", "cpu_s", "long_jobs"]].sum()
    print(
        f"\ntotal: {int(total.jobs)} jobs, {total.cpu_s:.0f} CPU-s (sampled: a lower bound), "
        f"{total.wall_s:.0f} wall-s summed over jobs; {int(total.long_jobs)} jobs ran longer "
        f"than {DENSE_SAMPLING_S:g} s, where the sampled CPU time misses up to 30 s each"
    )
    payload = {
        "folder": str(args.folder.resolve()),
        "rules": table.round(3).reset_index().to_dict("records"),
        **total.to_dict(),
    }
    print(f"record: {write_record('workflow_cost', payload)}", file=sys.stderr)
    if args.json:
        args.json.write_text(json.dumps(payload, indent=2))


if __name__ == "__main__":
    main()
