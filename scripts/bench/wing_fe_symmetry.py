"""Benchmark: mirror symmetry of the assembled wing plate, a measure of its assembly error.

The plate and its mesh are symmetric about y = 0, so the exact stiffness K and mass M
commute with the reflection R (:func:`stochgram.models.wing.fe.mirror_dofs`):
``R A R^T = A``. scikit-fem's Bogner-Fox-Schmit element (an ``ElementGlobal``) finds each
element's basis by inverting a Vandermonde matrix of monomials in global coordinates,
which loses digits where an element is small against its distance from the origin (the
root is at x = 0, the tip at x = -L). ``||R A R^T - A|| / ||A||`` (Frobenius) bounds that
error from below. Printed for each named mesh and its refinements, with where the largest
entry differences of M sit, and M's asymmetry on the same mesh translated so that the
origin lies at mid-span (where the graded root elements then lie 25 mm from it).

Run:  python scripts/bench/wing_fe_symmetry.py [--refine 1 2]
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np
import scipy.sparse as sp
import yaml
from skfem import Basis, BilinearForm, ElementQuadBFS, MeshQuad, asm

from stochgram.models.wing.fe import (
    Plate,
    build_plate,
    chord_coordinates,
    mirror_dofs,
    span_coordinates,
)
from stochgram.models.wing.setup import setup_from_config


def reflection(plate: Plate) -> sp.csr_matrix:
    """R on the plate's free DOFs as a sparse matrix (:func:`.fe.mirror_dofs`)."""
    perm, sign = mirror_dofs(plate)
    return sp.csr_matrix((sign, (np.arange(perm.size), perm)), shape=(perm.size, perm.size))


def asymmetry(A, R) -> float:
    """``||R A R^T - A|| / ||A||`` (Frobenius)."""
    return sp.linalg.norm(R @ A @ R.T - A) / sp.linalg.norm(A)


def shifted_mass_asymmetry(p) -> float:
    """:func:`asymmetry` of the unit-density mass (all DOFs) on the mesh moved by L/2 in x."""
    xs = span_coordinates(p.span, p.elements_span, p.root_refinement, p.root_zone)
    mesh = MeshQuad.init_tensor(
        xs + p.span / 2, chord_coordinates(p.chord, p.elements_chord, p.edge_zone)
    )
    basis = Basis(mesh, ElementQuadBFS(), intorder=p.intorder)
    M = asm(BilinearForm(lambda u, v, w: u * v), basis).tocsr()
    # a plate of this mesh with every DOF free: mirror_dofs needs only its mesh and basis
    shifted = Plate(p, mesh, basis, M, M, np.arange(basis.N))
    return asymmetry(M, reflection(shifted))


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
            K, M = fe.restrict(fe.K), fe.restrict(fe.M)
            D = abs(R @ M @ R.T - M).tocoo()
            nd = fe.basis.nodal_dofs
            node = np.empty(fe.basis.N, dtype=int)
            node[nd.ravel()] = np.tile(np.arange(nd.shape[1]), nd.shape[0])
            worst = D.row[np.argmax(D.data)]
            x_worst = fe.mesh.p[0, node[fe.free[worst]]]
            rel = {"K": asymmetry(K, R), "M": sp.linalg.norm(D) / sp.linalg.norm(M)}
            print(
                f"{mesh} x{f} ({p.elements_span} x {p.elements_chord} elements, "
                f"{fe.free.size} free DOFs): ||RKR^T - K||/||K|| {rel['K']:.1e}, "
                f"||RMR^T - M||/||M|| {rel['M']:.1e}, largest M difference at x = "
                f"{x_worst * 1e3:.1f} mm; origin at mid-span: ||RMR^T - M||/||M|| "
                f"{shifted_mass_asymmetry(p):.1e}"
            )


if __name__ == "__main__":
    main()
