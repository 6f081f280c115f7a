"""Figures of the paper, redrawn from the workflow's tables and NetCDF files.

Every function returns the matplotlib Figure; :func:`save` writes it atomically to
each path given (PDF and PNG). Sizes are for a single paper column (about 3.4 in) or
a full width (about 7 in), with fonts readable at that size.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from .io import atomic_path  # noqa: E402

__all__ = ["save", "uav_measures"]

plt.rcParams.update(
    {
        "font.size": 9,
        "axes.labelsize": 9,
        "axes.titlesize": 9,
        "legend.fontsize": 8,
        "xtick.labelsize": 8,
        "ytick.labelsize": 8,
        "savefig.dpi": 200,
        "savefig.bbox": "tight",
    }
)


def save(fig, *paths: str | os.PathLike) -> None:
    """Save ``fig`` to every path (format from the suffix), atomically, then close it."""
    for path in paths:
        fmt = os.path.splitext(str(path))[1].lstrip(".") or "png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt)
    plt.close(fig)


def _boxes(ax, groups, labels, color):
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
        Tidy ``Q, build, nu, inv_det_root`` (``results/uav/measures.csv``).
    """
    levels = sorted(measures["Q"].unique())
    labels = [f"{q:g}$I_2$" for q in levels]
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.8), constrained_layout=True)
    for ax, col, color, ylabel in (
        (axes[0], "nu", "tab:blue", r"$\nu(W) = 1/\lambda_{\min}(W)$"),
        (axes[1], "inv_det_root", "tab:orange", r"$1/\det(W)^{1/n}$"),
    ):
        groups = [measures.loc[measures["Q"] == q, col].to_numpy() for q in levels]
        _boxes(ax, groups, labels, color)
        ax.set_xlabel(r"process noise covariance $Q$ (m$^2$/s)")
        ax.set_ylabel(ylabel + r"  (1/[W])")
    handles = [
        plt.Line2D([], [], color="k", marker="+", linestyle="none", markersize=7, label="mean"),
        plt.Line2D([], [], color="0.3", linewidth=1.6, label="median"),
    ]
    axes[1].legend(handles=handles, loc="upper right", frameon=False)
    k = int(measures.groupby("Q").size().iloc[0])
    fig.suptitle(f"Unobservability measures of the UAV Gramian ensembles (K = {k} builds)")
    fig.text(
        0.5,
        -0.04,
        r"[W] = m$^2$ s per unit$^2$ of the states of interest ($\theta$ in rad, wind in m/s)",
        ha="center",
        fontsize=7,
    )
    return fig
