"""
Strain gauges on a vibrating cantilever
=======================================

Where to put 3 strain gauges on a vibrating cantilever? An end-to-end example of stochgram.

A clamped-free Euler-Bernoulli beam, reduced to its first three bending modes (6 states:
modal displacements q and velocities), is shaken by a random modal force (process noise).
Twelve candidate strain gauges along the span read the surface strain, proportional to the
curvature ``sum_i phi_i''(x) q_i``. We want the initial modal displacements (the states of
interest) to be as observable as possible with r = 3 gauges:

1. stochastic empirical Gramians per candidate gauge (``per_output=True``), the paper's
   independent-noise method, and their noise floor;
2. the gauges chosen by three methods of ``stochgram.placement.select`` (greedy, convex
   relaxation + rounding, exhaustive search over the 220 layouts);
3. the certificate: a lower bound on every layout's cost, and each choice's gap to it.

Run:  python examples/cantilever_strain_gauges.py
"""

import numpy as np

import stochgram.placement as placement
from stochgram import Integration, Noise, empirical_gramian

BETA_L = np.array([1.875104, 4.694091, 7.854757])  # clamped-free eigenvalues beta_i L
L, ZETA = 1.0, 0.05  # span (m), modal damping ratio
OMEGA = BETA_L**2 * 1.0  # circular frequencies (rad/s) for EI / (rho A L^4) = 1 s^-2
GAUGES = np.linspace(0.05, 0.95, 12) * L  # candidate positions (m)
# 3 s sampled at 500 Hz; Euler-Maruyama with 25 steps per sample (h = 8e-5 s). Explicit Euler
# adds energy (omega h)^2 / 2 per step against the damping's zeta omega h: at omega_3 = 61.7
# rad/s that is 5 % of mode 3's damping here (with 4 steps per sample of 5 ms mode 3 grew).
T1, DT, SUBSTEPS = 3.0, 2e-3, 25


def curvature(x: np.ndarray) -> np.ndarray:
    """Mode curvatures phi_i''(x) (len(x), 3) of the clamped-free beam, each mode scaled to a
    root curvature of 1 (the modal coordinates are then strains at the root)."""
    b = BETA_L / L
    s = (np.cosh(BETA_L) + np.cos(BETA_L)) / (np.sinh(BETA_L) + np.sin(BETA_L))
    bx = np.outer(x, b)
    return (np.cosh(bx) + np.cos(bx) - s * (np.sinh(bx) + np.sin(bx))) / 2.0


C = curvature(GAUGES)  # (12, 3): strain per unit modal displacement at each gauge


def f(x, u, t):
    """Modal dynamics, vectorised over leading axes: x = [q_1..q_3, qdot_1..qdot_3]."""
    q, v = x[..., :3], x[..., 3:]
    return np.concatenate([v, -2 * ZETA * OMEGA * v - OMEGA**2 * q], axis=-1)


def h(x):
    """Strain at the 12 candidate gauges (..., 12)."""
    return x[..., :3] @ C.T


def main(builds: int = 30, r: int = 3, seed: int = 1) -> dict:
    t = np.arange(0.0, T1 + 1e-9, DT)
    G = np.vstack([np.zeros((3, 3)), np.eye(3)])  # random modal forces drive the velocities
    W = empirical_gramian(
        f,
        h,
        np.zeros(6),
        t,
        1e-2,
        states=[0, 1, 2],
        per_output=True,
        noise=Noise(Q=1e-4 * np.eye(3), G=G, builds=builds, seed=seed),
        integration=Integration(substeps=SUBSTEPS),
    )
    share = np.asarray(W.attrs["noise_share"])  # (gauge, state): noise floor / diagonal
    print(
        f"per-gauge Gramians {dict(W.sizes)}; noise floor share of the diagonal: "
        f"median {np.median(share):.2f}"
    )
    out = {}
    for method in ("greedy", "relaxation", "exhaustive"):
        res = placement.select(W, r=r, objective="nu", method=method)
        out[method] = res
        print(
            f"{method:11s} gauges at x = {np.round(GAUGES[res.outputs], 3)} m: mean nu = "
            f"{res.cost:.4g}, bound {res.bound:.4g}, gap {100 * res.gap:.2f} %"
        )
    return out, W


def figure(W, chosen: dict):
    """Each gauge's information about each mode (the diagonal of its mean Gramian) along the
    span, and the gauges every method chose."""
    import matplotlib.pyplot as plt

    diag = np.diagonal(W.mean("build").values, axis1=-2, axis2=-1)  # (gauge, mode)
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(6.0, 3.6), sharex=True, height_ratios=[3, 1.3], constrained_layout=True
    )
    for k in range(diag.shape[1]):
        top.semilogy(GAUGES, diag[:, k], "o-", ms=3, label=f"mode {k + 1}")
    top.set_ylabel("mean Gramian\ndiagonal (s)")
    top.legend(fontsize=7, frameon=False, ncol=3)
    for j, res in enumerate(chosen.values()):
        bottom.plot(GAUGES[res.outputs], np.full(len(res.outputs), j), "v", ms=7)
    bottom.set_yticks(range(len(chosen)))
    bottom.set_yticklabels([f"{m} ({100 * r.gap:.1f} %)" for m, r in chosen.items()], fontsize=7)
    bottom.set_ylim(-0.7, len(chosen) - 0.3)
    bottom.set_xlabel("gauge position x (m; clamped at 0)")
    top.set_title(
        "Information per gauge (modes scaled to unit root strain); chosen gauges "
        "and gaps to the certificate",
        fontsize=8,
    )
    return fig


if __name__ == "__main__":
    chosen, W = main()
    figure(W, chosen)
