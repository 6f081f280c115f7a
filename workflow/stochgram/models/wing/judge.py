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
    not, so a far start or a flat direction cannot make it diverge), until each step is
    below 1e-2 of that realisation's standard error. ``model(theta)``
    gives the stimulus (R, T, r) and its derivative (R, 2, T, r)
    (:func:`.design.stimulus_model`)."""
    R = y.shape[0]
    yf = y.reshape(R, -1)

    def residual(theta):
        xi, dxi = model(theta)
        p = encoder.p_fire(xi, c, d)
        J = ((c * p * (1 - p))[:, None] * dxi).reshape(R, 2, -1)  # (R, 2, T r)
        res = yf - p.reshape(R, -1)
        return res, J, (res**2).sum(axis=1)

    theta = start.copy()
    res, J, ss = residual(theta)
    mu = np.full(R, 1e-6)
    done = np.zeros(R, dtype=bool)
    for _ in range(iterations):
        A = J @ np.swapaxes(J, 1, 2)  # (R, 2, 2)
        scale = np.trace(A, axis1=1, axis2=2)[:, None, None] * np.eye(2)
        step = np.linalg.solve(A + mu[:, None, None] * scale + 1e-300, J @ res[..., None])[..., 0]
        trial = theta + step
        res_t, J_t, ss_t = residual(trial)
        better = ss_t <= ss
        settled = np.abs(ss - ss_t) <= 1e-12 * ss  # accepted or not, the fit no longer moves
        theta = np.where(better[:, None], trial, theta)
        res = np.where(better[:, None], res_t, res)
        J = np.where(better[:, None, None], J_t, J)
        ss = np.where(better, ss_t, ss)
        mu = np.where(better, mu / 3, mu * 4)
        # converged: a step below 1e-2 of the estimate's own standard error (Gauss-Newton
        # covariance with the residual variance), a fit that no longer moves, or no descent
        # left at any damping
        var = ss / max(yf.shape[1] - 2, 1)
        se = np.sqrt(var[:, None] * np.abs(np.diagonal(np.linalg.pinv(A), axis1=1, axis2=2)))
        small = np.all(np.abs(step) <= 1e-2 * se, axis=1)
        done |= small | settled | (mu > 1e8)
        if np.all(done):
            break
    return theta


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
