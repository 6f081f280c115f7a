"""
Your own model, compiled
========================

A user's own nonlinear system through the opt-in compiled path of ``stochgram.compiled``.

A forced Duffing oscillator, x1' = x2, x2' = -x1 - beta x1^3 - 2 zeta x2 + u(t) + noise,
read through two outputs, the position and a nonlinear "power" sensor x1 x2. We want the
observability of both initial states. The model is written twice:

- for one trajectory, as numba ``@njit`` functions ``f1(x, u, t, dx)`` and ``h1(x, y)``
  (what ``stochgram.compiled.dynamics`` and ``stochgram.compiled.output`` wrap);
- vectorised over trajectories with NumPy (the plain path).

Both paths draw the same noise streams per build, so their stochastic Gramians agree to
round-off; the compiled one steps whole blocks of trajectories in compiled loops. The
example then reads the ensemble: its measures per build and how much of each Gramian is the
noise floor of the independent-noise method. With a perturbation of eps = 1e-3 the
ensemble is almost all noise floor (the difference of two independent noise responses,
which does not shrink with eps while the signal does, as 1/eps^2 against 1); with eps = 0.05
the signal dominates.

Run:  python examples/compiled_user_model.py
"""

import time
from dataclasses import replace

import numba
import numpy as np

from stochgram import Integration, Noise, compiled, empirical_gramian
from stochgram.measures import condition_number, unobservability_index

BETA, ZETA = 0.5, 0.1  # cubic stiffness [1/m^2] and damping ratio [-] (unit mass, w0 = 1 rad/s)
T = np.linspace(0.0, 20.0, 2001)  # output grid [s], 100 Hz
U = 0.3 * np.sin(1.2 * T)  # forcing [m/s^2], one value per output time
# force noise on x2, Wiener rate Q [(m/s^2)^2 s], 40 builds
NOISE = Noise(Q=[[1e-5]], G=[[0.0], [1.0]], builds=40, seed=11)
STEPS = Integration(substeps=4)  # Euler-Maruyama, 4 steps per output sample


@numba.njit
def f1(x, u, t, dx):
    """One trajectory: dx = f(x, u, t) (written into ``dx``)."""
    dx[0] = x[1]
    dx[1] = -x[0] - BETA * x[0] ** 3 - 2.0 * ZETA * x[1] + u[0]


@numba.njit
def h1(x, y):
    """One trajectory's outputs: position [m] and x1 x2 [m^2/s]."""
    y[0] = x[0]
    y[1] = x[0] * x[1]


def f(x, u, t):
    """The same drift, vectorised over the leading axes of x (..., 2)."""
    u = 0.0 if u is None else u
    x1, x2 = x[..., 0], x[..., 1]
    return np.stack([x2, -x1 - BETA * x1**3 - 2.0 * ZETA * x2 + u], axis=-1)


def h(x):
    """The same outputs, vectorised."""
    return np.stack([x[..., 0], x[..., 0] * x[..., 1]], axis=-1)


def main(builds: int = NOISE.builds) -> dict:
    args = ([0.5, 0.0], T, 0.05)  # x0 [m, m/s], output grid, eps [m and m/s]
    kw = {"u": U, "noise": replace(NOISE, builds=builds), "integration": STEPS}
    F, H = compiled.dynamics(f1), compiled.output(h1, 2)
    two = {**kw, "noise": replace(NOISE, builds=2)}
    empirical_gramian(F, H, *args, **two)  # compile once, outside the timing
    seconds = {}
    for name, (ff, hh) in {"plain": (f, h), "compiled": (F, H)}.items():
        start = time.perf_counter()
        W = empirical_gramian(ff, hh, *args, **kw)
        seconds[name] = time.perf_counter() - start
        if name == "plain":
            plain = W
    diff = float(np.abs(W.values - plain.values).max() / np.abs(plain.values).max())
    print(f"compiled against plain: largest difference {diff:.1e} of the largest entry")
    print(f"this machine: plain {seconds['plain']:.2f} s, compiled {seconds['compiled']:.2f} s")
    nu, kappa = unobservability_index(W.values), condition_number(W.values)
    share = np.asarray(W.attrs["noise_share"])
    print(f"nu: median {np.median(nu):.3g}, kappa: median {np.median(kappa):.3g} over {builds}")
    print(f"noise floor share of the diagonal (x1, x2), eps = 0.05: {np.round(share, 3)}")
    small = empirical_gramian(F, H, *args[:2], 1e-3, **kw)
    floor = np.asarray(small.attrs["noise_share"])
    print(f"the same with eps = 1e-3: {np.round(floor, 3)} (the floor is nearly all of it)")
    return {
        "W": W,
        "plain": plain,
        "difference": diff,
        "nu": nu,
        "kappa": kappa,
        "share": share,
        "share_small_eps": floor,
    }


def figure(out: dict):
    """The ensemble's measures, build by build."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(6.0, 2.6), constrained_layout=True)
    for ax, key, label in (
        (axes[0], "nu", r"$\nu = 1/\lambda_{\min}(W)$"),
        (axes[1], "kappa", r"$\kappa$ (-)"),
    ):
        ax.hist(out[key], bins=12, color="0.5")
        ax.set_xlabel(label)
        ax.set_ylabel("builds")
    fig.suptitle("The Duffing oscillator's stochastic Gramians (compiled path)", fontsize=9)
    return fig


if __name__ == "__main__":
    figure(main())
