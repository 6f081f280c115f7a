"""Figures of the wing's physics studies: the graded stiffness (``wing_stiffness``), how far
linear theory holds (``wing_nonlinearity``) and the POD size of the second-order terms
(``wing_pod_convergence``).

Every function returns the matplotlib Figure; :func:`stochgram.plotting.save` writes it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

from .placement.figures import grid_image

__all__ = ["nonlinearity_figure", "pod_figure", "stiffness_figure"]


def stiffness_figure(variants: dict, modulus: dict):
    """Uniform against graded stiffness: Young's modulus and the mean nu map of each
    profile at the common points, with its optimal layouts (one marker per w_nu).

    Parameters
    ----------
    variants : dict
        ``{profile: (maps, cases)}`` of :func:`.stiffness_study.stiffness_variant`.
    modulus : dict
        ``{profile: E}`` (Pa) at each variant's common points.
    """
    names = list(variants)
    e_all = np.concatenate([np.ravel(m) for m in modulus.values()]) / 1e9
    e_range = (e_all.min(), e_all.max())
    fig, axes = plt.subplots(
        len(names), 2, figsize=(7.0, 2.3 * len(names)), constrained_layout=True, squeeze=False
    )
    styles = (  # visible on both colour maps and on the legend's white
        {"marker": "o", "mfc": "white", "mec": "black"},
        {"marker": "s", "mfc": "black", "mec": "white"},
        {"marker": "^", "mfc": "red", "mec": "white"},
    )
    for row, name in zip(axes, names, strict=True):
        maps, cases = variants[name]
        x, y = maps["px"].values * 100, maps["py"].values * 100
        nu = maps["nu"].mean("build").values
        for ax, values, label, cmap in (
            (row[0], modulus[name] / 1e9, "E [GPa], same scale in every row", "magma"),
            (row[1], nu, r"mean $\nu$ [(rad/s)$^2$/s]", "viridis_r"),
        ):
            xs, ys, V = grid_image(x, y, values)
            norm = LogNorm(*e_range) if ax is row[0] else LogNorm(np.nanmin(V), np.nanmax(V))
            mesh = ax.pcolormesh(xs, ys, V, norm=norm, shading="nearest", cmap=cmap)
            fig.colorbar(mesh, ax=ax, label=label, shrink=0.9)
            for k, case in enumerate(cases):
                pos = np.asarray(case["positions"]) * 100
                ax.plot(
                    pos[:, 0],
                    pos[:, 1],
                    ls="none",
                    mew=0.8,
                    ms=5,
                    label=rf"$w_\nu$ = {case['w_nu']:g}",
                    **styles[k % len(styles)],
                )
            ax.set_aspect("equal")
            ax.set_xlabel("spanwise x (cm; root at 0)")
            ax.set_ylabel("chordwise y (cm)")
        row[0].set_title(f"{name}: Young's modulus", fontsize=8)
        row[1].set_title(f"{name}: mean $\\nu$ and r = {cases[0]['r']} layouts", fontsize=8)
    axes[-1, 1].legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.42), ncol=3)
    return fig


def nonlinearity_figure(series: dict, layouts: dict):
    """Geometric nonlinearity along the nominal motion (:func:`.nonlinearity.nonlinearity_study`):
    (a) the relative difference of the nonlinear beam's strain and stimulus from linear
    theory along the span, with the spanwise positions of the layouts' sensors, and of the
    plate model's second-order strain from the nonlinear beam's (if the series has it);
    (b, c) the top-surface strain near the root and at mid-span over the window."""
    plate = series.get("plate_second_order")
    s_mm = series["s"] * 1e3
    fig, axes = plt.subplots(1, 3, figsize=(7.0, 2.6), constrained_layout=True)
    ax = axes[0]
    ax.semilogy(s_mm, series["strain_rel_diff"], color="C0", label="strain")
    ax.semilogy(s_mm, series["stimulus_rel_diff"], color="C1", ls="--", label="stimulus")
    if plate is not None:
        ax.semilogy(plate["s"] * 1e3, plate["rel"], color="C4", ls="-.", label="plate, 2nd order")
    for level in (0.05, 0.10):
        ax.axhline(level, color="0.5", lw=0.7, ls=":")
    for k, (name, pos) in enumerate(layouts.items()):
        d = -np.asarray(pos)[:, 0] * 1e3
        ax.plot(
            d,
            np.interp(d, s_mm, series["strain_rel_diff"]),
            ("o", "s")[k % 2],
            ls="none",
            ms=4,
            mfc="none",
            color=f"C{k + 2}",
            label=f"sensors, {name}",
        )
    ax.set_xlabel("distance from the root (mm)")
    ax.set_ylabel("max |difference| / max |reference|")
    ax.set_title("(a) along the span", fontsize=8)
    ax.legend(fontsize=6, frameon=False)
    t_ms = series["time"] * 1e3
    for ax, d, tag in ((axes[1], 2.0, "(b)"), (axes[2], 0.5 * s_mm.max(), "(c)")):
        i = int(np.argmin(np.abs(s_mm - d)))
        ax.plot(t_ms, series["linear"][:, i] * 1e6, color="C0", label="linear")
        ax.plot(t_ms, series["nonlinear"][:, i] * 1e6, color="C3", ls="--", label="nonlinear")
        if plate is not None:
            j = int(np.argmin(np.abs(plate["s"] * 1e3 - s_mm[i])))
            ax.plot(
                t_ms, plate["strain"][:, j] * 1e6, color="C4", ls=":", label="plate, 2nd order"
            )
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("top-surface strain (1e-6)")
        ax.set_title(f"{tag} {s_mm[i]:.1f} mm from the root", fontsize=8)
        ax.legend(fontsize=6, frameon=False)
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig


def pod_figure(report: dict):
    """POD size of the second-order terms, each r against the largest: (a) the change of
    each stored layout's cost, with the standard error of its paired build differences and
    the tolerance band; (b) the median change of the mean nu and kappa maps.

    Parameters
    ----------
    report : dict
        :func:`.pod_study.pod_report`.
    """
    sizes, ref = report["pod_sizes"], report["reference_r"]
    below = sorted(int(r) for r in sizes if int(r) != ref)
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.6), constrained_layout=True, sharex=True)
    tol = 100 * report["cost_tolerance"]
    axes[0].axhspan(-tol, tol, fc="0.88", ec="0.55", lw=0.6, label=f"±{tol:g} % band")
    for k, lay in enumerate(sizes[str(below[0])]["layout_cost_change"]):
        entries = [sizes[str(r)]["layout_cost_change"][lay] for r in below]
        label = rf"$w_\nu$ = {lay[1:]}" if lay.startswith("w") else lay
        axes[0].errorbar(
            np.array(below) + 0.15 * (k - 0.5),
            [100 * e["change"] for e in entries],
            yerr=[100 * e["se"] for e in entries],
            marker="os"[k % 2],
            ms=4,
            capsize=2,
            color=f"C{k}",
            label=label,
        )
    axes[0].axhline(0.0, color="black", lw=0.6)
    axes[0].set_ylabel(f"layout cost change to r = {ref} (%)")
    axes[0].set_title("(a) the stored layouts' costs", fontsize=8)
    for key, label, marker in (
        ("nu_map_median_change", r"mean $\nu$ map", "o"),
        ("kappa_map_median_change", r"mean $\kappa$ map", "s"),
    ):
        change = [100 * sizes[str(r)]["vs_reference"][key] for r in below]
        axes[1].plot(below, change, marker=marker, ms=4, label=label)
    axes[1].set_ylim(bottom=0.0)
    axes[1].set_ylabel(f"median change to r = {ref} (%)")
    axes[1].set_title("(b) maps", fontsize=8)
    for ax in axes:
        ax.axvline(report["default_r"], color="grey", lw=0.8, ls=":", label="workflow's r")
        ax.set_xlabel("POD vectors r of the second-order terms")
        ax.set_xticks(below)
        ax.grid(alpha=0.3)
        ax.legend(frameon=False, fontsize=7)
    return fig
