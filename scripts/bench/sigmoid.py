"""Benchmark: the sigmoid difference of the placement objective, tanh/exp vs sinh/cosh.

``sigmoid_difference`` computes ``P(c (z + h)) - P(c (z - h))`` as
``tanh(a) / (1 + cosh(b) / cosh(a))`` with the ratio of the cosh from three exp; until 0.3.1
it was ``sinh(a) / (cosh(b) + cosh(a))``. NumPy vectorises sinh and cosh only with AVX-512
(SVML); tanh and exp at every x86-64 SIMD level. This prints the CPU's SIMD extensions, the
cost per element of each function in float32 and float64, the time of ``point_gramians``
(the objective's inner loop) with each form on a wing ensemble, and each form's error in
float32 against the float64 value of the same float32 inputs. With ``--case R W`` it also
runs the placement case (r, w_nu) of the default config with each form under cProfile and
prints its time and the share of the sigmoid, the interpolation and the Gramian sums.

Run:  python scripts/bench/sigmoid.py [results/wing/ensemble.nc] [--points 480] [--case 20 0]
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import cProfile  # noqa: E402
import pstats  # noqa: E402
from unittest import mock  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from timing import best  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement import domain  # noqa: E402
from stochgram.models.wing.placement.sweep import run_case  # noqa: E402
from stochgram.seeds import job_seed  # noqa: E402


def sinh_cosh(center, half, c, d):
    """The form of 0.3.1 and before: ``sinh(c h) / (cosh(c (center - d)) + cosh(c h))``."""
    ch = c * half
    return np.sinh(ch) / (np.cosh(c * (center - d)) + np.cosh(ch))


FORMS = {"tanh/exp": domain.sigmoid_difference, "sinh/cosh": sinh_cosh}


def simd() -> str:
    from numpy._core._multiarray_umath import __cpu_features__ as feats

    return " ".join(k for k in ("AVX2", "FMA3", "AVX512F", "AVX512_SKX") if feats.get(k))


def profile_case(problem, r: int, w_nu: float, config: str = "config/config.yaml") -> None:
    """The placement job's ``run_case`` for (r, w_nu) with each form, under cProfile."""
    cfg = yaml.safe_load(open(config))
    p, pso = cfg["placement"], cfg["placement"]["pso"]
    problem = problem.with_weight(w_nu)
    label = ("placement", f"r={r}", f"w={w_nu:g}")
    for name, form in FORMS.items():
        with mock.patch.object(domain, "sigmoid_difference", form):
            prof = cProfile.Profile()
            prof.enable()
            out = run_case(
                problem,
                r,
                seed=job_seed(cfg["seed"], *label),
                random_seed=job_seed(cfg["seed"], *label, "random"),
                runs=pso["runs"],
                particles=pso["particles"],
                iterations=pso["iterations"],
                inertia=pso["inertia"],
                c1=pso["c1"],
                c2=pso["c2"],
                vmax=pso["vmax"],
                patience=pso["patience"],
                seed_with_grid=pso["seed_with_grid"],
                seed_with_random=pso["seed_with_random"],
                refine_maxiter=p["refine"]["maxiter"],
                random_count=p["baselines"]["random_layouts"],
            )
            prof.disable()
        own = {key[2]: v[2] for key, v in pstats.Stats(prof).stats.items()}  # tottime
        print(
            f"case r = {r}, w_nu = {w_nu:g}, {name}: {out['runtime_s']:.1f} s (profiled); "
            f"sigmoid {own[form.__name__]:.1f} s, interpolation {own['_interp']:.1f} s, "
            f"Gramian sums {own['gramian_from_differences']:.1f} s; cost {out['cost']:.6g}"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ensemble", nargs="?", default="results/wing/ensemble.nc")
    ap.add_argument("--points", type=int, default=480, help="sensor positions per call")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--case", nargs=2, metavar=("R", "W_NU"), help="also profile this case")
    args = ap.parse_args()
    print(f"CPU SIMD: {simd()}; numpy {np.__version__}")
    x32 = np.random.default_rng(0).standard_normal(1_000_000).astype(np.float32)
    for dtype in (np.float32, np.float64):
        x = x32.astype(dtype)
        cost = {
            f: best(lambda f=f, x=x: getattr(np, f)(x), args.repeat) / x.size * 1e9
            for f in ("sinh", "cosh", "tanh", "exp")
        }
        print(
            f"{np.dtype(dtype).name}: "
            + ", ".join(f"{k} {v:.1f}" for k, v in cost.items())
            + " ns per element"
        )
    problem = domain.PlacementProblem.from_ensemble(
        read_netcdf(args.ensemble, ["xi_center", "xi_halfdiff"])
    )
    lo, hi = problem.bounds
    pts = lo + (hi - lo) * np.random.default_rng(1).random((args.points, 2))
    times = {}
    for name, form in FORMS.items():
        with mock.patch.object(domain, "sigmoid_difference", form):
            times[name] = best(lambda: problem.point_gramians(pts), args.repeat)
        print(
            f"point_gramians, {args.points} points, K = {problem.builds}, {name}: "
            f"{times[name]:.3f} s"
        )
    print(f"ratio sinh/cosh : tanh/exp = {times['sinh/cosh'] / times['tanh/exp']:.2f}")
    center, half = problem.stimulus(pts)
    c32, d32 = np.float32(problem.c), np.float32(problem.d)
    ref = domain.sigmoid_difference(center.astype(float), half.astype(float), problem.c, problem.d)
    nz = ref != 0
    for name, form in FORMS.items():
        rel = np.abs(form(center, half, c32, d32).astype(float) - ref)[nz] / np.abs(ref[nz])
        print(
            f"float32 {name}: relative error median {np.median(rel):.2e}, "
            f"99th percentile {np.percentile(rel, 99):.2e}, max {rel.max():.2e}"
        )
    if args.case:
        profile_case(problem, int(args.case[0]), float(args.case[1]))


if __name__ == "__main__":
    main()
