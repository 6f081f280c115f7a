"""Simulated measurements for estimation: the wing's filtered output coordinates, and how a
layout of finite-size sensors reads them.

The projected stimulus at a node is a fixed linear map of the STA-filtered output
coordinates ``u = [eta, s1..s4]`` (:func:`.simulate.output_matrix`), and so is the mean over
a sensor's patch: ``xi = u @ R.T`` with ``R = sum_c w_c O[node_c]`` (the patch weights of
:func:`stochgram.geometry.patch_weights`). :func:`estimation_runs` stores u, not xi at every
node: 310 numbers per sample instead of one per node, so a long horizon and many
realisations stay small, and any layout is read afterwards.

The runs (one job, :func:`estimation_runs`), all from the nominal state at t0 over the
longest horizon:

- ``nominal``: the unperturbed, noise-free run;
- ``plus``/``minus``: the noise-free runs with each state of interest offset by +/- eps
  (the sensitivity, as the deterministic Gramian's simulations);
- ``shifted``: noise-free with the true delta (how linear the stimulus is in delta);
- ``curvature``: noise-free at (+D1, 0), (-D1, 0), (0, +D2), (0, -D2) and (D1, D2), D the
  ``model_range``: the second-order terms of the estimator's stimulus model;
- ``truth``: R realisations with the true delta at t0 and each its own process-noise path
  (from t0, as the Gramians' noise), the world's data before the encoder and the
  measurement noise;
- ``process``: K unperturbed realisations with their own process noise (another seed
  label), which the process-aware design may use: the optimiser's sample of the noise.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr

from ...geometry import grid_order, patch_domain, patch_weights
from . import encoder
from .model import WingModel
from .setup import WingSetup
from .simulate import (
    STATES,
    NominalRun,
    Runs,
    histories_batch,
    output_matrix,
    perturbation_offsets,
)
from .study import prepare

__all__ = ["JUDGE_LABEL", "PROCESS_LABEL", "Readout", "estimation_groups", "estimation_runs"]

#: The seed label of the held-out realisations (:func:`stochgram.seeds.job_seed`): shared
#: with no ensemble (training "wing", test "wing-test").
JUDGE_LABEL = ("estimation", "judge")
#: The seed label of the design's own process-noise sample.
PROCESS_LABEL = ("estimation", "process")


class Readout:
    """The stimulus of finite-size sensors from filtered output coordinates.

    Parameters
    ----------
    x, y : (nodes,) ndarray
        Node coordinates (m) of a tensor grid.
    matrix : (nodes, coords) ndarray
        :func:`.simulate.output_matrix` (strain per output coordinate).
    sensor_size : float
        Side of each sensor's square patch (m); 0 for point sensors.
    """

    def __init__(self, x, y, matrix, sensor_size: float):
        self.xs, self.ys, self._node = grid_order(np.asarray(x), np.asarray(y))
        self.matrix = np.asarray(matrix, dtype=float)
        self.sensor_size = float(sensor_size)

    @classmethod
    def from_dataset(cls, ds: xr.Dataset, sensor_size: float) -> Readout:
        """From :func:`estimation_runs`'s dataset."""
        return cls(ds["x"].values, ds["y"].values, ds["output_matrix"].values, sensor_size)

    def domain(self):
        """``(lo, hi, nodes)``: where sensors fit on the wing and the candidate nodes
        (:func:`stochgram.geometry.patch_domain`)."""
        return patch_domain(self.xs, self.ys, self.sensor_size)

    def rows(self, pos) -> np.ndarray:
        """Rows (r, coords): the stimulus of sensors at pos (r, 2) (m) per output coordinate."""
        idx, w = patch_weights(self.xs, self.ys, np.asarray(pos, dtype=float), self.sensor_size)
        return np.einsum("rc,rcj->rj", w, self.matrix[self._node[idx]])

    def stimulus(self, u: np.ndarray, pos) -> np.ndarray:
        """Stimulus (..., T, r) of sensors at pos from filtered coordinates u (..., T, coords),
        in u's precision (float32 truth: float32 products, no float64 copy of u), float64."""
        u = np.asarray(u)
        dtype = u.dtype if u.dtype in (np.float32, np.float64) else np.float64
        return (u.astype(dtype, copy=False) @ self.rows(pos).T.astype(dtype)).astype(float)


def _filtered(wing, sim, enc, C_xi: float, J: int, q: np.ndarray) -> np.ndarray:
    """STA-filtered output coordinates (..., T, coords) over the window, scaled by C_xi."""
    taps = encoder.sta_taps(sim.dt, enc.a, enc.b, enc.omega_sta, enc.N)
    return encoder.project(q, taps, sim.dt, C_xi, axis=-2)[..., J:, :]


def estimation_groups(
    Q,
    eps: float,
    *,
    delta,
    realisations: int,
    seed,
    process_builds: int = 0,
    process_seed=None,
    model_range=None,
) -> tuple[list[Runs], np.ndarray]:
    """The groups of simulations of :func:`estimation_runs` (parameters as there; Q the
    noise's covariance rate, eps the Gramian's perturbation, rad/s): the noise-free runs
    (nominal, +/- eps per state, the true delta, the curvature stencil), the truth's
    realisations and the process realisations; and the stencil's steps D (2,) (rad/s)."""
    delta = np.asarray(delta, dtype=float)
    D = 2 * np.maximum(np.abs(delta), eps) if model_range is None else model_range
    D = np.asarray(D, dtype=float)
    if D.shape != (2,) or not np.all(D > 0):
        raise ValueError(f"model_range must be two steps > 0 (rad/s), got {D.tolist()}")
    stencil = np.array([[D[0], 0], [-D[0], 0], [0, D[1]], [0, -D[1]], [D[0], D[1]]])
    groups = [
        Runs(np.vstack([np.zeros(2), perturbation_offsets(eps), delta, stencil])),
        Runs(delta[None], Q=Q, builds=realisations, seed=seed, noise="common"),
    ]
    if process_builds:
        groups.append(Runs(np.zeros((1, 2)), Q=Q, builds=process_builds, seed=process_seed))
    return groups, D


def estimation_runs(
    model: WingModel,
    setup: WingSetup,
    *,
    horizon: float,
    delta,
    realisations: int,
    nominal: NominalRun,
    seed,
    process_builds: int = 0,
    process_seed=None,
    model_range=None,
) -> xr.Dataset:
    """The runs of the estimation study over ``[t0, t0 + horizon]`` (module docstring).

    Parameters
    ----------
    model, setup
        The wing; its simulation's t1 and t_end are replaced by the horizon.
    horizon : float
        The longest horizon (s), a multiple of dt.
    delta : (2,) array_like
        True perturbation of (phidot, omega) at t0 (rad/s).
    realisations : int
        Truth realisations R.
    nominal : NominalRun
        The nominal run of this model and setup (:func:`.study.nominal_dataset`): the
        shared state at t0 and filter history (the nominal's start up to t0 does not
        depend on the horizon), and its stimulus scale C_xi (strain s), so that the
        stimulus is the one the Gramians saw.
    seed : SeedSequence or int
        The truth's noise (realisation b: child b).
    process_builds, process_seed
        The number of unperturbed noisy realisations for the design (0: none) and their
        seed, which must differ from ``seed``.
    model_range : (2,) array_like, optional
        Steps D (rad/s) of the curvature runs (default: twice ``|delta|``, at least eps).

    Returns
    -------
    xarray.Dataset
        ``nominal``, ``plus``, ``minus`` (state, time, coord), ``shifted`` (time, coord),
        ``truth`` (realisation, time, coord; float32), ``output_matrix`` (node, coord),
        ``x``, ``y``; attributes dt, t0, eps, delta, C_xi, horizon_s.
    """
    sim0 = setup.simulation
    sim = replace(sim0, t1=float(horizon), t_end=sim0.t0 + float(horizon))
    wing, sim = prepare(model, replace(setup, simulation=sim))
    nom, J = nominal, int(round(setup.encoder.N / sim.dt))
    if nom.z0.shape != (wing.size,) or nom.before.shape != (J + 1, wing.coords):
        raise ValueError(
            f"nominal must be the nominal run of this model and setup: state {nom.z0.shape} "
            f"and filter history {nom.before.shape}, expected ({wing.size},) and "
            f"({J + 1}, {wing.coords})"
        )
    delta = np.asarray(delta, dtype=float)
    groups, D = estimation_groups(
        setup.Q,
        sim.eps,
        delta=delta,
        realisations=realisations,
        seed=seed,
        process_builds=process_builds,
        process_seed=process_seed,
        model_range=model_range,
    )
    q = histories_batch(wing, sim, nom, groups)
    det, truth, *proc = (_filtered(wing, sim, setup.encoder, nom.C_xi, J, g) for g in q)
    det, truth = det[0], truth[:, 0]
    extra = {}
    if proc:
        extra["process"] = (
            ("process_build", "time", "coord"),
            proc[0][:, 0],
            {"long_name": "unperturbed, own process noise (the design's sample)"},
        )
    time = sim.t0 + sim.dt * np.arange(det.shape[1])
    coord = ("time", "coord")
    return xr.Dataset(
        {
            "nominal": (coord, det[0], {"long_name": "filtered output coordinates, nominal"}),
            "plus": (("state", *coord), det[1:5:2], {"long_name": "offset +eps per state"}),
            "minus": (("state", *coord), det[2:5:2], {"long_name": "offset -eps per state"}),
            "shifted": (coord, det[5], {"long_name": "noise-free run with the true delta"}),
            "curvature": (
                ("stencil", *coord),
                det[6:],
                {"long_name": "noise-free at (+-D1, 0), (0, +-D2), (D1, D2)"},
            ),
            "truth": (
                ("realisation", *coord),
                truth.astype(np.float32),
                {"long_name": "true delta at t0, own process noise"},
            ),
            **extra,
            "output_matrix": (("node", "coord"), output_matrix(model, setup.strain)),
            "x": (("node",), model.x, {"units": "m"}),
            "y": (("node",), model.y, {"units": "m"}),
        },
        coords={"time": ("time", time, {"units": "s"}), "state": list(STATES)},
        attrs={
            "dt": sim.dt,
            "t0": sim.t0,
            "eps": sim.eps,
            "delta": list(map(float, delta)),
            "C_xi": float(nom.C_xi),
            "horizon_s": float(horizon),
            "model_range": list(map(float, D)),
            "substeps": sim.substeps,
            "encoder_c": setup.encoder.c,
            "encoder_d": setup.encoder.d,
        },
    )
