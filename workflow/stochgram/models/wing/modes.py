"""Modes and solves of the wing plate split by its mirror symmetry about y = 0.

The plate, its mesh and its root clamp are symmetric about the chord's mid-line, so its
stiffness, mass and the centrifugal geometric stiffness commute with the reflection R
(:func:`.fe.mirror_dofs`; exactly, to round-off, with :class:`.bfs.ElementRectBFS`). The
free DOFs then split into the orthogonal subspaces of symmetric (R v = v) and
antisymmetric (R v = -v) vectors, spanned by the orthonormal columns of P_s and P_a, and
such a matrix A is block diagonal in them: ``A^-1 b = sum_p P_p A_p^-1 P_p^T b`` with the
half-size blocks ``A_p = P_p^T A P_p``, and the eigenpairs of (A, M) are those of the two
half problems. Each half is factorised and solved on its own: half the DOFs, and for the
modes about half of them each, which cuts the eigensolver's dense work (it grows with the
DOFs times the square of the modes) about four times. A plate graded along the chord is not
symmetric (:attr:`.fe.PlateParams.mirror_symmetric`); its "split" is one block, all DOFs.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from .fe import Plate, factorise, mirror_dofs

__all__ = ["MirrorFactor", "MirrorSplit", "natural_modes", "shift_invert_modes", "start_vector"]

#: Largest coupling ||P_s^T A P_a|| / ||A|| (Frobenius) accepted as mirror-symmetric.
COUPLING_TOL = 1e-10


class MirrorSplit:
    """The free DOFs of a plate split into its symmetric and antisymmetric subspaces.

    Attributes
    ----------
    bases : tuple of two sparse (n, n_p) matrices
        Orthonormal columns P_s, P_a: a pair of mirror DOFs (i, j) gives
        ``(e_i +- sign_j e_j) / sqrt(2)``, a DOF on the mid-line (j = i) belongs to the
        subspace of its sign (w, w_x: symmetric; w_y, w_xy: antisymmetric).
    masses : list of two sparse matrices
        The plate's mass matrix in each half (:meth:`halves`), shared by every eigenproblem
        of the plate.
    """

    def __init__(self, plate: Plate):
        if not plate.params.mirror_symmetric:
            self.bases = (sp.identity(plate.free.size, format="csr"),)
            self.masses = [sp.csr_matrix(plate.restrict(plate.M))]
            return
        perm, sign = mirror_dofs(plate)
        i = np.arange(perm.size)
        pair = i[i < perm]  # one DOF of each mirror pair; its image is perm[pair]
        r2 = 1.0 / np.sqrt(2.0)
        bases = []
        for parity in (1.0, -1.0):
            fixed = i[(perm == i) & (sign == parity)]  # on the mid-line, of this parity
            m = pair.size + fixed.size
            rows = np.concatenate([pair, perm[pair], fixed])
            cols = np.concatenate([np.arange(pair.size)] * 2 + [np.arange(pair.size, m)])
            vals = np.concatenate(
                [np.full(pair.size, r2), parity * sign[perm[pair]] * r2, np.ones(fixed.size)]
            )
            bases.append(sp.csr_matrix((vals, (rows, cols)), shape=(perm.size, m)))
        if sum(P.shape[1] for P in bases) != perm.size:
            raise ValueError("the mirror split does not cover the free DOFs")
        self.bases = tuple(bases)
        self.masses = self.halves(sp.csr_matrix(plate.restrict(plate.M)))

    def halves(self, A) -> list:
        """The blocks ``P_p^T A P_p`` (sparse CSR) of a mirror-symmetric matrix A.

        Raises ValueError if A couples the two subspaces (it is not mirror-symmetric).
        """
        if len(self.bases) == 1:
            return [sp.csr_matrix(A)]
        Ps, Pa = self.bases
        coupling = sp.linalg.norm(Ps.T @ (A @ Pa)) / sp.linalg.norm(A)
        if coupling > COUPLING_TOL:
            raise ValueError(
                f"the matrix is not mirror-symmetric about y = 0 (coupling {coupling:.1e} of "
                f"its norm, above {COUPLING_TOL:g})"
            )
        return [(P.T @ (A @ P)).tocsr() for P in self.bases]


class MirrorFactor:
    """Sparse LU of a mirror-symmetric SPD matrix A, one per half (:func:`.fe.factorise`)."""

    def __init__(self, split: MirrorSplit, A):
        self.split = split
        self.blocks = split.halves(sp.csr_matrix(A))
        self.lus = [factorise(B) for B in self.blocks]

    def solve(self, b: np.ndarray) -> np.ndarray:
        """``A^-1 b`` for b of shape (n,) or (n, m)."""
        return sum(
            P @ lu.solve(np.asarray(P.T @ b))
            for P, lu in zip(self.split.bases, self.lus, strict=True)
        )


def start_vector(n: int) -> np.ndarray:
    """ARPACK's start vector (n,): fixed, since its default one is random, which would make
    the modes (and all results) differ in the last digits from run to run."""
    return np.cos(np.arange(n) * 0.7) + 1.0


def shift_invert_modes(A, M, lu, k: int, v0: np.ndarray):
    """Lowest k eigenpairs (ascending) of (A, M) by shift-invert ARPACK about 0, with the
    factorisation ``lu`` of A (an object with ``solve``) and the start vector ``v0``."""
    opinv = sla.LinearOperator(A.shape, matvec=lu.solve, dtype=float)
    lam, X = sla.eigsh(A, k=k, M=M, sigma=0.0, which="LM", v0=v0, OPinv=opinv)
    order = np.argsort(lam)
    return lam[order], X[:, order]


def natural_modes(
    plate: Plate, k: int, extra=None, factor: MirrorFactor | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Lowest ``k`` circular frequencies (rad/s) and mass-normalised modes (free DOFs).

    Parameters
    ----------
    plate : Plate
    k : int
        Number of modes.
    extra : sparse matrix, optional
        Added to the stiffness (e.g. a stressed state); must be mirror-symmetric.
    factor : MirrorFactor, optional
        The factorised stiffness (with ``extra``), to reuse.

    Each half is asked for about k/2 modes plus a margin; if a half's highest computed
    eigenvalue lies below the k-th lowest of both (it may hold more of the lowest k), that
    half is solved again with more. The result is the lowest k of the union, as the
    unsplit problem's (eigenvalues equal to its own to 3e-8 on the least well-conditioned
    modes of the x2 mesh, with the same residuals; ``python benchmarks/wing_modes.py``).
    """
    n = plate.free.size
    if not 1 <= k < n:
        raise ValueError(f"need 1 <= k < {n} modes, got {k}")
    if factor is None:
        Kf = plate.restrict(plate.K)
        factor = MirrorFactor(MirrorSplit(plate), Kf if extra is None else Kf + extra)
    split, Mf = factor.split, plate.restrict(plate.M)
    v0 = start_vector(n)
    sizes = [P.shape[1] for P in split.bases]
    halves = len(sizes)
    want = [min(m - 1, (k + halves - 1) // halves + max(2, k // 16)) for m in sizes]
    found = [None] * halves
    while True:
        for p in range(halves):
            if found[p] is None or found[p][0].size < want[p]:
                P = split.bases[p]
                found[p] = shift_invert_modes(
                    factor.blocks[p], split.masses[p], factor.lus[p], want[p], P.T @ v0
                )
        lam_all = np.sort(np.concatenate([f[0] for f in found]))
        kth = lam_all[k - 1]
        short = [
            p for p in range(halves) if found[p][0].size < sizes[p] - 1 and found[p][0][-1] < kth
        ]
        if not short:
            break
        for p in short:
            want[p] = min(sizes[p] - 1, want[p] + max(2, k // 4))
    lam = np.concatenate([f[0] for f in found])
    X = np.hstack([P @ f[1] for P, f in zip(split.bases, found, strict=True)])
    order = np.argsort(lam, kind="stable")[:k]
    lam, X = lam[order], X[:, order]
    X /= np.sqrt(np.einsum("ij,ij->j", X, Mf @ X))
    # fix the sign of each mode: its largest entry is positive
    X *= np.sign(X[np.argmax(np.abs(X), axis=0), np.arange(X.shape[1])])
    return np.sqrt(np.clip(lam, 0.0, None)), X
