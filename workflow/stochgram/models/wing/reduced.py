"""The reduced wing model's right-hand side and RK4 integrator, batched over trajectories.

State and modal equations as in :mod:`.simulate`; with the model's second-order terms
(:mod:`.second_order`) the acceleration gets their tension, transverse loads and the
inertia of the shortening.
"""

from __future__ import annotations

import logging

import numpy as np

from .kinematics import Kinematics, deflection_loads, trajectory_scalars
from .model import WingModel
from .second_order import omega_z, shortening_coefficients
from .setup import SimulationParams

__all__ = ["ReducedWing", "perturbation_offsets", "required_substeps"]
log = logging.getLogger(__name__)


class ReducedWing:
    """Right-hand side and RK4 integrator of the modal wing model, batched over trajectories."""

    def __init__(self, model: WingModel, kinematics: Kinematics):
        self.model, self.kin = model, kinematics
        self.m = model.dim
        self.lam = model.omega0**2
        self.damp = model.damping
        self.Gcat = np.concatenate(list(model.geometric), axis=1)  # (m, 4m)
        self.fx, self.fy = model.fx, model.fy
        self.deflection = model.deflection_strain.shape[1] > 0
        self.so = model.second_order
        if self.so is not None:
            self.Gso = np.concatenate([*self.so.g1, *self.so.g2], axis=1)  # (m, (r1 + r2) m)
            self.r1 = self.so.g1.shape[0]
            self.txy = np.vstack([self.so.tx, self.so.ty])  # (2n, m)

    @property
    def size(self) -> int:
        return 3 + 2 * self.m

    @property
    def coords(self) -> int:
        """Number of output coordinates (:func:`output_matrix`)."""
        extra = 0 if self.so is None else self.so.g2.shape[0]
        return self.m + 4 + (2 * self.m if self.deflection else 0) + extra

    def rhs(self, t: float, z: np.ndarray, rates: np.ndarray, left: bool = False) -> np.ndarray:
        """dz/dt for a batch ``z`` (B, 3 + 2m) with noise rates ``dW/dt`` (B, 2); ``left``
        takes the nominal accelerations' limits from the left (see ``Kinematics.rates``)."""
        m = self.m
        s, phidot = trajectory_scalars(self.kin, t, z[:, :3], rates, left)
        eta, etad = z[:, 3 : 3 + m], z[:, 3 + m :]
        acc = self._linear_acceleration(s, eta, etad)
        if self.so is not None:
            acc = self._second_order(acc, t, z, s, left)[0]
        return np.concatenate([rates, phidot[:, None], etad, acc], axis=1)

    def _linear_acceleration(self, s, eta, etad):
        """eta'' (B, m) of linear theory for load scalars s (B, 11)."""
        geo = (eta @ self.Gcat).reshape(-1, 4, self.m)
        return (
            -self.damp * etad
            - self.lam * eta
            - np.einsum("bi,bim->bm", s[:, :4], geo)
            + s[:, 4:5] * eta
            + s[:, 5:6] * self.fx
            + s[:, 6:7] * self.fy
        )

    def _second_order(self, acc, t, z, s, left):
        """Add the second-order forces (:mod:`.second_order`) to the linear acceleration acc
        (B, m); returns the acceleration and group 2's coefficients zeta2 (B, r2).

        The tension's coefficients are ``zeta = zeta0 + Z xi''`` (u2'' in group 2), so with
        ``GU_l = U^T G_l eta``: ``(I + GU^T Z) xi'' = U^T (acc + loads) - zeta0 . GU``."""
        so, m = self.so, self.m
        eta, etad = z[:, 3 : 3 + m], z[:, 3 + m :]
        U = so.pod
        xi, xid = eta @ U, etad @ U
        px, py = deflection_loads(s, eta, etad)
        c2, Q, Qd = shortening_coefficients(
            so.pairs, xi, xid, s, omega_z(self.kin, t, z[:, :3], left)
        )
        zeta = np.hstack([np.hstack([px @ U, py @ U]) @ so.p1.T, c2 @ so.p2.T])
        acc = (
            acc
            + np.hstack([s[:, 5:6] * Q - s[:, 7:8] * Qd, s[:, 6:7] * Q - s[:, 9:10] * Qd])
            @ self.txy
        )
        Ge = (eta @ self.Gso).reshape(z.shape[0], -1, m)  # (B, r1 + r2, m): G_l eta
        GU = Ge @ U  # (B, r1 + r2, r)
        Z = so.inertia_map(xi)  # (B, r2, r)
        A = np.eye(U.shape[1]) + np.swapaxes(GU[:, self.r1 :], 1, 2) @ Z
        rhs = acc @ U - (zeta[:, None, :] @ GU)[:, 0]
        xidd = np.linalg.solve(A, rhs[:, :, None])[:, :, 0]
        zeta[:, self.r1 :] += (Z @ xidd[:, :, None])[:, :, 0]
        return acc - (zeta[:, None, :] @ Ge)[:, 0], zeta[:, self.r1 :]

    def advance(self, z, t: float, dt: float, substeps: int, rates) -> np.ndarray:
        """Integrate the batch over one output step ``[t, t + dt]`` (RK4, ``substeps`` steps)."""
        h = dt / substeps
        for s in range(substeps):
            ts = t + s * h
            k1 = self.rhs(ts, z, rates)
            k2 = self.rhs(ts + 0.5 * h, z + 0.5 * h * k1, rates)
            k3 = self.rhs(ts + 0.5 * h, z + 0.5 * h * k2, rates)
            k4 = self.rhs(ts + h, z + h * k3, rates, left=True)  # the step's own end
            z = z + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(z)):
            raise FloatingPointError(f"wing state became non-finite at t = {t + dt:.6g} s")
        return z

    def outputs(self, t: float, z: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """Output coordinates ``[eta, s1..s4, px, py]`` (B, coords) of a batch at time t (the
        load scalars with the step that ended at t)."""
        s, _ = trajectory_scalars(self.kin, t, z[:, :3], rates, left=True)
        eta, parts = z[:, 3 : 3 + self.m], [z[:, 3 : 3 + self.m], s[:, :4]]
        etad = z[:, 3 + self.m :]
        if self.deflection:
            parts += [*deflection_loads(s, eta, etad)]
        if self.so is not None:  # group 2's stress coefficients need the acceleration
            acc = self._linear_acceleration(s, eta, etad)
            parts.append(self._second_order(acc, t, z, s, True)[1])
        return np.concatenate(parts, axis=1)

    def run(self, z, k_start: int, k_stop: int, sim: SimulationParams, noise=None, rates=None):
        """Step ``z`` from output index ``k_start`` to ``k_stop``.

        ``noise`` is a callable returning increments dW (B, 2) per step, or None; ``rates``
        the noise rates of the step that ended at ``k_start`` (zero if None).

        Returns
        -------
        z : (B, size) ndarray
            The state at ``k_stop``.
        q : (B, k_stop - k_start + 1, coords) ndarray
            Output coordinates at every output time, the start included.
        rates : (B, 2) ndarray
            The noise rates of the last step.
        """
        rates = np.zeros((z.shape[0], 2)) if rates is None else rates
        q = np.empty((z.shape[0], k_stop - k_start + 1, self.coords))
        q[:, 0] = self.outputs(k_start * sim.dt, z, rates)
        for j, k in enumerate(range(k_start, k_stop)):
            if j and j % 50 == 0:
                log.info(
                    "batch of %d: t = %.4f s (%d of %d steps)",
                    z.shape[0],
                    k * sim.dt,
                    j,
                    k_stop - k_start,
                )
            rates = np.zeros((z.shape[0], 2)) if noise is None else noise() / sim.dt
            z = self.advance(z, k * sim.dt, sim.dt, sim.substeps, rates)
            q[:, j + 1] = self.outputs((k + 1) * sim.dt, z, rates)
        return z, q, rates


def perturbation_offsets(eps: float) -> np.ndarray:
    """Offsets (4, 2) of (phidot, omega) of the Gramian's simulations: +eps, -eps on phidot,
    then on omega (rad/s)."""
    return eps * np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])


def required_substeps(model: WingModel, sim: SimulationParams, peak: float) -> int:
    """RK4 steps per dt that keep ``omega_max h <= 2`` (stability limit 2.83) at peak tension
    (with second-order terms, their tension bounded by ``sum |zeta_l|_max |G_l|_2``)."""
    lam_g = max(0.0, float(np.linalg.eigvalsh(model.geometric[0]).max()))
    extra = 0.0  # the second-order tension at its largest along the snapshots
    if (so := model.second_order) is not None:
        spectral = [np.abs(np.linalg.eigvalsh(g)).max() for g in (*so.g1, *so.g2)]
        extra = float(np.dot(so.zeta_max, spectral))
    omega_max = np.sqrt(float(np.max(model.omega0**2)) + peak * lam_g + extra)
    return max(sim.substeps, int(np.ceil(omega_max * sim.dt / 2.0)))
