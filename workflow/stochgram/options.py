"""The options of a Gramian or Fisher-information build: its process noise and its integration.

:func:`stochgram.empirical_gramian` and :func:`stochgram.fisher.fisher_information` take one
:class:`Noise` and one :class:`Integration` instead of ten keyword arguments, so that a caller
(e.g. a workflow reading a config) spells each setting once. Both check their fields when
they are made.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .checks import integer, one_of

__all__ = ["METHODS", "PATHS", "QUADRATURES", "Integration", "Noise"]

#: How the 2m simulations of a build draw their noise.
PATHS = ("independent", "common")
#: Integrators: Euler--Maruyama, or classical RK4 (deterministic only).
METHODS = ("euler", "rk4")
#: Weights of the output samples.
QUADRATURES = ("rectangle", "trapezoid")


@dataclass(frozen=True)
class Noise:
    """Process noise ``G dW`` with ``E[dW dW^T] = Q dt``, and the Monte Carlo ensemble.

    Attributes
    ----------
    Q : (q, q) array_like, optional
        Wiener covariance rate (symmetric PSD, units of state^2 / time per noise input);
        None or 0 for the deterministic Gramian.
    G : (n, q) array_like, optional
        Noise input matrix; identity if None.
    builds : int
        Number of stochastic builds K (the deterministic Gramian is repeated K times).
    seed : int, sequence of int or SeedSequence
        Root seed of the noise streams; build b uses child ``first_build + b``.
    first_build : int
        Index of the first build's stream (to split an ensemble into chunks).
    paths : {"independent", "common"}
        ``"independent"`` (the paper's 2n-simulation method): each simulation of a build
        has its own noise path, so part of W is the noise floor
        (:func:`stochgram.noise.noise_floor`); ``"common"``: the simulations of a build
        share one path (common random numbers).
    """

    Q: Any = None
    G: Any = None
    builds: int = 1
    seed: Any = 0
    first_build: int = 0
    paths: str = "independent"

    def __post_init__(self):
        object.__setattr__(self, "builds", integer(self.builds, "builds", 1))
        object.__setattr__(self, "first_build", integer(self.first_build, "first_build", 0))
        one_of(self.paths, PATHS, "paths")


@dataclass(frozen=True)
class Integration:
    """How the simulations are stepped and the output samples weighted.

    Attributes
    ----------
    method : {"euler", "rk4"}
        Euler--Maruyama, or RK4 (deterministic only).
    substeps : int
        Integration steps per output interval.
    quadrature : {"rectangle", "trapezoid"}
        Weights of the output samples (rectangle: ``dt`` each, as in the definition).
    block : int
        Output samples accumulated per batched matrix product (memory against speed; the
        result does not depend on it).
    """

    method: str = "euler"
    substeps: int = 1
    quadrature: str = "rectangle"
    block: int = 256

    def __post_init__(self):
        one_of(self.method, METHODS, "method")
        one_of(self.quadrature, QUADRATURES, "quadrature")
        object.__setattr__(self, "substeps", integer(self.substeps, "substeps", 1))
        object.__setattr__(self, "block", integer(self.block, "block", 1))


def checked(noise, integration) -> tuple[Noise, Integration]:
    """The options, defaulted and type-checked (a string where a :class:`Noise` belongs is
    the old ``noise=`` keyword: its value is now ``Noise(paths=...)``)."""
    noise = Noise() if noise is None else noise
    integration = Integration() if integration is None else integration
    if not isinstance(noise, Noise):
        raise TypeError(
            f"noise must be a stochgram.Noise, got {noise!r} (the paths of a build are "
            f"Noise(paths={noise!r}) when it is one of {PATHS})"
        )
    if not isinstance(integration, Integration):
        raise TypeError(f"integration must be a stochgram.Integration, got {integration!r}")
    return noise, integration
