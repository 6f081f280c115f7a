"""The documentation's results pages, rendered from the result files (rule ``docs_results``).

Each page is Markdown (MyST) with tables built from the workflow's JSON and CSV files and the
figures it drew, so that no number on a results page is copied by hand. The pages and the
figures they show go to ``results/docs/``; ``docs/conf.py`` copies them into the docs' source
when the site is built.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pandas as pd

__all__ = [
    "literature_page",
    "markdown_table",
    "newest_reference",
    "performance_page",
    "placement_page",
    "uav_page",
]


def markdown_table(rows: Sequence[Sequence], header: Sequence[str]) -> str:
    """A Markdown table of rows (cells formatted with ``str``)."""
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def _figure(name: str, caption: str) -> str:
    return f"```{{figure}} figures/{name}.png\n:width: 100%\n\n{caption}\n```\n"


def _pm(value: float, se: float, digits: int = 3) -> str:
    """``value ± se``; a dash where the run has no value (e.g. an r the quick run skips)."""
    if value != value:  # NaN
        return "—"
    return f"{value:.{digits}g} ± {se:.2g}"


def uav_page(cost_table: pd.DataFrame, made_by: str) -> str:
    """The UAV results: the ensemble-mean cost per noise level and weight."""
    wide = cost_table.pivot(index="q", columns="w_nu", values="cost")
    rows = [[f"{q:g}", *(f"{v:.4g}" for v in wide.loc[q])] for q in wide.index]
    return (
        f"# UAV wind estimation (paper Sec. 6.1)\n\n{made_by}\n\n"
        "Ensemble-mean cost j = κ + w_ν ν of the UAV's stochastic Gramians per process-noise "
        "level q (m²/s), from `results/uav/cost_table.csv`.\n\n"
        + markdown_table(rows, ["q (m²/s)", *(f"w_ν = {w:g}" for w in wide.columns)])
        + "\n"
        + _figure("uav_measures", "ν and 1/det(W)^(1/n) per noise level (the paper's Fig. 2).")
    )


def placement_page(summary: pd.DataFrame, r: int, made_by: str) -> str:
    """The placement sweep at ``r`` sensors: training and held-out test cost per method."""
    sub = summary[summary["r"] == r].sort_values(["w_nu", "cost_test"])
    rows = [
        [m, f"{w:g}", f"{tr:.4g}", _pm(te, se, 4)]
        for m, w, tr, te, se in sub[
            ["method", "w_nu", "cost_train", "cost_test", "cost_test_se"]
        ].itertuples(index=False)
    ]
    return (
        f"# Sensor placement (paper Sec. 5 and 6.2)\n\n{made_by}\n\n"
        f"Layouts of r = {r} sensors by every method, scored by the ensemble-mean cost on the "
        "training builds and on held-out test builds (± one standard error), from "
        "`results/placement/summary.csv`.\n\n"
        + markdown_table(rows, ["method", "w_ν", "training cost", "test cost"])
        + "\n"
        + _figure("placement_cost", "Test (filled) and training (open) cost against r.")
        + "\n"
        + _figure(f"placement_r{r}", "The optimal layouts over the mean ν map.")
    )


def literature_page(comparison: pd.DataFrame, weber: dict, veins: dict, made_by: str) -> str:
    """Against the literature: Mohren et al. 2018 side by side, Weber et al.'s claims with
    their verdicts, and the layouts on veins against the free wing."""
    mohren = [
        [m, s, r, f"{t:.3g}", _pm(o, se)]
        for m, s, r, t, o, se in comparison[
            ["method", "strain", "r", "mohren2018", "ours", "ours_se"]
        ].itertuples(index=False)
    ]
    claims = [
        [
            name,
            c["source"],
            c["claim"],
            _pm(c["value"], c["se"]),
            f"{c['direction']} {c['threshold']:.3g}",
            f"{c['holds']} ({c['note']})",
        ]
        for name, c in weber["claims"].items()
    ]
    vein_rows = [
        [
            f"κ + {e['w_nu']:g} ν",
            f"{e['veins']['test_cost']:.4g}",
            f"{e['free']['test_cost']:.4g}",
            _pm(e["test_cost_ratio"]["ratio"], e["test_cost_ratio"]["se"]),
        ]
        for e in veins["paper"].values()
    ]
    info = veins["information"]
    vein_rows.append(
        [
            f"{info['objective']} design (held-out MSE, (rad/s)²)",
            _pm(info["veins"]["mse"], info["veins"]["mse_se"]),
            _pm(info["free"]["mse"], info["free"]["mse_se"]),
            _pm(info["mse_ratio"]["ratio"], info["mse_ratio"]["se"]),
        ]
    )
    return (
        f"# Against the literature\n\n{made_by}\n\n"
        "## Mohren et al. 2018: rotation classification\n\n"
        "Cross-validated accuracy (± SE over folds) on this project's wing beside Mohren et "
        "al.'s on theirs, from `results/literature/mohren2018_comparison.csv`.\n\n"
        + markdown_table(mohren, ["method", "strain", "r", "Mohren 2018", "ours"])
        + "\n## Weber et al. 2021 and 2023: the claims\n\n"
        "One statistic per claim with its standard error; *holds* only when it lies on the "
        "claim's side of the threshold by more than two SE (`results/literature/weber.json`).\n\n"
        + markdown_table(claims, ["claim", "source", "says", "ours", "threshold", "verdict"])
        + "\n"
        + _figure("literature", "Accuracy against r (a, b); Weber's statistics (c, d).")
        + f"\n## Sensors on veins\n\nVenation: {veins['venation']}. r = {veins['r']} sensors on "
        "the veins against the free wing, held-out scores and their paired ratio (veins over "
        "free), from `results/literature/veins.json`.\n\n"
        + markdown_table(vein_rows, ["objective", "on veins", "free wing", "ratio"])
        + "\n"
        + _figure("veins", "The layouts on the veins (filled) and on the free wing (open).")
    )


def _clock(seconds: float) -> str:
    m, s = divmod(round(seconds), 60)
    return f"{m}:{s:02d}"


def newest_reference(folder: str | Path) -> Path | None:
    """The newest release reference ``<version>.json`` in ``folder`` (versions compared as
    numbers: 0.10.0 after 0.9.0), or None if there is none."""
    refs = list(Path(folder).glob("*.json"))
    return max(refs, key=lambda p: tuple(int(x) for x in p.stem.split(".")), default=None)


def performance_page(reference: dict, top: int = 12) -> str:
    """The release's reference figures (``benchmarks/reference/<version>.json``, written by
    ``benchmarks/reference.py``): the machine, the default run against its budget with the
    ``top`` rules by job seconds, and the benchmark suite's entries."""
    cpu, run = reference["cpu"], reference["workflow"]
    flags = ", ".join(cpu["isa_flags"]) if cpu["isa_flags"] else "unknown"
    budget = run["budget"]
    met = run["wall_s"] <= budget["wall_s"] and run["job_wall_s"] <= budget["job_wall_s"]
    rules = list(run["rules"].items())
    rows = [
        [f"`{n}`", v["jobs"], f"{v['job_wall_s']:.0f}", f"{v['max_rss_mb']:.0f}"]
        for n, v in rules[:top]
    ]
    rest = rules[top:]
    if rest:
        rows.append(
            [
                f"the other {len(rest)} rules",
                sum(v["jobs"] for _, v in rest),
                f"{sum(v['job_wall_s'] for _, v in rest):.0f}",
                f"{max(v['max_rss_mb'] for _, v in rest):.0f}",
            ]
        )
    rows.append(["**total**", run["jobs"], f"**{run['job_wall_s']:.0f}**", ""])
    return (
        f"## Reference figures of {reference['version']}\n\n"
        f"From `benchmarks/reference/{reference['version']}.json`, written on "
        f"{reference['date'][:10]} at commit `{reference['commit']}`.\n"
        f"Machine: {cpu['model']}, {cpu['cores']} logical cores, instruction-set flags "
        f"{flags}; Python {reference['python']}. The speed probe (a fixed pure-Python loop, "
        "`benchmarks/provenance.py`) took "
        f"{reference['speed_probe_s']:.2f} s when the file was written and "
        f"{run['speed_probe_s']:.2f} s in the session of the run: scale by it to compare "
        "with your machine.\n\n"
        f"**Default run** (`{run['config']}`, `-j{run['cores']}`, commit `{run['commit']}`): "
        f"{_clock(run['wall_s'])} wall, {run['user_cpu_s']:.0f} user CPU-s (Snakemake "
        f"included), {run['job_wall_s']:.0f} job wall-s over {run['jobs']} jobs. Budget: "
        f"{_clock(budget['wall_s'])} wall and {budget['job_wall_s']:.0f} job-s: "
        f"**{'met' if met else 'not met'}**.\n\n"
        + markdown_table(rows, ["rule", "jobs", "job wall-s", "peak memory (MB)"])
        + "\n**The benchmark suite** (`benchmarks/suite.py`, one core, when the file was "
        "written):\n\n"
        + markdown_table(
            [
                [f"`{k}`", e["what"], f"{e['value']:.4g} {e['unit']}"]
                for k, e in reference["suite"].items()
            ],
            ["entry", "measures", "value"],
        )
    )
