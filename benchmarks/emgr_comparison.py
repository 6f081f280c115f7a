"""Benchmark: our empirical observability Gramian against emgr's Python port.

emgr (C. Himpe, https://gramian.de, BSD-2-Clause) is not a dependency and not shipped: pass
the path of its ``emgr.py`` (e.g. ``py/emgr.py`` of https://github.com/gramian/emgr, tested
with version 5.99). On a stable linear system x' = A x, y = C x (n states, p outputs) both
compute the observability Gramian over [0, T] on the same time grid; the reference is the
exact finite-horizon Gramian ``W_T = W_inf - e^{A^T T} W_inf e^{A T}`` (Lyapunov). For each
step dt it prints the CPU time and the relative error (Frobenius) of emgr's default (SSP
Runge-Kutta, rectangle sums, one trajectory per state) and of ours (RK4 with trapezoid
quadrature, and Euler with rectangle sums as in the stochastic method; the 2n trajectories
stepped together), and the time ratios, at equal dt and at equal or better accuracy.

With ``--uav`` it compares instead the throughput on the UAV model (5 states, the
positions measured, the paper's initial state, dt = 0.01 s): emgr's observability Gramian
(its trajectories counted by wrapping its integrator; SSP2 with three drift evaluations per
step) against one noise level's stochastic ensemble of ours (100 builds of the 6
trajectories of the three states of interest, Euler--Maruyama, one drift evaluation per
step), plain and compiled, in trajectory-steps per CPU second. Only the costs compare:
emgr centres each trajectory's output on a constant (steady state, last or mean value),
not on the nominal trajectory, so on the moving UAV its Gramian is dominated by the nominal
output and is not the Gramian of ``y^{+i} - y^{-i}``.

Run:  python benchmarks/emgr_comparison.py /path/to/emgr.py [--states 16] [--uav]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import importlib.util  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.linalg import expm, solve_continuous_lyapunov  # noqa: E402

from stochgram import Integration, empirical_gramian  # noqa: E402

T = 10.0  # horizon [s]
STEPS = (0.02, 0.01, 0.005)  # output steps dt [s]
REPEATS = 3


class _Flat(np.ndarray):
    """emgr 5.99 calls ``ndarray.flatten(0)``, which NumPy 2 rejects (order must be a
    string); its outputs are returned as this view, which reads 0 as "C"."""

    def flatten(self, order="C"):
        return np.asarray(self).flatten("C" if order == 0 else order)


def system(n: int, p: int, seed: int = 0):
    """A stable A (eigenvalues with real parts in [-2, -0.2]) and a random C."""
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    A = Q @ (np.diag(-rng.uniform(0.2, 2.0, n)) + np.triu(rng.standard_normal((n, n)), 1)) @ Q.T
    return A, rng.standard_normal((p, n))


def exact(A, C):
    W = solve_continuous_lyapunov(A.T, -C.T @ C)
    E = expm(A * T)
    return W - E.T @ W @ E


def timed(fn):
    best = np.inf
    for _ in range(REPEATS):
        t = time.process_time()
        W = fn()
        best = min(best, time.process_time() - t)
    return np.asarray(W), best


def uav_comparison(mod, horizon: float = 30.0) -> None:
    """Trajectory-steps per CPU second on the UAV: emgr against our plain and compiled
    ensembles (best of REPEATS each)."""
    from stochgram.models.uav import model as uav

    x0 = {"x_E": 0.0, "y_N": 0.0, "theta": np.pi / 6, "W_x": 0.35, "W_y": -0.15}
    dt, V = 0.01, 10.0
    drift = uav.dynamics(V)
    trajectories = [0]
    integrate = mod.ODE

    def counted(*args):
        trajectories[0] += 1
        return integrate(*args)

    mod.ODE = counted
    xs = uav.initial_state(x0)[:, None]
    _, cpu = timed(
        lambda: mod.emgr(
            lambda x, u, _p, _t: drift(x[:, 0])[:, None],
            lambda x, u, _p, _t: x[:2].view(_Flat),
            (1, 5, 2),
            (dt, horizon),
            "o",
            xs=xs,
            xm=1e-3,
        )
    )
    mod.ODE = integrate
    steps = int(np.floor(horizon / dt)) + 1
    per_run = trajectories[0] // REPEATS
    rates = {"emgr (SSP2, deterministic)": per_run * steps / cpu}
    print(f"UAV, horizon {horizon:g} s, dt = {dt:g} s: emgr integrates {per_run} trajectories")
    kw = dict(airspeed=V, eps=1e-3, dt=dt, x0=x0, states_of_interest=["theta", "W_x", "W_y"])
    uav.gramian_ensemble(0.1, builds=2, t1=1.0, seed=1, compiled=True, **kw)  # compile
    for name, compiled in (("ours, plain", False), ("ours, compiled", True)):
        _, cpu = timed(
            lambda c=compiled: uav.gramian_ensemble(
                0.1, builds=100, t1=horizon, seed=1, compiled=c, **kw
            )
        )
        rates[f"{name} (Euler-Maruyama, 100 builds)"] = 100 * 6 * steps / cpu
    for name, rate in rates.items():
        print(f"  {name:42s} {rate:10.3g} trajectory-steps/s")
    e = rates["emgr (SSP2, deterministic)"]
    for name, rate in list(rates.items())[1:]:
        print(f"{name} / emgr: {rate / e:.0f}x the trajectory-steps per CPU second")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("emgr", help="path of emgr.py (emgr's Python port)")
    ap.add_argument("--states", type=int, default=16)
    ap.add_argument("--outputs", type=int, default=2)
    ap.add_argument("--uav", action="store_true", help="the UAV throughput comparison")
    a = ap.parse_args()
    spec = importlib.util.spec_from_file_location("emgr", a.emgr)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    if a.uav:
        uav_comparison(mod)
        return
    n, p = a.states, a.outputs
    A, C = system(n, p)
    ref = exact(A, C)
    print(f"linear system: n = {n}, p = {p}, horizon {T:g} s; emgr {mod.__version__}")

    def err(W):
        return np.linalg.norm(W - ref) / np.linalg.norm(ref)

    results = {}
    for dt in STEPS:
        t = np.linspace(0.0, T, int(round(T / dt)) + 1)
        runs = {
            "emgr (SSP2, rectangle)": lambda dt=dt: mod.emgr(
                lambda x, u, _p, _t: A @ x,
                lambda x, u, _p, _t: (C @ x).view(_Flat),
                (1, n, p),
                (dt, T),
                "o",
            ),
            "ours (RK4, trapezoid)": lambda t=t: empirical_gramian(
                lambda x, u, _t: x @ A.T,
                lambda x: x @ C.T,
                np.zeros(n),
                t,
                1.0,
                integration=Integration(method="rk4", quadrature="trapezoid"),
            ).values[0],
            "ours (Euler, rectangle)": lambda t=t: empirical_gramian(
                lambda x, u, _t: x @ A.T, lambda x: x @ C.T, np.zeros(n), t, 1.0
            ).values[0],
        }
        for name, fn in runs.items():
            W, cpu = timed(fn)
            results[name, dt] = (cpu, err(W))
            print(f"  dt = {dt:<6g} {name:24s} {cpu * 1e3:8.1f} ms CPU, rel. error {err(W):.1e}")
    e_name = "emgr (SSP2, rectangle)"
    for dt in STEPS:
        for name in ("ours (RK4, trapezoid)", "ours (Euler, rectangle)"):
            ratio = results[e_name, dt][0] / results[name, dt][0]
            print(f"dt = {dt:g}: emgr / {name}: {ratio:.1f}x the CPU time")
    # equal or better accuracy: our coarsest step at least as accurate as emgr's finest
    e_cpu, e_err = results[e_name, STEPS[-1]]
    name = "ours (RK4, trapezoid)"
    ok = [dt for dt in STEPS if results[name, dt][1] <= e_err]
    if ok:
        dt = max(ok)
        print(
            f"equal or better accuracy: {name} at dt = {dt:g} ({results[name, dt][1]:.1e}) vs "
            f"emgr at dt = {STEPS[-1]:g} ({e_err:.1e}): "
            f"{e_cpu / results[name, dt][0]:.0f}x faster"
        )


if __name__ == "__main__":
    main()
