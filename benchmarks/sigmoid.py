"""Benchmark: the placement objective's sensor Gramians, compiled kernel vs NumPy.

Since 0.3.6 ``PlacementProblem.point_gramians`` runs the compiled
``point_kernel.sensor_gramians``: interpolation, firing difference and Gramian sums in one
pass, with its own vectorised float32 ``exp``/``expm1``. Until 0.3.5 it was NumPy in
float32: the interpolation, ``tanh(a) / (1 + cosh(b) / cosh(a))`` with the cosh ratio from
three ``exp`` (NumPy vectorises tanh and exp at every x86-64 SIMD level, sinh and cosh only
with AVX-512), then ``gramian_from_differences`` in float64. That path is kept here
(:func:`numpy_float32`) as the reference of the speed-up.

Prints the CPU's SIMD extensions, NumPy's cost per element of the functions involved, the
time per sample (point x build x state x time step) of each path on a wing ensemble and
their ratio, and each path's error against the float64 Gramians of the same float32
stimulus (``gramian_from_differences`` of ``PlacementProblem.differences``), relative to
each Gramian's largest entry; and whether the compiled loop and its NumPy twin agree bit for
bit. With ``--case R W`` it also times the placement case (r, w_nu) of the default config
under cProfile and prints the share of the compiled loop.

Run:  python benchmarks/sigmoid.py [results/wing/ensemble.nc] [--points 480] [--case 20 0]
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import cProfile  # noqa: E402
import pstats  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from timing import best  # noqa: E402

from stochgram.gramian import gramian_from_differences  # noqa: E402
from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement import domain  # noqa: E402
from stochgram.models.wing.placement.point_kernel import interpolate_rows  # noqa: E402
from stochgram.models.wing.placement.sweep import CaseOptions, case_seeds, run_case  # noqa: E402


def tanh_exp32(center, half, c, d):
    """The 0.3.2-0.3.5 form in the inputs' dtype: ``tanh(a) / (1 + cosh(b) / cosh(a))``."""
    a = c * half
    A, B = np.abs(a), np.abs(c * (center - d))
    one = np.ones((), dtype=A.dtype)
    with np.errstate(over="ignore"):
        ratio = np.exp(B - A) * (one + np.exp(-2 * B)) / (one + np.exp(-2 * A))
    return np.tanh(a) / (one + ratio)


def numpy_float32(problem, pts, batch: int = 32) -> np.ndarray:
    """``point_gramians`` of 0.3.5: NumPy in float32 batches, sums in float64."""
    idx, w = problem._weights(pts)
    K, _, T = problem.sample_shape
    c, d = np.float32(problem.c), np.float32(problem.d)
    weights = np.full(T, problem.dt)
    out = np.empty((pts.shape[0], K, 2, 2))
    for s in range(0, pts.shape[0], batch):
        ii, ww = idx[s : s + batch], w[s : s + batch]
        center = interpolate_rows(problem._flat[0], ii, ww)
        half = interpolate_rows(problem._flat[1], ii, ww)
        D = tanh_exp32(center, half, c, d).astype(np.float64).reshape(-1, K, 2, T, 1)
        out[s : s + batch] = gramian_from_differences(D, weights, problem.eps)
    return out


def simd() -> str:
    from numpy._core._multiarray_umath import __cpu_features__ as feats

    return " ".join(k for k in ("AVX2", "FMA3", "AVX512F", "AVX512_SKX") if feats.get(k))


def profile_case(problem, r: int, w_nu: float, config: str = "config/config.yaml") -> None:
    """The placement job's ``run_case`` for (r, w_nu), under cProfile."""
    cfg = yaml.safe_load(open(config))
    p = cfg["placement"]
    seed, random_seed = case_seeds(cfg["seed"], r, w_nu)
    options = CaseOptions.from_config(p["pso"], p["refine"], p["baselines"]["random_layouts"])
    prof = cProfile.Profile()
    prof.enable()
    out = run_case(
        problem.with_weight(w_nu), r, seed=seed, random_seed=random_seed, options=options
    )
    prof.disable()
    own = {key[2]: v[2] for key, v in pstats.Stats(prof).stats.items()}  # tottime
    print(
        f"case r = {r}, w_nu = {w_nu:g}: {out['runtime_s']:.1f} s (profiled), of which the "
        f"compiled loop {own['_loop']:.1f} s; cost {out['cost']:.6g}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ensemble", nargs="?", default="results/wing/ensemble.nc")
    ap.add_argument("--points", type=int, default=480, help="sensor positions per call")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--case", nargs=2, metavar=("R", "W_NU"), help="also profile this case")
    args = ap.parse_args()
    print(f"CPU SIMD: {simd()}; numpy {np.__version__}")
    x = -np.abs(np.random.default_rng(0).standard_normal(1_000_000)).astype(np.float32)
    cost = {
        f: best(lambda f=f: getattr(np, f)(x), args.repeat) / x.size * 1e9
        for f in ("tanh", "exp", "expm1")
    }
    print("NumPy float32: " + ", ".join(f"{k} {v:.1f}" for k, v in cost.items()) + " ns/element")
    problem = domain.PlacementProblem.from_ensemble(
        read_netcdf(args.ensemble, ["xi_center", "xi_halfdiff"])
    )
    lo, hi = problem.bounds
    pts = lo + (hi - lo) * np.random.default_rng(1).random((args.points, 2))
    K, _, T = problem.sample_shape
    samples = pts.shape[0] * K * 2 * T
    paths = {
        "compiled": lambda: problem.point_gramians(pts, compiled=True),
        "NumPy, the same operations": lambda: problem.point_gramians(pts, compiled=False),
        "NumPy float32 (0.3.5)": lambda: numpy_float32(problem, pts),
    }
    ref = gramian_from_differences(
        problem.differences(pts)[..., None], np.full(T, problem.dt), problem.eps
    )
    scale = np.abs(ref).max(axis=(-1, -2), keepdims=True)
    times = {}
    for name, fn in paths.items():
        times[name] = best(fn, args.repeat, warmup=True)
        err = np.abs(fn() - ref) / scale
        print(
            f"point_gramians, {args.points} points, K = {K}, {name}: {times[name]:.3f} s, "
            f"{times[name] / samples * 1e9:.2f} ns/sample; error vs float64 median "
            f"{np.median(err):.2e}, max {err.max():.2e}"
        )
    same = np.array_equal(paths["compiled"](), paths["NumPy, the same operations"]())
    print(f"compiled and NumPy (the same operations) equal bit for bit: {same}")
    for name in ("NumPy, the same operations", "NumPy float32 (0.3.5)"):
        print(f"ratio {name} : compiled = {times[name] / times['compiled']:.2f}")
    if args.case:
        profile_case(problem, int(args.case[0]), float(args.case[1]))


if __name__ == "__main__":
    main()
