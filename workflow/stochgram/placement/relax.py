"""Convex relaxations of the discrete sensor-selection problem and certified lower bounds.

Discrete form (paper eq. 15): choose r of p candidate nodes, ``gamma in {0,1}^p``,
``sum gamma = r``; build i's Gramian ``W_i(gamma) = sum_k gamma_k W_{k,i}`` is affine in
gamma. Relaxing to ``gamma in [0, 1]^p`` gives convex problems whose optimum is a lower bound
on every feasible node design (also those obeying a minimum spacing, a further restriction):

- mean unobservability index ``(1/K) sum_i 1 / lambda_min(W_i)``: lambda_min is concave, 1/t
  convex and decreasing;
- ``-(1/K) sum_i det(W_i)^(1/n)`` and ``-(1/K) sum_i log det W_i``;
- ``(1/K) sum_i trace W_i^-1`` (A-optimal, on Fisher informations): trace of the inverse is
  convex on the positive definite matrices.

For the 2 x 2 Gramians of the wing these are second-order-cone (and exponential-cone)
programs: with ``W = [[a, b], [b, c]]``, ``lambda_min(W) >= t  <=>  ||(2b, a - c)|| <= a + c
- 2t``, ``det^(1/2) >= t  <=>  ||(2b, 2t, a - c)|| <= a + c`` and, with ``s = a + c``,
``v = (a - c, 2b)``, ``trace W^-1 = 4 s / (s^2 - |v|^2) <= 4 / w  <=>  |v|^2 <= s (s - w)``
(a rotated cone); larger Gramians use linear matrix inequalities. They are solved with
cvxpy (Clarabel; SCS only where Clarabel fails).

The bound does not rest on the solver's tolerance. For a convex differentiable f and any
gamma, ``f(gamma) + min_s grad f(gamma) . (s - gamma)`` over the capped simplex (the r
smallest gradient entries) lies below f on the whole set (the Frank-Wolfe bound); it is
computed in NumPy at the solver's design, and it equals the optimum at an optimum. Mean nu
is not differentiable where lambda_min is double, as it is at the optimum of many builds;
its bound is the Lagrangian dual function at the solver's multipliers (any psd multipliers
give a bound; :func:`dual_bound_nu`). This also makes a working set sound: the relaxation
is solved on the candidates with the most negative gradient (or largest dual score), and
the set grows until the bound is within ``tol`` of the design's value.

The condition number has its own bounds (:mod:`.kappa`).
"""

from __future__ import annotations

import cvxpy as cp
import numpy as np

from .objectives import RELAXABLE

__all__ = ["dual_bound_nu", "linearised_bound", "relax"]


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


def _solve_relaxation(Wn: np.ndarray, r: int, objective: str, cliques=None):
    """Solve the relaxation on the candidates of ``Wn`` (p, K, n, n).

    Returns (status, gamma, Z): for ``nu`` Z (K, n, n) are the multipliers of the
    constraints ``W_i - t_i I psd`` (from the cone's dual for 2 x 2 Gramians), else None.

    2 x 2 Gramians use second-order cones, larger ones linear matrix inequalities
    (``lambda_min(W) >= t  <=>  W - t I psd``; ``det(W)^(1/n) >= t`` through a
    lower-triangular Z with ``[[W, Z], [Z^T, diag Z]] psd`` and ``t <= geo_mean(diag Z)``;
    ``log_det``). The Gramians are scaled for the solver (see :func:`_scale`). The caller
    (:func:`relax`) has checked ``objective`` and ``r``. ``cliques`` (q, p), sparse: sets
    of candidates that hold at most one sensor (``cliques @ g <= 1``).
    """
    p, K, n = Wn.shape[:3]
    s = _scale(Wn, r, objective)
    g = cp.Variable(p)
    cons = [g >= 0, g <= 1, cp.sum(g) == r]
    if cliques is not None and cliques.shape[0]:
        cons.append(cliques @ g <= 1)
    t = cp.Variable(K)
    if n == 2:
        A, B, C = (m / s for m in _entries(Wn))
        a, b, c = A @ g, B @ g, C @ g
        if objective == "nu":
            # lambda_min(W) >= t  <=>  W - t I psd  <=>  ||(2b, a - c)|| <= a + c - 2t
            cons.append(cp.SOC(a + c - 2 * t, cp.vstack([2 * b, a - c]), axis=0))
        elif objective == "trace_inv":
            # trace W^-1 <= 4 / t  <=>  |v|^2 <= s (s - t), a rotated cone, i.e.
            # ||(2 (a - c), 4 b, t)|| <= 2 s - t  with s = a + c, v = (a - c, 2b)
            cons.append(cp.SOC(2 * (a + c) - t, cp.vstack([2 * (a - c), 4 * b, t]), axis=0))
        else:  # det(W)^(1/2) >= t  <=>  ||(2b, 2t, a - c)|| <= a + c
            cons.append(cp.norm(cp.vstack([2 * b, 2 * t, a - c]), 2, axis=0) <= a + c)
    else:
        for i, X in enumerate(_design_matrices(Wn / s, g)):
            if objective == "nu":
                cons.append(X - t[i] * np.eye(n) >> 0)
            elif objective == "trace_inv":  # [[X, I], [I, U]] psd  =>  trace X^-1 <= trace U
                U = cp.Variable((n, n), symmetric=True)
                cons += [cp.bmat([[X, np.eye(n)], [np.eye(n), U]]) >> 0, cp.trace(U) <= t[i]]
            elif objective == "det_root":
                Z = cp.Variable((n, n))
                cons += [Z[j, k] == 0 for j in range(n) for k in range(j + 1, n)]
                cons += [cp.bmat([[X, Z], [Z.T, cp.diag(cp.diag(Z))]]) >> 0]
                cons.append(t[i] <= cp.geo_mean(cp.diag(Z)))
            else:
                cons.append(t[i] <= cp.log_det(X))
    if objective == "nu":
        prob = cp.Problem(cp.Minimize(cp.sum(cp.inv_pos(t)) / K), cons)
    elif objective == "trace_inv":
        total = 4 * cp.sum(cp.inv_pos(t)) if n == 2 else cp.sum(t)
        prob = cp.Problem(cp.Minimize(total / K), cons)
    elif objective == "det_root":
        prob = cp.Problem(cp.Minimize(-cp.sum(t) / K), cons)
    elif n == 2:  # log det = 2 log det^(1/2)
        prob = cp.Problem(cp.Minimize(-2 * cp.sum(cp.log(t)) / K), cons)
    else:
        prob = cp.Problem(cp.Minimize(-cp.sum(t) / K), cons)
    status = _solve(prob)
    if status != "optimal":
        return status, None, None
    Z = None
    if objective == "nu" and n == 2:
        # the cone's dual (y0, y) pairs as y0 (a + c - 2t) + y . (2b, a - c) = tr(Z (W - t I))
        y0, y = cons[-1].dual_value
        Z = np.stack([np.stack([y0 + y[1], y[0]], -1), np.stack([y[0], y0 - y[1]], -1)], -2)
    elif objective == "nu":
        Z = np.stack([np.asarray(cons[3 + i].dual_value) for i in range(K)])
    return status, np.clip(g.value, 0, 1), Z


def _value_gradient(Wn: np.ndarray, gamma: np.ndarray, objective: str):
    """Objective (mean over builds) and its gradient (p,) at the design gamma (p,)."""
    W = np.einsum("p,pkij->kij", gamma, Wn)
    K, n = W.shape[0], W.shape[-1]
    lam, V = np.linalg.eigh(W)
    if np.any(lam[:, 0] <= 0):
        return np.inf, None
    if objective == "nu":
        f = float(np.mean(1.0 / lam[:, 0]))
        v = V[:, :, 0]
        G = -np.einsum("ki,kj->kij", v, v) / lam[:, :1, None] ** 2 / K
    else:
        inv = np.einsum("kin,kn,kjn->kij", V, 1.0 / lam, V)
        if objective == "trace_inv":  # d trace W^-1 = -trace(W^-1 dW W^-1)
            f = float((1.0 / lam).sum(axis=1).mean())
            G = -np.einsum("kin,kn,kjn->kij", V, lam**-2.0, V) / K
        elif objective == "det_root":
            d = np.exp(np.log(lam).mean(axis=1))
            f = float(-d.mean())
            G = -inv * (d / n)[:, None, None] / K
        else:
            f = float(-np.log(lam).sum(axis=1).mean())
            G = -inv / K
    return f, np.einsum("pkij,kij->p", Wn, G)


def _clique_multipliers(grad: np.ndarray, r: int, cliques) -> np.ndarray:
    """Multipliers mu >= 0 (q,) of ``cliques @ s <= 1`` in ``min grad . s`` over the capped
    simplex: the duals of that linear program (HiGHS), zero where it fails. Any mu >= 0
    gives a valid bound (:func:`linearised_bound`); these make it tight."""
    from scipy.optimize import linprog

    p = grad.size
    res = linprog(
        grad,
        A_ub=cliques,
        b_ub=np.ones(cliques.shape[0]),
        A_eq=np.ones((1, p)),
        b_eq=[r],
        bounds=(0, 1),
        method="highs",
    )
    if res.status != 0:
        return np.zeros(cliques.shape[0])
    return np.clip(-np.asarray(res.ineqlin.marginals, dtype=float), 0, None)


def linearised_bound(
    Wn: np.ndarray, gamma: np.ndarray, r: int, objective: str, cliques=None
) -> dict:
    """The Frank-Wolfe lower bound of a relaxable objective at the design ``gamma``.

    ``f(gamma) + sum of the r smallest gradient entries - grad . gamma`` lies below the
    objective of every design of the capped simplex (f is convex); it is lowered by 1e-9 of
    the magnitudes involved for floating-point rounding. With ``cliques`` (q, p; sets that
    hold at most one sensor, :meth:`.candidates.Candidates.cliques`) the linear minimum
    over the smaller set is bounded by Lagrangian duality: for any ``mu >= 0``, ``min grad .
    s >= (sum of the r smallest entries of grad + cliques^T mu) - sum mu``; mu are the
    duals of that linear program, and the bound holds whatever their accuracy.

    Returns
    -------
    dict
        ``bound`` (None where a build's design Gramian is singular), ``value`` f(gamma).
    """
    f, grad = _value_gradient(Wn, np.asarray(gamma, dtype=float), objective)
    if grad is None:
        return {"bound": None, "value": f}
    shifted, offset = grad, 0.0
    if cliques is not None and cliques.shape[0]:
        mu = _clique_multipliers(grad, r, cliques)
        shifted, offset = grad + cliques.T @ mu, float(mu.sum())
    lmo = float(np.partition(shifted, r - 1)[:r].sum()) - offset
    lin = float(grad @ gamma)
    bound = f + lmo - lin
    bound -= 1e-9 * (abs(f) + abs(lmo) + abs(lin) + 2 * offset)
    return {"bound": bound, "value": f}


def dual_bound_nu(Wn: np.ndarray, Z: np.ndarray, r: int) -> dict:
    """Lagrangian lower bound on the mean-nu relaxation from multipliers Z (K, n, n).

    For any ``Z_i psd`` the dual function of ``min (1/K) sum_i 1/t_i`` subject to ``W_i(gamma)
    - t_i I psd`` is ``sum_i 2 sqrt(tr Z_i / K) - (sum of the r largest c_k)`` with ``c_k =
    sum_i tr(Z_i W_{k,i})``; maximised over a common scale of Z it is ``(sum_i sqrt(tr Z_i /
    K))^2 / (sum of the r largest c_k)``. Z is projected onto the psd cone first (a solver's
    duals are psd to its tolerance), so the bound holds for whatever Z is given; it is
    lowered by 1e-9 for floating-point rounding.

    Returns
    -------
    dict
        ``bound`` and ``scores`` c (p,) (larger: the candidate helps more).
    """
    lam, V = np.linalg.eigh(0.5 * (Z + np.swapaxes(Z, -1, -2)))
    Z = np.einsum("kin,kn,kjn->kij", V, np.clip(lam, 0, None), V)
    K = Z.shape[0]
    c = np.einsum("pkij,kij->p", Wn, Z)
    top = float(-np.partition(-c, r - 1)[:r].sum())
    A = float(np.sqrt(np.trace(Z, axis1=1, axis2=2) / K).sum())
    if top <= 0 or A <= 0:
        return {"bound": None, "scores": c}
    return {"bound": A * A / top * (1 - 1e-9), "scores": c}


def relax(
    Wn: np.ndarray,
    r: int,
    objective: str,
    *,
    tol: float = 1e-5,
    start_size: int | None = None,
    cliques=None,
) -> dict:
    """Solve the relaxation on a growing working set; return the certified bound.

    Parameters
    ----------
    Wn : (p, K, n, n) ndarray
        Per-candidate Gramians.
    r : int
        Number of candidates in a design.
    objective : str
        One of :data:`RELAXABLE`.
    tol : float
        Relative distance between the design's value and the bound at which the working set
        stops growing.
    start_size : int, optional
        First working set (default ``max(4 r, 64)``): the candidates with the most negative
        gradient at the uniform design ``r / p``; it doubles with the candidates of the most
        negative gradient at the last design until the bound is within ``tol``.
    cliques : scipy sparse matrix (q, p), optional
        Sets of candidates of which a layout holds at most one
        (:meth:`.candidates.Candidates.cliques`, from a minimum spacing): kept in the
        relaxation and in its bound (:func:`linearised_bound`). Not for ``nu``.

    Returns
    -------
    dict
        ``bound`` (in the objective's units: :func:`dual_bound_nu` from the solver's
        multipliers for ``nu``, whose lambda_min is double at the optimum of many builds;
        :func:`linearised_bound` at the design for the others),
        ``gamma`` (p,), ``value`` (the objective at gamma), ``status``, ``working_set``
        (its final size). ``bound`` and ``gamma`` are None when no solve ended optimal.
    """
    if objective not in RELAXABLE:
        raise ValueError(f"objective must be one of {RELAXABLE}, got {objective!r}")
    p = Wn.shape[0]
    if not 1 <= r <= p:
        raise ValueError(f"r must be in 1..{p}, got {r}")
    if cliques is not None and objective == "nu":
        raise ValueError("cliques bound the differentiable objectives only, not 'nu'")
    _, grad = _value_gradient(Wn, np.full(p, r / p), objective)
    size = min(p, start_size or max(4 * r, 64))
    S = np.arange(p) if grad is None else np.sort(np.argsort(grad)[:size])
    best = {"bound": None, "gamma": None, "value": None, "status": "not solved"}
    while True:
        sub = None if cliques is None else cliques[:, S]
        if sub is not None:
            sub = sub[np.flatnonzero(sub.getnnz(axis=1) > 1)]
        status, gS, Z = _solve_relaxation(Wn[S], r, objective, sub)
        if status == "optimal":
            gamma = np.zeros(p)
            gamma[S] = gS
            lb = linearised_bound(Wn, gamma, r, objective, cliques)
            if Z is not None:  # nu is not differentiable where lambda_min is double
                dual = dual_bound_nu(Wn, Z, r)
                lb["bound"] = dual["bound"]
                grad = -dual["scores"]
            else:
                _, grad = _value_gradient(Wn, gamma, objective)
            if lb["bound"] is not None and (best["bound"] is None or lb["bound"] > best["bound"]):
                best = {**lb, "gamma": gamma, "status": status}
            if best["bound"] is not None and best["value"] - best["bound"] <= tol * abs(
                best["value"]
            ):
                break
        else:
            best["status"] = best["status"] if best["bound"] is not None else status
        if S.size == p:
            break
        outside = np.setdiff1d(np.arange(p), S)
        order = outside if grad is None else outside[np.argsort(grad[outside])]
        S = np.union1d(S, order[: S.size])
    return {**best, "working_set": int(S.size)}
