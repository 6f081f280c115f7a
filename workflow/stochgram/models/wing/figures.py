"""Figures of the wing study: the model (paper Fig. 1), the encoder (Fig. 3), the maps
(Fig. 4), the convergence of the ensemble means and the mesh study.

Every function returns the matplotlib Figure; :func:`stochgram.plotting.save` writes it.
Lengths are drawn in cm (the wing is 5 x 2.5 cm), times in ms.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.patches import FancyArrowPatch, Rectangle

from ...geometry import tensor_grid
from ...measures import condition_number, unobservability_index
from .encoder import p_fire, sta
from .placement.figures import grid_image

__all__ = [
    "encoder_figure",
    "noise_study_maps",
    "wing_convergence",
    "wing_maps",
    "wing_mesh_convergence",
    "wing_model_figure",
]


def wing_maps(maps):
    """The paper's Fig. 4: mean nu and mean kappa over the wing, and the noise-free case.

    Parameters
    ----------
    maps : xarray.Dataset
        ``results/wing/maps.nc`` (``nu_mean``, ``kappa_mean``, ``nu_deterministic``,
        ``kappa_deterministic``, ``x``, ``y`` in m).
    """
    x, y = maps["x"].values * 100, maps["y"].values * 100  # cm
    panels = [
        ("nu_mean", rf"mean $\nu$, stochastic (K = {maps.attrs.get('builds', '?')})"),
        ("kappa_mean", r"mean $\kappa$, stochastic"),
        ("nu_deterministic", r"$\nu$, deterministic ($Q = 0$)"),
        ("kappa_deterministic", r"$\kappa$, deterministic ($Q = 0$)"),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(7.0, 4.4), constrained_layout=True)
    for ax, (name, title) in zip(axes.ravel(), panels, strict=True):
        xs, ys, V = grid_image(x, y, maps[name].values)
        finite = V[np.isfinite(V) & (V > 0)]
        mesh = ax.pcolormesh(
            xs,
            ys,
            np.where(np.isfinite(V), V, np.nan),
            norm=LogNorm(vmin=finite.min(), vmax=finite.max()),
            shading="nearest",
            cmap="viridis_r",
        )
        unit = r"(rad/s)$^2$/s" if name.startswith("nu") else "-"
        fig.colorbar(mesh, ax=ax, label=f"{name.split('_')[0]} [{unit}]", shrink=0.9)
        ax.set_title(title)
        ax.set_aspect("equal")
        ax.set_xlabel("spanwise x (cm; root at 0, tip at -5)")
        ax.set_ylabel("chordwise y (cm)")
    fig.suptitle("Unobservability over the wing (yellow: more observable)")
    return fig


def wing_convergence(ensemble, probes=((-0.5, 0.0), (-2.5, 0.0), (-4.5, 0.0))):
    """Running ensemble means of nu and kappa vs K at a few nodes (relative to K = all).

    Parameters
    ----------
    ensemble : xarray.Dataset
        ``results/wing/ensemble.nc`` (``W`` with dims build, node, row, col).
    probes : sequence of (x, y) in cm
        Locations; the nearest node of each is shown, with the median over all nodes.
    """
    W = ensemble["W"].values
    nu, kappa = unobservability_index(W), condition_number(W)
    K = np.arange(1, W.shape[0] + 1)
    x, y = ensemble["x"].values * 100, ensemble["y"].values * 100
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.8), constrained_layout=True, sharey=True)
    for ax, v, label in ((axes[0], nu, r"$\nu$"), (axes[1], kappa, r"$\kappa$")):
        run = np.cumsum(v, axis=0) / K[:, None]
        rel = run / run[-1]
        ax.plot(K, np.median(rel, axis=1), color="k", lw=2, label="median over nodes")
        for px, py in probes:
            i = int(np.argmin((x - px) ** 2 + (y - py) ** 2))
            ax.plot(K, rel[:, i], lw=1, label=f"node at ({x[i]:.1f}, {y[i]:.1f}) cm")
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_xlabel("number of builds K")
        ax.set_title(f"running mean of {label}")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(f"mean over K / mean over {W.shape[0]}")
    axes[1].legend(frameon=False, fontsize=7)
    return fig


def _arrow(ax, start, end, text, offset=(3, 3), **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=10, lw=1.2, **kw))
    ax.annotate(text, end, textcoords="offset points", xytext=offset, fontsize=8, va="top")


def wing_model_figure(x, y, strain, t: float):
    """The paper's Fig. 1: the plate and its boundary conditions, the mesh (and its grading
    at the root), and the top-surface spanwise strain at one instant.

    Parameters
    ----------
    x, y : (nodes,) ndarray
        Node coordinates (m).
    strain : (nodes,) ndarray
        Top-surface spanwise normal strain at time ``t`` (s).
    """
    from matplotlib.colors import SymLogNorm

    xs, ys, _, _ = tensor_grid(x, y)
    X, Y = xs * 100, ys * 100
    L, c = -X[0], Y[-1] - Y[0]
    fig = plt.figure(figsize=(7.0, 5.4), constrained_layout=True)
    grid = fig.add_gridspec(2, 3, height_ratios=[1.0, 1.15], width_ratios=[1.2, 1.2, 0.7])
    ax = fig.add_subplot(grid[0, 0])
    ax.add_patch(Rectangle((-L, Y[0]), L, c, fc="0.9", ec="k"))
    ax.add_patch(Rectangle((0, Y[0]), 0.25, c, fc="none", ec="k", hatch="////"))
    _arrow(  # the label right of the arrow's tip, clear of the title and of "clamped"
        ax, (0.6, Y[0] - 0.2), (0.6, Y[-1] + 0.7), r"$y$: flapping $\dot\phi$", (5, 2), color="C0"
    )
    _arrow(ax, (-L - 0.1, Y[0] - 0.45), (-L + 1.6, Y[0] - 0.45), "", color="k")
    ax.text(-L + 1.7, Y[0] - 0.45, "span x (root at 0)", va="center", fontsize=7)
    ax.plot([0.6], [0.0], "o", mfc="none", mec="C3", ms=9)
    ax.plot([0.6], [0.0], ".", color="C3")
    ax.annotate(
        r"$n(\phi)$: body $\omega$",
        (0.6, 0),
        xytext=(8, -3),
        textcoords="offset points",
        fontsize=7,
        color="C3",
    )
    ax.text(0.2, Y[-1] + 0.15, "clamped", fontsize=7, ha="right")
    ax.text(-L / 2, 0, "free edges\nh = 12.7 µm", ha="center", va="center", fontsize=7)
    ax.set_xlim(-L - 0.3, 2.6)
    ax.set_ylim(Y[0] - 0.8, Y[-1] + 1.2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_title("(a) plate and boundary conditions", fontsize=8)
    for col, (xlim, scale, unit, title) in enumerate(
        (
            ((X[0], X[-1]), 1.0, "cm", f"(b) BFS mesh, {X.size - 1} x {Y.size - 1} elements"),
            ((-3.0, 0.0), 10.0, "mm", "(c) at the root"),
        ),
        start=1,
    ):
        ax = fig.add_subplot(grid[0, col])
        for v in X * scale:
            ax.axvline(v, color="0.3", lw=0.4)
        for v in Y * scale:
            ax.axhline(v, color="0.3", lw=0.4)
        ax.set_xlim(*xlim)
        ax.set_ylim(Y[0] * scale, Y[-1] * scale if col == 1 else Y[0] * scale + 3.0)
        ax.set_aspect("equal")
        ax.set_xlabel(f"x ({unit})")
        ax.set_ylabel(f"y ({unit})")
        ax.set_title(title, fontsize=8)
    ax = fig.add_subplot(grid[1, :])
    _, _, V = grid_image(x, y, strain)
    lim = float(np.nanmax(np.abs(V)))
    norm = SymLogNorm(linthresh=lim * 1e-2, vmin=-lim, vmax=lim)
    mesh = ax.pcolormesh(X, Y, V, shading="nearest", cmap="RdBu_r", norm=norm)
    fig.colorbar(mesh, ax=ax, label=r"$\varepsilon_{xx}$, top surface [-] (symmetric log)")
    ax.set_aspect("equal")
    ax.set_xlabel("spanwise x (cm; root at 0)")
    ax.set_ylabel("chordwise y (cm)")
    ax.set_title(
        f"(d) top-surface normal strain (membrane + bending) at t = {t * 1e3:.1f} ms", fontsize=8
    )
    return fig


def encoder_figure(a, b, omega_sta, N, c, d, xi):
    """The paper's Fig. 3: the STA filter and the firing probability, with the range of
    the projected stimulus over the wing.

    Parameters
    ----------
    a, b, N : float
        STA delay, width and length (s).
    omega_sta : float
        STA angular frequency (rad/s).
    c, d : float
        Sigmoid slope and half-maximum.
    xi : ndarray
        Nominal projected stimulus over the wing (any shape).
    """
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.8), constrained_layout=True)
    tau = np.linspace(0.0, N, 801)
    axes[0].plot(tau * 1e3, sta(tau, a, b, omega_sta), color="k")
    axes[0].axhline(0, color="0.6", lw=0.8)
    axes[0].set_xlabel(r"lag $\tau$ (ms)")
    axes[0].set_ylabel(r"STA($\tau$)")
    axes[0].set_title(
        rf"(a) STA filter: a = {a * 1e3:g} ms, b = {b * 1e3:g} ms, "
        rf"$\omega_{{\mathrm{{STA}}}}$ = {omega_sta:g} rad/s",
        fontsize=8,
    )
    axes[0].grid(alpha=0.3)
    xi = np.asarray(xi).ravel()
    lo, hi = float(xi.min()), float(xi.max())
    q5, q95 = np.percentile(xi, [5, 95])
    grid = np.linspace(min(lo, d - 4 / c) - 0.1, max(hi, d + 4 / c) + 0.1, 400)
    ax = axes[1]
    ax.axvspan(
        lo, hi, color="C0", alpha=0.15, label=rf"nominal $\xi$ over the wing [{lo:.2f}, {hi:.2f}]"
    )
    ax.axvspan(q5, q95, color="C0", alpha=0.3, label="5-95 % of the samples")
    ax.plot(grid, p_fire(grid, c, d), color="k", label=f"c = {c:g}, d = {d:g}")
    ax.axvline(d, color="0.5", ls=":", lw=0.8)
    ax.set_xlabel(r"projected stimulus $\xi$ [-]")
    ax.set_ylabel(r"$P_\mathrm{fire}$")
    ax.set_title("(b) nonlinear activation", fontsize=8)
    ax.legend(frameon=False, fontsize=6, loc="upper left")
    ax.grid(alpha=0.3)
    return fig


def wing_mesh_convergence(variants: dict):
    """Mesh study: the chord-averaged mean nu along the span, the nominal peak stimulus near
    the root and the cost of the layouts, one line per mesh (at the common points)."""
    fig, axes = plt.subplots(1, 3, figsize=(7.0, 2.7), constrained_layout=True)
    names = sorted(variants)
    for k, name in enumerate(names):
        ds = variants[name]
        px, py = ds["px"].values, ds["py"].values
        xs = np.unique(np.round(px, 12))
        nu = ds["nu"].mean("build").values
        prof = np.array([np.mean(np.log10(nu[np.isclose(px, v)])) for v in xs])
        style = {"color": f"C{k}", "lw": 1.2, "label": name.replace("_x", " x")}
        axes[0].plot(-xs * 1e3, prof, **style)
        centre = np.isclose(np.abs(py), np.abs(py).min())
        peak = ds["xi"].values.max(axis=0)
        order = np.argsort(-px[centre])
        axes[1].plot(-px[centre][order] * 1e3, peak[centre][order], marker=".", **style)
        cost = ds["layout_cost"].values
        axes[2].plot(range(cost.size), cost, "o", color=f"C{k}", label=style["label"])
    axes[0].set_xlabel("distance from the root (mm)")
    axes[0].set_ylabel(r"chord mean of log$_{10}$ mean $\nu$")
    axes[0].set_title("(a) mean $\\nu$ along the span", fontsize=8)
    axes[1].set_xlim(0, 6)
    axes[1].set_xlabel("distance from the root (mm)")
    axes[1].set_ylabel(r"max$_t$ nominal $\xi$ at mid-chord")
    axes[1].set_title("(b) nominal stimulus near the root", fontsize=8)
    labels = list(variants[names[0]]["layout"].values)
    axes[2].set_xticks(range(len(labels)), [f"$w_\\nu$ = {v[1:]}" for v in labels])
    axes[2].set_yscale("log")
    axes[2].set_ylabel(r"$\bar J$ of the stored layout")
    axes[2].set_title("(c) layout cost on each mesh", fontsize=8)
    axes[2].legend(frameon=False, fontsize=6)
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig


def noise_study_maps(maps):
    """Mean nu and mean kappa over the wing for each Gramian variant (rows)."""
    variants = list(maps["variant"].values)
    x, y = maps["x"].values * 100, maps["y"].values * 100
    fig, axes = plt.subplots(
        len(variants),
        2,
        figsize=(7.0, 1.55 * len(variants)),
        constrained_layout=True,
        squeeze=False,
    )
    for row, variant in zip(axes, variants, strict=True):
        for ax, name, label in (
            (row[0], "nu_mean", r"mean $\nu$"),
            (row[1], "kappa_mean", r"mean $\kappa$"),
        ):
            xs, ys, V = grid_image(x, y, maps[name].sel(variant=variant).values)
            ok = np.isfinite(V) & (V > 0)
            if ok.any():
                mesh = ax.pcolormesh(
                    xs,
                    ys,
                    np.where(ok, V, np.nan),
                    shading="nearest",
                    cmap="viridis_r",
                    norm=LogNorm(V[ok].min(), V[ok].max()),
                )
                fig.colorbar(mesh, ax=ax, label=label, shrink=0.9)
            ax.set_aspect("equal")
            ax.set_title(f"{variant}: {label}", fontsize=8)
            ax.set_ylabel("y (cm)")
    for ax in axes[-1]:
        ax.set_xlabel("spanwise x (cm; root at 0)")
    fig.suptitle("Wing: the maps of each Gramian variant (yellow: more observable)")
    return fig
