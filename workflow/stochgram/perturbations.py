"""The perturbation plan of an empirical Gramian: states of interest, +/- eps initial states,
output grid and quadrature weights, and whether the builds are stochastic."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .checks import integer
from .noise_sources import diffusion_factor

__all__ = ["Perturbations", "perturbations", "perturbed_initial_states"]


def _state_indices(states, n: int, state_names: Sequence[str] | None) -> list[int]:
    if states is None:
        return list(range(n))
    idx = []
    for s in states:
        if isinstance(s, str):
            if state_names is None or s not in state_names:
                raise ValueError(f"unknown state of interest {s!r}; state names: {state_names}")
            idx.append(list(state_names).index(s))
        else:
            i = int(s)
            if not 0 <= i < n:
                raise ValueError(f"state of interest index {i} is outside 0..{n - 1}")
            idx.append(i)
    if len(set(idx)) != len(idx):
        raise ValueError(f"states of interest repeat: {list(states)}")
    if not idx:
        raise ValueError("states of interest must not be empty")
    return idx


def perturbed_initial_states(x0: np.ndarray, idx: Sequence[int], eps: np.ndarray) -> np.ndarray:
    """Return the ``(2m, n)`` initial states ``x0 + eps_i e_i`` (even rows), ``x0 - eps_i e_i``.

    Parameters
    ----------
    x0 : (n,) ndarray
        Nominal initial state.
    idx : sequence of int
        Indices of the ``m`` states of interest.
    eps : (m,) ndarray
        Perturbation sizes, in the units of the corresponding states.
    """
    m = len(idx)
    X = np.tile(np.asarray(x0, dtype=float), (2 * m, 1))
    for j, i in enumerate(idx):
        X[2 * j, i] += eps[j]
        X[2 * j + 1, i] -= eps[j]
    return X


def _quadrature_weights(t: np.ndarray, quadrature: str) -> np.ndarray:
    dt = np.diff(t)
    if not np.all(dt > 0):
        raise ValueError("t must be strictly increasing")
    if not np.allclose(dt, dt[0], rtol=1e-9, atol=0.0):
        raise ValueError("the output grid t must be uniformly spaced")
    dt = dt[0]
    w = np.full(t.size, dt)
    if quadrature == "trapezoid":
        w[0] = w[-1] = 0.5 * dt
    elif quadrature != "rectangle":
        raise ValueError(f"quadrature must be 'rectangle' or 'trapezoid', got {quadrature!r}")
    return w


@dataclass
class Perturbations:
    """The validated setup of the 2m perturbed simulations of an ensemble.

    Attributes
    ----------
    x0 : (n,) ndarray
        Nominal initial state.
    idx : list of int
        Indices of the m states of interest.
    names : list of str
        Their names.
    eps : (m,) ndarray
        Perturbation sizes.
    t : (N + 1,) ndarray
        Output grid.
    weights : (N + 1,) ndarray
        Quadrature weights of the output samples.
    builds : int
        Builds requested; ``K`` of them are simulated (1 when deterministic).
    stochastic : bool
        Whether there is process noise.
    """

    x0: np.ndarray
    idx: list
    names: list
    eps: np.ndarray
    t: np.ndarray
    weights: np.ndarray
    builds: int
    stochastic: bool

    @property
    def K(self) -> int:
        return self.builds if self.stochastic else 1


def perturbations(
    x0, t, eps, *, states=None, state_names=None, G=None, Q=None, builds=1, quadrature="rectangle"
) -> Perturbations:
    """Validate the inputs of :func:`output_differences` (see there) before any work."""
    x0 = np.asarray(x0, dtype=float)
    if x0.ndim != 1:
        raise ValueError(f"x0 must be a 1-D state vector (n,), got shape {x0.shape}")
    n = x0.size
    if state_names is not None and len(state_names) != n:
        raise ValueError(f"state_names has {len(state_names)} names for a state of size {n}")
    idx = _state_indices(states, n, state_names)
    m = len(idx)
    eps = np.broadcast_to(np.asarray(eps, dtype=float), (m,)).copy()
    if not np.all(np.isfinite(eps)) or np.any(eps <= 0):
        raise ValueError(f"eps must be > 0 for every state of interest, got {eps.tolist()}")
    builds = integer(builds, "builds", 1)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(
            f"t must be a 1-D array of at least two output times (the Gramian integrates "
            f"over them), got shape {t.shape}"
        )
    if not np.all(np.isfinite(t)):
        raise ValueError("t has non-finite entries")
    names = [state_names[i] if state_names is not None else f"x{i}" for i in idx]
    return Perturbations(
        x0,
        idx,
        names,
        eps,
        t,
        _quadrature_weights(t, quadrature),
        builds,
        diffusion_factor(Q, G, n) is not None,
    )
