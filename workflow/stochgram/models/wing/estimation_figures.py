"""Figures of the placement-for-estimation study (results/figures/placement_for_estimation*).

Lengths in cm, errors in (rad/s)^2. Every function returns the matplotlib Figure;
:func:`stochgram.plotting.save` writes it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Rectangle

__all__ = ["STYLES", "estimation_layouts", "estimation_wing", "mse_against_r"]

#: Objective -> (label, colour, marker, line style).
STYLES = {
    "A": (r"A: tr $F^{-1}$", "tab:blue", "o", "-"),
    "D": (r"D: $-\log\det F$", "tab:orange", "s", "-"),
    "E": (r"E: $1/\lambda_{\min} F$", "tab:green", "^", "-"),
    "P": (r"P: tr $F_P^{-1}$ (process-aware)", "tab:red", "D", "-"),
    "paper_w0": (r"paper, $w_\nu = 0$", "0.35", "x", "--"),
    "paper_w0.1": (r"paper, $w_\nu = 0.1$", "black", "+", "--"),
}


def mse_against_r(table: pd.DataFrame):
    """Held-out MSE (trace over phidot and omega, ML estimator) against r for each
    objective, one panel per output model (rows) and horizon (columns); the probability
    output at its first sigma_y. The paper's layouts are dashed reference lines."""
    t = table[table["estimator"] == "ml"]
    outputs = list(dict.fromkeys(t["output_model"]))
    horizons = sorted(t["horizon_s"].unique())
    fig, axes = plt.subplots(
        len(outputs),
        len(horizons),
        figsize=(1.9 * len(horizons) + 0.8, 2.2 * len(outputs) + 0.6),
        sharex=True,
        squeeze=False,
        constrained_layout=True,
    )
    for i, output in enumerate(outputs):
        o = t[t["output_model"] == output]
        sigmas = o["sigma_y"].dropna().unique()
        if sigmas.size:
            o = o[np.isclose(o["sigma_y"], sigmas[0])]
        note = f", $\\sigma_y$ = {sigmas[0]:g}" if sigmas.size else ""
        for j, h in enumerate(horizons):
            ax = axes[i, j]
            g = o[np.isclose(o["horizon_s"], h)]
            for name, (label, color, marker, ls) in STYLES.items():
                s = g[g["objective"] == name].sort_values("r")
                if s.empty:
                    continue
                ax.errorbar(
                    s["r"],
                    s["mse_phidot"] + s["mse_omega"],
                    yerr=np.hypot(s["mse_phidot_se"], s["mse_omega_se"]),
                    color=color,
                    marker=marker,
                    ls=ls,
                    ms=3.5,
                    lw=1,
                    capsize=1.5,
                    label=label,
                )
            ax.set_yscale("log")
            ax.set_title(f"{output}{note}, {1e3 * h:g} ms", fontsize=8)
            if i == len(outputs) - 1:
                ax.set_xlabel("sensors r")
            if j == 0:
                ax.set_ylabel(r"held-out MSE [(rad/s)$^2$]")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), fontsize=8)
    return fig


def estimation_layouts(layouts: dict, span: float, chord: float, sensor_size: float):
    """The r-sensor layouts of each objective on the wing: the sensors' patches to scale.

    Parameters
    ----------
    layouts : dict
        ``{objective: (r, 2) positions in m}``.
    span, chord, sensor_size : float
        The wing and the patch side (m).
    """
    names = [n for n in STYLES if n in layouts]
    fig, axes = plt.subplots(
        len(names), 1, figsize=(4.6, 1.45 * len(names) + 0.3), sharex=True, squeeze=False,
        constrained_layout=True,
    )  # fmt: skip
    s = 100 * sensor_size
    for ax, name in zip(axes[:, 0], names, strict=True):
        label, color, marker, _ = STYLES[name]
        ax.add_patch(
            Rectangle((-100 * span, -50 * chord), 100 * span, 100 * chord, fc="0.93", ec="k")
        )
        pos = 100 * np.asarray(layouts[name])
        for x, y in pos:
            ax.add_patch(Rectangle((x - s / 2, y - s / 2), s, s, fc=color, ec="none", alpha=0.8))
        ax.plot(pos[:, 0], pos[:, 1], ls="none", marker=marker, color="k", ms=3, label=label)
        ax.set_aspect("equal")
        ax.set_xlim(-100 * span - 0.1, 0.1)
        ax.set_ylim(-50 * chord - 0.1, 50 * chord + 0.1)
        ax.set_ylabel("y [cm]")
        ax.set_title(f"{label} (root at x = 0)", fontsize=8, loc="left")
    axes[-1, 0].set_xlabel("x [cm]")
    return fig


def estimation_wing(table: pd.DataFrame):
    """Estimation error of each layout (simulated measurements) against candidate measures."""
    panels = (
        ("independent/nu", r"mean $\nu$, independent noise (paper)"),
        ("deterministic/nu", r"$\nu$, noise-free"),
        ("crb_trace", r"tr CRB, measurement noise only"),
        ("fisher/trace_inv", r"tr $F^{-1}$, with process noise"),
    )
    fig, axes = plt.subplots(1, 4, figsize=(7.0, 2.5), constrained_layout=True, sharey=True)
    for ax, (col, label) in zip(axes, panels, strict=True):
        for k, (m, g) in enumerate(table.groupby("method")):
            ax.loglog(g[col], g["err_trace"], ".", ms=3, color=f"C{k}", label=m)
        ax.set_xlabel(label, fontsize=7)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(r"LS error tr $E[ee^T]$ [(rad/s)$^2$]")
    axes[-1].legend(frameon=False, fontsize=5)
    fig.suptitle("Wing: estimation error on simulated measurements vs each layout's measures")
    return fig
