"""Fisher information about the initial state under process noise (empirical, whitened).

The stochastic Gramian of the 2n-simulation method grows with the process noise (its noise
floor); the information the outputs carry about the initial state shrinks with it. For

    dx = f(x, u, t) dt + G dW,  E[dW dW^T] = Q dt,      y_k = h(x(t_k)) + v_k,  Cov v_k = R,

linearised along the nominal trajectory, the outputs are ``y_k = S_k theta + C_k e_k +
v_k``: the sensitivity ``S_k = dy_k / dtheta`` to the states of interest theta (here from
the same +/- eps simulations as the empirical Gramian, noise-free or along a common noisy
path), plus the response ``e_k`` to the process noise and the measurement noise. The noise
is correlated in time, so ``F = S^T Sigma^{-1} S`` (Sigma the covariance of all the noisy
outputs) is whitened by a Kalman filter instead of forming Sigma: the filter, run on the
columns of S as if they were measurements, turns them into innovations ``psi_k`` with
covariances ``Sigma_k``, and ``F = sum_k psi_k^T Sigma_k^{-1} psi_k``.

The linearisation ``A(t) = df/dx``, ``C_k = dh/dx`` comes from central differences of the
user's f and h along the nominal (noise-free) trajectory; the filter uses the same
Euler--Maruyama discretisation as :func:`stochgram.simulate.iterate` (``F = I + h A``,
process noise ``G Q G^T h`` per step), so for a linear system it is the exact Fisher
information of the discrete model.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np
import xarray as xr

from .checks import positive
from .compiled import core as compiled
from .compiled import kalman as compiled_kalman
from .gramian import output_differences
from .noise_sources import NoiseSource, diffusion_factor, noise_streams
from .options import Integration, Noise, checked
from .perturbations import perturbations
from .simulate import Dynamics, _input_at, array_input

__all__ = ["fisher_information", "gaussian_information"]


def _jacobian(fun, x: np.ndarray, steps: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Central-difference Jacobians (K, out, n) of fun at the states x (K, n), batched;
    ``steps`` from :func:`_steps`."""
    offsets, twice = steps
    n = x.shape[-1]
    Y = np.asarray(fun(x[:, None] + offsets))  # (K, 2n, out)
    return np.swapaxes((Y[:, :n] - Y[:, n:]) / twice, 1, 2)


def _steps(step: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The offsets ``[diag(step); -diag(step)]`` (2n, n) and ``2 step`` (n, 1)."""
    return np.concatenate([np.diag(step), -np.diag(step)]), 2 * step[:, None]


def fisher_information(
    f: Dynamics,
    h: Callable[[np.ndarray], np.ndarray],
    x0,
    t,
    eps,
    *,
    R,
    states: Sequence[int | str] | None = None,
    state_names: Sequence[str] | None = None,
    u=None,
    noise: Noise | None = None,
    integration: Integration | None = None,
    sensitivity: str = "deterministic",
    jacobian_step: float = 1e-6,
) -> xr.DataArray:
    """Fisher information about the initial states of interest from noisy outputs.

    Parameters
    ----------
    f, h, x0, t, eps, states, state_names, u, noise, integration
        As in :func:`stochgram.empirical_gramian`: Euler--Maruyama only (the integration's
        ``substeps``; its ``quadrature`` and ``block`` do not apply, nor ``noise.paths``
        and ``noise.first_build``: the filter follows each build's own path).
    R : (p, p) array_like or float
        Covariance of the measurement noise of each output sample (output units squared);
        must be positive definite.
    sensitivity : {"deterministic", "common"}
        Sensitivity S and linearisation from the noise-free trajectory (one result, the
        first-order information of an estimator that linearises about the nominal motion),
        or along the noisy trajectory of each of ``noise.builds`` builds (common random numbers:
        the information an estimator linearising about the true, noise-driven motion
        sees).
    jacobian_step : float
        Relative step of the central differences of f and h.

    Returns
    -------
    xarray.DataArray
        Dims ``(build, row, col)``: F in 1 / state^2 (the inverse Cramer--Rao bound of an
        unbiased estimate of the initial states of interest).
    """
    opts, integ = checked(noise, integration)
    if integ.method != "euler":
        raise ValueError(f"the Fisher information steps by Euler--Maruyama, not {integ.method!r}")
    G, Q, seed, substeps = opts.G, opts.Q, opts.seed, integ.substeps
    plan = perturbations(
        x0, t, eps, states=states, state_names=state_names, G=G, Q=Q, builds=opts.builds
    )
    jacobian_step = positive(jacobian_step, "jacobian_step")
    if sensitivity not in ("deterministic", "common"):
        raise ValueError(f"sensitivity must be 'deterministic' or 'common', got {sensitivity!r}")
    if sensitivity == "common" and not plan.stochastic:
        raise ValueError("sensitivity='common' needs process noise (Q)")
    if sensitivity == "deterministic":
        plan = replace(plan, stochastic=False)
    t, n, m, K = plan.t, plan.x0.size, len(plan.idx), plan.K
    L = diffusion_factor(Q, G, n)
    LLt = np.zeros((n, n)) if L is None else L @ L.T
    # the linearisation follows each build's own trajectory: the nominal one, or the
    # unperturbed trajectory along the build's common noise path (the same draws as its
    # 2m perturbed simulations: one path per stream, consumed step by step)
    x = np.tile(plan.x0, (K, 1))
    source = None  # the builds' common noise paths
    if sensitivity == "common":
        ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
        source = NoiseSource(L, (K, 1), noise_streams(ss, K))
    F_info = np.zeros((K, m, m))
    Xhat = np.zeros((K, n, m))  # the filter's state estimates, fed with the columns of S
    P = np.zeros((K, n, n))  # x0 is the parameter: the noise response starts at zero
    step = jacobian_step * np.maximum(np.abs(plan.x0), 1.0)
    Rm = _measurement_covariance(R, np.asarray(h(x)).shape[-1])
    blocks = output_differences(
        f,
        h,
        plan,
        u=u,
        G=G,
        Q=Q if plan.stochastic else None,
        seed=seed,
        substeps=substeps,
        noise="common",
    )
    state = (x, Xhat, P, F_info)
    if compiled.fused(f, h, "euler", u):
        update = _compiled_update(f, h, t, u, substeps, source, step, LLt, Rm)
    else:
        update = _numpy_update(f, h, t, u, substeps, source, _steps(step), LLt, Rm)
    for ks, D in blocks:  # D (K, m, count, p): the sensitivities, 2 eps S
        update(state, np.moveaxis(D, 1, -1) / (2.0 * plan.eps), ks)  # S (K, count, p, m)
    return xr.DataArray(
        0.5 * (F_info + np.swapaxes(F_info, 1, 2)),
        dims=("build", "row", "col"),
        coords={"build": np.arange(K), "row": plan.names, "col": plan.names},
        attrs={
            "long_name": "Fisher information about the initial states of interest",
            "units": "1 / state^2",
            "sensitivity": sensitivity,
            "R": repr(Rm.tolist()),
        },
        name="F",
    )


def _numpy_update(f, h, t, u, substeps, noise, steps, LLt, Rm):
    """The filter in NumPy, all builds at once: ``update(state, S, ks)`` filters the
    sensitivities S (K, count, p, m) of samples ks and steps ``state = (x, Xhat, P, F)``
    (updated in place) to the next block."""
    eye = np.eye(LLt.shape[0])

    def update(state, S, ks):
        x, Xhat, P, F_info = state
        for j, k in enumerate(ks):
            Ck = _jacobian(h, x, steps)  # (K, p, n)
            Ct = np.swapaxes(Ck, 1, 2)
            Sinv = np.linalg.inv(Ck @ P @ Ct + Rm)
            psi = S[:, j] - Ck @ Xhat  # (K, p, m) innovations of the sensitivity
            F_info += np.swapaxes(psi, 1, 2) @ Sinv @ psi
            gain = P @ Ct @ Sinv
            Xhat += gain @ psi
            P -= gain @ Ck @ P
            P[:] = 0.5 * (P + np.swapaxes(P, 1, 2))
            if k == t.size - 1:
                break
            dt = (t[k + 1] - t[k]) / substeps
            uk = None if callable(u) else _input_at(u, k, t[k])
            for sub in range(substeps):
                ts = t[k] + sub * dt
                us = u(ts) if callable(u) else uk
                Fk = eye + dt * _jacobian(lambda X, us=us, ts=ts: f(X, us, ts), x, steps)
                Xhat[:] = Fk @ Xhat
                P[:] = Fk @ P @ np.swapaxes(Fk, 1, 2) + LLt * dt
                x += dt * np.asarray(f(x, us, ts))
                if noise is not None:
                    x[:, noise.rows] += noise(dt)[:, 0]

    return update


def _compiled_update(f, h, t, u, substeps, noise, step, LLt, Rm):
    """The same update for a compiled model: one jitted call per block
    (:mod:`stochgram.compiled.kalman`); the linearisation path takes the block's noise at
    once (:meth:`NoiseSource.take`, the same draws as step by step)."""
    kern = compiled_kalman.kalman_kernel(f, h)
    u = array_input(u, t)
    U = np.zeros((t.size, 0)) if u is None else u.reshape(t.size, -1)
    n = LLt.shape[0]
    rows = np.zeros(0, dtype=np.int64) if noise is None else np.arange(n)[noise.rows]
    empty = np.zeros((1, 0, 1, 0))

    def update(state, S, ks):
        x, Xhat, P, F_info = state
        stepped = ks[ks < t.size - 1]  # the samples after which the state is stepped
        dW = empty
        if noise is not None and stepped.size:
            hs = np.repeat((t[stepped + 1] - t[stepped]) / substeps, substeps)
            dW = noise.take(hs)
        kern(
            x,
            Xhat,
            P,
            F_info,
            np.ascontiguousarray(S),
            int(ks[0]),
            t,
            substeps,
            U,
            dW,
            rows,
            step,
            LLt,
            Rm,
        )

    return update


def _measurement_covariance(R, p: int) -> np.ndarray:
    R = np.atleast_2d(np.asarray(R, dtype=float))
    if R.shape == (1, 1) and p > 1:
        R = R[0, 0] * np.eye(p)
    if R.shape != (p, p) or np.any(np.linalg.eigvalsh(0.5 * (R + R.T)) <= 0):
        raise ValueError(f"R must be a positive definite ({p}, {p}) matrix")
    return R


def gaussian_information(W: xr.DataArray, sigma) -> xr.DataArray:
    """Fisher information about the states of interest from per-output Gramians, for outputs
    read with independent white Gaussian measurement noise.

    With ``S_k = (y^{+i}_k - y^{-i}_k) / (2 eps_i)`` the sensitivity of sample k, the
    Gramian on the rectangle rule is ``W = dt sum_k S_k^T S_k``, so the information of the
    samples of output s read with noise of standard deviation ``sigma_s`` is ``F_s = W_s /
    (sigma_s^2 dt)``: additive over outputs, so a layout's F is the sum of its sensors'.
    Without process noise this is the exact Fisher information of a linear(ised) model (the
    :func:`fisher_information` of ``Q = 0`` and ``R = sigma^2``, tested).

    Parameters
    ----------
    W : xarray.DataArray
        :func:`stochgram.empirical_gramian` with the rectangle rule, deterministic or with
        ``Noise(paths="common")`` (the sensitivity along each build's noisy path), optionally
        ``per_output``. An independent-noise ensemble is refused: its Gramian holds the
        energy of two independent noise paths (the noise floor), not a sensitivity.
    sigma : float or (p,) array_like
        Standard deviation of the measurement noise of each output sample (output units),
        one value or one per output (``per_output`` Gramians); > 0.

    Returns
    -------
    xarray.DataArray
        F, with W's dims and coordinates, in 1 / state^2 (``units`` attribute).
    """
    attrs = W.attrs
    if attrs.get("quadrature", "rectangle") != "rectangle":
        raise ValueError("W must use the rectangle rule (quadrature='rectangle')")
    if attrs.get("noise") == "independent":
        raise ValueError(
            "W is an independent-noise ensemble, whose Gramian is mostly the noise floor; "
            "use the deterministic Gramian or noise='common' for the sensitivity"
        )
    sigma = np.asarray(sigma, dtype=float)
    if not np.all(np.isfinite(sigma)) or np.any(sigma <= 0):
        raise ValueError(f"sigma must be finite and > 0, got {sigma.tolist()}")
    if sigma.ndim == 1:
        if "output" not in W.dims or sigma.size != W.sizes["output"]:
            raise ValueError(
                f"sigma has {sigma.size} values; one per output needs per-output Gramians "
                f"with {W.sizes.get('output', 'no')} outputs"
            )
        sigma = xr.DataArray(sigma, dims="output")
    elif sigma.ndim:
        raise ValueError(f"sigma must be a number or one per output, got shape {sigma.shape}")
    F = W / (sigma**2 * float(attrs["dt"]))
    F.attrs = {**attrs, "long_name": "Fisher information", "units": "1 / state^2"}
    return F.rename("F")
