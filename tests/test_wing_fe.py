"""The wing's plate element and its mirror-split modes and solves, against scikit-fem's
element, the unsplit eigenproblem and a direct sparse solve."""

from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from skfem import Basis, BilinearForm, ElementQuadBFS, MeshQuad, asm
from skfem.helpers import dd, ddot, dot, grad, trace

from stochgram.models.wing import modes
from stochgram.models.wing.bfs import ElementRectBFS
from stochgram.models.wing.fe import PlateParams, build_plate, factorise, mirror_dofs
from stochgram.models.wing.modes import MirrorFactor, MirrorSplit, natural_modes

FORMS = {
    "bending": BilinearForm(
        lambda u, v, w: 0.65 * ddot(dd(u), dd(v)) + 0.35 * trace(dd(u)) * trace(dd(v))
    ),
    "geometric": BilinearForm(lambda u, v, w: dot(grad(u), grad(v))),
    "mass": BilinearForm(lambda u, v, w: u * v),
}

PLATE = PlateParams(
    span=0.05,
    chord=0.025,
    thickness=12.7e-6,
    youngs_modulus=0.3e9,
    poisson=0.35,
    density=1180.0,
    alpha=500.0,
    beta=0.0,
    elements_span=20,
    elements_chord=10,
    root_refinement=2,
    root_zone=3,
    edge_zone=1,
)


def test_rectangle_bfs_equals_scikit_fem_where_its_vandermonde_is_well_conditioned():
    """Unequal rectangles of size about 1 near the origin, where scikit-fem's inverse of the
    global Vandermonde matrix keeps its digits: the same matrices to 1e-10 (skfem's own
    round-off there is about 1e-12)."""
    mesh = MeshQuad.init_tensor(np.array([-1.0, -0.3, 0.2, 1.0, 1.6]), np.array([-1, 0.4, 1.1]))
    for name, form in FORMS.items():
        ref = asm(form, Basis(mesh, ElementQuadBFS(), intorder=6)).toarray()
        ours = asm(form, Basis(mesh, ElementRectBFS(), intorder=6)).toarray()
        assert np.abs(ours - ref).max() < 1e-10 * np.abs(ref).max(), name


def test_rectangle_bfs_rejects_a_mesh_that_is_not_of_axis_aligned_rectangles():
    mesh = MeshQuad.init_tensor(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    p = mesh.p.copy()
    p[0, 4] += 0.1  # move the middle node: its elements are no longer rectangles
    with pytest.raises(ValueError, match="axis-aligned rectangles"):
        asm(FORMS["mass"], Basis(MeshQuad(p, mesh.t), ElementRectBFS(), intorder=4))


def test_plate_matrices_are_mirror_symmetric_to_round_off():
    """R A R^T = A for the graded plate's stiffness and mass (scikit-fem's element gave
    6.6e-6 for the mass on the workflow's mesh, 3.4e-4 refined twice)."""
    plate = build_plate(PLATE)
    perm, sign = mirror_dofs(plate)
    R = sp.csr_matrix((sign, (np.arange(perm.size), perm)))
    for A in (plate.restrict(plate.K), plate.restrict(plate.M)):
        assert sp.linalg.norm(R @ A @ R.T - A) < 1e-13 * sp.linalg.norm(A)


def test_mirror_split_is_orthonormal_and_its_factor_solves_like_a_direct_solve():
    plate = build_plate(PLATE)
    split = MirrorSplit(plate)
    P = sp.hstack(split.bases).toarray()
    np.testing.assert_allclose(P.T @ P, np.eye(P.shape[1]), atol=1e-14)
    K = plate.restrict(plate.K)
    b = np.random.default_rng(0).standard_normal((K.shape[0], 3))
    x = MirrorFactor(split, K).solve(b)
    np.testing.assert_allclose(x, factorise(K).solve(b), rtol=1e-8, atol=1e-10 * np.abs(x).max())
    with pytest.raises(ValueError, match="not mirror-symmetric"):
        split.halves(K + sp.diags(np.arange(K.shape[0], dtype=float)) * 1e-3 * K.diagonal().max())


@pytest.mark.parametrize("chord", [0.025, 0.004])
def test_split_modes_are_the_unsplit_problems(chord, monkeypatch):
    """The lowest k modes from the two halves equal ARPACK's on the whole plate: the same
    eigenvalues and M-orthonormal modes with small residuals. Tolerance 1e-6: either solve
    gets the lowest mode of the narrow plate (ill-conditioned K) to about 1e-7 only (its
    relative residual 5e-7, Rayleigh quotients 4e-8 off, in both); the others agree to
    1e-9. On the narrow plate (chord 4 mm) most low modes are symmetric, so the symmetric
    half is solved again with more modes."""
    plate = build_plate(replace(PLATE, chord=chord))
    K, M = plate.restrict(plate.K), plate.restrict(plate.M)
    k = 14
    calls = []
    solve = modes.shift_invert_modes
    monkeypatch.setattr(modes, "shift_invert_modes", lambda *a: calls.append(a[3]) or solve(*a))
    omega, X = natural_modes(plate, k)
    lu = factorise(K)
    op = sla.LinearOperator(K.shape, matvec=lu.solve, dtype=float)
    lam = np.sort(sla.eigsh(K, k=k, M=M, sigma=0.0, which="LM", OPinv=op)[0])
    np.testing.assert_allclose(omega**2, lam, rtol=1e-6)
    np.testing.assert_allclose(X.T @ (M @ X), np.eye(k), atol=1e-10)
    residual = np.linalg.norm(K @ X - (M @ X) * omega**2, axis=0)
    assert np.all(residual < 1e-6 * np.linalg.norm(K @ X, axis=0))
    perm, sign = mirror_dofs(plate)
    symmetric = np.einsum("ij,ij->j", X, sign[:, None] * X[perm]) > 0
    first = (k + 1) // 2 + 2  # modes the first solve of each half asks for
    if chord < 0.01:
        assert symmetric.sum() >= first and len(calls) == 3 and calls[2] > first, calls
    else:
        assert len(calls) == 2
