"""The candidates of a sensor selection: their Gramians, positions and spacing, validated.

A candidate set is p candidate outputs (sensors), each with an ensemble of K per-output
Gramians (n x n), optionally with coordinates (p, d) and a minimum distance between chosen
candidates (the library's spacing rule, :func:`stochgram.geometry.far_enough`).
:func:`candidate_gramians` reads them from a DataArray with named dims, or from a plain
array whose axes are named, and refuses ambiguous input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..checks import PSD_RTOL, nonnegative, symmetric_psd
from ..geometry import SPACING_RTOL, spacing_mask

__all__ = ["CANDIDATE_DIMS", "Candidates", "candidate_gramians"]


@dataclass
class Candidates:
    """Candidate outputs and their Gramians.

    Attributes
    ----------
    gramians : (p, K, n, n) ndarray
        Per-output Gramian ensembles.
    coords : (p, d) ndarray, optional
        Positions of the candidates.
    d_allowed : float
        Smallest allowed distance between chosen candidates (needs ``coords``); finite and
        >= 0.
    allow_indefinite : bool
        Accept candidate Gramians that are not positive semi-definite (to the relative
        tolerance :data:`stochgram.checks.PSD_RTOL`). They are refused by default: an
        empirical Gramian is PSD by construction, so an indefinite one is a bug upstream
        (a bias correction, a wrong axis order). Symmetry is required in either case.
    """

    gramians: np.ndarray
    coords: np.ndarray | None = None
    d_allowed: float = 0.0
    allow_indefinite: bool = False

    def __post_init__(self):
        self.gramians = np.asarray(self.gramians, dtype=float)
        if self.gramians.ndim != 4 or self.gramians.shape[-1] != self.gramians.shape[-2]:
            raise ValueError(
                f"gramians must have shape (candidate, build, n, n), got {self.gramians.shape}"
            )
        if self.p < 1:
            raise ValueError("gramians must hold at least one candidate")
        symmetric_psd(self.gramians, "candidate Gramians", PSD_RTOL, not self.allow_indefinite)
        self.d_allowed = nonnegative(self.d_allowed, "d_allowed")
        if self.coords is not None:
            coords = np.asarray(self.coords, dtype=float)
            if coords.ndim != 2 or coords.shape[0] != self.p:
                raise ValueError(
                    f"coords must have shape (p, d) = ({self.p}, d), one row per candidate; "
                    f"got {coords.shape}"
                    + (" (1-D positions: pass coords[:, None])" if coords.ndim == 1 else "")
                )
            if not np.all(np.isfinite(coords)):
                raise ValueError("coords has non-finite entries")
            self.coords = coords
        elif self.d_allowed > 0:
            raise ValueError("d_allowed > 0 needs the candidates' coords")
        self._close: dict[int, np.ndarray] = {}
        self._cliques = None

    @property
    def p(self) -> int:
        return self.gramians.shape[0]

    def allowed(self, chosen) -> np.ndarray:
        """Which candidates keep the minimum distance to every chosen one (chosen excluded).

        Each candidate's too-close neighbours are found once (:func:`spacing_mask` of that
        candidate alone) and kept: the searches ask about overlapping sets many times.
        """
        ok = np.ones(self.p, dtype=bool)
        if self.coords is not None and self.d_allowed > 0:
            for k in chosen:
                ok[self._too_close(int(k))] = False
        ok[list(chosen)] = False
        return ok

    def _too_close(self, k: int) -> np.ndarray:
        """Indices of the candidates closer than the minimum distance to candidate k."""
        close = self._close.get(k)
        if close is None:
            close = np.flatnonzero(~spacing_mask(self.coords, [k], self.d_allowed))
            self._close[k] = close
        return close

    def cliques(self):
        """Sets of candidates of which a layout holds at most one, as a sparse 0/1 matrix
        (q, p), or None without a minimum distance.

        Row i holds the candidates in the half-open box ``[x_i, x_i + h)^d`` with ``h = D (1
        - 2 SPACING_RTOL) / sqrt(d)``: its diameter is below the spacing rule's threshold
        (:func:`stochgram.geometry.far_enough`), so any two of them are too close. Rows with
        one member are dropped. A relaxation that keeps ``cliques @ gamma <= 1`` still
        contains every feasible layout, and is much tighter where the best candidates
        crowd together (:func:`stochgram.placement.relax.relax`).
        """
        if self.coords is None or self.d_allowed <= 0:
            return None
        import scipy.sparse as sp

        if self._cliques is None:
            d = self.coords.shape[1]
            h = self.d_allowed * (1 - 2 * SPACING_RTOL) / np.sqrt(d)
            rows, cols = [], []
            for i, c in enumerate(self.coords):
                m = np.flatnonzero(np.all((self.coords >= c) & (self.coords < c + h), axis=1))
                if m.size > 1:
                    rows += [i] * m.size
                    cols += m.tolist()
            A = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(self.p, self.p))
            self._cliques = A[np.flatnonzero(A.getnnz(axis=1))]
        return self._cliques

    def layout_gramians(self, indices) -> np.ndarray:
        """Gramians (K, n, n) of the layout of the candidates ``indices``."""
        return self.gramians[list(indices)].sum(axis=0)


#: The axes of candidate Gramians: the candidate (``output`` or ``candidate``), the build,
#: and the Gramian's rows and columns.
CANDIDATE_DIMS = ("candidate", "build", "row", "col")


def candidate_gramians(W, dims=None) -> np.ndarray:
    """(p, K, n, n) candidate Gramians from a DataArray with named dims, or from an array
    whose axes ``dims`` names; a plain array without ``dims`` is refused (its axes are
    ambiguous: empirical_gramian(per_output=True) gives (build, output, row, col))."""
    named = getattr(W, "dims", None)
    if named is not None:
        if dims is not None:
            raise ValueError("dims names the axes of a plain array; a DataArray has its own")
        data, dims = np.asarray(W.values), tuple(named)
    else:
        if dims is None:
            shape = np.shape(W)
            raise ValueError(
                f"W is a plain array of shape {shape} whose axes are ambiguous: pass an "
                f"xarray.DataArray with dims (build, output, row, col) (as "
                f"empirical_gramian(..., per_output=True) returns), or name the axes with "
                f"dims=, e.g. dims={CANDIDATE_DIMS}"
            )
        data, dims = np.asarray(W), tuple(dims)
    dims = tuple("candidate" if d == "output" else d for d in dims)
    if "build" not in dims:  # one build
        data, dims = data[..., None, :, :], (*dims[:-2], "build", *dims[-2:])
    if sorted(dims) != sorted(CANDIDATE_DIMS) or len(dims) != data.ndim:
        raise ValueError(
            f"W must have the dims (build, output or candidate, row, col) in any order, "
            f"got {named or dims} for shape {data.shape}"
        )
    return np.transpose(data, [dims.index(d) for d in CANDIDATE_DIMS]).astype(float)
