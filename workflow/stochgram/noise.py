"""The noise floor of independent-noise Gramian ensembles, and its removal.

In the paper's 2n-simulation method each perturbed simulation carries its own noise, so the
difference ``y^{+i} - y^{-i}`` holds the difference of two independent noise responses,
whose energy adds to the diagonal of every Gramian. For additive noise the ensemble mean is
``E[W] = W_det + diag(beta)``; :func:`noise_floor` estimates beta from the ensemble itself
and :func:`bias_corrected` removes it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bias_corrected", "noise_floor"]


def noise_floor(W: np.ndarray, W_mean: np.ndarray) -> np.ndarray:
    """Unbiased estimate of the noise floor of an independent-noise Gramian ensemble.

    With independent noise in each of the 2m simulations of a build, ``D_i = y^{+i} -
    y^{-i}`` carries the difference of two independent noise responses, and ``E[W_ii] =
    W(E[D])_ii + beta_i``: the diagonal holds the floor ``beta_i = sum_k w_k tr Cov(D_ik) /
    (4 eps_i^2)`` (off the diagonal the noise of different states is independent and
    averages out). For additive noise on a linear system ``beta_i = sum_k w_k 2 tr(C P_k
    C^T) / (4 eps_i^2)``, ``P_k`` the state covariance. The estimate from K builds is

        beta_i = K / (K - 1) (mean_b W_b,ii - W(mean_b D)_ii),

    the sample covariance of D across builds (unbiased). ``W - diag(beta)`` (see
    :func:`bias_corrected`) then has the mean ``W(E[D])``, the noise-free Gramian of a
    linear system.

    Parameters
    ----------
    W : (..., K, m, m) ndarray
        The builds' Gramians.
    W_mean : (..., m, m) ndarray
        The Gramian of the differences averaged over the K builds.

    Returns
    -------
    (..., m) ndarray
        beta, in the units of W.
    """
    W, W_mean = np.asarray(W, float), np.asarray(W_mean, float)
    K = W.shape[-3]
    if K < 2:
        raise ValueError("the noise floor needs at least two builds")
    mean_diag = W.diagonal(axis1=-2, axis2=-1).mean(axis=-2)
    return K / (K - 1) * (mean_diag - W_mean.diagonal(axis1=-2, axis2=-1))


def bias_corrected(W, floor=None):
    """``W - diag(beta)``: the independent-noise Gramians without their noise floor.

    ``floor`` (..., m) defaults to ``W.attrs["noise_floor"]`` of an ensemble returned by
    :func:`empirical_gramian`. Single corrected builds may be indefinite (their mean is
    unbiased); measures of them are then infinite.
    """
    import xarray as xr  # here, not at import (the core's array functions do without)

    if floor is None:
        if not isinstance(W, xr.DataArray) or "noise_floor" not in W.attrs:
            raise ValueError(
                "W carries no noise_floor (an independent-noise ensemble of 2+ builds)"
            )
        floor = W.attrs["noise_floor"]
    floor = np.asarray(floor, dtype=float)
    m = floor.shape[-1]
    out = W - floor[..., None, :] * np.eye(m)
    if isinstance(out, xr.DataArray):
        out.attrs.update(W.attrs, long_name="bias-corrected empirical observability Gramian")
    return out
