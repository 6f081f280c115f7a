"""Benchmark: UAV simulation throughput, batching ratio and peak memory vs horizon.

Prints figures (not a test). Run:  python benchmarks/uav_throughput.py
[--compiled-rate: only the compiled path's rate, best of 5, to compare two checkouts;
--profile: where one compiled level's time goes]
Single core: set OMP_NUM_THREADS=1 etc. (done below before NumPy is imported).
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import json  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from stochgram.models.uav import model as uav  # noqa: E402
from stochgram.simulate import iterate, noise_streams  # noqa: E402

X0 = {"x_E": 0.0, "y_N": 0.0, "theta": np.pi / 6, "W_x": 0.35, "W_y": -0.15}
PARAMS = dict(airspeed=10.0, eps=1e-3, dt=0.01, x0=X0, states_of_interest=["theta", "W_x", "W_y"])


def gramian_rate(builds: int, t1: float, repeat: int = 3, compiled: bool = False) -> float:
    """Trajectory-steps per second of one noise level's Gramian ensemble (best of repeat;
    with ``compiled`` after a warm-up call that compiles the model)."""
    if compiled:
        uav.gramian_ensemble(0.1, builds=2, t1=1.0, seed=1, compiled=True, **PARAMS)
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        uav.gramian_ensemble(0.1, builds=builds, t1=t1, seed=1, compiled=compiled, **PARAMS)
        best = min(best, time.perf_counter() - t0)
    return builds * 6 * (round(t1 / 0.01) + 1) / best


def fresh_process(code: str) -> str:
    """Run ``code`` in a fresh Python process and return what it printed."""
    out = subprocess.run(
        [sys.executable, "-c", code.replace("np.pi / 6", repr(np.pi / 6))],
        capture_output=True,
        text=True,
        check=True,
    )
    return out.stdout.strip()


def compile_seconds() -> float:
    """Wall time of the first compiled call in a fresh process (numba compilation)."""
    code = (
        "import time; t0 = time.perf_counter(); import numpy as np; "
        "from stochgram.models.uav import model as uav; "
        f"uav.gramian_ensemble(0.1, builds=2, t1=0.1, seed=1, compiled=True, **{PARAMS!r}); "
        "print(time.perf_counter() - t0)"
    )
    return float(fresh_process(code))


def identical(builds: int = 20, t1: float = 30.0) -> bool:
    """Whether the compiled ensemble equals the plain one bit for bit."""
    a = uav.gramian_ensemble(0.1, builds=builds, t1=t1, seed=1, **PARAMS)
    b = uav.gramian_ensemble(0.1, builds=builds, t1=t1, seed=1, compiled=True, **PARAMS)
    return bool(np.array_equal(a.values, b.values))


def simulate_rate(batch_builds: int, steps: int, trajectories_total: int) -> float:
    """Trajectory-steps/s of the same iterate() path with `batch_builds` x 6 per batch."""
    f = uav.dynamics(10.0)
    x0 = uav.initial_state(X0)
    t = 0.01 * np.arange(steps + 1)
    n_batches = max(1, trajectories_total // (6 * batch_builds))
    t0 = time.perf_counter()
    for b in range(n_batches):
        X = np.broadcast_to(x0, (batch_builds, 6, 5)).copy()
        rngs = noise_streams([1, b], batch_builds)
        for _ in iterate(f, X, t, G=uav.G, Q=0.1 * np.eye(2), rngs=rngs, check_finite=False):
            pass
    return n_batches * batch_builds * 6 * steps / (time.perf_counter() - t0)


def single_rate(steps: int, trajectories: int) -> float:
    """Trajectory-steps/s looping over single trajectories (batch shape (n,))."""
    f = uav.dynamics(10.0)
    x0 = uav.initial_state(X0)
    t = 0.01 * np.arange(steps + 1)
    t0 = time.perf_counter()
    for i in range(trajectories):
        rngs = noise_streams([2, i], 1)
        for _ in iterate(
            f, x0.copy(), t, G=uav.G, Q=0.1 * np.eye(2), rngs=rngs, check_finite=False
        ):
            pass
    return trajectories * steps / (time.perf_counter() - t0)


def ns_per_value(draw, values: int, repeat: int) -> float:
    """Nanoseconds per value of ``draw()``, which produces ``values`` values; best of 3 runs
    of ``repeat`` calls."""
    draw()
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(repeat):
            draw()
        best = min(best, time.perf_counter() - t0)
    return best / (repeat * values) * 1e9


#: One UAV build's block of noise: 64 steps x 6 trajectories x 2 components.
BLOCK_VALUES = 64 * 6 * 2


def normal_draw_ns() -> float:
    """Nanoseconds per standard normal drawn as :class:`stochgram.noise_sources.NoiseSource`
    draws them for one UAV build (a block, one call per stream). Every compiled or plain
    path consumes these same numbers."""
    g, z = np.random.default_rng(1), np.empty(BLOCK_VALUES)
    return ns_per_value(lambda: g.standard_normal(out=z), BLOCK_VALUES, 20000)


def uniform_draw_ns() -> float:
    """Nanoseconds per uniform double from the same generator and block (the cost of the
    integers a normal needs, and of NumPy's call)."""
    g, z = np.random.default_rng(1), np.empty(BLOCK_VALUES)
    return ns_per_value(lambda: g.random(out=z), BLOCK_VALUES, 20000)


def compiled_draw_ns(streams: int = 100) -> float:
    """Nanoseconds per standard normal from :func:`stochgram.compiled.normals.filler` (the
    same numbers as :func:`normal_draw_ns`'s), one call per block of ``streams`` builds as
    the compiled path draws them."""
    from stochgram.compiled.normals import filler

    fill = filler([np.random.default_rng(i) for i in range(streams)])
    z = np.empty((streams, BLOCK_VALUES))
    return ns_per_value(lambda: fill(z), z.size, 300)


def trig_ns(n: int = 1_000_000) -> tuple[float, float]:
    """Nanoseconds per angle of ``math.sin`` and ``math.cos`` and of
    :func:`stochgram.compiled.sincos` in a compiled loop (headings near pi/6)."""
    import math

    from stochgram.compiled import core as compiled

    numba, sincos = compiled._numba(), compiled.sincos()

    @numba.njit
    def separate(x, out):
        for k in range(x.size):
            out[k, 0] = math.sin(x[k])
            out[k, 1] = math.cos(x[k])

    @numba.njit
    def joint(x, out):
        for k in range(x.size):
            sincos(x[k], out[k], 0, 1)

    x = np.pi / 6 + 1e-3 * np.random.default_rng(1).standard_normal(n)
    out = np.empty((n, 2))
    return tuple(ns_per_value(lambda f=f: f(x, out), n, 3) for f in (separate, joint))


def profile_compiled(top: int = 8) -> None:
    """cProfile of one compiled level (100 builds, 150 s), the functions by own time."""
    import cProfile
    import pstats

    uav.gramian_ensemble(0.1, builds=2, t1=1.0, seed=1, compiled=True, **PARAMS)
    prof = cProfile.Profile()
    prof.enable()
    uav.gramian_ensemble(0.1, builds=100, t1=150.0, seed=1, compiled=True, **PARAMS)
    prof.disable()
    pstats.Stats(prof).sort_stats("tottime").print_stats(top)


def peak_memory_mib(t1: float) -> float:
    """Peak RSS (MiB) of a fresh process computing one level's 100-build ensemble."""
    # VmHWM (peak resident set) is reset by exec, unlike ru_maxrss, which a child
    # inherits from its parent's high-water mark.
    code = (
        "import numpy as np; from stochgram.models.uav import model as uav; "
        f"uav.gramian_ensemble(0.1, builds=100, t1={t1}, seed=1, **{PARAMS!r}); "
        "print([l.split()[1] for l in open('/proc/self/status') if l.startswith('VmHWM')][0])"
    )
    return int(fresh_process(code)) / 1024


def main() -> None:
    if "--profile" in sys.argv:
        profile_compiled()
        return
    if "--compiled-rate" in sys.argv:  # for A/B runs of two checkouts (PYTHONPATH=...)
        import stochgram

        rate = gramian_rate(100, 150.0, repeat=5, compiled=True)
        print(f"compiled_traj_steps_per_s_batch600 {rate:.4g} ({stochgram.__file__})")
        return
    res = {}
    res["gramian_traj_steps_per_s_batch600"] = gramian_rate(100, 150.0)
    res["gramian_traj_steps_per_s_batch3000"] = gramian_rate(500, 150.0, repeat=1)
    res["compiled_traj_steps_per_s_batch600"] = gramian_rate(100, 150.0, compiled=True)
    res["compiled_traj_steps_per_s_batch3000"] = gramian_rate(500, 150.0, 1, compiled=True)
    res["compiled_over_plain_ratio_batch600"] = (
        res["compiled_traj_steps_per_s_batch600"] / res["gramian_traj_steps_per_s_batch600"]
    )
    ns = normal_draw_ns()
    res["normal_draw_ns_per_value"] = ns
    # 2 noise components per trajectory-step (x_E, y_N): the rate the draws alone allow
    res["noise_draws_bound_traj_steps_per_s"] = 1e9 / (2 * ns)
    res["uniform_draw_ns_per_value"] = uniform_draw_ns()
    res["compiled_normal_draw_ns_per_value"] = compiled_draw_ns()
    res["compiled_draws_bound_traj_steps_per_s"] = 1e9 / (
        2 * res["compiled_normal_draw_ns_per_value"]
    )
    res["sin_and_cos_ns_per_angle"], res["sincos_ns_per_angle"] = trig_ns()
    res["compiled_first_call_seconds"] = compile_seconds()
    res["compiled_equals_plain_bitwise"] = float(identical())
    res["simulate_traj_steps_per_s_batch600"] = simulate_rate(100, 15000, 600)
    single = single_rate(3000, 10)
    batched = simulate_rate(100, 3000, 600)
    res["single_trajectory_traj_steps_per_s"] = single
    res["batched_over_single_ratio"] = batched / single
    total = 5 * 100 * 6 * 15001
    res["full_uav_stage_traj_steps"] = total
    res["full_uav_stage_seconds_one_core"] = total / res["gramian_traj_steps_per_s_batch600"]
    res["full_uav_stage_seconds_one_core_compiled"] = (
        total / res["compiled_traj_steps_per_s_batch600"]
    )
    for t1 in (150.0, 1500.0):
        res[f"peak_rss_MiB_t1_{int(t1)}s"] = peak_memory_mib(t1)
    for k, v in res.items():
        print(f"{k:45s} {v:.4g}")
    print(json.dumps(res))


if __name__ == "__main__":
    main()
