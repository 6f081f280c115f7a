"""Simulation of the reduced wing model and its stochastic empirical Gramians per node.

State of one trajectory (packed, shape ``(3 + 2m,)``)::

    [dphidot, domega, phi, eta_1..eta_m, etadot_1..etadot_m]

where ``phidot = phidot_nom(t) + dphidot`` and ``omega = omega_nom(t) + domega`` are the
paper's states (rad/s; the deviations carry the perturbation and the integrated noise),
``phi`` the flapping angle (rad, integrated from phidot: it sets the direction of the body
axis in the wing frame) and ``eta`` the modal coordinates.

Modal equations (mass-normalised modes)::

    eta'' + c eta' + (Lambda + sum_i s_i(t) G_i - s5(t) I) eta = cx(t) fx + cy(t) fy

with the load scalars of :mod:`.kinematics` (``load_model="full"``) or of the reduced
literature model (``load_model="reduced"``).

Discretisation of the noise (dphidot = u1 dt + dW1, domega = u2 dt + dW2, E dW dW^T = Q dt):
over each output step ``[t_k, t_k + dt]`` the Wiener increment ``dW_k`` is drawn once and
the rates change linearly, ``d(dphidot)/dt = dW_k / dt``; the plate is loaded by the
realised angular acceleration ``phi'' = phi''_nom(t) + dW_k1 / dt`` (the velocity impulse
of the increment spread over the step). The nominal parts are evaluated exactly at every
RK4 stage; the whole state is integrated by RK4 with ``substeps`` steps per ``dt``. This is
the Wong--Zakai (piecewise-linear noise) scheme; for additive noise on the rates it
converges to the Ito solution.
"""

from __future__ import annotations

import logging

import numpy as np

from ... import encoder
from ...simulate import NoiseSource, diffusion_factor, noise_streams
from .config import EncoderParams, SimulationParams
from .kinematics import Kinematics, frame_rates, load_scalars, reduced_load_scalars
from .plate import WingModel

__all__ = [
    "ReducedWing",
    "gramian_ensemble",
    "node_gramians",
    "nominal_c_xi",
    "perturbed_histories",
]

STATES = ("phidot", "omega")
log = logging.getLogger(__name__)


class ReducedWing:
    """Right-hand side and RK4 integrator of the modal wing model, batched over trajectories."""

    def __init__(self, model: WingModel, kinematics: Kinematics, load_model: str = "full"):
        if load_model not in ("full", "reduced"):
            raise ValueError(f"load_model must be 'full' or 'reduced', got {load_model!r}")
        self.model, self.kin, self.load_model = model, kinematics, load_model
        m = model.modes
        self.m = m
        self.lam = model.omega0**2
        self.damp = model.damping
        self.Gcat = np.concatenate(list(model.G), axis=1)  # (m, 4m)
        self.fx, self.fy = model.fx, model.fy

    @property
    def size(self) -> int:
        return 3 + 2 * self.m

    def scalars(self, t: float, z: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """Load scalars (B, 7) and the realised phidot (B,) at time t."""
        pd_n, om_n, pdd_n, omd_n = self.kin.rates(t)
        phidot = pd_n + z[:, 0]
        omega = om_n + z[:, 1]
        phidd = pdd_n + rates[:, 0]
        if self.load_model == "full":
            Om, dOm = frame_rates(z[:, 2], phidot, omega, phidd, omd_n + rates[:, 1])
            return load_scalars(Om, dOm), phidot
        return reduced_load_scalars(phidot, omega, phidd), phidot

    def rhs(self, t: float, z: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """dz/dt for a batch ``z`` (B, 3 + 2m) with noise rates ``dW/dt`` (B, 2)."""
        m = self.m
        s, phidot = self.scalars(t, z, rates)
        eta, etad = z[:, 3 : 3 + m], z[:, 3 + m :]
        geo = (eta @ self.Gcat).reshape(-1, 4, m)
        acc = (
            -self.damp * etad
            - self.lam * eta
            - np.einsum("bi,bim->bm", s[:, :4], geo)
            + s[:, 4:5] * eta
            + s[:, 5:6] * self.fx
            + s[:, 6:7] * self.fy
        )
        return np.concatenate([rates, phidot[:, None], etad, acc], axis=1)

    def advance(self, z, t: float, dt: float, substeps: int, rates=None) -> np.ndarray:
        """Integrate the batch over one output step ``[t, t + dt]`` (RK4, ``substeps`` steps)."""
        if rates is None:
            rates = np.zeros((z.shape[0], 2))
        h = dt / substeps
        for s in range(substeps):
            ts = t + s * h
            k1 = self.rhs(ts, z, rates)
            k2 = self.rhs(ts + 0.5 * h, z + 0.5 * h * k1, rates)
            k3 = self.rhs(ts + 0.5 * h, z + 0.5 * h * k2, rates)
            k4 = self.rhs(ts + h, z + h * k3, rates)
            z = z + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(z)):
            raise FloatingPointError(f"wing state became non-finite at t = {t + dt:.6g} s")
        return z

    def run(self, z, k_start: int, k_stop: int, sim: SimulationParams, noise=None):
        """Step ``z`` from output index ``k_start`` to ``k_stop``; return (z, eta history).

        The history has shape (B, k_stop - k_start + 1, m), including the start sample.
        ``noise`` is a callable returning increments dW (B, 2) per step, or None.
        """
        hist = np.empty((z.shape[0], k_stop - k_start + 1, self.m))
        hist[:, 0] = z[:, 3 : 3 + self.m]
        for j, k in enumerate(range(k_start, k_stop)):
            if j and j % 50 == 0:
                log.info(
                    "batch of %d: t = %.4f s (%d of %d steps)",
                    z.shape[0],
                    k * sim.dt,
                    j,
                    k_stop - k_start,
                )
            rates = None if noise is None else noise() / sim.dt
            z = self.advance(z, k * sim.dt, sim.dt, sim.substeps, rates)
            hist[:, j + 1] = z[:, 3 : 3 + self.m]
        return z, hist


def _taps(enc: EncoderParams, dt: float) -> np.ndarray:
    return encoder.sta_taps(dt, enc.a, enc.b, enc.omega_sta, enc.N)


def _perturb(z: np.ndarray, eps: float) -> np.ndarray:
    """Apply +eps, -eps to phidot (sims 0, 1) and omega (sims 2, 3); z is (K, 4, size)."""
    z = z.copy()
    z[:, 0, 0] += eps
    z[:, 1, 0] -= eps
    z[:, 2, 1] += eps
    z[:, 3, 1] -= eps
    return z


def perturbed_histories(
    wing: ReducedWing,
    sim: SimulationParams,
    window_before: float,
    *,
    Q=None,
    builds: int = 1,
    seed=0,
    first_build: int = 0,
) -> np.ndarray:
    """Modal histories of the 4 perturbed simulations of each build.

    Parameters
    ----------
    wing : ReducedWing
    sim : SimulationParams
    window_before : float
        History kept before ``t0`` (s), e.g. the encoder's filter length N.
    Q : (2, 2) array_like, optional
        Wiener covariance rate of the noise on (phidot, omega) ((rad/s)^2/s); None or 0
        for the deterministic case (one build).
    builds, seed, first_build
        As in :func:`stochgram.empirical_gramian`: build b uses child ``first_build + b``
        of ``SeedSequence(seed)``.

    Returns
    -------
    ndarray, shape (K, 4, T, m)
        ``eta`` at ``t0 - window_before, ..., t0 + t1`` for sims (+phidot, -phidot,
        +omega, -omega).
    """
    factor = diffusion_factor(Q, None, 2)
    K = builds if factor is not None else 1
    k0, k1 = sim.index(sim.t0), sim.index(sim.t0 + sim.t1)
    kb = k0 - int(round(window_before / sim.dt))
    if kb < 0:
        raise ValueError("the history before t0 reaches before t = 0")
    size = wing.size
    noise = None
    if factor is not None:
        ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
        src = NoiseSource(factor, (K, 4), noise_streams(ss, first_build + K)[first_build:])
        noise = lambda: src(sim.dt).reshape(K * 4, 2)  # noqa: E731
    if noise is None or sim.noise_start == "perturbation":
        z, warm = wing.run(np.zeros((1, size)), 0, k0, sim)
        z = np.broadcast_to(z, (K, 4, size))
        before = np.broadcast_to(warm[:, kb:], (K * 4, k0 - kb + 1, wing.m))
    else:
        z, warm = wing.run(np.zeros((K * 4, size)), 0, k0, sim, noise)
        z = z.reshape(K, 4, size)
        before = warm[:, kb:]
    z = _perturb(z, sim.eps).reshape(K * 4, size)
    _, after = wing.run(z, k0, k1, sim, noise)
    hist = np.concatenate([before, after[:, 1:]], axis=1)
    return hist.reshape(K, 4, hist.shape[1], wing.m)


def nominal_c_xi(wing: ReducedWing, sim: SimulationParams, enc: EncoderParams) -> float:
    """Default C_xi: the largest nominal STA-filtered strain over nodes and t >= ramp end."""
    k_end = sim.index(sim.t_end)
    _, hist = wing.run(np.zeros((1, wing.size)), 0, k_end, sim)
    conv = (
        encoder.project(hist[0], _taps(enc, sim.dt), sim.dt, 1.0, axis=0)
        @ wing.model.strain_shapes.T
    )
    k_ramp = int(np.ceil(wing.kin.ramp_end / sim.dt - 1e-9))
    value = float(conv[k_ramp:].max())
    if not value > 0:
        raise ValueError("the nominal filtered strain is never positive after the ramp")
    return value


def node_gramians(P: np.ndarray, eps: float, dt: float) -> np.ndarray:
    """Per-node 2 x 2 Gramians from outputs P (K, 4, T, nodes) of the 4 perturbed sims.

    ``W_ij = dt / (4 eps^2) sum_k (P^{+i}_k - P^{-i}_k)(P^{+j}_k - P^{-j}_k)`` (rectangle rule
    over all T samples). Returns shape (K, nodes, 2, 2).
    """
    D = P[:, 0::2] - P[:, 1::2]  # (K, 2, T, nodes)
    return np.einsum("bitn,bjtn->bnij", D, D) * (dt / (4.0 * eps**2))


def gramian_ensemble(
    wing: ReducedWing,
    sim: SimulationParams,
    enc: EncoderParams,
    C_xi: float,
    *,
    Q=None,
    builds: int = 1,
    seed=0,
    first_build: int = 0,
) -> dict[str, np.ndarray]:
    """Projected stimuli and per-node Gramians of an ensemble of builds.

    Returns
    -------
    dict
        ``xi`` (K, 4, T, nodes): projected stimulus over the Gramian window
        ``t0 .. t0 + t1`` for the 4 perturbed simulations; ``W`` (K, nodes, 2, 2): the
        per-node stochastic empirical Gramians of ``P_fire``; ``time`` (T,) in s.
    """
    hist = perturbed_histories(
        wing, sim, enc.N, Q=Q, builds=builds, seed=seed, first_build=first_build
    )
    nb = int(round(enc.N / sim.dt))
    conv = encoder.project(hist, _taps(enc, sim.dt), sim.dt, C_xi, axis=2)[:, :, nb:]
    xi = conv @ wing.model.strain_shapes.T  # (K, 4, T, nodes)
    P = encoder.p_fire(xi, enc.c, enc.d)
    time = sim.t0 + sim.dt * np.arange(xi.shape[2])
    return {"xi": xi, "W": node_gramians(P, sim.eps, sim.dt), "time": time}
