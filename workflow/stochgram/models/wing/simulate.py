"""Simulation of the reduced wing model and its stochastic empirical Gramians per node.

State of one trajectory (packed, shape ``(3 + 2m,)``)::

    [dphidot, domega, phi, eta_1..eta_m, etadot_1..etadot_m]

where ``phidot = phidot_nom(t) + dphidot`` and ``omega = omega_nom(t) + domega`` are the
paper's states (rad/s; the deviations carry the perturbation and the integrated noise),
``phi`` the flapping angle (rad, integrated from phidot: it sets the direction of the body
axis in the wing frame) and ``eta`` the modal coordinates.

Modal equations (mass-normalised Ritz vectors, load scalars of :mod:`.kinematics`)::

    eta'' + c eta' + (Lambda + sum_i s_i(t) G_i - s5(t) I) eta = cx(t) fx + cy(t) fy

Output coordinates ``q = [eta, s1..s4, px, py]``: the top-surface spanwise strain at the
nodes is ``S eta + E s + E_x px + E_y py`` (bending plus the quasi-static membrane strain
of the in-plane loads on the undeformed plate and of those proportional to the deflection,
``px = k1 eta' + k2 eta``, ``py = k3 eta' + k4 eta``, see :mod:`.kinematics`; ``px, py`` are
absent with the model's ``loads="undeformed"``, and ``strain="bending"`` drops every
membrane part). In linear theory (``nonlinear="linear"``) the deflection loads act on the
membrane only; with the model's second-order terms (:mod:`.second_order`) their tension and
the shortening's act on the deflection, and the output coordinates end with the shortening's
stress coefficients zeta2 (:class:`.reduced.ReducedWing`). The load scalars at output time
t_k are those of the realised motion at t_k, with the noise acceleration of the step that
ends there.

Discretisation of the noise (dphidot = u1 dt + dW1, domega = u2 dt + dW2, E dW dW^T = Q dt):
over each output step ``[t_k, t_k + dt]`` the Wiener increment ``dW_k`` is drawn once and
the rates change linearly, ``d(dphidot)/dt = dW_k / dt``; the plate is loaded by the
realised angular acceleration ``phi'' = phi''_nom(t) + dW_k1 / dt``. The whole state is
integrated by RK4 with ``substeps`` steps per ``dt``: the Wong--Zakai (piecewise-linear
noise) scheme, which for additive noise on the rates converges to the Ito solution.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...geometry import tensor_grid
from ...gramian import gramian_from_differences
from ...simulate import NoiseSource, diffusion_factor, noise_streams
from . import encoder
from .model import WingModel
from .reduced import ReducedWing, perturbation_offsets
from .setup import EncoderParams, SimulationParams

__all__ = [
    "STATES",
    "STRAINS",
    "NominalRun",
    "chord_mean",
    "ReducedWing",
    "node_gramian_ensemble",
    "node_gramians",
    "nominal_run",
    "histories",
    "histories_batch",
    "Runs",
    "output_matrix",
    "perturbation_offsets",
    "stimulus",
]

STATES = ("phidot", "omega")
STRAINS = ("total", "bending")
log = logging.getLogger(__name__)


def output_matrix(model: WingModel, strain: str = "total") -> np.ndarray:
    """Map (nodes, coords) from output coordinates ``[eta, s1..s4, px, py]`` to the nodal
    strain (coords = m + 4, plus 2m with first-order loads)."""
    if strain not in STRAINS:
        raise ValueError(f"strain must be one of {STRAINS}, got {strain!r}")
    E = [model.membrane_strain, model.deflection_strain]
    if model.second_order is not None:
        E.append(model.second_order.strain)
    E = np.hstack(E)
    return np.hstack([model.strain_shapes, E if strain == "total" else np.zeros_like(E)])


def _taps(enc: EncoderParams, dt: float) -> np.ndarray:
    return encoder.sta_taps(dt, enc.a, enc.b, enc.omega_sta, enc.N)


@dataclass
class NominalRun:
    """The noise-free, unperturbed run, shared by every build.

    Attributes
    ----------
    z0 : (size,) ndarray
        State at the perturbation time t0.
    before : (J + 1, coords) ndarray
        Output coordinates from ``t0 - N`` to ``t0`` (the encoder's filter history).
    C_xi : float
        Scale of the projected stimulus (strain s).
    xi : (T, nodes) ndarray
        Nominal projected stimulus over the Gramian window ``t0 .. t0 + t1``.
    """

    z0: np.ndarray
    before: np.ndarray
    C_xi: float
    xi: np.ndarray


def chord_mean(x: np.ndarray, y: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Mean over the chord (trapezoidal rule in y) of nodal values (..., nodes) -> (..., nx)."""
    xs, ys, ix, iy = tensor_grid(x, y)
    grid = np.empty((*values.shape[:-1], ys.size, xs.size))
    grid[..., iy, ix] = values
    return np.trapezoid(grid, ys, axis=-2) / (ys[-1] - ys[0])


def nominal_run(
    wing: ReducedWing, sim: SimulationParams, enc: EncoderParams, strain: str = "total"
) -> NominalRun:
    """Run the nominal motion to ``t_end``.

    ``C_xi`` defaults to the largest chord-mean of the nominal STA-filtered strain, over the
    span and the times after the ramp. (The largest nodal value, at a corner of the clamped
    root where the plate's strain is singular, grows without bound under mesh refinement;
    its chord mean, an integral of that integrable singularity, converges.)
    """
    k0, k1, k_end = sim.index(sim.t0), sim.index(sim.t0 + sim.t1), sim.index(sim.t_end)
    z0, qa, _ = wing.run(np.zeros((1, wing.size)), 0, k0, sim)
    _, qb, _ = wing.run(z0, k0, k_end, sim)
    q = np.concatenate([qa[0], qb[0, 1:]])
    conv = (
        encoder.project(q, _taps(enc, sim.dt), sim.dt, 1.0, axis=0)
        @ output_matrix(wing.model, strain).T
    )
    if enc.C_xi is None:
        k_ramp = int(np.ceil(wing.kin.ramp_end / sim.dt - 1e-9))
        C_xi = float(chord_mean(wing.model.x, wing.model.y, conv[k_ramp:]).max())
        if not C_xi > 0:
            raise ValueError("the nominal filtered strain is never positive after the ramp")
    else:
        C_xi = float(enc.C_xi)
    J = int(round(enc.N / sim.dt))
    return NominalRun(z0[0], qa[0, k0 - J :], C_xi, conv[k0 : k1 + 1] / C_xi)


@dataclass(frozen=True)
class Runs:
    """One group of simulations from t0 (the parameters of :func:`histories`).

    Attributes
    ----------
    offsets : (S, 2) array_like
        The simulations' offsets of (phidot, omega) (rad/s).
    Q : (2, 2) array_like, optional
        Wiener covariance rate of the noise on (phidot, omega) ((rad/s)^2/s); None or 0
        for the deterministic case (one build).
    builds, seed, first_build, noise
        As in :func:`stochgram.empirical_gramian`: build b uses child ``first_build + b``
        of ``SeedSequence(seed)``; ``noise="common"`` gives the S simulations of a build one
        noise path.
    """

    offsets: np.ndarray
    Q: object = None
    builds: int = 1
    seed: object = 0
    first_build: int = 0
    noise: str = "independent"


def histories(wing: ReducedWing, sim: SimulationParams, nominal: NominalRun, offsets, **kw):
    """Output coordinates (K, S, J + T, coords) of the S simulations per build of
    ``Runs(offsets, **kw)`` that start at t0 from the nominal state (:func:`histories_batch`
    of one group)."""
    return histories_batch(wing, sim, nominal, [Runs(offsets, **kw)])[0]


def histories_batch(
    wing: ReducedWing, sim: SimulationParams, nominal: NominalRun, groups: Sequence[Runs]
) -> list[np.ndarray]:
    """Output coordinates of groups of simulations that start at t0 from the nominal state
    with the rates offset, stepped from t0 as one batch.

    A step of the reduced model costs little more for a larger batch (its matrix products
    dominate), so one batch of all groups is cheaper than one per group. Each group draws
    its noise from its own streams, so its histories are those it would have alone.

    Parameters
    ----------
    wing : ReducedWing
    sim : SimulationParams
    nominal : NominalRun
        The shared state at t0 and the filter history before it.
    groups : sequence of Runs

    Returns
    -------
    list of ndarray, shape (K, S, J + T, coords)
        Per group, ``q`` at ``t0 - N, ..., t0 + t1``; the sample at t0 is the offset
        state's.
    """
    k0, k1 = sim.index(sim.t0), sim.index(sim.t0 + sim.t1)
    starts = [_start(wing, sim, nominal, g, k0) for g in groups]
    z = np.concatenate([s["z"] for s in starts])
    rates = np.concatenate([s["rates"] for s in starts])

    def increments():
        return np.concatenate([s["increments"]() for s in starts])

    _, after, _ = wing.run(z, k0, k1, sim, increments, rates)
    out, i = [], 0
    for s in starts:
        n = s["z"].shape[0]
        hist = np.concatenate([s["before"][:, :-1], after[i : i + n]], axis=1)
        out.append(hist.reshape(*s["shape"], *hist.shape[1:]))
        i += n
    return out


def _start(wing: ReducedWing, sim: SimulationParams, nominal: NominalRun, g: Runs, k0: int):
    """A group's states at t0 (K S, size), filter histories, noise rates of the step that
    ended at t0, increments callable (K S, 2) from t0 on, and batch shape (K, S)."""
    if g.noise not in ("independent", "common"):
        raise ValueError(f"noise must be 'independent' or 'common', got {g.noise!r}")
    offsets = np.atleast_2d(np.asarray(g.offsets, dtype=float))
    S = offsets.shape[0]
    factor = diffusion_factor(g.Q, None, 2)
    K = g.builds if factor is not None else 1
    J = nominal.before.shape[0] - 1
    if factor is None:

        def increments():
            return np.zeros((K * S, 2))

    else:
        streams = noise_streams(g.seed, g.first_build + K)[g.first_build :]
        src = NoiseSource(factor, (K, S), streams, common=g.noise == "common")

        def increments():
            return np.broadcast_to(src(sim.dt), (K, S, 2)).reshape(K * S, 2)

    rates = np.zeros((K * S, 2))
    if factor is None or sim.noise_start == "perturbation":
        z = np.broadcast_to(nominal.z0, (K, S, wing.size)).copy()
        before = np.broadcast_to(nominal.before, (K * S, *nominal.before.shape))
    else:
        z, warm, rates = wing.run(np.zeros((K * S, wing.size)), 0, k0, sim, increments)
        z = z.reshape(K, S, wing.size)
        before = warm[:, k0 - J :]
    z[:, :, :2] += offsets
    return {
        "z": z.reshape(K * S, wing.size),
        "before": before,
        "rates": rates,
        "increments": increments,
        "shape": (K, S),
    }


def node_gramians(P: np.ndarray, eps: float, dt: float) -> np.ndarray:
    """Per-node 2 x 2 Gramians (K, nodes, 2, 2) from outputs P (K, 4, T, nodes).

    ``W_ij = dt / (4 eps^2) sum_k (P^{+i}_k - P^{-i}_k)(P^{+j}_k - P^{-j}_k)`` (rectangle rule
    over all T samples), one Gramian per node (output).
    """
    D = P[:, 0::2] - P[:, 1::2]  # (K, 2, T, nodes)
    return gramian_from_differences(D, np.full(D.shape[2], dt), eps, per_output=True)


def node_gramian_ensemble(
    wing: ReducedWing,
    sim: SimulationParams,
    enc: EncoderParams,
    nominal: NominalRun,
    *,
    strain: str = "total",
    Q=None,
    builds: int = 1,
    seed=0,
    first_build: int = 0,
    noise: str = "independent",
) -> dict[str, np.ndarray]:
    """Projected stimuli and per-node Gramians of an ensemble of builds.

    Returns
    -------
    dict
        ``xi`` (K, 4, T, nodes): projected stimulus over the Gramian window
        ``t0 .. t0 + t1`` for the 4 perturbed simulations; ``W`` (K, nodes, 2, 2): the
        per-node stochastic empirical Gramians of ``P_fire``; ``time`` (T,) in s.
    """
    q = histories(
        wing,
        sim,
        nominal,
        perturbation_offsets(sim.eps),
        Q=Q,
        builds=builds,
        seed=seed,
        first_build=first_build,
        noise=noise,
    )
    xi = stimulus(wing, sim, enc, nominal, q, strain)  # (K, 4, T, nodes)
    P = encoder.p_fire(xi, enc.c, enc.d)
    time = sim.t0 + sim.dt * np.arange(xi.shape[2])
    return {"xi": xi, "W": node_gramians(P, sim.eps, sim.dt), "time": time}


def stimulus(wing, sim, enc, nominal: NominalRun, q: np.ndarray, strain: str) -> np.ndarray:
    """Projected stimulus (..., T, nodes) over the window of histories q (..., J + T, coords)."""
    J = nominal.before.shape[0] - 1
    conv = encoder.project(q, _taps(enc, sim.dt), sim.dt, nominal.C_xi, axis=-2)[..., J:, :]
    return conv @ output_matrix(wing.model, strain).T
