"""
Thermometers on a rod, with a certificate
=========================================

How good is a sensor layout when the best one cannot be enumerated? ``placement.select``
answers with a certified lower bound on the cost of every layout, so each layout comes with
its gap to the optimum (an upper bound on how much better any layout could be).

A rod of length 1 m with both ends held at 0 °C cools by diffusion; its temperature is a sum
of sine modes a_k(t) sin(k pi z), each decaying at alpha (k pi)^2 and shaken by a random heat
input. Forty candidate thermometers along the rod read the temperature at their position.
We want the initial amplitudes of the first five modes (the states of interest), D-optimally
(``log_det``: the smallest volume of the estimation error's ellipsoid), with r thermometers
at least 5 cm apart:

1. per-thermometer stochastic Gramians (``per_output=True``);
2. layouts by greedy selection and by the convex relaxation with rounding, for r = 5...10;
3. each layout's certified gap: the relaxation of the spacing-constrained problem bounds
   every layout's mean cost from below.

Run:  python examples/placement_certificate.py
"""

import numpy as np

import stochgram.placement as placement
from stochgram import Integration, Noise, empirical_gramian

ALPHA = 0.01  # thermal diffusivity over length^2 [1/s]
MODES = 8  # modes simulated; the first five are the states of interest
CANDIDATES = np.linspace(0.025, 0.975, 40)  # thermometer positions z [m]
D_ALLOWED = 0.05  # smallest spacing of two thermometers [m]
K = np.arange(1, MODES + 1)
SHAPES = np.sin(np.pi * np.outer(CANDIDATES, K))  # (40, 8): reading per unit mode amplitude


def f(x, u, t):
    """Modal amplitudes a_k [°C] decay at alpha (k pi)^2 [1/s]."""
    return -ALPHA * (np.pi * K) ** 2 * x


def h(x):
    """Temperature at each candidate thermometer [°C]."""
    return x @ SHAPES.T


def main(builds: int = 20, r_values=range(5, 11), seed: int = 3) -> dict:
    t = np.arange(0.0, 20.0 + 1e-9, 0.05)  # 20 s at 20 Hz [s]
    W = empirical_gramian(
        f,
        h,
        np.zeros(MODES),
        t,
        0.1,
        states=range(5),
        per_output=True,
        noise=Noise(Q=1e-5 * np.eye(MODES), G=np.eye(MODES), builds=builds, seed=seed),
        integration=Integration(substeps=2),
    )
    coords = CANDIDATES[:, None]
    out = {}
    for r in r_values:
        for method in ("greedy", "relaxation"):
            res = placement.select(
                W, r=r, objective="log_det", method=method, coords=coords, d_allowed=D_ALLOWED
            )
            out[method, r] = res
            print(
                f"r = {r:2d} {method:10s}: -mean log det {res.cost:8.4f}, bound {res.bound:8.4f}, "
                f"gap {100 * res.gap:5.2f} %, z = {np.round(np.sort(CANDIDATES[res.outputs]), 3)}"
            )
    return out


def figure(out: dict):
    """(a) the r = 8 layouts over the mode shapes; (b) each method's certified gap against r."""
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(7.0, 2.8), constrained_layout=True)
    z = np.linspace(0, 1, 201)
    for k in range(5):
        a.plot(z, np.sin(np.pi * (k + 1) * z), lw=0.8, color=f"C{k}", alpha=0.6)
    for j, method in enumerate(("greedy", "relaxation")):
        zs = CANDIDATES[out[method, 8].outputs]
        a.plot(
            zs,
            np.full(zs.size, -1.25 - 0.2 * j),
            "v",
            ms=6,
            color="k" if j else "0.5",
            label=f"{method}, r = 8",
        )
    a.set_xlabel("position along the rod z (m)")
    a.set_ylabel("mode shape sin(k π z) (-)")
    a.set_ylim(-2.1, 1.1)
    a.legend(fontsize=7, frameon=False, loc="lower center", ncol=2)
    for j, method in enumerate(("greedy", "relaxation")):
        rs = sorted(r for m, r in out if m == method)
        b.plot(
            rs,
            [100 * out[method, r].gap for r in rs],
            "o-",
            color="k" if j else "0.5",
            label=method,
        )
    b.set_xlabel("thermometers r")
    b.set_ylabel("certified gap to the optimum (%)")
    b.set_ylim(bottom=0)
    b.legend(fontsize=7, frameon=False)
    return fig


if __name__ == "__main__":
    figure(main())
