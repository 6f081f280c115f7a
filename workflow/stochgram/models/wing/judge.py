"""The held-out judge: how well a layout lets one estimate delta from simulated data.

No optimiser sees these data. The world (:func:`.readout.estimation_runs`): the true delta
at t0, each realisation with its own process-noise path (own seed label), the encoder; then
the measurement: Gaussian noise of standard deviation sigma_y on every P_fire sample
(``probability``) or Bernoulli spikes per bin (``spikes``; :mod:`.design`). The measurement
noise of a layout is drawn from its own stream (``layout_id`` spawns it), so a layout found
by two objectives gets the same score, and every layout sees the same process noise (the
comparisons between layouts are paired over realisations).

Estimators (the process noise is not modelled by either):

- ``ls``: least squares on the linear sensitivity of the outputs, ``(H^T H)^-1 H^T (y -
  p_nom)`` (``probability`` only);
- ``ml``: maximum likelihood on the model ``p(delta) = P_fire(xi(delta))`` with the
  second-order stimulus model of :meth:`.design.EstimationProblem.model`:
  Gauss--Newton from the ``ls`` estimate for ``probability``, Fisher scoring
  (:func:`stochgram.spikes.bernoulli_ml`) from delta = 0 for ``spikes``.

Per state: MSE (rad/s)^2 with its standard error, bias with its standard error and
``SNR = |delta| / RMSE``.
"""

from __future__ import annotations

import numpy as np

from ...spikes import bernoulli_ml
from . import encoder
from .design import EstimationProblem, stimulus_model

__all__ = ["ESTIMATORS", "error_stats", "estimate", "noise_free_error", "paired_ratio"]

ESTIMATORS = {"probability": ("ls", "ml"), "spikes": ("ml",)}
_P_CLIP = 1e-12  # firing probabilities kept in [clip, 1 - clip] inside the spike likelihood


def _gauss_newton(y, model, c, d, start, iterations: int = 50) -> np.ndarray:
    """Nonlinear least squares of y (R, T, r) on P_fire of the stimulus model, per
    realisation, from ``start`` (R, 2): Gauss--Newton steps damped as Levenberg--Marquardt
    (a step is taken only where it lowers the residual; the damping grows where it does
    not, so a far start or a flat direction cannot make it diverge).

    A realisation has converged when, at its current estimate, the undamped Gauss--Newton
    step is below 1e-2 of the estimate's standard error (the Gauss--Newton covariance
    with the residual variance), or when no step lowers its residual at any damping
    (damping above 1e8); it then takes no further steps, so each estimate is that of its
    realisation alone, whatever the others in the batch. ``model(theta)`` gives the
    stimulus (n, T, r) and its derivative (n, 2, T, r) of any n rows theta (n, 2), row by
    row (:func:`.design.stimulus_model`)."""
    R = y.shape[0]
    yf = y.reshape(R, -1)
    dof = max(yf.shape[1] - 2, 1)

    def residual(theta, rows):
        xi, dxi = model(theta)
        p = encoder.p_fire(xi, c, d)
        J = ((c * p * (1 - p))[:, None] * dxi).reshape(len(theta), 2, -1)  # (n, 2, T r)
        res = yf[rows] - p.reshape(len(theta), -1)
        return res, J, (res**2).sum(axis=1)

    def normal_equations(rows):
        A = J[rows] @ np.swapaxes(J[rows], 1, 2)  # (n, 2, 2)
        return A, (J[rows] @ res[rows][..., None])[..., 0]

    theta = np.array(start, dtype=float)
    res, J, ss = residual(theta, slice(None))
    mu = np.full(R, 1e-6)
    done = _small_step(*normal_equations(slice(None)), ss, dof)
    for _ in range(iterations):
        a = np.flatnonzero(~done)
        if a.size == 0:
            break
        A, g = normal_equations(a)
        scale = np.trace(A, axis1=1, axis2=2)[:, None, None] * np.eye(2)
        step = np.linalg.solve(A + mu[a, None, None] * scale + 1e-300, g[..., None])[..., 0]
        res_t, J_t, ss_t = residual(theta[a] + step, a)
        better = ss_t <= ss[a]
        b = a[better]
        theta[b] += step[better]
        res[b], J[b], ss[b] = res_t[better], J_t[better], ss_t[better]
        mu[a] = np.where(better, mu[a] / 3, mu[a] * 4)
        done[a] = mu[a] > 1e8  # no descent left at any damping
        done[b] |= _small_step(*normal_equations(b), ss[b], dof)
    return theta


def _small_step(A, g, ss, dof: int) -> np.ndarray:
    """Whether the undamped Gauss--Newton step ``A^-1 g`` (n, 2) is below 1e-2 of the
    standard errors ``sqrt(diag(A^-1) ss / dof)`` in both states."""
    Ainv = np.linalg.pinv(A)
    gn = (Ainv @ g[..., None])[..., 0]
    se = np.sqrt((ss / dof)[:, None] * np.abs(np.diagonal(Ainv, axis1=1, axis2=2)))
    return np.all(np.abs(gn) <= 1e-2 * se, axis=1)


def estimate(
    problem: EstimationProblem,
    truth: np.ndarray,
    pos,
    output: str,
    horizon: float,
    rng: np.random.Generator,
    sigma_y: float | None = None,
) -> dict[str, np.ndarray]:
    """Estimates (R, 2) of delta by each estimator of the output model, from the truth's
    filtered coordinates ``truth`` (R, T, coords) read at the sensors pos (r, 2) over the
    horizon (s); ``sigma_y`` for ``probability``."""
    n = problem.horizon_samples(horizon)
    xi0, G, H = problem.model(pos)
    xi0, G, H = xi0[:n], G[:, :n], H[:, :n]
    p_true = encoder.p_fire(problem.readout.stimulus(truth[:, :n], pos), problem.c, problem.d)
    c, d = problem.c, problem.d
    if output == "probability":
        if sigma_y is None or not sigma_y > 0:
            raise ValueError(f"sigma_y must be > 0 for the probability output, got {sigma_y!r}")
        y = p_true + sigma_y * rng.standard_normal(p_true.shape)
        p0, g = problem.output_sensitivity(pos)
        S = np.moveaxis(g[:, :n], 0, -1).reshape(-1, 2)  # (T r, 2): the linear sensitivity
        z = (y - p0[:n]).reshape(y.shape[0], -1)
        ls = np.linalg.lstsq(S, z.T, rcond=None)[0].T
        ml = _gauss_newton(y, lambda th: stimulus_model(xi0, G, H, th), c, d, ls)
        return {"ls": ls, "ml": ml}
    if output != "spikes":
        raise ValueError(f"unknown output model {output!r}")
    k = problem.bins(n)
    xi0, G, H = xi0[k], G[:, k], H[:, k]
    spikes = rng.random(p_true[:, k].shape) < p_true[:, k]

    last = {}  # the model at the last theta asked for: scoring asks p, then its gradient

    def evaluate(theta):
        if last.get("theta") is None or not np.array_equal(last["theta"], theta):
            xi, dxi = stimulus_model(xi0, G, H, theta)
            p = np.clip(encoder.p_fire(xi, c, d), _P_CLIP, 1 - _P_CLIP)
            last.update(theta=theta.copy(), p=p, dxi=dxi)
        return last["p"], last["dxi"]

    def probability(theta):
        return evaluate(theta)[0]

    def gradient(theta):
        p, dxi = evaluate(theta)
        return (c * p * (1 - p))[:, None] * dxi

    fit = bernoulli_ml(spikes, probability, gradient, np.zeros(2), max_iter=50, se_tol=1e-2)
    return {"ml": fit["theta"]}


def noise_free_error(problem: EstimationProblem, pos, horizon: float) -> dict[str, np.ndarray]:
    """Errors (2,) of the ``probability`` estimators on the noise-free run with the true
    delta (no process, no measurement noise): the estimator's own bias, from the linear
    sensitivity (``ls``) or the second-order stimulus model inside the encoder (``ml``)."""
    n = problem.horizon_samples(horizon)
    xi0, G, H = problem.model(pos)
    y = encoder.p_fire(
        problem.readout.stimulus(problem.shifted[None, :n], pos), problem.c, problem.d
    )
    p0, g = problem.output_sensitivity(pos)
    S = np.moveaxis(g[:, :n], 0, -1).reshape(-1, 2)
    ls = np.linalg.lstsq(S, (y[0] - p0[:n]).reshape(-1), rcond=None)[0][None]
    model = lambda th: stimulus_model(xi0[:n], G[:, :n], H[:, :n], th)  # noqa: E731
    ml = _gauss_newton(y, model, problem.c, problem.d, ls)
    return {"ls": ls[0] - problem.delta, "ml": ml[0] - problem.delta}


def error_stats(est: np.ndarray, delta) -> dict:
    """MSE, bias, their standard errors and the SNR per state of estimates (R, 2)."""
    delta = np.asarray(delta, dtype=float)
    err = est - delta
    R = err.shape[0]
    out = {}
    for i, s in enumerate(("phidot", "omega")):
        e2 = err[:, i] ** 2
        mse = float(e2.mean())
        out[f"mse_{s}"] = mse
        out[f"mse_{s}_se"] = float(e2.std(ddof=1) / np.sqrt(R))
        out[f"bias_{s}"] = float(err[:, i].mean())
        out[f"bias_{s}_se"] = float(err[:, i].std(ddof=1) / np.sqrt(R))
        out[f"snr_{s}"] = float(abs(delta[i]) / np.sqrt(mse)) if mse > 0 else float("inf")
    return out


def paired_ratio(a, b) -> tuple[float, float]:
    """``mean(a) / mean(b)`` of paired samples and its standard error (delta method: the
    SE of ``mean(a - ratio b) / mean(b)``)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    ratio = a.mean() / b.mean()
    se = (a - ratio * b).std(ddof=1) / np.sqrt(a.size) / b.mean()
    return float(ratio), float(se)
