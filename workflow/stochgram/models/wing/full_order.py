"""Full-order reference of the wing: every FE DOF, implicit BDF2 time stepping.

The same equations as the reduced model (:mod:`.simulate`) without the Ritz reduction::

    M w'' + C w' + (K + sum_i s_i(t) K_G^(i) - s5(t) M) w = cx(t) Fx + cy(t) Fy

and the same output (with first-order loads, the membrane strain of the in-plane loads
``rho h (k1 w' + k2 w, k3 w' + k4 w)`` solved on the full FE membrane at every output
time), on all free DOFs of the FE plate, integrated by the second-order backward differentiation
formula (BDF2, L-stable) on the first-order form (w, v = w') with ``substeps`` steps per
output interval. Why not Newmark's average acceleration (the trapezoidal rule): the
membrane tension makes the plate stiff (Ritz frequencies up to ~3e4 rad/s, omega h >> 1),
its stiff components follow the loads quasi-statically, and the trapezoidal rule does not
damp their errors: measured on the test mesh, its stimulus converged at first order in h
(1.1e-3 at dt/8, 3.4e-3 at dt/4), BDF2 at second order. The rigid states (dphidot, domega,
phi) and the noise increments are the reduced model's (same streams, same piecewise-linear
noise), so both see the same load scalars up to the integration error of phi.

Linear solves: the effective stiffness
``K_eff = (1/b^2 + alpha/b - s5) M + (1 + beta/b) K + sum_i s_i K_G^(i)`` (b = 2h/3)
changes every step (the tension follows phidot^2) and
differs between trajectories. Each step factorises it once, as a banded Cholesky factor of
the symmetrically scaled matrix (nodes ordered along the chord, so the band is about
4 (n_y + 2) wide), for the mean load scalars of the batch, and solves every trajectory's own
system by conjugate gradients preconditioned with that factor; the trajectories differ by
the noise and the perturbations only (relative changes of order 1e-3), so a few
iterations reach the tolerance. CG starts from w extrapolated along the BDF2 history,
``w + h (3 v - v_prev) / 2``: on the workflow's check (13 trajectories, 8 substeps) 6471
iterations in all against 9794 from ``w`` itself, the same stimuli to 1.4e-8 of their
maximum and Gramians to 6.6e-6 (the solver's tolerance, far below the reduced model's
differences of order 1e-3; ``python benchmarks/full_order_guess.py``).
"""

from __future__ import annotations

import logging
import time as _time

import numpy as np
import scipy.linalg as sl
import scipy.sparse as sp

from ...noise_sources import NoiseSource, diffusion_factor, noise_streams
from . import encoder
from .fe import (
    bending_strain_operator,
    build_plate,
    geometric_stiffness,
    transverse_loads,
)
from .kinematics import SCALARS, Kinematics, trajectory_scalars
from .membrane import DeflectionMembrane, Membrane, membrane_fields
from .setup import WingSetup
from .simulate import NominalRun, node_gramians

__all__ = ["FullOrderWing", "full_order_ensemble"]
log = logging.getLogger(__name__)

REFACTOR_AFTER = 6  # CG iterations of a solve above which the preconditioner is refactored


def _band(A: sp.spmatrix, u: int) -> np.ndarray:
    """Upper banded storage ``ab[u + i - j, j] = A[i, j]`` (i <= j) of a symmetric matrix."""
    A = A.tocoo()
    keep = A.row <= A.col
    ab = np.zeros((u + 1, A.shape[0]))
    ab[u + A.row[keep] - A.col[keep], A.col[keep]] = A.data[keep]
    return ab


class FullOrderWing:
    """BDF2 integrator of the full FE wing, batched over trajectories.

    Parameters
    ----------
    setup : WingSetup
        Plate, kinematics and strain output (the reduction basis is not used).
    substeps : int
        BDF2 steps per output interval ``dt``.
    rtol : float
        Convergence of the per-trajectory solves: the preconditioned residual (an estimate
        of the error of w) relative to ``|w|``.
    extrapolate : bool
        CG's first guess: w extrapolated along the BDF2 history (default), or the last
        step's w (as 0.3.4; ``python benchmarks/full_order_guess.py`` compares them).
    """

    def __init__(
        self,
        setup: WingSetup,
        substeps: int = 4,
        rtol: float = 1e-12,
        extrapolate: bool = True,
    ):
        self.kin: Kinematics = setup.kinematics
        self.substeps, self.rtol = int(substeps), float(rtol)
        self.extrapolate = bool(extrapolate)
        fe = build_plate(setup.plate)
        membrane = Membrane(fe)
        resultants, self.membrane_strain = membrane_fields(fe, membrane=membrane)
        if setup.strain == "bending":
            self.membrane_strain = np.zeros_like(self.membrane_strain)
        deflection = setup.loads == "first_order" and setup.strain == "total"
        # order the free DOFs by node position along the span, then the chord
        nd = fe.basis.nodal_dofs
        node = np.empty(fe.basis.N, dtype=int)
        node[nd.ravel()] = np.tile(np.arange(nd.shape[1]), nd.shape[0])
        px, py = np.round(fe.mesh.p[:, node[fe.free]], 12)
        order = np.lexsort((np.arange(fe.free.size), py, px))
        dofs = fe.free[order]

        def sub(A):
            return A[dofs][:, dofs].tocsr()

        K, M = sub(fe.K), sub(fe.M)
        KG = [sub(geometric_stiffness(fe, N)) for N in resultants.values()]
        # symmetric diagonal scaling: the BFS DOFs (w, w_x, w_y, w_xy) differ by powers of
        # the element size
        d = 1.0 / np.sqrt(M.diagonal())
        D = sp.diags(d)
        self.K, self.M = D @ K @ D, D @ M @ D
        self.KG = [D @ A @ D for A in KG]
        self.F = np.column_stack([d * f[dofs] for f in transverse_loads(fe)])  # (n, 2)
        self.strain_op = bending_strain_operator(fe)[:, dofs] @ D  # acts on scaled DOFs
        self.deflection = (
            DeflectionMembrane(fe, membrane).in_dofs(order, d) if deflection else None
        )
        self.alpha, self.beta = setup.plate.alpha, setup.plate.beta
        coo = (abs(self.K) + abs(self.M) + sum(abs(A) for A in self.KG)).tocoo()
        self.u = int(np.max(coo.col - coo.row))
        self._bands = [_band(A, self.u) for A in (self.M, self.K, *self.KG)]
        self._mass = sl.cholesky_banded(self._bands[0], lower=False, check_finite=False)
        self.n = K.shape[0]
        self._stack = sp.vstack([self.M, self.K, *self.KG]).tocsr()  # (6 n, n)
        self.iterations = []  # per step: the largest CG iteration count of the batch
        self._factor, self.factorisations = None, 0

    def _coefficients(self, s: np.ndarray, h: float) -> np.ndarray:
        """Weights (B, 6) of (M, K, KG1..KG4) in the BDF2 K_eff for load scalars s (B, 7)."""
        b = 2.0 * h / 3.0
        cM = 1.0 / b**2 + self.alpha / b - s[:, 4]
        cK = np.full(s.shape[0], 1.0 + self.beta / b)
        return np.column_stack([cM, cK, s[:, :4]])

    def _apply(self, c: np.ndarray, X: np.ndarray) -> np.ndarray:
        """``K_eff,b x_b`` for every column b of X (n, B), weights c (B, 6)."""
        AX = (self._stack @ X).reshape(len(self.KG) + 2, self.n, -1)  # one sparse product
        return np.einsum("anb,ba->nb", AX, c)

    def _preconditioner(self, c: np.ndarray):
        """Banded Cholesky factor of the batch-mean K_eff, refactored only when the last
        solve needed more than ``REFACTOR_AFTER`` CG iterations (K_eff changes slowly: the
        tension follows the flapping, and the mass term dominates at small steps)."""
        if self._factor is None or (self.iterations and self.iterations[-1] > REFACTOR_AFTER):
            cm = c.mean(axis=0)
            ab = sum(w * band for w, band in zip(cm, self._bands, strict=True))
            self._factor = sl.cholesky_banded(ab, lower=False, check_finite=False)
            self.factorisations += 1
        return self._factor

    def _solve(self, c: np.ndarray, B: np.ndarray, X0: np.ndarray) -> np.ndarray:
        """Solve every trajectory's K_eff x = b by CG, preconditioned by a mean K_eff."""
        factor = self._preconditioner(c)

        def prec(R):
            return sl.cho_solve_banded((factor, False), R, check_finite=False)

        X = X0 + prec(B - self._apply(c, X0))
        R = B - self._apply(c, X)
        Z = prec(R)
        P, rz = Z.copy(), np.einsum("ij,ij->j", R, Z)
        for it in range(1, 50):
            if np.all(np.linalg.norm(Z, axis=0) <= self.rtol * np.linalg.norm(X, axis=0)):
                self.iterations.append(it)
                return X
            AP = self._apply(c, P)
            step = rz / np.einsum("ij,ij->j", P, AP)
            X += P * step
            R -= AP * step
            Z = prec(R)
            rz_new = np.einsum("ij,ij->j", R, Z)
            P = Z + P * (rz_new / rz)
            rz = rz_new
        raise RuntimeError("the full-order solve did not converge in 50 CG iterations")

    def _rigid_rhs(self, t: float, rigid: np.ndarray, rates: np.ndarray) -> np.ndarray:
        phidot = self.kin.rates(t)[0] + rigid[:, 0]  # phidot is continuous
        return np.column_stack([rates[:, 0], rates[:, 1], phidot])

    def outputs(self, t: float, state: dict, rates: np.ndarray) -> np.ndarray:
        """Top-surface strain (B, nodes) of the batch at time t."""
        s, _ = trajectory_scalars(self.kin, t, state["rigid"], rates, left=True)
        out = (self.strain_op @ state["w"]).T + s[:, :4] @ self.membrane_strain.T
        if self.deflection is not None:
            w, v = state["w"], state["v"]
            out += self.deflection.strain(s[:, 7] * v + s[:, 8] * w, s[:, 9] * v + s[:, 10] * w).T
        return out

    def run(self, state: dict, k_start: int, k_stop: int, dt: float, noise=None, rates=None):
        """Step the batch ``state`` from output index ``k_start`` to ``k_stop``.

        ``state`` holds ``rigid`` (B, 3), ``w``, ``v`` (n, B) at the current and the
        previous step (``w_prev``, ``v_prev``: the BDF2 history) and ``s`` (B, 7), the load
        scalars the last step ended with. ``noise`` and ``rates`` as in
        :meth:`.simulate.ReducedWing.run`. Returns (state, strain (B, T, nodes), rates).
        """
        B = state["rigid"].shape[0]
        rates = np.zeros((B, 2)) if rates is None else rates
        strain = np.empty((B, k_stop - k_start + 1, self.strain_op.shape[0]))
        strain[:, 0] = self.outputs(k_start * dt, state, rates)
        h = dt / self.substeps
        b = 2.0 * h / 3.0
        rigid, w, v, w_prev, v_prev, s = (
            state[k].copy() for k in ("rigid", "w", "v", "w_prev", "v_prev", "s")
        )
        start = _time.perf_counter()
        for j, k in enumerate(range(k_start, k_stop)):
            rates = np.zeros((B, 2)) if noise is None else noise() / dt
            # the loads jump at t_k (new noise rates, a perturbation of the rates, the ends
            # of the ramp): move the BDF2 history onto the smooth continuation of the
            # solution after the jump
            s_new, _ = trajectory_scalars(self.kin, k * dt, rigid, rates)
            jump = s_new[:, :7] - s[:, :7]  # the loads on the dynamics (not k1..k4)
            if np.any(jump):
                df = self.F @ jump[:, 5:7].T + (self.M @ w) * jump[:, 4]
                for i, A in enumerate(self.KG):
                    df -= (A @ w) * jump[:, i]
                da = sl.cho_solve_banded((self._mass, False), df, check_finite=False)
                v_prev = v_prev - h * da
                w_prev = w_prev + 0.5 * h**2 * da
            for sub in range(self.substeps):
                t = k * dt + sub * h
                k1 = self._rigid_rhs(t, rigid, rates)
                k2 = self._rigid_rhs(t + h / 2, rigid + h / 2 * k1, rates)
                k4 = self._rigid_rhs(t + h, rigid + h * k2, rates)  # k3 = k2: rhs linear
                rigid = rigid + h / 6 * (k1 + 4 * k2 + k4)
                s, _ = trajectory_scalars(self.kin, t + h, rigid, rates, left=True)
                w_hat = (4.0 * w - w_prev) / 3.0
                v_hat = (4.0 * v - v_prev) / 3.0
                rhs = self.F @ s[:, 5:7].T
                rhs += self.M @ ((1.0 / b**2 + self.alpha / b) * w_hat + v_hat / b)
                if self.beta:
                    rhs += (self.beta / b) * (self.K @ w_hat)
                # CG's first guess: w extrapolated to second order along the BDF2
                # history (v and its last change)
                guess = w + h * (1.5 * v - 0.5 * v_prev) if self.extrapolate else w
                w_new = self._solve(self._coefficients(s, h), rhs, guess)
                w_prev, v_prev = w, v
                w, v = w_new, (w_new - w_hat) / b
            state = {"rigid": rigid, "w": w, "v": v, "w_prev": w_prev, "v_prev": v_prev, "s": s}
            strain[:, j + 1] = self.outputs((k + 1) * dt, state, rates)
            if (j + 1) % 40 == 0:
                log.info(
                    "full order, batch of %d: t = %.4f s, %.1f s",
                    B,
                    (k + 1) * dt,
                    _time.perf_counter() - start,
                )
        return state, strain, rates

    def rest(self, batch: int) -> dict:
        """The batch at rest (before the flapping starts)."""
        z = np.zeros((self.n, batch))
        return {
            "rigid": np.zeros((batch, 3)),
            "w": z,
            "v": z,
            "w_prev": z,
            "v_prev": z,
            "s": np.zeros((batch, len(SCALARS))),
        }


def full_order_ensemble(
    setup: WingSetup,
    nominal: NominalRun,
    *,
    builds: int,
    seed,
    substeps: int = 4,
    extrapolate: bool = True,
) -> dict:
    """Full-order stimuli and per-node Gramians of the nominal run, the noise-free build
    and builds 0 to ``builds - 1`` (noise from t0, the reduced model's noise streams);
    ``extrapolate`` as in :class:`FullOrderWing`.

    Returns
    -------
    dict
        ``xi_nominal`` (T, nodes), ``xi`` (1 + builds, 4, T, nodes) and ``W`` (1 + builds,
        nodes, 2, 2): index 0 is the noise-free build; ``iterations`` (CG iterations per
        step), ``runtime_s``.
    """
    sim, enc = setup.simulation, setup.encoder
    if sim.noise_start != "perturbation":
        raise ValueError("the full-order check supports noise_start = 'perturbation' only")
    start = _time.perf_counter()
    wing = FullOrderWing(setup, substeps=substeps, extrapolate=extrapolate)
    k_ramp, k0 = sim.index(setup.kinematics.ramp_start), sim.index(sim.t0)
    k1 = sim.index(sim.t0 + sim.t1)
    J = int(round(enc.N / sim.dt))
    # nothing moves before the ramp: start there at rest
    state, before, _ = wing.run(wing.rest(1), k_ramp, k0, sim.dt)
    before = before[:, -(J + 1) :]
    # the window: nominal, the 4 noise-free perturbed sims, 4 per noisy build
    B = 1 + 4 * (1 + builds)
    state = {k: np.repeat(v, B, axis=0 if k in ("rigid", "s") else 1) for k, v in state.items()}
    state["rigid"][1:, 0] += np.tile([sim.eps, -sim.eps, 0.0, 0.0], 1 + builds)
    state["rigid"][1:, 1] += np.tile([0.0, 0.0, sim.eps, -sim.eps], 1 + builds)
    factor = diffusion_factor(setup.Q, None, 2)
    src = NoiseSource(
        factor, (builds, 4), noise_streams(seed, builds), common=setup.noise == "common"
    )
    idx = np.arange(5, B)

    def noise():
        dW = np.zeros((B, 2))
        dW[idx] = np.broadcast_to(src(sim.dt), (builds, 4, 2)).reshape(-1, 2)
        return dW

    _, after, _ = wing.run(state, k0, k1, sim.dt, noise=noise)
    strain = np.concatenate([np.broadcast_to(before, (B, *before.shape[1:]))[:, :-1], after], 1)
    taps = encoder.sta_taps(sim.dt, enc.a, enc.b, enc.omega_sta, enc.N)
    xi = encoder.project(strain, taps, sim.dt, nominal.C_xi, axis=1)[:, J:]
    sims = xi[1:].reshape(1 + builds, 4, *xi.shape[1:])
    P = encoder.p_fire(sims, enc.c, enc.d)
    return {
        "xi_nominal": xi[0],
        "xi": sims,
        "W": node_gramians(P, sim.eps, sim.dt),
        "iterations": np.asarray(wing.iterations),
        "runtime_s": _time.perf_counter() - start,
    }


def _entry_rel_diff(W: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per Gramian: the largest entry difference relative to the reference's largest entry."""
    return np.abs(W - ref).max(axis=(-1, -2)) / np.abs(ref).max(axis=(-1, -2))


def compare_full_order(
    full: dict, W: np.ndarray, xi_nominal: np.ndarray, x: np.ndarray, root: float = 5e-3
) -> dict:
    """Differences of the reduced model's results from the full-order ones.

    Parameters
    ----------
    full : dict
        :func:`full_order_ensemble`.
    W : (1 + builds, nodes, 2, 2) ndarray
        The reduced model's per-node Gramians of the same builds (index 0 noise-free).
    xi_nominal : (T, nodes) ndarray
        The reduced model's nominal stimulus over the window.
    x : (nodes,) ndarray
        Spanwise node coordinates (m); ``root`` (m) delimits the root region ``|x| < root``.

    Returns
    -------
    dict
        ``stimulus_max_abs_diff`` (nominal xi, on the scale where its maximum is 1), and for
        the noisy builds (pooled over nodes and builds) ``gramian_rel_diff_median``,
        ``gramian_rel_diff_p95`` (per node: the largest entry difference of the 2 x 2
        Gramian relative to that node's largest entry), ``nu_rel_diff_median``,
        ``kappa_rel_diff_median`` and the same over the root region; the noise-free build's
        under ``deterministic``.
    """
    from ... import measures

    Wf = full["W"]
    if W.shape != Wf.shape:
        raise ValueError(f"reduced Gramians of shape {W.shape}, full-order {Wf.shape}")

    def stats(Wr, Wref, sel):
        rel = _entry_rel_diff(Wr, Wref)[..., sel]
        nu = measures.unobservability_index(Wr) / measures.unobservability_index(Wref) - 1
        ka = measures.condition_number(Wr) / measures.condition_number(Wref) - 1
        return {
            "gramian_rel_diff_median": float(np.median(rel)),
            "gramian_rel_diff_p95": float(np.percentile(rel, 95)),
            "nu_rel_diff_median": float(np.median(np.abs(nu[..., sel]))),
            "kappa_rel_diff_median": float(np.median(np.abs(ka[..., sel]))),
        }

    everywhere, near = np.ones(x.size, dtype=bool), np.abs(x) < root
    return {
        "stimulus_max_abs_diff": float(np.abs(xi_nominal - full["xi_nominal"]).max()),
        **stats(W[1:], Wf[1:], everywhere),
        "root_region": stats(W[1:], Wf[1:], near),
        "deterministic": stats(W[:1], Wf[:1], everywhere),
        "noisy_builds": int(Wf.shape[0] - 1),
        "root_region_m": root,
    }
