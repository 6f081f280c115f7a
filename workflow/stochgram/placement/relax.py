"""Convex relaxations of the discrete sensor-selection problem and certified lower bounds.

Discrete form (paper eq. 15): choose r of p candidate nodes, ``gamma in {0,1}^p``,
``sum gamma = r``; build i's Gramian ``W_i(gamma) = sum_k gamma_k W_{k,i}`` is affine in
gamma. Relaxing to ``gamma in [0, 1]^p`` gives convex problems whose optimum is a lower bound
on every feasible node design (also those obeying a minimum spacing, a further restriction):

- mean unobservability index ``(1/K) sum_i 1 / lambda_min(W_i)``: lambda_min is concave, 1/t
  convex and decreasing;
- ``-(1/K) sum_i det(W_i)^(1/n)`` and ``-(1/K) sum_i log det W_i``.

For the 2 x 2 Gramians of the wing these are second-order-cone (and exponential-cone)
programs: with ``W = [[a, b], [b, c]]``, ``lambda_min(W) >= t  <=>  ||(2b, a - c)|| <= a + c
- 2t`` and ``det^(1/2) >= t  <=>  ||(2b, 2t, a - c)|| <= a + c``. They are solved with cvxpy
(Clarabel; SCS only where Clarabel fails).

The condition number is quasi-convex for one matrix (``{kappa <= t}`` is convex), not for the
mean over builds. For each build the bound ``min_gamma kappa(W_i(gamma))`` is computed (for
2 x 2 Gramians one second-order-cone program, see :func:`kappa_bound`); their mean is a lower
bound on the mean-kappa objective of every node design, because the minimum of a sum is at
least the sum of the minima.
"""

from __future__ import annotations

import cvxpy as cp
import numpy as np

__all__ = ["kappa_bound", "relax"]

OBJECTIVES = ("nu", "det_root", "log_det")


def _entries(Wn: np.ndarray):
    """Affine maps gamma -> (a, b, c) of every build: arrays (K, p)."""
    return Wn[:, :, 0, 0].T, Wn[:, :, 0, 1].T, Wn[:, :, 1, 1].T


SOLVERS = ("CLARABEL", "SCS")


def _solve(prob: cp.Problem) -> str:
    """Solve with Clarabel (interior point); if it fails or is inaccurate, with SCS.

    Returns the final status: ``optimal`` or ``infeasible`` when a solver proved it, else
    the last status seen (``optimal_inaccurate``, ``solver_error``, ...), which callers must
    not take as an answer.
    """
    status = "solver_error"
    for name in SOLVERS:
        opts = {"eps": 1e-8, "max_iters": 20000} if name == "SCS" else {}
        try:
            prob.solve(solver=name, **opts)
        except cp.error.SolverError:
            continue
        status = prob.status
        if status in ("optimal", "infeasible"):
            return status
    return status


def _scale(Wn: np.ndarray, r: int | None = None, objective: str = "det_root") -> float:
    """A scale of the design Gramians that makes the solver's variables O(1).

    The average r-candidate design ``(r / p) sum_k W_k`` per build: the median of its
    smallest eigenvalue (``nu``) or of its geometric-mean eigenvalue (the others); the
    largest entry when that is not positive (or without r)."""
    big = float(np.abs(Wn).max())
    if r is None:
        return big
    lam = np.linalg.eigvalsh(Wn.sum(axis=0) * (r / Wn.shape[0]))  # (K, n)
    if np.any(lam[:, 0] <= 0):
        return big
    v = lam[:, 0] if objective == "nu" else np.exp(np.log(lam).mean(axis=1))
    return float(np.median(v))


def _design_matrices(Wn: np.ndarray, g) -> list:
    """cvxpy expressions of every build's design Gramian sum_k g_k W_{k,i} (symmetric)."""
    p, K, n = Wn.shape[:3]
    out = []
    for i in range(K):
        M = Wn[:, i].reshape(p, n * n).T  # (n^2, p)
        X = cp.reshape(M @ g, (n, n), order="C")
        out.append(0.5 * (X + X.T))
    return out


def relax(Wn: np.ndarray, r: int, objective: str) -> dict:
    """Solve the relaxation; return ``bound`` (in the objective's units), ``gamma``, ``status``.

    Node Gramians ``Wn`` (p, K, n, n) of any n: 2 x 2 Gramians use second-order cones,
    larger ones linear matrix inequalities (``lambda_min(W) >= t  <=>  W - t I psd``;
    ``det(W)^(1/n) >= t`` through a lower-triangular Z with ``[[W, Z], [Z^T, diag Z]] psd``
    and ``t <= geo_mean(diag Z)``; ``log_det``). The Gramians are scaled for the solver (see
    :func:`_scale`) and the bound scaled back. A bound counts only if a solver reports
    ``optimal``; otherwise ``bound`` and ``gamma`` are None and ``status`` says why.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
    p, K, n = Wn.shape[:3]
    if not 1 <= r <= p:
        raise ValueError(f"r must be in 1..{p}, got {r}")
    s = _scale(Wn, r, objective)
    g = cp.Variable(p)
    cons = [g >= 0, g <= 1, cp.sum(g) == r]
    t = cp.Variable(K)
    if n == 2:
        A, B, C = (m / s for m in _entries(Wn))
        a, b, c = A @ g, B @ g, C @ g
        if objective == "nu":
            # lambda_min(W) >= t  <=>  W - t I psd  <=>  ||(2b, a - c)|| <= a + c - 2t
            cons.append(cp.norm(cp.vstack([2 * b, a - c]), 2, axis=0) <= a + c - 2 * t)
        else:  # det(W)^(1/2) >= t  <=>  ||(2b, 2t, a - c)|| <= a + c
            cons.append(cp.norm(cp.vstack([2 * b, 2 * t, a - c]), 2, axis=0) <= a + c)
    else:
        for i, X in enumerate(_design_matrices(Wn / s, g)):
            if objective == "nu":
                cons.append(X - t[i] * np.eye(n) >> 0)
            elif objective == "det_root":
                Z = cp.Variable((n, n))
                cons += [Z[j, k] == 0 for j in range(n) for k in range(j + 1, n)]
                cons += [cp.bmat([[X, Z], [Z.T, cp.diag(cp.diag(Z))]]) >> 0]
                cons.append(t[i] <= cp.geo_mean(cp.diag(Z)))
            else:
                cons.append(t[i] <= cp.log_det(X))
    if objective == "nu":
        prob = cp.Problem(cp.Minimize(cp.sum(cp.inv_pos(t)) / K), cons)
    elif objective == "det_root":
        prob = cp.Problem(cp.Minimize(-cp.sum(t) / K), cons)
    elif n == 2:  # log det = 2 log det^(1/2)
        prob = cp.Problem(cp.Minimize(-2 * cp.sum(cp.log(t)) / K), cons)
    else:
        prob = cp.Problem(cp.Minimize(-cp.sum(t) / K), cons)
    status = _solve(prob)
    if status != "optimal":
        return {"bound": None, "gamma": None, "status": status}
    value = float(prob.value)
    # the solver's optimum is accurate to its tolerance: lower it by that, so it stays a bound
    value -= 1e-7 * max(1.0, abs(value))
    if objective == "log_det":
        bound = value - n * np.log(s)
    else:
        bound = value / s if objective == "nu" else value * s
    return {"bound": bound, "gamma": np.clip(g.value, 0, 1), "status": prob.status}


def kappa_bound(Wn: np.ndarray, r: int, build: int) -> float:
    """Smallest kappa of build ``build`` over relaxed designs (node Gramians (p, K, n, n)).

    kappa is scale-free, so the design set is homogenised (its perspective: ``g = gamma
    tau``, ``gamma in [0, 1]^p``, ``sum gamma = r``) and normalised, which makes the minimum
    one convex program: for 2 x 2 Gramians ``W = [[a, b], [b, c]]``, ``kappa = (1 + rho) /
    (1 - rho)`` with ``rho = ||(a - c, 2b)|| / (a + c)`` minimised at ``a + c = 1`` (a
    second-order cone); for larger ones ``min t`` subject to ``I <= W(g) <= t I`` (linear
    matrix inequalities). A solve that does not end ``optimal`` raises ``RuntimeError``
    (never taken as a bound).
    """
    p, _, n = Wn.shape[:3]
    s = _scale(Wn)
    g, tau = cp.Variable(p), cp.Variable(nonneg=True)
    cons = [g >= 0, g <= tau, cp.sum(g) == r * tau]
    if n == 2:
        A, B, C = (m[build] / s for m in _entries(Wn))
        a, b, c = A @ g, B @ g, C @ g
        prob = cp.Problem(cp.Minimize(cp.norm(cp.hstack([a - c, 2 * b]), 2)), [*cons, a + c == 1])
    else:
        X = _design_matrices(Wn[:, build : build + 1] / s, g)[0]
        t = cp.Variable()
        cons += [X >> np.eye(n), t * np.eye(n) - X >> 0]
        prob = cp.Problem(cp.Minimize(t), cons)
    status = _solve(prob)
    if status != "optimal":
        raise RuntimeError(f"the kappa bound of build {build} ended {status}")
    if n > 2:  # lower by the solver's tolerance, so that the bound stays a bound
        return max(1.0, float(prob.value) * (1 - 1e-7))
    rho = max(0.0, float(prob.value) - 1e-7)
    return (1.0 + rho) / (1.0 - rho) if rho < 1 else float("inf")
