"""Argument checks of the public API: each error names the argument and what it expects.

One implementation of each rule, so that every function refuses a bad value the same way
(``builds=4.5`` is an error, never a silent 4), before any work is done.
"""

from __future__ import annotations

import importlib.util
import numbers

import numpy as np

__all__ = ["integer", "nonnegative", "one_of", "positive", "require", "symmetric_psd"]

#: Default relative tolerance of :func:`symmetric_psd`: float32 storage of a Gramian
#: (relative round-off 6e-8 per entry) moves its eigenvalues by up to about n times that
#: relative to the largest; 1e-6 covers n <= 16 with margin.
PSD_RTOL = 1e-6


def integer(value, name: str, minimum: int | None = None, maximum: int | None = None) -> int:
    """``value`` as an ``int``, refusing non-integers (bools and floats such as 4.0
    included) and values outside ``minimum..maximum``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    value = int(value)
    if (minimum is not None and value < minimum) or (maximum is not None and value > maximum):
        lo = "" if minimum is None else f"{minimum}"
        hi = "" if maximum is None else f"{maximum}"
        raise ValueError(f"{name} must be in {lo}..{hi}, got {value}")
    return value


def _real(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def nonnegative(value, name: str) -> float:
    """``value`` as a finite ``float`` >= 0 (NaN and infinity refused)."""
    value = _real(value, name)
    if value < 0:
        raise ValueError(f"{name} must be >= 0, got {value}")
    return value


def one_of(value, allowed: tuple, name: str):
    """``value`` if it is one of ``allowed``; otherwise a ValueError naming ``name``."""
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return value


def positive(value, name: str) -> float:
    """``value`` as a finite ``float`` > 0."""
    value = _real(value, name)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return value


def symmetric_psd(W: np.ndarray, name: str, rtol: float = PSD_RTOL, psd: bool = True) -> None:
    """Refuse Gramians (..., n, n) that are not symmetric, or (``psd``) not positive
    semi-definite, to ``rtol`` of each matrix's largest absolute entry / eigenvalue.

    Raises
    ------
    ValueError
        Naming ``name``, the first offending matrix's index and how far off it is.
    """
    W = np.asarray(W, dtype=float)
    if W.ndim < 2 or W.shape[-1] != W.shape[-2]:
        raise ValueError(f"{name} must have shape (..., n, n), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise ValueError(f"{name} has non-finite entries")
    scale = np.abs(W).max(axis=(-2, -1))
    asym = np.abs(W - np.swapaxes(W, -1, -2)).max(axis=(-2, -1))
    bad = asym > rtol * scale
    if np.any(bad):
        i = tuple(int(j) for j in np.argwhere(bad)[0])
        raise ValueError(
            f"{name} must be symmetric: matrix {i} differs from its transpose by "
            f"{asym[i]:.3g}, {asym[i] / scale[i]:.3g} of its largest entry (tolerance {rtol:g})"
        )
    if not psd:
        return
    from .measures import eigenvalues

    lam = eigenvalues(W)
    bad = lam[..., 0] < -rtol * np.abs(lam).max(axis=-1)
    if np.any(bad):
        i = tuple(int(j) for j in np.argwhere(bad)[0])
        raise ValueError(
            f"{name} must be positive semi-definite: matrix {i} has the eigenvalue "
            f"{lam[i][0]:.3g} (largest {lam[i][-1]:.3g}); pass allow_indefinite=True to "
            f"place sensors on such candidates anyway (their costs then follow "
            f"stochgram.measures, which treats an indefinite Gramian as singular)"
        )


def require(module: str, extra: str, what: str) -> None:
    """Raise ``ImportError`` naming the extra to install if the optional ``module`` is
    missing (checked without importing it)."""
    if importlib.util.find_spec(module) is None:
        raise ImportError(
            f"{what} needs the optional package {module}: pip install 'stochgram[{extra}]'"
        )
