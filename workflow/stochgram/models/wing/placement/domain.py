"""Sensor-placement objective on the wing (paper Sec. 5), vectorised over layouts.

A sensor at a continuous position p = (x, y) on the wing sees the projected stimulus
averaged over its footprint, a square patch of side ``sensor_size`` centred at p (the
exact mean of the bilinear interpolant of the FE nodes,
:func:`stochgram.geometry.patch_weights`; ``sensor_size = 0`` is the paper's point sensor,
interpolated from the four nodes of its element), for each build and each of the 4
perturbed simulations (the stimulus is linear in the strain, so this is the encoder fed
with the mean strain); its output is ``P_fire`` of that stimulus
and its Gramian per build ``W_i(p) = dt / (4 eps^2) sum_k Phi_k^T Phi_k`` with
``Phi_k = [P^{+1} - P^{-1}, P^{+2} - P^{-2}]``. A layout's Gramian is the sum over its
sensors, and its cost the ensemble mean ``J = (1/K) sum_i kappa(W_i) + w_nu nu(W_i)``.
The discrete form restricts sensors to nodes: ``W_i(gamma) = sum_k gamma_k W_{k,i}``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ....geometry import grid_order, patch_domain, patch_weights
from ....gramian import gramian_from_differences
from ....io import read_arrays
from ....noise import noise_floor
from ....placement.candidates import Candidates
from ....placement.continuous import Domain
from ....placement.objectives import Objective
from .point_kernel import firing_difference, interpolate_rows, sensor_gramians

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["PlacementProblem", "sigmoid_difference"]

#: The ensemble file's sample variables and their dimensions (node-major rows).
ENSEMBLE_VARIABLES = ("xi_center", "xi_halfdiff")
ENSEMBLE_DIMS = ("node", "build", "state", "time")
#: The dimensions of the stored node Gramians (:meth:`PlacementProblem.node_gramian_array`).
NODE_GRAMIAN_DIMS = ("node", "build", "row", "col")


def sigmoid_difference(center, half, c: float, d: float) -> np.ndarray:
    """``P(center + half) - P(center - half)`` of the encoder ``P(x) = 1 / (1 + exp(-c (x -
    d)))``, float64: the difference of the firing probabilities of the +/- simulations
    without the cancellation of subtracting them (:func:`.point_kernel.firing_difference`
    of ``exp(-|c (center - d)|)`` and ``expm1(-|c half|)``, with the sign of ``half``).
    :meth:`PlacementProblem.point_gramians` computes the same in float32, compiled.
    """
    a = c * np.asarray(half, dtype=float)
    with np.errstate(under="ignore"):
        E = np.exp(-np.abs(c * (np.asarray(center, dtype=float) - d)))
    return np.copysign(firing_difference(E, np.expm1(-np.abs(a))), a)


@dataclass
class PlacementProblem:
    """Interpolated stimuli of a wing ensemble and the costs of sensor layouts.

    Attributes
    ----------
    xs, ys : ndarray
        Node coordinates of the tensor grid (m), increasing.
    center, half : (ny, nx, K, 2, T) float32 ndarray
        Projected stimulus, centre and half-difference of the +/- simulations.
    c, d : float
        Sigmoid slope and half-maximum of the encoder.
    eps, dt : float
        Perturbation (rad/s) and sample interval (s).
    w_nu : float
        Weight of nu in the cost.
    d_allowed : float
        Smallest allowed sensor spacing (m).
    penalty : float
        Cost of a layout that violates ``d_allowed``: infinite by default (feasibility
        first); the paper's sigma if finite, which must exceed every feasible cost
        (:func:`.sweep.run_case` refuses a result that violates the spacing).
    sensor_size : float
        Side of a sensor's square footprint (m); 0 for point sensors. Sensors, and the
        candidate nodes, are kept where the whole patch lies on the wing (:attr:`bounds`).
    compiled : bool or None
        :meth:`point_gramians` by the compiled loop (True, where numba is installed), by
        NumPy (False) or by the size of each call (None); the same bits either way. The
        sweep's optimisers ask for many small batches: True.
    node : (ny * nx,) int ndarray or None
        None: ``center`` and ``half`` are the grids above. Else they are node-major rows
        (p, K, 2, T), as the ensemble files store them, and ``node[j * nx + i]`` is the row
        of the node at ``(xs[i], ys[j])`` (:meth:`from_ensemble`: no copy into grid order).
    """

    xs: np.ndarray
    ys: np.ndarray
    center: np.ndarray
    half: np.ndarray
    c: float
    d: float
    eps: float
    dt: float
    w_nu: float = 0.0
    d_allowed: float = 1e-3
    penalty: float = np.inf
    sensor_size: float = 0.0
    compiled: bool | None = None
    node: np.ndarray | None = None

    @classmethod
    def from_ensemble(cls, ds: xr.Dataset, **kw) -> PlacementProblem:
        """Build from ``results/wing/ensemble.nc`` (``xi_center``, ``xi_halfdiff``, x, y)
        read as an xarray Dataset (:func:`stochgram.io.read_netcdf`)."""
        rows = [ds[name].transpose(*ENSEMBLE_DIMS).values for name in ENSEMBLE_VARIABLES]
        return cls._from_rows(ds["x"].values, ds["y"].values, rows, ds.attrs, **kw)

    @classmethod
    def from_file(cls, path: str | os.PathLike, **kw) -> PlacementProblem:
        """Build from an ensemble file directly (:func:`stochgram.io.read_arrays`): the
        samples memory-mapped, so a job reads only the rows of the nodes it evaluates, and
        without importing xarray. The same problem as :meth:`from_ensemble` of the file."""
        a = read_arrays(path, ["x", "y", *ENSEMBLE_VARIABLES])
        rows = [a.ordered(name, ENSEMBLE_DIMS) for name in ENSEMBLE_VARIABLES]
        return cls._from_rows(a.data["x"], a.data["y"], rows, a.attrs, **kw)

    @classmethod
    def _from_rows(cls, x, y, rows, a: dict, **kw) -> PlacementProblem:
        xs, ys, node = grid_order(x, y, "the ensemble's nodes")
        # the files are node-major: rows per node, used in place (float32 as stored)
        return cls(
            xs,
            ys,
            rows[0],
            rows[1],
            float(a["encoder_c"]),
            float(a["encoder_d"]),
            float(a["eps"]),
            float(a["dt"]),
            **kw,
            node=node,
        )

    @property
    def objective(self) -> Objective:
        """The cost ``kappa + w_nu nu`` (:class:`stochgram.placement.Objective`)."""
        return Objective("combined", self.w_nu)

    def candidates(
        self, Wn: np.ndarray | None = None, allow_indefinite: bool = False
    ) -> Candidates:
        """The discrete form: the nodes as candidates of :mod:`stochgram.placement.select`,
        with their Gramians ``Wn`` (p, K, 2, 2) (computed if None) and the spacing;
        ``allow_indefinite`` for Gramians that are not PSD by construction (the
        bias-corrected ones of the noise study)."""
        Wn = self.node_gramians() if Wn is None else Wn
        return Candidates(Wn, self.nodes(), self.d_allowed, allow_indefinite)

    def with_weight(self, w_nu: float) -> PlacementProblem:
        """The same problem (sharing its arrays) with another weight of nu."""
        return replace(self, w_nu=float(w_nu))

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper corners of the sensors' positions (m): the wing, shrunk by half
        the sensor size, so that every patch lies on it."""
        return patch_domain(self.xs, self.ys, self.sensor_size)[:2]

    @property
    def builds(self) -> int:
        return self.sample_shape[0]

    @property
    def sample_shape(self) -> tuple[int, int, int]:
        """(K, 2, T): builds, states of interest and time samples of a sensor's stimulus."""
        return self.center.shape[-3:]

    def grids(self) -> tuple[np.ndarray, np.ndarray]:
        """The centre and half-difference as grids (ny, nx, K, 2, T) (copies if node-major)."""
        shape = (self.ys.size, self.xs.size, *self.sample_shape)
        return tuple(f[self._row].reshape(shape) for f in self._flat)

    def nodes(self) -> np.ndarray:
        """Coordinates (p, 2) of the candidate nodes, row-major over (y, x): the FE nodes
        within :attr:`bounds` (all of them for point sensors)."""
        return patch_domain(self.xs, self.ys, self.sensor_size)[2]

    def __post_init__(self):
        self.center, self.half = (
            np.ascontiguousarray(a, dtype=np.float32) for a in (self.center, self.half)
        )
        ny, nx = self.ys.size, self.xs.size
        p = ny * nx
        lead = (ny, nx) if self.node is None else (p,)
        if self.center.shape != self.half.shape or self.center.shape[:-3] != lead:
            form = "grids (ny, nx, K, 2, T)" if self.node is None else "node rows (p, K, 2, T)"
            raise ValueError(
                f"center {self.center.shape} and half {self.half.shape} must be {form} "
                f"with (ny, nx) = {(ny, nx)}"
            )
        if self.center.shape[-2] != 2:
            raise ValueError(f"center has {self.center.shape[-2]} states, not 2")
        size = self.sensor_size
        short = min(self.xs[-1] - self.xs[0], self.ys[-1] - self.ys[0])
        if not (np.isfinite(size) and 0 <= size < short):
            raise ValueError(
                f"sensor_size must be >= 0 m and smaller than the wing's chord ({short:g} m), "
                f"got {size!r}"
            )
        # (p, F) rows of the centre and the half-difference (views), and the row of each
        # grid position's node
        self._flat = tuple(a.reshape(p, -1) for a in (self.center, self.half))
        self._row = np.arange(p) if self.node is None else np.asarray(self.node).reshape(p)

    def _weights(self, pts: np.ndarray):
        """Rows (N, C) of the nodes and the weights (N, C, float32) of the readings of
        sensors at points (N, 2) (:func:`stochgram.geometry.patch_weights`)."""
        idx, w = patch_weights(self.xs, self.ys, pts, self.sensor_size)
        return self._row[idx], w.astype(np.float32)

    def stimulus(self, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Interpolated centre and half-difference (N, K, 2, T) at points (N, 2) (float32)."""
        idx, w = self._weights(np.asarray(pts, dtype=float).reshape(-1, 2))
        out = [interpolate_rows(self._flat[g], idx, w) for g in range(2)]
        shape = (idx.shape[0], *self.sample_shape)
        return out[0].reshape(shape), out[1].reshape(shape)

    def point_gramians(self, pts: np.ndarray, compiled: bool | None = None) -> np.ndarray:
        """Per-build Gramians (N, K, 2, 2) of sensors at points (N, 2) (m), in s.

        :func:`.point_kernel.sensor_gramians`: the :meth:`stimulus` (float32), its firing
        differences in float32 and their products summed in float64; the Gramians of
        :meth:`differences` (float64) to float32 round-off. ``compiled`` (default: the
        attribute) chooses the compiled loop or NumPy, which give the same bits.
        """
        compiled = self.compiled if compiled is None else compiled
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        idx, w = self._weights(pts)
        c, d = np.float32(self.c), np.float32(self.d)
        scale = self.dt / (4.0 * self.eps**2)
        return sensor_gramians(*self._flat, idx, w, c, d, scale, self.builds, compiled)

    def point_noise_floor(self, pts: np.ndarray) -> np.ndarray:
        """Noise floor (N, 2) of the Gramians of sensors at points (N, 2), estimated from the
        ensemble's builds (:func:`stochgram.noise.noise_floor`); meaningful for an
        independent-noise ensemble."""
        D = self.differences(pts)[..., None]  # (N, K, 2, T, 1)
        weights = np.full(D.shape[-2], self.dt)
        W = gramian_from_differences(D, weights, self.eps)
        return noise_floor(W, gramian_from_differences(D.mean(axis=1), weights, self.eps))

    def differences(self, pts: np.ndarray) -> np.ndarray:
        """Output differences ``P^{+i} - P^{-i}`` (N, K, 2, T) of sensors at points (N, 2)."""
        return sigmoid_difference(*self.stimulus(pts), self.c, self.d)

    def node_differences(self) -> np.ndarray:
        """:meth:`differences` at the nodes (p, K, 2, T), in :meth:`nodes` order (point
        sensors: read off the grid, as interpolating at a node returns its value exactly)."""
        if self.sensor_size > 0:
            return self.differences(self.nodes())
        shape = (-1, *self.sample_shape)
        center, half = (g.reshape(shape) for g in self.grids())
        return sigmoid_difference(center, half, self.c, self.d)

    def domain(self) -> Domain:
        """The wing as a continuous domain of :mod:`stochgram.placement.continuous`: the
        interpolating callback :meth:`point_gramians`, the wing's box and the spacing."""
        return Domain(
            self.point_gramians, *self.bounds, self.objective, self.d_allowed, self.penalty
        )

    def layout_gramians(self, layouts: np.ndarray) -> np.ndarray:
        """Layout Gramians (P, K, 2, 2) of layouts (P, r, 2): the sum over sensors."""
        return self.domain().layout_gramians(layouts)

    def cost(self, layouts: np.ndarray, penalised: bool = True) -> np.ndarray:
        """Mean cost (P,) of layouts (P, r, 2); ``penalty`` where sensors are too close."""
        return self.domain().cost(layouts, penalised)

    def build_costs(self, layout: np.ndarray) -> np.ndarray:
        """Per-build costs (K,) of one layout (r, 2)."""
        return self.domain().build_costs(layout)

    def node_gramians(self) -> np.ndarray:
        """Gramians (p, K, 2, 2) of sensors at the nodes (the discrete form's candidates)."""
        return self.point_gramians(self.nodes())

    def node_gramian_array(self) -> xr.DataArray:
        """:meth:`node_gramians` with the nodes' coordinates, to be stored and read back
        with :meth:`stored_node_gramians` (dims node, build, row, col)."""
        import xarray as xr

        xy = self.nodes()
        return xr.DataArray(
            self.node_gramians(),
            dims=NODE_GRAMIAN_DIMS,
            coords={"x": ("node", xy[:, 0]), "y": ("node", xy[:, 1])},
            attrs={"long_name": "Gramian of a sensor at each node", "units": "s"},
            name="W",
        )

    def stored_node_gramians(self, W: xr.DataArray) -> np.ndarray:
        """The node Gramians (p, K, 2, 2) from :meth:`node_gramian_array` of this problem's
        ensemble, checked against its nodes and builds (raises ValueError otherwise)."""
        return self._checked_node_gramians(W.values, W["x"].values, W["y"].values)

    def read_node_gramians(self, path: str | os.PathLike) -> np.ndarray:
        """:meth:`stored_node_gramians` of a file written from :meth:`node_gramian_array`,
        read without xarray."""
        a = read_arrays(path, ["W", "x", "y"], mmap=False)
        return self._checked_node_gramians(
            a.ordered("W", NODE_GRAMIAN_DIMS), a.data["x"], a.data["y"]
        )

    def _checked_node_gramians(self, W: np.ndarray, x, y) -> np.ndarray:
        xy = self.nodes()
        shape = (xy.shape[0], self.builds, 2, 2)
        if W.shape != shape:
            raise ValueError(f"stored node Gramians have shape {W.shape}, this ensemble {shape}")
        stored = np.column_stack([x, y])
        if not np.allclose(stored, xy, rtol=0, atol=1e-12):  # m; the same grid, not a near one
            raise ValueError("stored node Gramians belong to other nodes than this ensemble's")
        return np.asarray(W, dtype=float)
