"""Geometrically exact (Reissner) planar beam: the nonlinear reference of the wing's bending.

The wing's spanwise strip as a shear-deformable beam in the flapping frame: arc length s in
[0, L] from the clamped root (s = -x of the plate), axial displacement u, transverse
deflection w (along z) and section rotation theta, with the exact strain measures

    eps   = (1 + u') cos theta + w' sin theta - 1       (axial)
    gamma = w' cos theta - (1 + u') sin theta           (shear)
    kappa = theta'                                      (curvature)

and the energy ``(EA eps^2 + GA gamma^2 + EI kappa^2) / 2`` per unit length; the top
surface (z = +h/2 at theta = 0) stretches by ``eps - (h/2) kappa``, the plate's
``u_x,x - (h/2) w_,xx`` in linear theory. Linear elements with one-point (mid-point)
integration (no shear locking), lumped masses (rho A; rho I for theta) at the nodes, the
nodes graded towards the root (spacing ``L (i / n)^1.5``).

Loads: the inertial force of every node at its deformed position and velocity,
``-m (Omega' x r + Omega x (Omega x r) + 2 Omega x r')`` (:func:`.kinematics.acceleration`;
flapping only, Omega = phidot e_y: the body rotation, 0.02 rad/s nominally, is left out),
and the plate's mass-proportional damping ``alpha m w'`` on the deflection. Time stepping:
BDF2 (L-stable: the axial and shear modes are stiff and follow quasi-statically) with
Newton's method on the exact tangent.

``drive`` scales the transverse inertial load of the undeformed beam (``rho A phi'' s``,
the load that bends the wing) and nothing else: the response is ``eps_0 + drive eps_1 +
drive^2 eps_2 + ...``, and linear theory (the plate model's: the centrifugal tension of the
undeformed beam stiffening the bending, the first-order in-plane loads, no geometric
nonlinearity) is ``eps_0 + eps_1``, obtained from runs at ``drive = +-delta``
(:func:`linear_response`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sl

from .kinematics import Kinematics, acceleration, frame_rates

#: Newton's method stops when the update is below NEWTON_TOL of ``|q|`` plus NEWTON_FLOOR (m or
#: rad): round-off of the residual, whose stiff shear terms are ~1e6 times the bending
#: ones, limits the update to about 1e-13 of ``|q|``.
NEWTON_TOL, NEWTON_FLOOR = 1e-11, 1e-16

__all__ = [
    "Beam",
    "BeamParams",
    "beam_from_plate",
    "elastica_tip",
    "inertial_coefficients",
    "linear_response",
    "nominal_response",
    "tip_load",
]


@dataclass(frozen=True)
class BeamParams:
    """Section properties along the span (SI units).

    Attributes
    ----------
    length : float
        L (m).
    EA, GA, EI : callables
        Axial (N), shear (N) and bending (N m^2) stiffness at arc lengths s (m).
    rho_a, rho_i : float
        Mass (kg/m) and rotary inertia (kg m) per unit length.
    thickness : float
        h (m), for the top-surface strain.
    alpha : float
        Mass-proportional damping of the deflection (1/s).
    elements : int
        Number of elements.
    deflection_in_plane : bool
        Keep the span-wise inertial loads of the deflection (Euler ``phi'' w``, Coriolis
        ``2 phidot w'``; True, the physics); False drops them, to measure how much of the
        nonlinearity is their modulation of the tension.
    """

    length: float
    EA: object
    GA: object
    EI: object
    rho_a: float
    rho_i: float
    thickness: float
    alpha: float = 0.0
    elements: int = 200
    deflection_in_plane: bool = True

    def __post_init__(self):
        if self.elements < 2 or not self.length > 0:
            raise ValueError("need a positive length and at least 2 elements")


def inertial_coefficients(phidot: float, phiddot: float, alpha: float = 0.0):
    """Inertial loads per unit mass of a point of the strip in the flapping frame, linear in
    its position (X, Z) and velocity: ``A`` (2, 2) (1/s^2) and ``C`` (2, 2) (1/s) with
    ``F = A (X, Z) + C (X', Z')``, from ``-(Omega' x r + Omega x (Omega x r) + 2 Omega x
    r')`` for Omega = phidot e_y (rad/s, phiddot rad/s^2); ``C`` includes the damping
    ``-alpha Z'`` (alpha 1/s) of the deflection. X runs along the span from the root
    (x = -X)."""
    Om, dOm = frame_rates(0.0, phidot, 0.0, phiddot, 0.0)
    ex, ez = np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])

    def per_unit(vec):  # -(Omega' x r + Omega x Omega x r) in (X, Z) for r = vec
        a = acceleration(vec, Om, dOm)
        return np.array([a[0], -a[2]])  # X = -x: the x force -a_x is -F_X

    def coriolis(vec):
        a = 2 * np.cross(Om, vec)
        return np.array([a[0], -a[2]])  # -(2 Omega x v) in (X, Z)

    A = np.column_stack([per_unit(ex), per_unit(ez)])
    C = np.column_stack([coriolis(ex), coriolis(ez)])
    C[1, 1] -= alpha
    return A, C


class Beam:
    """Residual, tangent and time stepping of a :class:`BeamParams` beam.

    DOFs: (u, w, theta) per node, node-major; node 0 (s = 0) is clamped and not a DOF.
    """

    def __init__(self, p: BeamParams):
        self.p = p
        n = p.elements
        self.s = p.length * (np.arange(n + 1) / n) ** 1.5
        self.le = np.diff(self.s)  # element lengths
        mid = 0.5 * (self.s[1:] + self.s[:-1])
        self.mid = mid
        self.EA, self.GA, self.EI = (
            np.broadcast_to(f(mid), mid.shape) for f in (p.EA, p.GA, p.EI)
        )
        lumped = np.zeros(n + 1)
        np.add.at(lumped, np.arange(n), self.le / 2)
        np.add.at(lumped, np.arange(1, n + 1), self.le / 2)
        self.lumped = lumped[1:]  # (n,) length per free node
        self.mass = np.repeat(self.lumped, 3) * np.tile([p.rho_a, p.rho_a, p.rho_i], n)
        self.ndof = 3 * n

    def _full(self, q: np.ndarray) -> np.ndarray:
        """Nodal (u, w, theta) of all nodes (n + 1, 3), the clamped root included."""
        return np.vstack([np.zeros(3), q.reshape(-1, 3)])

    def _measures(self, Q: np.ndarray):
        """cos, sin of the mid-point rotation and eps, gamma, kappa per element."""
        du, dw = np.diff(Q[:, 0]) / self.le, np.diff(Q[:, 1]) / self.le
        th = 0.5 * (Q[1:, 2] + Q[:-1, 2])
        c, s = np.cos(th), np.sin(th)
        eps = (1 + du) * c + dw * s - 1
        gam = dw * c - (1 + du) * s
        return c, s, eps, gam, np.diff(Q[:, 2]) / self.le

    def strains(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """eps, gamma, kappa at the element mid-points."""
        return self._measures(self._full(q))[2:]

    def top_strain(self, q: np.ndarray) -> np.ndarray:
        """Top-surface strain ``eps - (h/2) kappa`` at the element mid-points."""
        eps, _, kap = self.strains(q)
        return eps - 0.5 * self.p.thickness * kap

    def internal(self, q: np.ndarray, tangent: bool = True):
        """Internal forces (ndof,) and, with ``tangent``, the banded tangent (ab form, 5
        sub- and super-diagonals) of the elastic energy."""
        Q = self._full(q)
        le = self.le
        c, s, eps, gam, kap = self._measures(Q)
        N, V, M = self.EA * eps, self.GA * gam, self.EI * kap
        z = np.zeros_like(le)
        # derivatives of eps, gamma, kappa with respect to (u_a, w_a, th_a, u_b, w_b, th_b)
        Be = np.stack([-c / le, -s / le, gam / 2, c / le, s / le, gam / 2], axis=1)
        Bg = np.stack([s / le, -c / le, -(1 + eps) / 2, -s / le, c / le, -(1 + eps) / 2], axis=1)
        Bk = np.stack([z, z, -1 / le, z, z, 1 / le], axis=1)
        fe = le[:, None] * (N[:, None] * Be + V[:, None] * Bg + M[:, None] * Bk)
        f = np.zeros(Q.size)
        idx = 3 * np.arange(le.size)[:, None] + np.arange(6)
        np.add.at(f, idx, fe)
        if not tangent:
            return f[3:]
        # second derivatives of eps and gamma in (u', w', theta_m), mapped to the DOFs
        T = np.zeros((le.size, 3, 6))
        T[:, 0, 0], T[:, 0, 3] = -1 / le, 1 / le
        T[:, 1, 1], T[:, 1, 4] = -1 / le, 1 / le
        T[:, 2, 2] = T[:, 2, 5] = 0.5
        He = np.zeros((le.size, 3, 3))
        He[:, 0, 2] = He[:, 2, 0] = -s
        He[:, 1, 2] = He[:, 2, 1] = c
        He[:, 2, 2] = -(1 + eps)
        Hg = np.zeros((le.size, 3, 3))
        Hg[:, 0, 2] = Hg[:, 2, 0] = -c
        Hg[:, 1, 2] = Hg[:, 2, 1] = -s
        Hg[:, 2, 2] = -gam
        geo = np.einsum("eia,eij,ejb->eab", T, N[:, None, None] * He + V[:, None, None] * Hg, T)
        Ke = le[:, None, None] * (
            self.EA[:, None, None] * Be[:, :, None] * Be[:, None, :]
            + self.GA[:, None, None] * Bg[:, :, None] * Bg[:, None, :]
            + self.EI[:, None, None] * Bk[:, :, None] * Bk[:, None, :]
            + geo
        )
        ab = np.zeros((11, Q.size))
        rows, cols = idx[:, :, None], idx[:, None, :]
        np.add.at(ab, (5 + rows - cols, np.broadcast_to(cols, Ke.shape)), Ke)
        return f[3:], ab[:, 3:]

    def inertial(self, q, v, phidot: float, phiddot: float, drive: float = 1.0):
        """Inertial and damping forces (ndof,) at the deformed positions and velocities, and
        their Jacobians A, C (2, 2) per unit mass with respect to each node's (u, w) and
        (u', w'): ``F = m (F0 + A (q - q0) + C v)``, with F0 the load on the undeformed beam
        (its transverse part times ``drive``); theta carries none."""
        A, C = inertial_coefficients(phidot, phiddot, self.p.alpha)
        if not self.p.deflection_in_plane:
            A[0, 1] = C[0, 1] = 0.0
        Qn, Vn = q.reshape(-1, 3), v.reshape(-1, 3)
        X0 = np.column_stack([self.s[1:], np.zeros(self.s.size - 1)])
        F0 = X0 @ A.T  # the load on the undeformed beam
        F0[:, 1] *= drive
        F = F0 + Qn[:, :2] @ A.T + Vn[:, :2] @ C.T
        out = np.zeros_like(Qn)
        out[:, :2] = self.p.rho_a * self.lumped[:, None] * F
        return out.ravel(), A, C

    def _jacobian_band(self, ab, A, C, ca: float, cv: float):
        """Add ``ca M - m (A + cv C)`` on the (u, w) blocks of each node to the band."""
        ab = ab.copy()
        ab[5] += ca * self.mass
        m = self.p.rho_a * self.lumped
        J = A + cv * C
        for i in range(2):
            for j in range(2):
                # entry (3k + i, 3k + j): band row 5 + i - j, column 3k + j
                ab[5 + i - j, j::3] -= m * J[i, j]
        return ab

    def step(self, q, qs, vs, t: float, h: float, kin: Kinematics, drive: float, order: int):
        """One BDF step to t; ``qs``, ``vs``: the last (and for order 2 the one before)
        positions and velocities, newest first. Returns (q, v)."""
        if order == 1:
            aq, bq = 1.0 / h, -qs[0] / h  # v = (q - q0) / h
            av, bv = 1.0 / h, -vs[0] / h
        else:
            aq, bq = 1.5 / h, (-2.0 * qs[0] + 0.5 * qs[1]) / h
            av, bv = 1.5 / h, (-2.0 * vs[0] + 0.5 * vs[1]) / h
        phidot, _, phiddot, _ = kin.rates(t, left=True)
        phidot, phiddot = float(phidot), float(phiddot)
        for _ in range(30):
            v = aq * q + bq
            a = av * v + bv
            f, ab = self.internal(q)
            g, A, C = self.inertial(q, v, phidot, phiddot, drive)
            res = self.mass * a + f - g
            dq = sl.solve_banded((5, 5), self._jacobian_band(ab, A, C, av * aq, aq), -res)
            q = q + dq
            if np.linalg.norm(dq) <= NEWTON_TOL * np.linalg.norm(q) + NEWTON_FLOOR:
                return q, aq * q + bq
        raise RuntimeError(f"the beam's Newton iteration did not converge at t = {t:.6g} s")

    def run(self, kin: Kinematics, t_start: float, times, substeps: int, drive: float = 1.0):
        """Top-surface strain (len(times), elements) and the tip's (u, w, theta)
        (len(times), 3) (m, m, rad) from rest at ``t_start`` (before which nothing moves),
        sampled at ``times`` (s, increasing, a multiple of the step apart)."""
        times = np.asarray(times, dtype=float)
        dt = times[1] - times[0]
        h = dt / substeps
        q = np.zeros(self.ndof)
        qs, vs = [q, q], [q, q]
        out = np.empty((times.size, self.p.elements))
        tip = np.empty((times.size, 3))
        t, k, order = t_start, 0, 1
        steps = int(round((times[-1] - t_start) / h))
        for _ in range(steps):
            t += h
            q, v = self.step(qs[0], qs, vs, t, h, kin, drive, order)
            qs, vs, order = [q, qs[0]], [v, vs[0]], 2
            while k < times.size and abs(t - times[k]) < 1e-9 * dt:
                out[k], tip[k] = self.top_strain(q), q[-3:]
                k += 1
        if k < times.size:
            raise ValueError("times must lie on the step grid after t_start")
        return out, tip


def linear_response(beam: Beam, kin, t_start, times, substeps, delta: float = 0.02):
    """Linear theory's top-surface strain and tip motion (:meth:`Beam.run`): ``eps_0 +
    eps_1`` from runs at ``drive = +-delta``
    (central differences: the error is the cubic term times delta^2, and eps_0 carries the
    quartic term times delta^2; with delta = 0.02 and a nonlinearity of a few per cent,
    about 1e-5 of the strain)."""
    plus = beam.run(kin, t_start, times, substeps, delta)
    minus = beam.run(kin, t_start, times, substeps, -delta)
    return tuple(0.5 * (p + m) + (p - m) / (2 * delta) for p, m in zip(plus, minus, strict=True))


def nominal_response(beam: Beam, kin, t_start, times, substeps, delta: float = 0.02) -> dict:
    """Nonlinear (``drive = 1``) and linear top-surface strain (``nonlinear``, ``linear``)
    and tip motion (``tip_nonlinear``, ``tip_linear``) along the nominal motion."""
    nl, tip_nl = beam.run(kin, t_start, times, substeps, 1.0)
    lin, tip_lin = linear_response(beam, kin, t_start, times, substeps, delta)
    return {"nonlinear": nl, "linear": lin, "tip_nonlinear": tip_nl, "tip_linear": tip_lin}


def tip_load(beam: Beam, load: float, increments: int = 20) -> np.ndarray:
    """Static deflection under a dead transverse tip load (N, along z), by Newton's method
    over ``increments`` load steps. Returns the nodal (u, w, theta) (elements + 1, 3)."""
    q = np.zeros(beam.ndof)
    for P in load * np.arange(1, increments + 1) / increments:
        g = np.zeros(beam.ndof)
        g[-2] = P
        for _ in range(50):
            f, ab = beam.internal(q)
            dq = sl.solve_banded((5, 5), ab, g - f)
            q = q + dq
            if np.linalg.norm(dq) <= 1e-12 * np.linalg.norm(q):
                break
        else:
            raise RuntimeError(f"the static Newton iteration did not converge at P = {P:g} N")
    return beam._full(q)


def elastica_tip(alpha: float) -> dict:
    """Tip of an inextensible cantilever under a dead tip load normal to its undeformed axis
    (Bisshopp & Drucker 1945), load parameter ``alpha = P L^2 / EI``: the tip rotation
    theta0 solves ``sqrt(alpha) = K(k) - F(phi1, k)`` with ``k^2 = (1 + sin theta0) / 2`` and
    ``sin phi1 = 1 / (k sqrt 2)``; then ``w/L = 1 - 2 (E(k) - E(phi1, k)) / sqrt(alpha)`` and
    ``(L - x)/L = 1 - sqrt(2 sin theta0 / alpha)``."""
    from scipy.optimize import brentq
    from scipy.special import ellipe, ellipeinc, ellipk, ellipkinc

    def parts(theta0):
        m = (1 + np.sin(theta0)) / 2
        phi1 = np.arcsin(1 / np.sqrt(2 * m))
        return m, phi1

    def gap(theta0):
        m, phi1 = parts(theta0)
        return ellipk(m) - ellipkinc(phi1, m) - np.sqrt(alpha)

    theta0 = brentq(gap, 1e-9, np.pi / 2 - 1e-12, xtol=1e-15)
    m, phi1 = parts(theta0)
    return {
        "theta0": float(theta0),
        "deflection": float(1 - 2 * (ellipe(m) - ellipeinc(phi1, m)) / np.sqrt(alpha)),
        "shortening": float(1 - np.sqrt(2 * np.sin(theta0) / alpha)),
    }


def beam_from_plate(p, elements: int = 200) -> BeamParams:
    """The plate as a beam: per unit length the chord's E h c (axial), 5/6 G h c (shear)
    and the cylindrical bending stiffness ``E h^3 c / (12 (1 - nu^2))``, with E the chord
    mean of the plate's (graded) modulus (:func:`.fe.youngs_modulus_field`, 16-point Gauss
    rule); mass rho h c, rotary inertia rho c h^3 / 12, the plate's damping alpha."""
    from .fe import youngs_modulus_field

    y, wts = np.polynomial.legendre.leggauss(16)
    y = 0.5 * p.chord * y

    def E(s):
        s = np.atleast_1d(s)
        pts = np.stack(np.broadcast_arrays(-s[:, None], y[None, :]))
        return youngs_modulus_field(p, pts) @ wts / 2

    h, c, nu = p.thickness, p.chord, p.poisson
    return BeamParams(
        length=p.span,
        EA=lambda s: E(s) * h * c,
        GA=lambda s: 5 / 6 * E(s) / (2 * (1 + nu)) * h * c,
        EI=lambda s: E(s) * h**3 * c / (12 * (1 - nu**2)),
        rho_a=p.density * h * c,
        rho_i=p.density * c * h**3 / 12,
        thickness=h,
        alpha=p.alpha,
        elements=elements,
    )
