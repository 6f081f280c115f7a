"""stochgram: stochastic empirical observability Gramians and Gramian-based sensor placement.

Main entry points
-----------------
empirical_gramian
    Deterministic or stochastic (Monte Carlo ensemble) empirical observability Gramian
    of any vectorised nonlinear system ``dx = f(x, u, t) dt + G dW``.
Noise, Integration
    Its options: the process noise and ensemble, and how it is integrated.
simulate
    Batched Euler--Maruyama / RK4 simulation.
measures
    nu, kappa, det^(1/n), log det, trace and the combined cost ``kappa + w_nu nu``.
"""

from . import measures
from .gramian import empirical_gramian
from .options import Integration, Noise
from .simulate import simulate

__all__ = ["Integration", "Noise", "empirical_gramian", "measures", "simulate"]
try:  # the version lives in pyproject.toml only
    from importlib.metadata import PackageNotFoundError, version

    __version__ = version("stochgram")
except PackageNotFoundError:  # running from a checkout without installing
    __version__ = "unknown"
