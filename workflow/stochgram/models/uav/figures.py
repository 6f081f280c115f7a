"""Figures of the UAV study: the paper's Fig. 2 (:func:`uav_measures`), the noise study (the
same for every Gramian variant) and the filter's wind errors (:func:`estimation_uav`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

__all__ = ["estimation_uav", "noise_study_figure", "uav_measures"]

_STYLE = {
    "independent": ("tab:blue", "independent (paper)"),
    "corrected": ("tab:orange", "independent - noise floor"),
    "common": ("tab:green", "common noise"),
}


def _variant_boxes(ax, table: pd.DataFrame, column: str, levels) -> None:
    width = 0.8 / len(_STYLE)
    singular = []
    for k, (variant, (color, label)) in enumerate(_STYLE.items()):
        groups = []
        for q in levels:
            v = table.loc[(table.variant == variant) & (table.q == q), column].to_numpy()
            groups.append(v[np.isfinite(v) & (v > 0)])
        pos = np.arange(len(levels)) + (k - (len(_STYLE) - 1) / 2) * width
        keep = [i for i, g in enumerate(groups) if g.size]
        if not keep:
            singular.append(variant)
        if keep:
            ax.boxplot(
                [groups[i] for i in keep],
                positions=pos[keep],
                widths=0.8 * width,
                showfliers=False,
                patch_artist=True,
                boxprops={"facecolor": color, "alpha": 0.5},
                medianprops={"color": color},
            )
        ax.plot([], [], "s", color=color, alpha=0.5, label=label)
    det = table.loc[table.variant == "deterministic", column].to_numpy()
    if det.size and np.isfinite(det[0]) and det[0] > 0:
        ax.axhline(det[0], color="k", lw=1, ls="--", label="noise-free")
    else:
        singular.append("noise-free")
    if singular:
        ax.text(
            0.02,
            0.02,
            "singular:\n" + "\n".join(singular),
            transform=ax.transAxes,
            ha="left",
            va="bottom",
            fontsize=6,
            in_layout=False,
        )
    ax.set_xticks(range(len(levels)), [f"{q:g}" for q in levels])
    ax.set_yscale("log")
    ax.grid(alpha=0.3, axis="y")


def noise_study_figure(table: pd.DataFrame):
    """Rows: scenarios; columns: nu and 1/det^(1/n) of the Gramian variants, and the
    worst-direction Cramer-Rao bound 1/lambda_min of the Fisher information."""
    scenarios = [s for s in ("positions", "heading") if s in set(table.scenario)]
    levels = sorted(table.q.unique())
    fig, axes = plt.subplots(
        len(scenarios),
        3,
        figsize=(7.0, 2.5 * len(scenarios)),
        constrained_layout=True,
        squeeze=False,
    )
    for row, scenario in zip(axes, scenarios, strict=True):
        g = table[table.scenario == scenario]
        _variant_boxes(row[0], g, "nu", levels)
        _variant_boxes(row[1], g, "inv_det_root", levels)
        pos = {q: i for i, q in enumerate(levels)}
        f = g[(g.variant == "fisher") & np.isfinite(g.nu)]
        if len(f):
            row[2].semilogy(f.q.map(pos), f.nu, "o-", color="tab:red", label="nominal motion")
        else:
            row[2].text(
                0.5,
                0.9,
                "nominal linearisation:\nsingular at every q",
                ha="center",
                va="top",
                transform=row[2].transAxes,
                fontsize=6,
                color="tab:red",
                in_layout=False,
            )
        fc = g[(g.variant == "fisher_common") & np.isfinite(g.nu)]
        if len(fc):
            med = fc.groupby("q")["nu"].median()
            row[2].semilogy(
                med.index.map(pos),
                med.values,
                "s--",
                color="tab:purple",
                label="along the noisy path (median)",
            )
            row[2].legend(frameon=False, fontsize=6, loc="upper left")
        else:
            row[2].text(
                0.5,
                0.6,
                "along the noisy path:\nsingular at every q",
                ha="center",
                va="top",
                transform=row[2].transAxes,
                fontsize=6,
                color="tab:purple",
                in_layout=False,
            )
        row[2].set_xticks(range(len(levels)), [f"{q:g}" for q in levels])
        row[0].set_ylabel(rf"$\nu(W)$ (1/[W]), {scenario}")
        row[1].set_ylabel(r"$1/\det(W)^{1/n}$ (1/[W])")
        row[2].set_ylabel(r"$1/\lambda_{\min}(F)$ (state$^2$)")
        row[2].grid(alpha=0.3)
        for ax in row:
            ax.set_xlabel(r"position noise $q$ (m$^2$/s)")
    axes[0][0].legend(frameon=False, fontsize=6, loc="upper right")
    axes[0][2].set_title("Fisher information, worst direction", fontsize=8)
    fig.suptitle("UAV: what each Gramian variant says about the noise (paper's Fig. 2)")
    return fig


def _level_boxes(ax, groups, labels, color):
    ax.boxplot(
        groups,
        tick_labels=labels,
        widths=0.55,
        showmeans=True,
        meanprops={"marker": "+", "markeredgecolor": "k", "markersize": 7},
        medianprops={"color": color, "linewidth": 1.6},
        flierprops={"marker": ".", "markersize": 3, "markeredgecolor": "0.5"},
    )
    ax.set_yscale("log")
    ax.grid(True, which="major", axis="y", alpha=0.3)


def uav_measures(measures: pd.DataFrame):
    """The paper's Fig. 2: box plots of nu and 1/det(W)^(1/n) per noise level.

    Parameters
    ----------
    measures : DataFrame
        Tidy ``q, build, nu, inv_det_root`` (``results/uav/measures.csv``).
    """
    levels = sorted(measures["q"].unique())
    labels = [f"{q:g}$I_2$" for q in levels]
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.8), constrained_layout=True)
    for ax, col, color, ylabel in (
        (axes[0], "nu", "tab:blue", r"$\nu(W) = 1/\lambda_{\min}(W)$"),
        (axes[1], "inv_det_root", "tab:orange", r"$1/\det(W)^{1/n}$"),
    ):
        groups = [measures.loc[measures["q"] == q, col].to_numpy() for q in levels]
        _level_boxes(ax, groups, labels, color)
        ax.set_xlabel(r"process noise covariance $Q$ (m$^2$/s)")
        ax.set_ylabel(ylabel + r"  (1/[W])")
    handles = [
        plt.Line2D([], [], color="k", marker="+", linestyle="none", markersize=7, label="mean"),
        plt.Line2D([], [], color="0.3", linewidth=1.6, label="median"),
    ]
    axes[1].legend(handles=handles, loc="upper right", frameon=False)
    k = int(measures.groupby("q").size().iloc[0])
    fig.suptitle(f"Unobservability measures of the UAV Gramian ensembles (K = {k} builds)")
    fig.text(
        0.5,
        -0.04,
        r"[W] = m$^2$ s per unit$^2$ of the states of interest ($\theta$ in rad, wind in m/s)",
        ha="center",
        fontsize=7,
    )
    return fig


def estimation_uav(table: pd.DataFrame):
    """UAV: EKF wind RMSE and filter covariance vs noise level, with the mean nu."""
    fig, ax = plt.subplots(figsize=(3.6, 2.8), constrained_layout=True)
    q = table["q"].to_numpy()
    ax.plot(q, table["rmse_Wx"], "o-", label=r"RMSE $W_x$")
    ax.plot(q, table["rmse_Wy"], "s-", label=r"RMSE $W_y$")
    ax.plot(q, np.sqrt(table["cov_trace"]), "k--", label=r"$\sqrt{\mathrm{tr}\,P_W}$ (filter)")
    ax.set_xlabel(r"process noise $q$ (m$^2$/s)")
    ax.set_ylabel("wind error (m/s)")
    ax2 = ax.twinx()
    ax2.semilogy(
        q[1:], table["nu_mean"].to_numpy()[1:], "^:", color="tab:red", label=r"mean $\nu$"
    )
    ax2.set_ylabel(r"mean $\nu$ (1/[W])", color="tab:red")
    ax.legend(frameon=False, fontsize=7, loc="center right")
    ax.set_title("UAV: EKF wind estimates vs noise", fontsize=8)
    return fig
