"""Second-order (moderate rotation) Euler--Bernoulli model of the wing's strip: which
nonlinear terms of the exact beam matter along the flapping motion.

The strip of :func:`.beam.beam_from_plate` as an Euler--Bernoulli beam in the flapping frame
(flapping only, Omega = phidot e_y), with arc length X from the clamped root, deflection w
and quasi-static axial equilibrium: the tension is

    N(X) = int_X^L F_X dX',   F_X = rho A (A_xx (X + u) + A_xz w + C_xz w' + C_xx u' - u'')

(A, C: the inertial coefficients of :meth:`.beam.Beam.inertial`), and the bending equation

    rho A w'' + (EI w'')'' - (N w_X)_X = rho A (drive A_zx X + A_zz w + C_zz w' + A_zx u + C_zx u')

with ``u = -1/2 int_0^X w_X^2`` the geometric shortening of an inextensible strip
(``'``: time derivatives; ``_X``: along the span). Linear theory (the plate model's:
:data:`TERMS` all off) keeps the tension of the undeformed strip ``N_0`` in the bending
and the first-order in-plane loads in the membrane output only. The terms:

- ``deflection_tension``: the tension of the first-order in-plane loads (Coriolis
  ``2 phidot w'``, Euler ``phi'' w``) stiffens the bending too;
- ``shortening_loads``: the loads of the shortened positions (transverse Euler and Coriolis
  of u; its centripetal tension);
- ``shortening_inertia``: the axial inertia ``-rho A u''`` of the shortening in the tension
  (the "inertia nonlinearity" of cantilevers).

Output: the top-surface strain ``N / EA - (h/2) w_XX``. Hermite cubic elements graded
towards the root (spacing ``L (i / n)^1.5``), consistent masses, four Gauss points per
element (the integrals along the span: the trapezoidal rule on them), BDF2 with Newton's
method on the exact Jacobian. Compared with the exact beam in :mod:`.nonlinearity`.
"""

from __future__ import annotations

import numpy as np

from .beam import BeamParams, inertial_coefficients
from .kinematics import Kinematics

__all__ = ["TERMS", "SecondOrderBeam"]

#: The second-order terms, in the order the study adds them.
TERMS = ("deflection_tension", "shortening_loads", "shortening_inertia")


def _hermite(xi: np.ndarray, le: float):
    """Cubic Hermite shape functions (w_a, w_a', w_b, w_b') and their first and second
    derivatives along the element at local coordinates xi in [-1, 1] (element length le)."""
    N = np.array(
        [
            (1 - xi) ** 2 * (2 + xi) / 4,
            le / 8 * (1 - xi) ** 2 * (1 + xi),
            (1 + xi) ** 2 * (2 - xi) / 4,
            le / 8 * (1 + xi) ** 2 * (xi - 1),
        ]
    )
    dN = np.array(
        [
            -3 / 4 * (1 - xi**2),
            le / 8 * ((1 - xi) ** 2 - 2 * (1 - xi**2)),
            3 / 4 * (1 - xi**2),
            le / 8 * ((1 + xi) ** 2 + 2 * (xi**2 - 1)),
        ]
    ) * (2 / le)
    d2N = (
        np.array([6 * xi / 4, le / 8 * (6 * xi - 2), -6 * xi / 4, le / 8 * (6 * xi + 2)])
        * (2 / le) ** 2
    )
    return N, dN, d2N


class SecondOrderBeam:
    """The model of the module docstring for a :class:`.beam.BeamParams` strip.

    Parameters
    ----------
    params : BeamParams
        Section properties; ``params.elements`` is the number of Hermite elements.
    terms : iterable of str
        A subset of :data:`TERMS`; empty is linear theory.
    """

    def __init__(self, params: BeamParams, terms=()):
        terms = frozenset(terms)
        if unknown := terms - set(TERMS):
            raise ValueError(f"unknown terms {sorted(unknown)}; choose from {TERMS}")
        self.p, self.terms = params, terms
        n, L = params.elements, params.length
        self.nodes = L * (np.arange(n + 1) / n) ** 1.5
        le = np.diff(self.nodes)
        gp, gw = np.polynomial.legendre.leggauss(4)
        nd = 2 * (n + 1)
        rows = []
        for e in range(n):
            N, dN, d2N = _hermite(gp, le[e])
            rows.append((2 * e, self.nodes[e] + (1 + gp) * le[e] / 2, gw * le[e] / 2, N, dN, d2N))
        G = 4 * n
        self.X = np.concatenate([r[1] for r in rows])  # Gauss points, increasing
        self.wg = np.concatenate([r[2] for r in rows])
        B, D, D2 = (np.zeros((G, nd)) for _ in range(3))
        for e, (first, _, _, N, dN, d2N) in enumerate(rows):
            sl = slice(4 * e, 4 * e + 4)
            B[sl, first : first + 4], D[sl, first : first + 4] = N.T, dN.T
            D2[sl, first : first + 4] = d2N.T
        self.B, self.D, self.D2 = B[:, 2:], D[:, 2:], D2[:, 2:]  # root clamped (w = w' = 0)
        EI = np.broadcast_to(params.EI(self.X), self.X.shape)
        self.EA = np.broadcast_to(params.EA(self.X), self.X.shape)
        self.M = params.rho_a * (self.B.T * self.wg) @ self.B
        self.K = (self.D2.T * (self.wg * EI)) @ self.D2
        self.ndof = nd - 2
        self._dx = np.diff(np.concatenate([[0.0], self.X]))

    def cumulative(self, f: np.ndarray) -> np.ndarray:
        """``int_0^X f`` at the Gauss points for values f (G, ...) there (trapezoidal rule,
        f constant between the root and the first point)."""
        inc = np.empty_like(f)
        inc[0] = self._dx[0] * f[0]
        inc[1:] = 0.5 * (f[1:] + f[:-1]) * self._dx[1:].reshape(-1, *(1,) * (f.ndim - 1))
        return np.cumsum(inc, axis=0)

    def tail(self, f: np.ndarray) -> np.ndarray:
        """``int_X^L f`` at the Gauss points (f constant beyond the last point)."""
        c = self.cumulative(f)
        return c[-1] + (self.p.length - self.X[-1]) * f[-1] - c

    def _forces(self, q, v, a, A, C, drive: float, jacobian: bool, aq: float, av: float):
        """Residual of the bending equation without ``M a`` (and its Jacobian with respect
        to q, with v = aq q + ..., a = av v + ...) plus the output tension (G,)."""
        ra, t = self.p.rho_a, self.terms
        short_loads, short_inertia = "shortening_loads" in t, "shortening_inertia" in t
        short = short_loads or short_inertia
        B, D = self.B, self.D
        wv, vv, dw, dv, da = B @ q, B @ v, D @ q, D @ v, D @ a
        N0 = self.tail(ra * A[0, 0] * self.X)
        Nw = self.tail(ra * (A[0, 1] * wv + C[0, 1] * vv))
        FXu = np.zeros_like(self.X)
        FZu = np.zeros_like(self.X)
        if short:  # the shortening u and its rates u', u''
            u, ud, udd = -self.cumulative(np.stack([0.5 * dw**2, dw * dv, dw * da + dv**2], 1)).T
        if short_loads:
            FXu += ra * (A[0, 0] * u + C[0, 0] * ud)
            FZu += ra * (A[1, 0] * u + C[1, 0] * ud)
        if short_inertia:
            FXu -= ra * udd
        Nu = self.tail(FXu)
        N_out = N0 + Nw + Nu
        N_stiff = N0 + Nu + (Nw if "deflection_tension" in t else 0.0)
        f = self.K @ q + D.T @ (self.wg * N_stiff * dw) - self.M @ (A[1, 1] * q + C[1, 1] * v)
        f -= drive * ra * A[1, 0] * (B.T @ (self.wg * self.X)) + B.T @ (self.wg * FZu)
        if not jacobian:
            return f, N_out
        J = self.K + (D.T * (self.wg * N_stiff)) @ D - self.M * (A[1, 1] + aq * C[1, 1])
        dN = np.zeros_like(D)
        if "deflection_tension" in t:
            dN += self.tail(ra * (A[0, 1] + aq * C[0, 1]) * B)
        if short:
            parts = [dw[:, None] * D, (dv + aq * dw)[:, None] * D]
            if short_inertia:
                parts.append((da + av * aq * dw + 2 * aq * dv)[:, None] * D)
            du, dud, *dudd = np.split(-self.cumulative(np.hstack(parts)), len(parts), axis=1)
            dFX, dFZ = np.zeros_like(D), np.zeros_like(D)
            if short_loads:
                dFX += ra * (A[0, 0] * du + C[0, 0] * dud)
                dFZ += ra * (A[1, 0] * du + C[1, 0] * dud)
            if short_inertia:
                dFX -= ra * dudd[0]
            dN += self.tail(dFX)
            J -= (B.T * self.wg) @ dFZ
        J += (D.T * (self.wg * dw)) @ dN
        return f, N_out, J

    def sampler(self, s: np.ndarray):
        """Operators of the top-surface strain at arc lengths s (m): the curvature matrix
        (len(s), ndof) and the tension interpolation weights (len(s), G)."""
        s = np.asarray(s, dtype=float)
        e = np.clip(np.searchsorted(self.nodes, s, side="right") - 1, 0, self.p.elements - 1)
        S2 = np.zeros((s.size, self.ndof + 2))
        for i, (ei, si) in enumerate(zip(e, s, strict=True)):
            le = self.nodes[ei + 1] - self.nodes[ei]
            xi = 2 * (si - self.nodes[ei]) / le - 1
            S2[i, 2 * ei : 2 * ei + 4] = _hermite(np.array([xi]), le)[2][:, 0]
        W = np.zeros((s.size, self.X.size))
        j = np.clip(np.searchsorted(self.X, s) - 1, 0, self.X.size - 2)
        frac = np.clip((s - self.X[j]) / (self.X[j + 1] - self.X[j]), 0.0, 1.0)
        W[np.arange(s.size), j] = 1 - frac
        W[np.arange(s.size), j + 1] = frac
        return S2[:, 2:], W

    def run(self, kin: Kinematics, t_start: float, times, substeps: int, s, drive: float = 1.0):
        """Top-surface strain (len(times), len(s)) at arc lengths s (m) and the tip
        deflection (len(times),) (m), from rest at ``t_start``, sampled at ``times`` (s, a
        multiple of the step apart), as :meth:`.beam.Beam.run`."""
        times = np.asarray(times, dtype=float)
        dt = times[1] - times[0]
        h = dt / substeps
        S2, W = self.sampler(s)
        EA_s = W @ self.EA
        q = np.zeros(self.ndof)
        qs, vs = [q, q], [q, q]
        out, tip = np.empty((times.size, S2.shape[0])), np.empty(times.size)
        t, k, order = t_start, 0, 1
        for _ in range(int(round((times[-1] - t_start) / h))):
            t += h
            if order == 1:
                aq, bq, av, bv = 1 / h, -qs[0] / h, 1 / h, -vs[0] / h
            else:
                aq, bq = 1.5 / h, (-2 * qs[0] + 0.5 * qs[1]) / h
                av, bv = 1.5 / h, (-2 * vs[0] + 0.5 * vs[1]) / h
            phidot, _, phiddot, _ = kin.rates(t, left=True)
            A, C = inertial_coefficients(float(phidot), float(phiddot), self.p.alpha)
            q = qs[0].copy()
            for _ in range(30):
                v = aq * q + bq
                a = av * v + bv
                f, N, J = self._forces(q, v, a, A, C, drive, True, aq, av)
                dq = np.linalg.solve(av * aq * self.M + J, -(self.M @ a + f))
                q = q + dq
                if np.linalg.norm(dq) <= 1e-11 * np.linalg.norm(q) + 1e-18:
                    break
            else:
                raise RuntimeError(f"the second-order beam did not converge at t = {t:.6g} s")
            v = aq * q + bq
            qs, vs, order = [q, qs[0]], [v, vs[0]], 2
            while k < times.size and abs(t - times[k]) < 1e-9 * dt:
                _, N = self._forces(q, v, av * v + bv, A, C, drive, False, aq, av)
                out[k] = W @ N / EA_s - 0.5 * self.p.thickness * (S2 @ q)
                tip[k] = q[-2]
                k += 1
        if k < times.size:
            raise ValueError("times must lie on the step grid after t_start")
        return out, tip
