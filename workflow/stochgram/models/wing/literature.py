"""This project's results beside other groups' published ones (results/literature/).

:data:`MOHREN2018` holds the cross-validated accuracies of Mohren, Daniel, Brunton & Brunton
2018 (PNAS 115:10564), from the per-run accuracy data of their public code
(github.com/tlmohren/Mohren_WingSparseSensors, ``accuracyData/``, 100 iterations each) as
quoted in this project's issue 28. Their wing is the Euler-Lagrange plate of Eberle et al.
2015 (flapping amplitude 15 degrees), not this project's; the comparison is of the method's
behaviour, not of a number that should match.
"""

from __future__ import annotations

import json

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

__all__ = ["MOHREN2018", "comparison", "literature_figure", "project_layouts"]

#: (method, strain, r) -> accuracy of Mohren et al. 2018; r = 1326 is every candidate.
MOHREN2018 = {
    ("all", "encoded", 1326): 0.900,
    ("all", "raw", 1326): 0.488,
    ("sspoc", "encoded", 10): 0.85,
    ("sspoc", "encoded", 15): 0.90,
    ("random", "encoded", 10): 0.63,
    ("random", "encoded", 20): 0.81,
    ("random", "encoded", 30): 0.89,
}


#: How Mohren et al.'s values are drawn (and their legend entries).
MOHREN_STYLE = {"ls": "none", "mfc": "none", "mec": "black", "mew": 1.2}


def project_layouts(
    cases: list[str],
    table: pd.DataFrame,
    layouts: dict,
    *,
    designs,
    output_model: str,
    horizon: float,
) -> dict[str, dict[int, np.ndarray]]:
    """This project's layouts per method and r: the paper's objective (``paper_w<w_nu>``,
    from the placement sweep's case files) and the information designs (from
    ``placement_for_estimation.csv`` and ``layouts.json``, at one output model and horizon).
    """
    out: dict[str, dict[int, np.ndarray]] = {}
    for path in cases:
        case = json.loads(open(path).read())
        out.setdefault(f"paper_w{case['w_nu']:g}", {})[int(case["r"])] = np.asarray(
            case["positions"]
        )
    known = set(table["objective"])
    for name in designs:
        if name not in known:
            raise ValueError(
                f"literature.mohren2018.designs: unknown design {name!r}; known: {sorted(known)}"
            )
        rows = table[
            (table["objective"] == name)
            & (table["output_model"] == output_model)
            & np.isclose(table["horizon_s"], horizon)
        ]
        if rows.empty:
            raise ValueError(
                f"literature.mohren2018: no {name} design for output model {output_model!r} "
                f"at horizon {horizon} s"
            )
        ids = rows.groupby("r")["layout_id"].first()
        out[name] = {int(r): np.asarray(layouts[i]["positions"]) for r, i in ids.items()}
    return out


def comparison(table: pd.DataFrame) -> pd.DataFrame:
    """Mohren et al.'s accuracies beside ours (same method, strain and r)."""
    rows = []
    for (method, strain, r), theirs in MOHREN2018.items():
        ours = table[(table["method"] == method) & (table["strain"] == strain)]
        ours = ours[ours["r"] == (ours["r"].max() if method == "all" else r)]
        rows.append(
            {
                "method": method,
                "strain": strain,
                "r": r,
                "mohren2018": theirs,
                "ours": float(ours["accuracy"].iloc[0]) if len(ours) else np.nan,
                "ours_se": float(ours["accuracy_se"].iloc[0]) if len(ours) else np.nan,
            }
        )
    return pd.DataFrame(rows)


def literature_figure(table: pd.DataFrame, weber: dict | None = None):
    """Accuracy against r, encoded (a) and raw (b) strain: SSPOC, random layouts (mean over
    draws) and this project's layouts, with standard errors over folds; every candidate as
    a line; Mohren et al.'s values as black open markers. With ``weber``
    (:func:`.weber_report.weber_report`), a second row: the placement sensitivity (c) and
    SSPOC's accuracy (d) of the uniform and the graded wing."""
    fig = plt.figure(figsize=(7.0, 6.4 if weber else 3.3), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1, 0.95]) if weber else (fig, None)
    axes = top.subplots(1, 2, sharey=True)
    markers = {"sspoc": "o", "random": "s"}
    for ax, strain in zip(axes, ("encoded", "raw"), strict=True):
        sub = table[table["strain"] == strain]
        methods = [m for m in dict.fromkeys(sub["method"]) if m != "all"]
        for k, method in enumerate(methods):
            m = sub[sub["method"] == method].sort_values("r")
            ax.errorbar(
                m["r"],
                m["accuracy"],
                yerr=m["accuracy_se"],
                color=f"C{k}",
                lw=1.0,
                marker=markers.get(method, "^"),
                ms=3,
                capsize=1.5,
                label=method,
            )
        full = sub[sub["method"] == "all"]
        if len(full):
            ax.axhline(
                full["accuracy"].iloc[0],
                color="grey",
                ls="--",
                lw=1.0,
                label=f"all {int(full['r'].iloc[0])} candidates",
            )
        for (method, s, r), acc in MOHREN2018.items():
            if s == strain:
                x = sub["r"][sub["method"] != "all"].max() if method == "all" else r
                ax.plot(x, acc, marker=markers.get(method, "D"), ms=7, **MOHREN_STYLE)
        ax.axhline(0.5, color="black", lw=0.5)
        ax.set_xlabel("sensors r")
        ax.set_title(f"({'ab'[strain == 'raw']}) {strain} strain", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("held-out accuracy (fraction of samples)")
    handles, labels = axes[0].get_legend_handles_labels()
    for method, name in (("sspoc", "SSPOC"), ("random", "random"), ("all", "all")):
        handles.append(plt.Line2D([], [], marker=markers.get(method, "D"), ms=6, **MOHREN_STYLE))
        labels.append(f"Mohren et al. 2018: {name}")
    top.legend(handles, labels, loc="outside lower center", ncol=5, frameon=False, fontsize=6)
    if weber:
        _weber_panels(bottom.subplots(1, 2), weber)
    return fig


#: Line styles of the stiffness profiles in the Weber panels.
PROFILE_STYLE = {
    "uniform": {"color": "C0", "marker": "o"},
    "graded": {"color": "C3", "marker": "s"},
}


def _weber_panels(axes, weber: dict) -> None:
    """(c) median-random over optimal held-out error against r, (d) SSPOC's accuracy."""
    claims = weber["claims"]
    ax = axes[0]
    for judge, ls in (("estimation", "-"), ("classification", "--")):
        per_r = claims[f"placement_sensitivity_{judge}"]["details"]["per_r"]
        rs = [int(r) for r in per_r]
        for name, style in PROFILE_STYLE.items():
            ax.errorbar(
                rs,
                [per_r[str(r)][name]["ratio"] for r in rs],
                yerr=[per_r[str(r)][name]["se"] for r in rs],
                ls=ls,
                lw=1.0,
                ms=4,
                capsize=1.5,
                label=f"{judge}, {name}",
                **style,
            )
    ax.axhline(1.0, color="black", lw=0.5)
    ax.set_yscale("log")
    ax.set_xlabel("sensors r")
    ax.set_ylabel("median random / optimal held-out error")
    ax.set_title("(c) placement sensitivity (Weber et al. 2023)", fontsize=8)
    ax.legend(fontsize=6, frameon=False)
    ax.grid(alpha=0.3)
    ax = axes[1]
    acc = claims["accuracy"]["details"]
    for name, style in PROFILE_STYLE.items():
        rs = [int(r) for r in acc[name]["sspoc"]]
        ax.plot(
            rs,
            [acc[name]["sspoc"][str(r)] for r in rs],
            lw=1.0,
            ms=4,
            label=f"SSPOC, {name}",
            **style,
        )
        ax.plot(
            rs,
            [acc[name]["random_mean"][str(r)] for r in rs],
            lw=1.0,
            ms=4,
            ls=":",
            mfc="none",
            label=f"random, {name}",
            **style,
        )
    ax.axhline(0.5, color="black", lw=0.5)
    ax.set_xlabel("sensors r")
    ax.set_ylabel("held-out accuracy (fraction of samples)")
    a = claims["accuracy"]
    ax.set_title(
        f"(d) accuracy: graded - uniform {a['value']:+.3f} ± {a['se']:.3f} ({a['holds']})",
        fontsize=8,
    )
    ax.legend(fontsize=6, frameon=False)
    ax.grid(alpha=0.3)
