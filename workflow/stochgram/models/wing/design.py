"""Placement for estimation on the wing: the information a layout carries about (phidot,
omega), and the layouts that maximise it.

A sensor's output is ``p(delta) = P_fire(xi(delta))``; the information is taken at the
nominal, where ``d xi / d delta = G = (xi^+ - xi^-) / (2 eps)`` from the noise-free +/- eps
runs. The estimators' model adds the second-order terms, ``xi(delta) = xi_nom + G delta +
delta^T H delta / 2`` with H from noise-free runs at +/- ``model_range``
(:meth:`EstimationProblem.model`; its error at the true delta:
:meth:`EstimationProblem.linearity`). Two output models:

- ``probability``: ``y = p + e``, e white Gaussian of standard deviation sigma_y per
  sample. ``F = sum_k g_k g_k^T / sigma_y^2`` with ``g = (P^+ - P^-) / (2 eps)``: the
  deterministic empirical Gramian over ``dt sigma_y^2``
  (:func:`stochgram.fisher.gaussian_information`).
- ``spikes``: in each bin of width ``spike_bin`` the sensor fires once with probability
  ``p`` at the bin's first sample, independently (:mod:`stochgram.spikes`);
  ``F = sum_k g_k g_k^T / (p_k (1 - p_k))``.

Both are additive over sensors, so per-candidate informations (:meth:`candidate_information`)
select layouts with any method of :mod:`stochgram.placement.select`; every horizon's comes
from one cumulative sum over time. That information ignores the process noise (the judge's
data contain it). The process-aware information of the ``probability`` output,

    F_P = H^T (sigma_y^2 I + Sigma)^-1 H = (H^T H - B^T (sigma_y^2 I + C)^-1 B) / sigma_y^2,

takes the covariance Sigma = U U^T of the outputs' response to the process noise from the
design's own noisy realisations (U: their deviations from the mean over K, / sqrt(K - 1);
Woodbury, never formed). It is not additive over sensors, but its parts are: ``H^T H``,
``B = U^T H`` and ``C = U^T U`` sum over sensors (:meth:`process_statistics`), so a greedy
search evaluates every candidate at the cost of a K x K solve (:func:`process_greedy`).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ...checks import integer, positive
from ...geometry import far_enough, min_distance
from ...placement.objectives import DESIGNS
from ...placement.select import select
from . import encoder
from .readout import Readout

__all__ = [
    "PROCESS_OBJECTIVE",
    "DESIGN_OBJECTIVES",
    "OUTPUT_MODELS",
    "EstimationProblem",
    "design_layouts",
    "process_greedy",
    "process_information",
    "random_population",
    "stimulus_curvature",
    "stimulus_model",
]

OUTPUT_MODELS = ("probability", "spikes")
#: The optimal designs of the information F (A, D, E), as objectives of the registry.
DESIGN_OBJECTIVES = DESIGNS
#: The name of the process-aware A-optimal design (tr F_P^-1, greedy).
PROCESS_OBJECTIVE = "P"


class EstimationProblem:
    """Sensitivities of sensor layouts from :func:`.readout.estimation_runs`.

    Parameters
    ----------
    runs : xarray.Dataset
        :func:`.readout.estimation_runs`.
    readout : Readout
        The sensors' footprint; it sets where sensors fit (``lo``, ``hi``: the wing
        shrunk by half the sensor size, m) and the candidate nodes (``candidates``).
    spike_bin : float
        Bin width of the spiking output (s), a multiple of the sample interval.
    """

    def __init__(self, runs: xr.Dataset, readout: Readout, spike_bin: float):
        self.readout = readout
        self.dt, self.eps = float(runs.attrs["dt"]), float(runs.attrs["eps"])
        self.c, self.d = float(runs.attrs["encoder_c"]), float(runs.attrs["encoder_d"])
        self.delta = np.asarray(runs.attrs["delta"], dtype=float)
        self.t0 = float(runs.attrs["t0"])
        self.nominal = runs["nominal"].values
        self.plus, self.minus = runs["plus"].values, runs["minus"].values
        self.shifted = runs["shifted"].values
        self.curvature = runs["curvature"].values
        self.model_range = np.asarray(runs.attrs["model_range"], dtype=float)
        self.process = runs["process"].values if "process" in runs else None
        self.lo, self.hi, self.candidates = readout.domain()
        stride = positive(spike_bin, "spike_bin") / self.dt
        self.stride = int(round(stride))
        if self.stride < 1 or abs(stride - self.stride) > 1e-9 * stride:
            raise ValueError(f"spike_bin = {spike_bin} s is not a multiple of dt = {self.dt} s")

    @property
    def samples(self) -> int:
        """Samples of the longest horizon (t0 included)."""
        return self.nominal.shape[0]

    def horizon_samples(self, horizon: float) -> int:
        """Samples of the window ``[t0, t0 + horizon]``; refuses a horizon beyond the runs."""
        n = int(round(positive(horizon, "horizon") / self.dt)) + 1
        if n > self.samples:
            longest = (self.samples - 1) * self.dt
            raise ValueError(f"horizon {horizon} s is longer than the simulation ({longest} s)")
        return n

    def model(self, pos):
        """``(xi_nom (T, r), G (2, T, r), H (3, T, r))``: the nominal stimulus, its delta
        derivative and the second-order coefficients ``(H_11, H_22, H_12)`` of the model
        ``xi = xi_nom + G delta + (H_11 d1^2 + H_22 d2^2) / 2 + H_12 d1 d2``."""
        rows = self.readout.rows(pos).T
        xi0 = self.nominal @ rows
        G = (self.plus @ rows - self.minus @ rows) / (2 * self.eps)
        c = self.curvature @ rows  # (5, T, r): (+D1, 0), (-D1, 0), (0, +D2), (0, -D2), (D1, D2)
        D1, D2 = self.model_range
        H11 = (c[0] + c[1] - 2 * xi0) / D1**2
        H22 = (c[2] + c[3] - 2 * xi0) / D2**2
        H12 = (c[4] - xi0 - D1 * G[0] - D2 * G[1] - 0.5 * (H11 * D1**2 + H22 * D2**2)) / (D1 * D2)
        return xi0, G, np.stack([H11, H22, H12])

    def output_sensitivity(self, pos):
        """``(p_nom (T, r), g (2, T, r))``: the firing probability and its central-difference
        derivative ``(P^+ - P^-) / (2 eps)`` (the Gramians' differences)."""
        rows = self.readout.rows(pos).T
        p0 = encoder.p_fire(self.nominal @ rows, self.c, self.d)
        g = encoder.p_fire(self.plus @ rows, self.c, self.d) - encoder.p_fire(
            self.minus @ rows, self.c, self.d
        )
        return p0, g / (2 * self.eps)

    def bins(self, n: int) -> np.ndarray:
        """Sample indices of the spike bins in the first n samples."""
        return np.arange(0, n, self.stride)

    def candidate_information(self, pos, output: str, horizons) -> np.ndarray:
        """Per-sensor Fisher information (p, H, 2, 2) about delta of sensors at pos (p, 2),
        for each horizon (s): 1 / (rad/s)^2, per unit sigma_y^-2 for ``probability``."""
        if output not in OUTPUT_MODELS:
            raise ValueError(f"output model must be one of {OUTPUT_MODELS}, got {output!r}")
        p0, g = self.output_sensitivity(pos)  # (T, p), (2, T, p)
        weight = np.zeros(p0.shape)
        if output == "probability":
            weight[:] = 1.0
        else:
            k = self.bins(p0.shape[0])
            weight[k] = 1.0 / (p0[k] * (1.0 - p0[k]))
        terms = np.einsum("itp,tp,jtp->tpij", g, weight, g)  # (T, p, 2, 2)
        cum = np.cumsum(terms, axis=0)
        n = [self.horizon_samples(h) for h in horizons]
        return np.stack([cum[k - 1] for k in n], axis=1)

    def process_statistics(self, pos, horizon: float):
        """Per-sensor parts (each summed over the horizon's samples) of the process-aware
        information of sensors at pos (p, 2): ``a`` (p, 2, 2) ``g g^T``, ``b`` (p, K, 2)
        ``U^T g`` and ``c`` (p, K, K) ``U^T U``, with U the process-noise deviations of
        P_fire (K realisations, / sqrt(K - 1))."""
        if self.process is None:
            raise ValueError("the runs hold no process-noise realisations (process_builds: 0)")
        n = self.horizon_samples(horizon)
        rows = self.readout.rows(pos).T
        _, g = self.output_sensitivity(pos)
        g = g[:, :n]  # (2, T, p)
        P = encoder.p_fire(self.process[:, :n] @ rows, self.c, self.d)  # (K, T, p)
        U = (P - P.mean(axis=0)) / np.sqrt(P.shape[0] - 1)
        a = np.einsum("itp,jtp->pij", g, g)
        b = np.einsum("ktp,itp->pki", U, g)
        c = np.einsum("ktp,ltp->pkl", U, U)
        return a, b, c

    def expected_spikes(self, pos, horizon: float) -> np.ndarray:
        """Expected spike count (r,) of each sensor at pos over the horizon (nominal)."""
        p0, _ = self.output_sensitivity(pos)
        return p0[self.bins(self.horizon_samples(horizon))].sum(axis=0)

    def linearity(self, pos) -> dict:
        """How far the noise-free stimulus with the true delta departs from the linear and
        from the second-order model at sensors pos: ``max |xi(delta) - model| / max |G
        delta|``, keys ``linear`` and ``quadratic``."""
        rows = self.readout.rows(pos).T
        xi0, G, H = self.model(pos)
        linear = np.einsum("i,itr->tr", self.delta, G)
        true = self.shifted @ rows - xi0
        scale = np.abs(linear).max()
        quad = linear + stimulus_curvature(H, self.delta[None])[0]
        return {
            "linear": float(np.abs(true - linear).max() / scale),
            "quadratic": float(np.abs(true - quad).max() / scale),
        }


def design_layouts(
    info: np.ndarray,
    coords: np.ndarray,
    r_values,
    objectives: dict[str, str],
    d_allowed: float,
    certify: tuple[str, ...] = (),
) -> list[dict]:
    """The layouts of each objective and r from per-candidate informations (p, 2, 2).

    Each objective (a name -> a registry objective of the information, e.g. ``{"A":
    "trace_inv"}``) is minimised by greedy selection with 1-swaps (``grid``) under the
    spacing; those named in ``certify`` also get their convex-relaxation bound and gap.

    Returns
    -------
    list of dict
        ``objective``, ``r``, ``nodes``, ``positions`` (m), ``cost``, ``bound``, ``gap``.
    """
    out = []
    for name, objective in objectives.items():
        for r in r_values:
            s = select(
                info[:, None],
                integer(r, "r", 1),
                objective=objective,
                method="grid",
                coords=coords,
                d_allowed=d_allowed,
                certify=name in certify,
                dims=("candidate", "build", "row", "col"),
            )
            out.append(
                {
                    "objective": name,
                    "r": int(r),
                    "nodes": s.outputs,
                    "positions": s.positions.tolist(),
                    "cost": s.cost,
                    "bound": s.bound,
                    "gap": s.gap,
                }
            )
    return out


def random_population(
    r: int,
    n: int,
    bounds,
    spacing: float,
    rng: np.random.Generator,
    root_scale: float | None = None,
) -> np.ndarray:
    """n feasible layouts (n, r, 2) drawn at random (rejection of too-close sensors).

    Uniform over the box ``bounds`` (m), or, with ``root_scale`` (m), with the spanwise
    distance from the root (the box's upper x) exponential of that mean, truncated to the
    box: the root-biased population, which samples the region the Gramian optima favour.
    """
    lo, hi = (np.asarray(b, dtype=float) for b in bounds)
    out, tries = [], 0
    while len(out) < n:
        tries += 1
        if tries > 10000:
            raise ValueError(f"cannot draw feasible random layouts of {r} sensors")
        L = lo + rng.random((256, r, 2)) * (hi - lo)
        if root_scale is not None:
            depth = rng.exponential(root_scale, (256, r))
            L[..., 0] = hi[0] - depth
            L = L[np.all(L[..., 0] >= lo[0], axis=1)]
        out.extend(L[far_enough(min_distance(L), spacing)][: n - len(out)])
    return np.array(out)


def stimulus_curvature(H: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Second-order part (R, T, r) of the stimulus model at deltas theta (R, 2)."""
    d1, d2 = theta[:, 0, None, None], theta[:, 1, None, None]
    return 0.5 * (H[0] * d1**2 + H[1] * d2**2) + H[2] * d1 * d2


def stimulus_model(xi0, G, H, theta):
    """The model's stimulus (R, T, r) and its derivative (R, 2, T, r) at theta (R, 2)."""
    xi = xi0 + np.einsum("ri,itk->rtk", theta, G) + stimulus_curvature(H, theta)
    d1, d2 = theta[:, 0, None, None], theta[:, 1, None, None]
    J = np.stack([G[0] + H[0] * d1 + H[2] * d2, G[1] + H[1] * d2 + H[2] * d1], axis=1)
    return xi, J


def process_information(a, b, c, sigma_y: float) -> np.ndarray:
    """``F_P = (a - b^T (sigma_y^2 I + c)^-1 b) / sigma_y^2`` (..., 2, 2) from summed parts
    (..., 2, 2), (..., K, 2), (..., K, K) (:meth:`EstimationProblem.process_statistics`)."""
    s2 = positive(sigma_y, "sigma_y") ** 2
    K = c.shape[-1]
    x = np.linalg.solve(s2 * np.eye(K) + c, b)
    F = (a - np.swapaxes(b, -1, -2) @ x) / s2
    return 0.5 * (F + np.swapaxes(F, -1, -2))


def process_greedy(parts, coords: np.ndarray, r_max: int, sigma_y: float, spacing: float):
    """Nested greedy layouts of 1..r_max sensors minimising tr F_P^-1 under the spacing.

    Parameters
    ----------
    parts : tuple of ndarray
        :meth:`EstimationProblem.process_statistics` of the candidates.
    coords : (p, 2) ndarray
        The candidates' positions (m).

    Returns
    -------
    list of dict
        For each r: ``objective`` (:data:`PROCESS_OBJECTIVE`), ``r``, ``nodes``,
        ``positions``, ``cost`` (tr F_P^-1, (rad/s)^2), ``bound``/``gap`` None.
    """
    a, b, c = parts
    p = a.shape[0]
    chosen, out = [], []
    A, B, C = np.zeros(a.shape[1:]), np.zeros(b.shape[1:]), np.zeros(c.shape[1:])
    ok = np.ones(p, dtype=bool)
    for r in range(1, integer(r_max, "r_max", 1) + 1):
        cand = np.flatnonzero(ok)
        if cand.size == 0:
            raise ValueError(f"no feasible candidate left for sensor {r}")
        F = process_information(A + a[cand], B + b[cand], C + c[cand], sigma_y)
        with np.errstate(divide="ignore", invalid="ignore"):
            det = F[:, 0, 0] * F[:, 1, 1] - F[:, 0, 1] ** 2
            cost = np.where(det > 0, (F[:, 0, 0] + F[:, 1, 1]) / det, np.inf)
        k = int(cand[np.argmin(cost)])
        chosen.append(k)
        A, B, C = A + a[k], B + b[k], C + c[k]
        ok &= far_enough(np.linalg.norm(coords - coords[k], axis=1), spacing)
        ok[k] = False
        out.append(
            {
                "objective": PROCESS_OBJECTIVE,
                "r": r,
                "nodes": list(chosen),
                "positions": coords[chosen].tolist(),
                "cost": float(np.min(cost)),
                "bound": None,
                "gap": None,
            }
        )
    return out
