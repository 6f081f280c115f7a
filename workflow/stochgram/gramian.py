"""Empirical (and stochastic empirical) observability Gramians.

For states of interest ``i = 1..m`` the initial state is perturbed by ``+eps_i e_i``
and ``-eps_i e_i`` and the system simulated, giving outputs ``y^{+i}, y^{-i}``. On the
output grid ``t_k = t_0 + k dt``, ``k = 0..N``,

    W_ij = dt / (4 eps_i eps_j) * sum_k (y^{+i}_k - y^{-i}_k)^T (y^{+j}_k - y^{-j}_k),

the rectangle-rule form of ``(1/4 eps^2) int Phi^T Phi dt`` (``Integration(quadrature=
"trapezoid")`` halves the two end samples instead). For a stochastic build
(``Noise(Q=...)``) each of the ``2m`` simulations has its own, independent noise
sequence (the "2n-simulation" method of the paper), so every build is positive
semi-definite by construction. A Monte Carlo ensemble of ``Noise.builds`` such Gramians is
returned; build ``b`` draws its noise from child ``b`` of ``SeedSequence(seed)``, so it
does not depend on how many builds are computed together.

W is accumulated while stepping, in blocks of output samples, so memory does not grow
with the horizon.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING

import numpy as np

from .compiled import core as compiled
from .noise import noise_floor
from .noise_sources import noise_streams
from .options import PATHS, Integration, Noise, checked
from .perturbations import Perturbations, perturbations, perturbed_initial_states
from .simulate import Dynamics, iterate

if TYPE_CHECKING:
    import xarray as xr

__all__ = [
    "NOISE",
    "empirical_gramian",
    "gramian_from_differences",
    "output_differences",
]

#: Noise treatments of a stochastic build (:data:`stochgram.options.PATHS`).
NOISE = PATHS

Output = Callable[[np.ndarray], np.ndarray]


def gramian_from_differences(D, weights, eps, *, per_output: bool = False) -> np.ndarray:
    """The empirical Gramian of output differences: the one kernel of the library.

    ``W_ij = sum_k w_k (D_ik . D_jk) / (4 eps_i eps_j)`` with ``D_ik = y^{+i}(t_k) -
    y^{-i}(t_k)``: the quadrature of ``(1/4 eps^2) int Phi^T Phi dt``.

    Parameters
    ----------
    D : (..., m, T, p) array_like
        Output differences of the m states of interest at T samples of p outputs.
    weights : (T,) array_like
        Quadrature weights of the samples (units of time).
    eps : float or (m,) array_like
        Perturbation sizes (units of the states).
    per_output : bool
        Return one Gramian per output, shape (..., p, m, m), instead of their sum
        (..., m, m).
    """
    D = np.asarray(D, dtype=float)
    eps = np.broadcast_to(np.asarray(eps, dtype=float), (D.shape[-3],))
    w = np.asarray(weights, dtype=float)
    if w.shape != (D.shape[-2],):
        raise ValueError(f"weights must have one entry per sample ({D.shape[-2]}), got {w.shape}")
    # C order, so that each matrix product sums in the same order whatever the batch: a
    # chunk of builds gives the same bits as the whole ensemble (a strided B let the
    # product's summation order depend on the number of builds, by an ulp)
    B = np.ascontiguousarray(D * ((1.0 / (2.0 * eps))[:, None, None] * np.sqrt(w)[None, :, None]))
    if per_output:
        B = np.ascontiguousarray(np.moveaxis(B, -1, -3))  # (..., p, m, T)
        return B @ np.swapaxes(B, -1, -2)
    B = B.reshape(*B.shape[:-2], -1)
    return B @ np.swapaxes(B, -1, -2)


def output_differences(
    f: Dynamics,
    h: Output,
    plan: Perturbations,
    *,
    u=None,
    G=None,
    Q=None,
    seed=0,
    method: str = "euler",
    substeps: int = 1,
    first_build: int = 0,
    block: int = 256,
    noise: str = "independent",
) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Simulate the 2m perturbed trajectories of each build; yield their output differences.

    Yields ``(k, D)`` for consecutive blocks of output samples: the sample indices ``k``
    (count,) and ``D`` (K, m, count, p) with ``D[b, i] = y^{+i} - y^{-i}`` of build b.
    Memory is bounded by the block, not by the horizon. Arguments as in
    :func:`empirical_gramian`; build b draws its noise from child ``first_build + b`` of
    ``SeedSequence(seed)``.
    """
    if noise not in NOISE:
        raise ValueError(f"noise must be one of {NOISE}, got {noise!r}")
    K, m, n, t = plan.K, len(plan.idx), plan.x0.size, plan.t
    X0 = np.broadcast_to(perturbed_initial_states(plan.x0, plan.idx, plan.eps), (K, 2 * m, n))
    X0 = X0.copy()
    y0 = np.asarray(h(X0))
    if y0.ndim < 3 or y0.shape[:2] != (K, 2 * m):
        raise ValueError(
            f"h(x) must map states of shape (..., n) to outputs (..., p); for x of shape "
            f"{X0.shape} it returned shape {y0.shape}"
        )
    rngs = None
    if plan.stochastic:
        ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
        rngs = noise_streams(ss, first_build + K)[first_build:]
    block = max(1, min(int(block), t.size))
    xbuf = np.empty((block, K, 2 * m, n))  # states of one block of output samples

    def differences(count: int, k_last: int):
        ks = np.arange(k_last - count + 1, k_last + 1)
        y = np.asarray(h(xbuf[:count]))  # (count, K, 2m, p)
        if y.shape != (count, *y0.shape):
            raise ValueError(
                f"h(x) returned shape {y.shape} for states of shape "
                f"{xbuf[:count].shape}; expected {(count, *y0.shape)}"
            )
        D = (y[:, :, 0::2] - y[:, :, 1::2]).transpose(1, 2, 0, 3)  # (K, m, count, p)
        return ks, _finite(D, ks, t, first_build)

    if compiled.fused(f, h, method, u):
        args = (f, h, plan, X0, u, G, Q, rngs, substeps, block, noise)
        for ks, D in compiled.gramian_differences(*args):
            yield ks, _finite(D, ks, t, first_build)
        return
    fill = 0
    for k, _, x in iterate(
        f,
        X0,
        t,
        u=u,
        G=G,
        Q=Q,
        rngs=rngs,
        substeps=substeps,
        method=method,
        check_finite=False,
        common_noise=noise == "common",
    ):
        xbuf[fill] = x
        fill += 1
        if fill == block:
            yield differences(fill, k)
            fill = 0
    if fill:
        yield differences(fill, t.size - 1)


def _finite(D: np.ndarray, ks: np.ndarray, t: np.ndarray, first_build: int) -> np.ndarray:
    if not np.all(np.isfinite(D)):
        b, j = np.argwhere(~np.all(np.isfinite(D), axis=(1, 3)))[0]
        raise FloatingPointError(
            f"state or output is non-finite in build {first_build + int(b)} at output "
            f"step {int(ks[j])} (t = {t[ks[j]]:.6g})"
        )
    return D


def empirical_gramian(
    f: Dynamics,
    h: Output,
    x0,
    t,
    eps,
    *,
    states: Sequence[int | str] | None = None,
    state_names: Sequence[str] | None = None,
    u=None,
    noise: Noise | None = None,
    integration: Integration | None = None,
    per_output: bool = False,
) -> xr.DataArray:
    """Empirical observability Gramian, deterministic or as a stochastic ensemble.

    Parameters
    ----------
    f : callable
        Drift ``f(x, u, t) -> dx/dt`` vectorised over the leading axes of ``x`` (…, n).
    h : callable
        Output map ``h(x) -> y`` vectorised over leading axes, returning (…, p).
    x0 : (n,) array_like
        Nominal initial state at ``t[0]``.
    t : (N + 1,) array_like
        Uniform output grid (time unit of ``f``); the sum runs over all its samples.
    eps : float or (m,) array_like
        Perturbation size(s) > 0, in the units of the states of interest.
    states : sequence of int or str, optional
        States of interest (indices, or names from ``state_names``); all by default.
    u : None, callable or array
        Input, as in :func:`stochgram.simulate.iterate`.
    state_names : sequence of str, optional
        Names of all ``n`` states (used for the coordinates).
    noise : Noise, optional
        The process noise and the ensemble (:class:`stochgram.Noise`: ``Q``, ``G``,
        ``builds``, ``seed``, ``first_build`` and ``paths``, independent or common); None
        for the deterministic Gramian. With ``paths="independent"`` (the paper's
        2n-simulation method) each of the 2m simulations of a build has its own noise
        path, so part of W is the energy of the difference of two independent noise
        responses (the noise floor, :func:`stochgram.noise.noise_floor`); with
        ``"common"`` the 2m simulations of a build share one path (common random
        numbers): W is the Gramian of the sensitivity along that noisy trajectory.
    integration : Integration, optional
        :class:`stochgram.Integration`: the integrator (Euler--Maruyama, or RK4 when
        deterministic), the substeps per output interval, the quadrature of the output
        samples and the block size of the batched sums; its defaults if None.
    per_output : bool
        One Gramian per output: dims ``(build, output, row, col)``; their sum over
        ``output`` is the Gramian of all outputs.

    Returns
    -------
    xarray.DataArray
        Dims ``("build", "row", "col")`` (``per_output``: ``("build", "output", "row",
        "col")``); units of output^2 * time / state^2. Attributes record eps, Q, dt, t0,
        t1, seed, states, method, substeps, quadrature and noise; for an independent-noise
        ensemble of at least two builds also ``noise_floor`` (m,) or (p, m), the estimate of
        :func:`stochgram.noise.noise_floor` from these builds, and ``noise_share``, its
        share of the mean diagonal.

    Raises
    ------
    ValueError
        For eps <= 0, wrong shapes, a non-PSD ``Q``, an output of the wrong shape, or a
        non-uniform grid. ``FloatingPointError`` if a trajectory becomes non-finite
        (the message names the build and output step).
    """
    opts, integ = checked(noise, integration)
    G, Q, seed, paths = opts.G, opts.Q, opts.seed, opts.paths
    plan = perturbations(
        x0,
        t,
        eps,
        states=states,
        state_names=state_names,
        G=G,
        Q=Q,
        builds=opts.builds,
        quadrature=integ.quadrature,
    )
    w, eps = plan.weights, plan.eps
    K, m = plan.K, len(plan.idx)
    W = W_mean = None
    for ks, D in output_differences(
        f,
        h,
        plan,
        u=u,
        G=G,
        Q=Q,
        seed=seed,
        method=integ.method,
        substeps=integ.substeps,
        first_build=opts.first_build,
        block=integ.block,
        noise=paths,
    ):
        inc = gramian_from_differences(D, w[ks], eps, per_output=per_output)
        inc_mean = gramian_from_differences(D.mean(axis=0), w[ks], eps, per_output=per_output)
        W = inc if W is None else W + inc
        W_mean = inc_mean if W_mean is None else W_mean + inc_mean
    # Round-off check: RMS output difference per state against the output's magnitude. The
    # builds' mean energy sum_k w_k |D_ik|^2 is 4 eps_i^2 times the mean diagonal of W.
    diagonal = W.diagonal(axis1=-2, axis2=-1).reshape(K, -1, m)
    diag_energy = diagonal.sum(axis=(0, 1)) / K * (4.0 * np.asarray(eps) ** 2)
    rms_diff = np.sqrt(np.clip(diag_energy, 0, None) / w.sum())
    small = (rms_diff > 0) & (rms_diff < 1e-8 * _output_scale(h, plan))
    if np.any(small):
        warnings.warn(
            f"eps may be too small: for states {[plan.idx[i] for i in np.flatnonzero(small)]} "
            f"the RMS output difference is below 1e-8 of the output magnitude, so round-off "
            f"can dominate the Gramian",
            RuntimeWarning,
            stacklevel=2,
        )
    W = 0.5 * (W + np.swapaxes(W, -1, -2))
    floor = None
    if plan.stochastic and paths == "independent" and K >= 2:
        floor = noise_floor(np.moveaxis(W, 0, -3), W_mean)  # builds on axis -3
    if K != plan.builds:
        W = np.repeat(W, plan.builds, axis=0)
    names = plan.names
    attrs = {
        "long_name": "empirical observability Gramian",
        "units": "output^2 s / state^2",
        "eps": eps,
        "Q": "none" if not plan.stochastic else repr(np.asarray(Q, dtype=float).tolist()),
        "dt": float(plan.t[1] - plan.t[0]),
        "t0": float(plan.t[0]),
        "t1": float(plan.t[-1] - plan.t[0]),
        "seed": repr(seed.entropy if isinstance(seed, np.random.SeedSequence) else seed),
        "states": names,
        "method": integ.method,
        "substeps": integ.substeps,
        "quadrature": integ.quadrature,
        "stochastic": int(plan.stochastic),
        "first_build": opts.first_build,
        "noise": paths if plan.stochastic else "none",
    }
    if floor is not None:
        attrs["noise_floor"] = floor
        attrs["noise_share"] = floor / W.diagonal(axis1=-2, axis2=-1).mean(axis=0)
    dims = ("build", "output", "row", "col") if per_output else ("build", "row", "col")
    coords = {
        "build": np.arange(opts.first_build, opts.first_build + plan.builds),
        "row": names,
        "col": names,
    }
    if per_output:
        coords["output"] = np.arange(W.shape[1])
    import xarray as xr  # here, not at import: jobs that only read arrays skip its 0.5 s

    return xr.DataArray(W, dims=dims, coords=coords, attrs=attrs, name="W")


def _output_scale(h: Output, plan: Perturbations) -> float:
    """The output magnitude at the nominal initial state (for the round-off check)."""
    return max(float(np.abs(np.asarray(h(plan.x0[None]))).max()), np.finfo(float).tiny)
