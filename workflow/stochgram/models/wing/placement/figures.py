"""Figures of the wing's placement sweep: the paper's Fig. 5 (cost against r, the layouts
over the mean nu map) and the certified gaps; :func:`grid_image` puts node values on the
mesh's tensor grid for any map."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import MaxNLocator

from ....geometry import tensor_grid
from ....placement.select import REGISTRY, methods
from ....plotting import method_style

__all__ = ["grid_image", "placement_cost", "placement_gap", "placement_layouts"]


def grid_image(x, y, v):
    """Nodes on a tensor grid -> (xs, ys, V) with V (ny, nx) (x along columns, y along rows)."""
    xs, ys, ix, iy = tensor_grid(x, y)
    V = np.full((ys.size, xs.size), np.nan)
    V[iy, ix] = v
    return xs, ys, V


def placement_cost(summary: pd.DataFrame, shown=None):
    """The paper's Fig. 5 top: cost vs number of sensors, on the held-out test builds.

    ``shown``: the methods (registry keys) to draw; by default every registered method in
    the summary except intermediate stages (:func:`stochgram.placement.select.methods`).

    Filled markers with 2-standard-error bars: the test cost; hollow markers: the same
    layouts' cost on the training builds (in-sample). One panel per w_nu (their scales
    differ by orders of magnitude); the 4th-degree polynomial is fitted to ``log10`` of the
    ``pso_ipm`` test costs (they span decades, where a polynomial in J overshoots).
    """
    shown = list(shown) if shown is not None else methods(summary["method"])
    weights = sorted(summary["w_nu"].unique())
    fig, axes = plt.subplots(
        1, len(weights), figsize=(7.0, 3.0), constrained_layout=True, squeeze=False
    )
    for ax, w in zip(axes[0], weights, strict=True):
        g = summary[summary.w_nu == w]
        for k, m in enumerate(shown):
            s = g[g.method == m].sort_values("r")
            (color, marker), label = method_style(m), REGISTRY[m].label
            shift = (k - len(shown) / 2) * 0.08
            ax.errorbar(
                s.r + shift,
                s.cost_test,
                yerr=2 * s.cost_test_se,
                fmt=marker,
                color=color,
                ms=4,
                lw=0.8,
                label=f"{label} (test)",
            )
            ax.plot(
                s.r + shift,
                s.cost_train,
                marker=marker,
                ls="none",
                mfc="none",
                color=color,
                ms=4,
                alpha=0.6,
            )
        ours = g[g.method == "pso_ipm"].sort_values("r")
        if len(ours) > 4:
            coef = np.polyfit(ours.r, np.log10(ours.cost_test), 4)
            rr = np.linspace(ours.r.min(), ours.r.max(), 200)
            ax.plot(
                rr,
                10 ** np.polyval(coef, rr),
                color="k",
                lw=1,
                label=r"4th-degree fit of $\log_{10}\bar J$ (test)",
            )
        ax.plot([], [], "o", mfc="none", color="0.4", label="training builds (in-sample)")
        ax.set_yscale("log")
        ax.set_xlabel("number of sensors r")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel(r"$\bar J = \overline{\kappa + w_\nu \nu}$")
        ax.set_title(rf"$w_\nu = {w:g}$")
        ax.grid(alpha=0.3)
    axes[0][-1].legend(frameon=False, fontsize=6)
    return fig


def placement_layouts(maps, cases: list[dict]):
    """The paper's Fig. 5 bottom: optimal layouts for each w_nu over the mean nu map."""
    from matplotlib.colors import LogNorm

    x, y = maps["x"].values * 100, maps["y"].values * 100
    xs, ys, V = grid_image(x, y, maps["nu_mean"].values)
    fig, ax = plt.subplots(figsize=(7.0, 3.2), constrained_layout=True)
    mesh = ax.pcolormesh(xs, ys, V, norm=LogNorm(), shading="nearest", cmap="viridis_r")
    fig.colorbar(mesh, ax=ax, label=r"mean $\nu$ [(rad/s)$^2$/s]")
    markers = ["o", "s", "^", "D"]
    for k, c in enumerate(sorted(cases, key=lambda c: c["w_nu"])):
        p = np.asarray(c["positions"]) * 100
        ax.plot(
            p[:, 0],
            p[:, 1],
            markers[k % 4],
            mfc="none",
            mew=1.5,
            ms=7,
            color=["r", "w", "m", "c"][k % 4],
            label=rf"$w_\nu = {c['w_nu']:g}$ (r = {c['r']}, test $\bar J$ = "
            rf"{c['scores']['pso_ipm']['cost_test']:.4g})",
        )
    ax.set_aspect("equal")
    ax.set_xlabel("spanwise x (cm; root at 0)")
    ax.set_ylabel("chordwise y (cm)")
    # a grey legend face, so that the white and the red open markers both show
    ax.legend(
        loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=2, facecolor="0.6", edgecolor="none"
    )
    ax.set_title("Optimal sensor layouts over the mean unobservability index")
    return fig


def placement_gap(certs: pd.DataFrame, shown=None):
    """Relative gap to the relaxation bound vs r, one panel per objective (symlog axis):
    the test ensemble (solid; its own bound and the designs' test costs) and the training
    ensemble (dashed).

    ``shown``: ``(method, w_nu)`` pairs to draw (``w_nu`` NaN for the rounded relaxation);
    by default the relaxation, ours at every weight, and every other method at the largest
    weight (the paper's objective).
    """
    objectives = [o for o in ("nu", "det_root", "log_det", "kappa") if o in set(certs.objective)]
    titles = {
        "nu": r"mean $\nu$",
        "det_root": r"$-$mean det$^{1/2}$",
        "log_det": r"$-$mean log det",
        "kappa": r"mean $\kappa$ (per-build bound)",
    }
    weights = sorted(certs["w_nu"].dropna().unique())
    if shown is None:
        shown = []
        for m in methods(certs["method"]):
            if m == "relaxation":
                shown.append((m, np.nan))
            else:
                shown += [(m, w) for w in (weights if m == "pso_ipm" else weights[-1:])]

    def rows(g, m, w):
        return g[(g.method == m) & (g.w_nu.isna() if np.isnan(w) else g.w_nu == w)]

    def label(m, w):
        return REGISTRY[m].label + ("" if np.isnan(w) else rf", $w_\nu = {w:g}$")

    fig, axes = plt.subplots(2, 2, figsize=(7.0, 5.0), constrained_layout=True, sharex=True)
    for ax, obj in zip(axes.ravel(), objectives, strict=False):
        g = certs[certs.objective == obj]
        for k, (m, w) in enumerate(shown):  # one colour per design in every panel
            for ens, ls in (("test", "-"), ("train", "--")):
                s = rows(g[g.ensemble == ens], m, w).sort_values("r")
                if len(s):
                    ax.plot(
                        s.r,
                        100 * s.gap,
                        marker=".",
                        lw=1,
                        ls=ls,
                        color=f"C{k}",
                        label=label(m, w) if ens == "test" else None,
                    )
        ax.axhline(0, color="0.5", lw=0.8)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_title(titles[obj])
        ax.set_ylabel("gap to the bound (%)")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("number of sensors r")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    axes[0][0].plot([], [], "k--", lw=1, label="training builds")
    # below the panels: inside, the legend covers the curves
    fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside lower center", ncol=3,
               frameon=False, fontsize=7)  # fmt: skip
    fig.suptitle(
        "Certified optimality gaps (bound: convex relaxation of the node design); "
        "solid: test builds",
        fontsize=8,
    )
    return fig
