"""Benchmark suite in asv's style: ``time_*`` functions are timed, ``track_*`` ones return a
figure (with its ``unit``). None needs a workflow run; each runs on one core in seconds.

``benchmarks/reference.py`` records every entry in the release's reference file, and
``python benchmarks/suite.py`` prints them (best of 3 for the timings). The functions follow
asv's conventions (``setup`` at module level, ``unit`` on ``track_*``), so that
``asv run`` could time them across commits.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

from stochgram import Integration, Noise, empirical_gramian  # noqa: E402
from stochgram.placement import select  # noqa: E402

CANDIDATES, BUILDS, STATES = 200, 20, 3
_W = None


def setup() -> None:
    """Per-candidate Gramians of a random rank-2 linear sensing problem on a line (p, K, n, n)."""
    global _W
    rng = np.random.default_rng(0)
    A = rng.standard_normal((CANDIDATES, BUILDS, STATES, 2))
    _W = np.einsum("pbik,pbjk->pbij", A, A)


def _select(method: str, certify: bool) -> None:
    if _W is None:
        setup()
    coords = np.linspace(0.0, 1.0, CANDIDATES)[:, None]
    select(
        _W,
        r=8,
        objective="log_det",
        method=method,
        coords=coords,
        d_allowed=0.02,
        certify=certify,
        dims=("candidate", "build", "row", "col"),
    )


def time_select_greedy() -> None:
    """Greedy selection of 8 of 200 candidates with the spacing, no certificate."""
    _select("greedy", certify=False)


def time_select_relaxation_certified() -> None:
    """The relaxation (cvxpy) with its rounding and certificate, same problem."""
    _select("relaxation", certify=True)


def time_gramian_ensemble_linear() -> None:
    """40 builds of a 6-state linear system's stochastic Gramian, 12 outputs, 1500 steps."""
    rng = np.random.default_rng(1)
    A = rng.standard_normal((6, 6))
    A -= (np.max(np.linalg.eigvals(A).real) + 0.5) * np.eye(6)
    C = rng.standard_normal((12, 6))
    t = np.linspace(0.0, 3.0, 751)
    empirical_gramian(
        lambda x, u, t: x @ A.T,
        lambda x: x @ C.T,
        np.zeros(6),
        t,
        1e-2,
        per_output=True,
        noise=Noise(Q=1e-4 * np.eye(6), builds=40),
        integration=Integration(substeps=2),
    )


def _uav_rate(compiled: bool) -> float:
    from uav_throughput import gramian_rate

    return round(gramian_rate(100, 30.0, repeat=3 if not compiled else 5, compiled=compiled), -3)


def track_uav_plain_steps_per_s() -> float:
    """UAV ensemble throughput, plain NumPy path (100 builds, 30 s)."""
    return _uav_rate(False)


track_uav_plain_steps_per_s.unit = "trajectory-steps/s"


def track_uav_compiled_steps_per_s() -> float:
    """UAV ensemble throughput, compiled path (100 builds, 30 s; compiled before timing)."""
    return _uav_rate(True)


track_uav_compiled_steps_per_s.unit = "trajectory-steps/s"


def best_time(fn: Callable[[], None], repeat: int = 3) -> float:
    """The smallest wall time of ``repeat`` calls, after one warm-up call (seconds)."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def run() -> dict:
    """Every entry of the suite: ``{name: {"value", "unit", "what"}}``."""
    setup()
    out = {}
    for name, fn in sorted(globals().items()):
        if name.startswith("time_"):
            out[name] = {"value": round(best_time(fn), 4), "unit": "s"}
        elif name.startswith("track_"):
            out[name] = {"value": fn(), "unit": fn.unit}
        else:
            continue
        out[name]["what"] = fn.__doc__.strip().splitlines()[0]
    return out


if __name__ == "__main__":
    for name, entry in run().items():
        print(f"{name:36s} {entry['value']:>12.4g} {entry['unit']:20s} {entry['what']}")
