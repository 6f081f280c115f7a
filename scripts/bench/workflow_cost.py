"""Benchmark: where the workflow's time goes, from the job benchmarks of a run.

Reads every ``results/benchmarks/<rule>/<job>.tsv`` (Snakemake's ``benchmark:`` files:
wall seconds ``s``, ``cpu_time`` in CPU-seconds, ``max_rss`` in MB) and prints, per rule,
the number of jobs, the summed wall and CPU seconds, the largest job and the peak memory,
with the totals; ``--json`` also writes them.

Run:  python scripts/bench/workflow_cost.py [results/benchmarks] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd


def rule_costs(folder: Path) -> pd.DataFrame:
    """Per-rule ``jobs, wall_s, cpu_s, largest_cpu_s, max_rss_mb`` of a benchmarks folder."""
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
    total = table[["jobs", "wall_s", "cpu_s"]].sum()
    print(
        f"\ntotal: {int(total.jobs)} jobs, {total.cpu_s:.0f} CPU-s, {total.wall_s:.0f} wall-s "
        "summed over jobs"
    )
    if args.json:
        args.json.write_text(
            json.dumps(
                {"rules": table.round(3).reset_index().to_dict("records"), **total.to_dict()},
                indent=2,
            )
        )


if __name__ == "__main__":
    main()
