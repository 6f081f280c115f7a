"""Ritz reduction basis of the wing plate: stressed modes, static and Krylov load vectors.

Under flapping the centrifugal membrane tension dominates the plate's bending stiffness by
about three orders of magnitude and vanishes twice per wingbeat; the tensioned plate tilts
with a bending boundary layer at the root of width sqrt(D / N) (about 0.5 mm at peak
tension). Unstressed natural modes span this badly. The basis is therefore built, at each
tension level sigma of ``tension_levels``, from the stiffness under a steady centrifugal
load ``A = K + sigma (K_G^(1) - M)``:

- its lowest ``modes_per_level`` modes (``A phi = lambda M phi``);
- with ``static_vectors``, the static responses ``A^-1 F`` to the two transverse load
  fields (flapping inertia ``x``, and ``y``);
- with ``krylov_order = k``, load-dependent Ritz vectors of orders 1..k: ``A^-1 K_G^(i) v``
  for the vectors v of the previous order (the static ones first) and the four membrane
  fields i. These span the response to the perturbation loads: a change of phidot changes
  the tension acting on the current deflection (``K_G^(1) w``), a change of omega the
  Coriolis membrane shear (``K_G^(4) w``).

Every vector is M-normalised; the union is split by parity about y = 0 (so a symmetric
load gives an exactly symmetric response; not for a plate graded along the chord, which has
no mirror symmetry), M-orthonormalised (dropping directions whose
Gram eigenvalue is below 1e-10 of the largest) and rotated to diagonalise the unstressed
stiffness (Ritz vectors, sorted by their Ritz frequency).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from .fe import Plate, mirror_dofs
from .modes import MirrorFactor, MirrorSplit, natural_modes

__all__ = ["BasisParams", "reduction_basis"]
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class BasisParams:
    """Parameters of the reduction basis.

    Attributes
    ----------
    modes_per_level : int
        Stressed modes computed at every tension level.
    tension_levels : tuple of float
        Centrifugal load levels sigma (rad^2/s^2); ``(0.0,)`` gives unstressed modes.
    static_vectors : bool
        Add the static responses to the transverse load fields at every level.
    krylov_order : int
        Orders of load-dependent Ritz vectors ``A^-1 K_G^(i) v`` (needs static vectors).
    """

    modes_per_level: int
    tension_levels: tuple = (0.0,)
    static_vectors: bool = False
    krylov_order: int = 0

    def __post_init__(self):
        object.__setattr__(self, "tension_levels", tuple(float(v) for v in self.tension_levels))
        if self.modes_per_level < 1:
            raise ValueError(f"modes_per_level must be >= 1, got {self.modes_per_level}")
        if not self.tension_levels or min(self.tension_levels) < 0:
            raise ValueError("tension_levels must be a non-empty list of values >= 0")
        if self.krylov_order < 0 or (self.krylov_order and not self.static_vectors):
            raise ValueError("krylov_order must be >= 0 and needs static_vectors")


def _m_normalised(V: np.ndarray, Mf) -> np.ndarray:
    norms = np.sqrt(np.einsum("ij,ij->j", V, Mf @ V))
    return V[:, norms > 0] / norms[norms > 0]


def reduction_basis(plate: Plate, params: BasisParams, KG: list, Fx, Fy) -> np.ndarray:
    """Ritz vectors (free DOFs, columns) of the basis described in the module docstring.

    Parameters
    ----------
    plate : Plate
    params : BasisParams
    KG : list of 4 sparse matrices
        Geometric stiffness of the membrane fields s1..s4 on the free DOFs.
    Fx, Fy : ndarray
        Transverse load vectors on the free DOFs.
    """
    Mf, Kf = plate.restrict(plate.M), plate.restrict(plate.K)
    split = MirrorSplit(plate)
    vecs = []
    for sigma in params.tension_levels:
        log.info(
            "basis: %d stressed modes at sigma = %.4g rad^2/s^2", params.modes_per_level, sigma
        )
        extra = sigma * (KG[0] - Mf) if sigma else None
        A = Kf + extra if extra is not None else Kf
        factor = MirrorFactor(split, A)
        _, X = natural_modes(plate, params.modes_per_level, extra, factor=factor)
        vecs.append(X)
        if params.static_vectors:
            block = _m_normalised(factor.solve(np.column_stack([Fx, Fy])), Mf)
            vecs.append(block)
            for _ in range(params.krylov_order):
                block = _m_normalised(factor.solve(np.hstack([G @ block for G in KG])), Mf)
                vecs.append(block)
    V = np.hstack(vecs)
    if plate.params.mirror_symmetric:
        perm, sign = mirror_dofs(plate)
        mirrored = sign[:, None] * V[perm]
        parts = (0.5 * (V + mirrored), 0.5 * (V - mirrored))
    else:
        parts = (V,)
    blocks = []
    for part in parts:
        gram = part.T @ (Mf @ part)
        lam, U = np.linalg.eigh(0.5 * (gram + gram.T))
        keep = lam > 1e-10 * lam.max()
        part = part @ (U[:, keep] / np.sqrt(lam[keep]))
        Kr = part.T @ (Kf @ part)
        lam, Q = np.linalg.eigh(0.5 * (Kr + Kr.T))
        blocks.append((lam, part @ Q))
    lam = np.concatenate([b[0] for b in blocks])
    V = np.hstack([b[1] for b in blocks])[:, np.argsort(lam, kind="stable")]
    V *= np.sign(V[np.argmax(np.abs(V), axis=0), np.arange(V.shape[1])])
    return V
