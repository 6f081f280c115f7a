"""Opt-in compiled models (numba): the user's one-trajectory ``f1``, ``h1`` wrapped and
stepped in compiled loops (:mod:`.core`), the Kalman filter of a compiled model
(:mod:`.kalman`) and NumPy's normal numbers drawn in compiled code (:mod:`.normals`).

The library's own modules import the submodules (so that the workflow tracks their code);
this package re-exports the user-facing names.
"""

from .core import *  # noqa: F403 (the user-facing names)
from .core import __all__  # noqa: F401
