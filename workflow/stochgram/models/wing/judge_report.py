"""The placement-for-estimation study as tables and claims (results/estimation/).

Reads the judge's tables and per-realisation errors (:mod:`.judge`) and the designs
(:mod:`.design`). Every comparison of two layouts is paired: the same held-out
realisations (process noise) for both, so a difference's standard error is that of the
per-realisation differences.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .judge import paired_ratio

__all__ = [
    "INFORMATION",
    "PAPER",
    "claims",
    "correlations",
    "main_table",
    "resolvable",
    "settings",
]

INFORMATION = ("A", "D", "E", "P")
PAPER = ("paper_w0", "paper_w0.1")
#: The columns of results/estimation/placement_for_estimation.csv (issue 26), then extras.
COLUMNS = [
    "objective", "output_model", "horizon_s", "sigma_y", "r", "mse_phidot", "mse_omega",
    "mse_phidot_se", "mse_omega_se", "snr_phidot", "snr_omega", "layout_id",
]  # fmt: skip


def main_table(table: pd.DataFrame) -> pd.DataFrame:
    """The designs' and the paper's rows for the maximum-likelihood estimator."""
    keep = table[(table["estimator"] == "ml") & table["population"].isin(["design", "paper"])]
    extra = [c for c in keep.columns if c not in COLUMNS and c not in ("estimator",)]
    return keep[COLUMNS + extra].reset_index(drop=True)


def settings(table: pd.DataFrame):
    """The (output model, horizon, sigma_y) settings of the designs, in order."""
    d = table[table["population"] == "design"]
    keys = d[["output_model", "horizon_s", "sigma_y"]].drop_duplicates()
    return [tuple(k) for k in keys.itertuples(index=False)]


def _label(output, h, s) -> str:
    return f"{output}/h={h:g}s" + ("" if pd.isna(s) else f"/sigma_y={s:g}")


def _select(t: pd.DataFrame, output, h, s) -> pd.DataFrame:
    same_s = t["sigma_y"].isna() if pd.isna(s) else np.isclose(t["sigma_y"], s)
    m = (t["output_model"] == output) & np.isclose(t["horizon_s"], h) & same_s
    return t[m & (t["estimator"] == "ml")]


def claims(table: pd.DataFrame, errors: dict, designs: list[dict], r_values) -> dict:
    """``best_objective_by_r``, ``ratio_to_paper``, ``resolvable``, ``a_optimal_gap`` and the
    target checks, per setting (:func:`settings`). ``errors`` maps the table's row index to
    the per-realisation errors (R, 2) in rad/s."""

    def trace_errors(row_index):
        e = errors[row_index]
        return (e**2).sum(axis=1)

    out = {k: {} for k in ("best_objective_by_r", "ratio_to_paper", "a_worse_than_other")}
    for output, h, s in settings(table):
        t = _select(table, output, h, s)
        label = _label(output, h, s)
        best, ratio, worse = {}, {}, {}
        for r in r_values:
            tr = t[t["r"] == r].assign(trace=lambda x: x["mse_phidot"] + x["mse_omega"])
            info = tr[tr["objective"].isin(INFORMATION)]
            if info.empty:
                continue
            b = info.loc[info["trace"].idxmin()]
            best[int(r)] = b["objective"]
            paper = tr[tr["objective"] == "paper_w0.1"]
            if not paper.empty:
                q, se = paired_ratio(trace_errors(b.name), trace_errors(paper.index[0]))
                ratio[int(r)] = {"objective": b["objective"], "ratio": q, "se": se}
            a = info[info["objective"] == "A"]
            if not a.empty:
                ea = trace_errors(a.index[0])
                diffs = {}
                for i, o in tr.iterrows():
                    if o["objective"] == "A":
                        continue
                    d = ea - trace_errors(i)
                    se = d.std(ddof=1) / np.sqrt(d.size)  # 0: the same layout
                    diffs[o["objective"]] = float(d.mean() / se) if se > 0 else 0.0
                worse[int(r)] = diffs  # paired z of MSE(A) - MSE(other); > 2: A worse
        out["best_objective_by_r"][label] = best
        out["ratio_to_paper"][label] = ratio
        out["a_worse_than_other"][label] = worse
    out["resolvable"] = resolvable(table)
    gaps = {}
    for d in designs:
        if d["objective"] == "A" and d.get("gap") is not None:
            label = _label(d["output_model"], d["horizon_s"], np.nan)
            gaps.setdefault(label, {})[int(d["r"])] = float(d["gap"])
    out["a_optimal_gap"] = gaps
    z = [
        v for by_r in out["a_worse_than_other"].values() for d in by_r.values() for v in d.values()
    ]
    g = [v for by_r in gaps.values() for r, v in by_r.items() if r >= 2]
    out["targets"] = {
        "a_never_worse_by_2_paired_se": {
            "met": bool(max(z, default=-np.inf) <= 2),
            "largest_paired_z": float(max(z, default=np.nan)),
            "comparisons": len(z),
            "above_2": int(sum(v > 2 for v in z)),
        },
        "a_gap_at_most_5_percent_for_r_ge_2": {
            "met": bool(max(g, default=np.inf) <= 0.05),
            "largest_gap": float(max(g, default=np.nan)),
            "median_gap": float(np.median(g)) if g else None,
        },
    }
    return out


def resolvable(table: pd.DataFrame) -> dict:
    """Per output model and sigma_y: the smallest (horizon, then r) at which a layout of an
    information objective reaches SNR > 1 on both states (ML estimator), or None."""
    t = table[(table["estimator"] == "ml") & table["objective"].isin(INFORMATION)]
    out = {}
    for (output, s), g in t.groupby(["output_model", t["sigma_y"].fillna(-1.0)]):
        label = output + ("" if s < 0 else f"/sigma_y={s:g}")
        ok = g[(g["snr_phidot"] > 1) & (g["snr_omega"] > 1)].sort_values(["horizon_s", "r"])
        out[label] = None
        if not ok.empty:
            f = ok.iloc[0]
            out[label] = {
                "r": int(f["r"]),
                "horizon_s": float(f["horizon_s"]),
                "objective": f["objective"],
                "snr_phidot": float(f["snr_phidot"]),
                "snr_omega": float(f["snr_omega"]),
            }
    return out


def correlations(rows: pd.DataFrame, measure_columns: list[str]) -> pd.DataFrame:
    """Spearman rho of the held-out MSE trace with each measure, per population and pooled,
    over distinct layouts (first row of each ``layout_id`` within the population) with a
    finite value of the measure."""
    from .estimation import spearman_summary

    rows = rows.assign(err_trace=rows["mse_phidot"] + rows["mse_omega"])
    groups = {
        "A": rows["objective"] == "A",
        "D": rows["objective"] == "D",
        "E": rows["objective"] == "E",
        "paper (w_nu = 0 and 0.1)": rows["objective"].isin(PAPER),
        "uniform random": rows["population"] == "uniform",
        "root-biased random": rows["population"] == "root_biased",
        "all": np.ones(len(rows), dtype=bool),
    }
    out = []
    for name, mask in groups.items():
        summary = spearman_summary(rows[np.asarray(mask)], measure_columns)
        for col in measure_columns:
            rho = summary["rho"][col]
            out.append(
                {
                    "population": name,
                    "measure": col,
                    "rho": np.nan if rho is None else rho,
                    "layouts": summary["rows"][col],
                }
            )
    return pd.DataFrame(out)


def correlation_measures(table, layouts, problems, horizon, sigma_y):
    """The rows of the correlation setting (probability output, ML, the first horizon and
    sigma_y) with the Gramian measures of each layout: ``test`` (the held-out
    independent-noise ensemble: kappa, nu, det^(1/2) of its Gramians and of its mean minus
    the noise floor, ``corrected``) and ``deterministic`` (noise-free), each a
    :class:`.placement.domain.PlacementProblem`.

    Returns
    -------
    rows : DataFrame
    measure_columns : list of str
    """
    from .estimation import layout_measures

    t = table[(table["output_model"] == "probability") & (table["estimator"] == "ml")]
    t = t[np.isclose(t["horizon_s"], horizon) & np.isclose(t["sigma_y"], sigma_y)].copy()
    variants = {
        "deterministic": problems["deterministic"],
        "test": problems["test"],
        "corrected": problems["test"],
    }
    values = {
        lid: layout_measures(variants, np.asarray(layouts[lid]["positions"]))
        for lid in t["layout_id"].unique()
    }
    columns = sorted(next(iter(values.values())))
    for col in columns:
        t[col] = t["layout_id"].map(lambda lid, c=col: values[lid][c])
    return t, columns


def markdown(table: pd.DataFrame, r_values=(1, 2, 5, 12, 20)) -> str:
    """The study page's summary, from ``placement_for_estimation.csv``: held-out
    MSE trace (rad/s)^2 per objective at the first horizon, for each sigma_y of the
    probability output and for spikes."""
    t = table.assign(trace=table["mse_phidot"] + table["mse_omega"])
    h0 = t["horizon_s"].min()
    objectives = [o for o in (*INFORMATION, *PAPER) if o in set(t["objective"])]
    lines = []
    for (output, s), g in t[np.isclose(t["horizon_s"], h0)].groupby(
        ["output_model", t["sigma_y"].fillna(-1.0)]
    ):
        note = "" if s < 0 else f", σ_y = {s:g}"
        lines += [
            f"*{output}{note}, horizon {1e3 * h0:g} ms* — held-out MSE, trace [(rad/s)²]:",
            "",
            "| r | " + " | ".join(objectives) + " |",
            "| --- |" + " --- |" * len(objectives),
        ]
        for r in r_values:
            row = g[g["r"] == r].set_index("objective")["trace"]
            cells = [f"{row[o]:.3g}" if o in row.index else "—" for o in objectives]
            lines.append(f"| {r} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":  # python -m stochgram.models.wing.judge_report results/estimation
    import sys
    from pathlib import Path

    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "results/estimation")
    print(markdown(pd.read_csv(folder / "placement_for_estimation.csv")))
