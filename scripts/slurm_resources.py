"""Regenerate the SLURM profile's per-rule resources from a run's job benchmarks.

Run:  python scripts/slurm_resources.py [results/benchmarks] [profiles/slurm/config.yaml]

Every rule's jobs write ``results/benchmarks/<rule>/<job>.tsv`` (Snakemake's ``benchmark:``).
For each rule the largest measured peak memory (max_rss, MB) and wall time (s) of its jobs
become ``mem_mb = max(500, 2 x max_rss)`` (capped at the node's 8000 MB where 1.25 x max_rss
fits) and ``runtime = max(5, ceil(3 x s / 60))`` min.
Rules listed in GROUPS run several jobs per cluster submission (``group-components``).
The profile is rewritten between its BEGIN/END markers; the rest is kept.
"""

import math
import sys
from pathlib import Path

import pandas as pd

MEM_FACTOR, TIME_FACTOR, MIN_MEM_MB, MIN_MINUTES = 2.0, 3.0, 500, 5
#: The node the profile assumes (docs/running.md: scale-out): a request is capped at its
#: memory where MIN_MARGIN x the measurement still fits, so that every job fits the node.
NODE_MB, MIN_MARGIN = 8000, 1.25
#: Below this peak RSS (MB) the benchmark sampled only the job's shell, not its Python
#: process (which needs more with NumPy loaded); such rules get the minimum memory.
PYTHON_FLOOR_MB = 30
BEGIN, END = "# BEGIN set-resources (scripts/slurm_resources.py)", "# END set-resources"


def measured(bench: Path) -> pd.DataFrame:
    """Largest max_rss (MB) and wall time (s) per rule, with the number of jobs."""
    rows = []
    for rule_dir in sorted(p for p in bench.iterdir() if p.is_dir()):
        tables = [pd.read_csv(f, sep="\t") for f in rule_dir.glob("*.tsv")]
        if not tables:
            continue
        t = pd.concat(tables)
        rows.append(
            {
                "rule": rule_dir.name,
                "jobs": len(tables),
                "max_rss": t["max_rss"].max(),
                "s": t["s"].max(),
            }
        )
    return pd.DataFrame(rows)


def block(table: pd.DataFrame) -> str:
    lines = [BEGIN, "set-resources:"]
    for r in table.itertuples():
        mem = max(MIN_MEM_MB, int(math.ceil(MEM_FACTOR * r.max_rss / 100.0) * 100))
        if mem > NODE_MB and MIN_MARGIN * r.max_rss <= NODE_MB:
            mem = NODE_MB
        minutes = max(MIN_MINUTES, int(math.ceil(TIME_FACTOR * r.s / 60.0)))
        what = f"measured {r.s:.0f} s, {r.max_rss:.0f} MB (largest of {r.jobs})"
        if r.max_rss < PYTHON_FLOOR_MB:  # the job's process ended before the first sample
            what = f"measured {r.s:.1f} s, memory not sampled (jobs under a second; {r.jobs})"
        lines += [
            f"  {r.rule}:  # {what}",
            f"    mem_mb: {mem}",
            f"    runtime: {minutes}",
        ]
    lines.append(END)
    return "\n".join(lines)


def main(bench: str = "results/benchmarks", profile: str = "profiles/slurm/config.yaml") -> None:
    table = measured(Path(bench))
    if table.empty:
        raise SystemExit(f"no benchmarks under {bench}: run the workflow first")
    text = Path(profile).read_text()
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    Path(profile).write_text(head + block(table) + tail)
    print(f"wrote resources of {len(table)} rules into {profile}")


if __name__ == "__main__":
    main(*sys.argv[1:])
