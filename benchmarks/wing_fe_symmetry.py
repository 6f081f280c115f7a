"""Benchmark: mirror symmetry of the assembled wing plate, a measure of its assembly error.

The plate and its mesh are symmetric about y = 0, so the exact stiffness K and mass M
commute with the reflection R (:func:`stochgram.models.wing.fe.mirror_dofs`):
``R A R^T = A``; ``||R A R^T - A|| / ||A||`` (Frobenius) bounds the assembly error from
below. scikit-fem's Bogner-Fox-Schmit element (an ``ElementGlobal``) finds each element's
basis by inverting a Vandermonde matrix of monomials in global coordinates, which loses
digits where an element is small against its distance from the origin (the root is at
x = 0, the tip at x = -L); the library's :class:`stochgram.models.wing.bfs.ElementRectBFS`
evaluates the same basis as tensor-product Hermite functions in local coordinates. For each
named mesh and its refinements it prints both elements' asymmetry of a bending form
(``w_,ij v_,ij``) and of the mass form (``w v``), where scikit-fem's largest mass entry
difference sits, and the difference of the two assemblies relative to the library's.

Run:  python benchmarks/wing_fe_symmetry.py [--refine 1 2]
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np
import scipy.sparse as sp
import yaml
from skfem import Basis, BilinearForm, ElementQuadBFS, asm
from skfem.helpers import dd, ddot

from stochgram.models.wing.bfs import ElementRectBFS
from stochgram.models.wing.fe import Plate, build_plate, mirror_dofs
from stochgram.models.wing.setup import setup_from_config

FORMS = {
    "bending": BilinearForm(lambda u, v, w: ddot(dd(u), dd(v))),
    "mass": BilinearForm(lambda u, v, w: u * v),
}


def reflection(plate: Plate) -> sp.csr_matrix:
    """R on the plate's free DOFs as a sparse matrix (:func:`.fe.mirror_dofs`)."""
    perm, sign = mirror_dofs(plate)
    return sp.csr_matrix((sign, (np.arange(perm.size), perm)), shape=(perm.size, perm.size))


def asymmetry(A, R) -> float:
    """``||R A R^T - A|| / ||A||`` (Frobenius)."""
    return sp.linalg.norm(R @ A @ R.T - A) / sp.linalg.norm(A)


def assembled(plate: Plate, element) -> dict:
    """The forms of :data:`FORMS` on the plate's mesh and free DOFs, with ``element``."""
    basis = Basis(plate.mesh, element, intorder=plate.params.intorder)
    return {name: plate.restrict(asm(form, basis).tocsr()) for name, form in FORMS.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--refine", type=int, nargs="+", default=[1, 2])
    args = ap.parse_args()
    wing = yaml.safe_load(open(args.config))["wing"]
    for mesh in wing["meshes"]:
        setup = setup_from_config({**wing, "mesh": mesh})
        for f in args.refine:
            p = replace(
                setup.plate,
                elements_span=f * setup.plate.elements_span,
                elements_chord=f * setup.plate.elements_chord,
            )
            fe = build_plate(p)
            R = reflection(fe)
            ours, skfem = assembled(fe, ElementRectBFS()), assembled(fe, ElementQuadBFS())
            D = abs(R @ skfem["mass"] @ R.T - skfem["mass"]).tocoo()
            nd = fe.basis.nodal_dofs
            node = np.empty(fe.basis.N, dtype=int)
            node[nd.ravel()] = np.tile(np.arange(nd.shape[1]), nd.shape[0])
            x_worst = fe.mesh.p[0, node[fe.free[D.row[np.argmax(D.data)]]]]
            print(
                f"{mesh} x{f} ({p.elements_span} x {p.elements_chord} elements, "
                f"{fe.free.size} free DOFs):"
            )
            for label, A in (("ElementRectBFS", ours), ("skfem ElementQuadBFS", skfem)):
                print(
                    f"  {label:20s} ||RAR^T - A||/||A||: bending "
                    f"{asymmetry(A['bending'], R):.1e}, mass {asymmetry(A['mass'], R):.1e}"
                )
            diff = {k: sp.linalg.norm(skfem[k] - ours[k]) / sp.linalg.norm(ours[k]) for k in FORMS}
            print(
                f"  skfem's largest mass asymmetry at x = {x_worst * 1e3:.1f} mm; "
                f"||A_skfem - A_rect||/||A_rect||: bending {diff['bending']:.1e}, "
                f"mass {diff['mass']:.1e}"
            )


if __name__ == "__main__":
    main()
