"""Benchmark: the stressed modes of one tension level, split by the mirror symmetry or not.

For the workflow's mesh and its refinements, at the lowest and the peak tension level, it
times :func:`stochgram.models.wing.modes.natural_modes` (both half problems, their
factorisations included) against one shift-invert ARPACK solve of the whole plate
(``eigsh`` with the library's sparse LU, :func:`stochgram.models.wing.fe.factorise`,
factorisation included), alternating, best of ``--repeat``, and prints CPU seconds, their
ratio, the largest relative difference of the eigenvalues and each solve's largest relative
residual.

Run:  python benchmarks/wing_modes.py [--refine 1 2] [--repeat 2]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from stochgram.models.wing.fe import build_plate, factorise, geometric_stiffness  # noqa: E402
from stochgram.models.wing.membrane import membrane_fields  # noqa: E402
from stochgram.models.wing.mesh_study import refined  # noqa: E402
from stochgram.models.wing.modes import (  # noqa: E402
    natural_modes,
    shift_invert_modes,
    start_vector,
)
from stochgram.models.wing.setup import setup_from_config  # noqa: E402
from stochgram.pipeline.config import validate_config  # noqa: E402


def unsplit(K, M, k):
    """Lowest k eigenpairs of (K, M) from one shift-invert ARPACK solve of the whole plate."""
    return shift_invert_modes(K, M, factorise(K), k, start_vector(K.shape[0]))


def residual(A, M, lam, X) -> float:
    """Largest relative residual ``||A x - lam M x|| / ||A x||`` of the pairs."""
    AX = A @ X
    return float(np.max(np.linalg.norm(AX - (M @ X) * lam, axis=0) / np.linalg.norm(AX, axis=0)))


def cpu(fn, *args):
    """``fn(*args)`` and its CPU seconds."""
    start = time.process_time()
    out = fn(*args)
    return out, time.process_time() - start


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--refine", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    cfg = validate_config(
        yaml.safe_load(open("config/config.yaml")), "workflow/schemas/config.schema.yaml"
    )["wing"]
    for factor in args.refine:
        setup = refined(setup_from_config(cfg), factor)
        k = setup.basis.modes_per_level
        plate = build_plate(setup.plate)
        Kf, Mf = plate.restrict(plate.K), plate.restrict(plate.M)
        resultants, _ = membrane_fields(plate)
        KG1 = plate.restrict(geometric_stiffness(plate, next(iter(resultants.values()))))
        print(f"mesh x{factor}: {Kf.shape[0]} free DOFs, {k} modes per tension level")
        for sigma in (min(setup.basis.tension_levels), max(setup.basis.tension_levels)):
            extra = sigma * (KG1 - Mf) if sigma else None
            A = (Kf + extra) if sigma else Kf
            best = {"split": np.inf, "whole": np.inf}
            for _ in range(args.repeat):
                (omega, Xs), t = cpu(natural_modes, plate, k, extra)
                best["split"] = min(best["split"], t)
                (lam, Xw), t = cpu(unsplit, A.tocsc(), Mf, k)
                best["whole"] = min(best["whole"], t)
            diff = np.max(np.abs(omega**2 / lam - 1))
            print(
                f"  sigma = {sigma:8.1f} rad^2/s^2: split {best['split']:6.2f} CPU-s, whole "
                f"{best['whole']:6.2f} CPU-s, ratio {best['whole'] / best['split']:.2f}; "
                f"eigenvalues within {diff:.1e}; largest relative residual split "
                f"{residual(A, Mf, omega**2, Xs):.1e}, whole {residual(A, Mf, lam, Xw):.1e}"
            )


if __name__ == "__main__":
    main()
