"""Spiking sensors: Bernoulli spike trains, their Fisher information, and the
maximum-likelihood estimate of the states of interest from them.

A spiking sensor fires at most one spike in each time bin k, with probability ``p_k(theta)``
(e.g. the neural encoder's firing probability at the bin), independently across bins and
sensors given theta. The log-likelihood of a train ``y_k in {0, 1}`` is

    l(theta) = sum_k y_k log p_k + (1 - y_k) log(1 - p_k),

and its Fisher information about theta is additive over bins and sensors,

    F = sum_k grad p_k grad p_k^T / (p_k (1 - p_k)),

so per-sensor informations sum to a layout's, as per-output Gramians do. The gradient of p
comes from the same +/- eps simulations as an empirical Gramian (``(p^+ - p^-) / (2 eps)``).
:func:`bernoulli_ml` maximises l by Fisher scoring (Gauss--Newton on the Bernoulli
likelihood) with step halving, vectorised over realisations.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .checks import integer, positive

__all__ = ["bernoulli_information", "bernoulli_ml", "draw_spikes"]


def _probabilities(p) -> np.ndarray:
    p = np.asarray(p, dtype=float)
    if not np.all((p > 0) & (p < 1)):
        raise ValueError("p must lie strictly between 0 and 1 (a probability per bin)")
    return p


def bernoulli_information(p, dp, *, per_sensor: bool = False) -> np.ndarray:
    """Fisher information of Bernoulli spike trains about m states.

    Parameters
    ----------
    p : (..., T, s) array_like
        Firing probability of each of s sensors in each of T bins, in (0, 1).
    dp : (..., m, T, s) array_like
        Its derivatives with respect to the m states (probability / state unit).
    per_sensor : bool
        One information per sensor, (..., s, m, m), instead of their sum (..., m, m).

    Returns
    -------
    ndarray
        F in 1 / state^2.
    """
    p = _probabilities(p)
    dp = np.asarray(dp, dtype=float)
    if dp.shape[:-3] + dp.shape[-2:] != p.shape:
        raise ValueError(
            f"dp must have shape (..., m, T, s) for p of shape {p.shape}, got {dp.shape}"
        )
    w = 1.0 / (p * (1.0 - p))  # (..., T, s)
    if per_sensor:
        return np.einsum("...itk,...tk,...jtk->...kij", dp, w, dp)
    return np.einsum("...itk,...tk,...jtk->...ij", dp, w, dp)


def draw_spikes(p, rng: np.random.Generator) -> np.ndarray:
    """Spike trains (bool, the shape of ``p``): bin k fires with probability ``p_k``."""
    p = _probabilities(p)
    return rng.random(p.shape) < p


def bernoulli_ml(
    spikes,
    probability: Callable[[np.ndarray], np.ndarray],
    gradient: Callable[[np.ndarray], np.ndarray],
    theta0,
    *,
    max_iter: int = 50,
    tol: float = 1e-10,
    se_tol: float | None = None,
) -> dict:
    """Maximum-likelihood estimates of theta from spike trains, by Fisher scoring.

    Parameters
    ----------
    spikes : (R, T, s) array_like of bool
        R realisations of the trains of s sensors over T bins.
    probability : callable
        ``probability(theta)`` for theta (n, m) gives the firing probabilities (n, T, s),
        row i from ``theta[i]`` alone: it is called with the rows of the realisations not
        yet converged, so that each step costs what those rows need.
    gradient : callable
        ``gradient(theta)`` gives their derivatives (n, m, T, s), likewise row by row.
    theta0 : (m,) or (R, m) array_like
        Starting point (e.g. the nominal states).
    max_iter : int
        Scoring steps at most.
    tol : float
        Stop when every realisation's step is below ``tol`` times ``(1 + |theta|)``.
    se_tol : float, optional
        Also count a realisation as converged when its step is below ``se_tol`` times its
        standard error (the square root of the diagonal of F^-1): far enough for any
        statistic of the estimates, and it stops the slow creep of a flat likelihood.
        A realisation whose step finds no ascent after 30 halvings is converged too.

    Returns
    -------
    dict
        ``theta`` (R, m) the estimates; ``information`` (R, m, m) the Fisher information at
        them (its inverse is the Cramer--Rao bound); ``iterations``; ``converged`` (R,) bool.
        Each step is theta + F^-1 grad l, halved (up to 30 times) until the log-likelihood
        does not decrease.
    """
    y = np.asarray(spikes, dtype=float)
    if y.ndim != 3 or not np.all((y == 0) | (y == 1)):
        raise ValueError("spikes must be an (R, T, s) array of 0/1 (bool) values")
    max_iter = integer(max_iter, "max_iter", 1)
    tol = positive(tol, "tol")
    R = y.shape[0]
    theta0 = np.asarray(theta0, dtype=float)
    theta = np.array(np.broadcast_to(theta0, (R, theta0.shape[-1])))

    def loglik(th, rows):
        """Log-likelihood of the realisations ``rows`` at th, and the firing probabilities
        it used."""
        p = np.array(probability(th), dtype=float)
        q = np.clip(p, 1e-300, 1 - 1e-16)
        yr = y[rows]
        return (yr * np.log(q) + (1 - yr) * np.log1p(-q)).sum(axis=(1, 2)), p

    converged = np.zeros(R, dtype=bool)
    ll, p = loglik(theta, slice(None))
    it = 0
    for it in range(1, max_iter + 1):  # noqa: B007 - the count is returned
        a = np.flatnonzero(~converged)  # only these realisations are stepped
        pa = _probabilities(p[a])
        dp = np.asarray(gradient(theta[a]), dtype=float)
        score = np.einsum("rmtk,rtk->rm", dp, (y[a] - pa) / (pa * (1 - pa)))
        F = bernoulli_information(pa, dp)
        step = np.linalg.solve(F, score[..., None])[..., 0]
        scale = np.ones(a.size)
        trial, ll_trial, p_trial = theta[a], ll[a], pa.copy()
        pending = np.arange(a.size)  # still without ascent; each halving re-tries only these
        for _ in range(30):
            rows = a[pending]
            trial[pending] = theta[rows] + scale[pending, None] * step[pending]
            ll_trial[pending], p_trial[pending] = loglik(trial[pending], rows)
            worse = ll_trial[pending] < ll[rows] - 1e-12 * np.abs(ll[rows])
            if not np.any(worse):
                pending = pending[:0]
                break
            pending = pending[worse]
            scale[pending] *= 0.5
        ok = np.ones(a.size, dtype=bool)
        ok[pending] = False  # no ascent found: stay
        theta[a[ok]], ll[a[ok]], p[a[ok]] = trial[ok], ll_trial[ok], p_trial[ok]
        taken = np.abs(scale[:, None] * step)
        small = np.all(taken <= tol * (1 + np.abs(theta[a])), axis=1)
        if se_tol is not None:
            se = np.sqrt(np.abs(np.diagonal(np.linalg.pinv(F), axis1=1, axis2=2)))
            small |= np.all(taken <= se_tol * se, axis=1)
        converged[a] |= small | ~ok
        if np.all(converged):
            break
    info = bernoulli_information(_probabilities(p), np.asarray(gradient(theta), dtype=float))
    return {"theta": theta, "information": info, "iterations": it, "converged": converged}
