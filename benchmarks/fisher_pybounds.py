"""Benchmark: our Fisher information under process noise against pybounds on the UAV.

pybounds (van Breugel lab; optional: ``pip install pybounds``, it pulls in casadi) computes
the stochastic observability Gramian of Boyacıoğlu & van Breugel (IEEE L-CSS 2025): the
Fisher information about the initial state of the linearised, discrete system
``x_{k+1} = Phi_k x_k + w_k``, ``y_k = C_k x_k + v_k`` by a backward recursion. It needs
``Q_k`` positive definite on *every* state, so the UAV's constant states (heading with
u = 0, wind) must be given some noise ``delta``; ours (``stochgram.fisher``) whitens by a
Kalman filter and takes the noise only where the model has it. The comparison is on the
states of interest (heading and wind) with the positions known: pybounds' principal
submatrix.

Prints, for each noise level q (Q = q I₂ on the positions, a Wiener rate in m²/s; per step
q·dt), the relative difference of the two Fisher informations, their trace relative to the
noise-free one, the same ratio for the paper's independent-noise Gramian, and how
pybounds' answer moves with ``delta`` (the trap). Also the noise-free check: pybounds'
deterministic Gramian with R = 1/dt against our empirical Gramian W.

Run:  python benchmarks/fisher_pybounds.py [--json out.json]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

from stochgram import Noise, empirical_gramian, simulate  # noqa: E402
from stochgram.fisher import fisher_information  # noqa: E402
from stochgram.models.uav.model import (  # noqa: E402
    STATE_NAMES,
    dynamics,
    initial_state,
    noise_model,
    output,
    output_grid,
)

V, EPS, DT, T1, SIGMA = 10.0, 1e-3, 0.01, 10.0, 0.5
X0 = {"x_E": 0.0, "y_N": 0.0, "theta": np.pi / 6, "W_x": 0.35, "W_y": -0.15}
STATES = ["theta", "W_x", "W_y"]
LEVELS = [0.05, 0.1, 0.2, 0.5, 1.0]
DELTAS = [1e-10, 1e-8, 1e-6, 1e-4]  # per-step variance on the constant states


def pybounds_modules():
    try:
        from pybounds import stochastic
    except ImportError as err:
        raise SystemExit("this benchmark needs pybounds: pip install pybounds") from err
    return stochastic


def pybounds_fisher(stochastic, Phis, Cs, q: float, delta: float, R: np.ndarray) -> np.ndarray:
    """pybounds' stochastic observability Gramian (5 x 5) with Q_k = diag(q dt, q dt, delta...)."""
    Qk = np.diag([q * DT, q * DT, delta, delta, delta])
    N = len(Cs)
    Qinvs = [np.linalg.inv(Qk)] * N
    Rinvs = [np.linalg.inv(R)] * N
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # its Q-spread warning: the trap itself
        return stochastic.stochastic_observability_gramian(Phis, Cs, Qinvs, Rinvs)


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", help="also write the figures as JSON")
    args = ap.parse_args()
    stochastic = pybounds_modules()
    f, x0, t = dynamics(V), initial_state(X0), output_grid(DT, T1)
    idx = [STATE_NAMES.index(s) for s in STATES]
    x_traj = simulate(f, x0, t)  # the nominal (noise-free) trajectory, (N, 5)
    Phis, Cs = stochastic.linearize(
        lambda x, u: f(np.asarray(x, float), None, 0.0),
        lambda x, u: output(np.asarray(x, float)),
        x_traj,
        np.zeros((t.size, 1)),
        DT,
    )
    sub = np.ix_(idx, idx)
    common = dict(states=STATES, state_names=STATE_NAMES)
    res = {"T_s": T1, "dt_s": DT, "sigma_m": SIGMA, "levels": LEVELS, "deltas": DELTAS}

    # noise-free: pybounds' deterministic Gramian with R = 1/dt is our W
    W = empirical_gramian(f, output, x0, t, EPS, **common).values[0]
    F_det_pb = stochastic.deterministic_observability_gramian(Phis, Cs, [np.eye(2) * DT] * t.size)[
        sub
    ]
    res["deterministic_W_vs_pybounds_rel_diff"] = rel(W, F_det_pb)

    R = SIGMA**2 * np.eye(2)
    F0_ours = fisher_information(f, output, x0, t, EPS, R=R, **common).values[0]
    rows = []
    for q in LEVELS:
        G, Q = noise_model(q)
        noise = Noise(Q=Q, G=G)
        ours = fisher_information(f, output, x0, t, EPS, R=R, noise=noise, **common).values[0]
        pb = {d: pybounds_fisher(stochastic, Phis, Cs, q, d, R)[sub] for d in DELTAS}
        ensemble = Noise(Q=Q, G=G, builds=50, seed=1)
        Wind = empirical_gramian(f, output, x0, t, EPS, noise=ensemble, **common)
        rows.append(
            {
                "q": q,
                "rel_diff_vs_pybounds": {f"{d:g}": rel(ours, pb[d]) for d in DELTAS},
                "trace_ratio_ours": float(np.trace(ours) / np.trace(F0_ours)),
                "trace_ratio_pybounds": {
                    f"{d:g}": float(np.trace(pb[d]) / np.trace(F0_ours)) for d in DELTAS
                },
                "trace_ratio_independent_W": float(
                    np.trace(Wind.values.mean(axis=0)) / np.trace(W)
                ),
            }
        )
    res["levels_detail"] = rows

    det = res["deterministic_W_vs_pybounds_rel_diff"]
    print(f"noise-free: |W - pybounds deterministic| / |.| = {det:.2e}")
    head = "".join(f"  pb d={d:g}" for d in DELTAS)
    print(f"{'q':>5s}  ours/F0{head}  indep W/W0  |ours - pb| / |pb| for each d")
    for r in rows:
        pbs = "".join(f"  {r['trace_ratio_pybounds'][f'{d:g}']:9.4f}" for d in DELTAS)
        diffs = ", ".join(f"{r['rel_diff_vs_pybounds'][f'{d:g}']:.1e}" for d in DELTAS)
        ratio = r["trace_ratio_independent_W"]
        print(f"{r['q']:5g}  {r['trace_ratio_ours']:7.4f}{pbs}  {ratio:10.1f}  {diffs}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=2)


if __name__ == "__main__":
    main()
