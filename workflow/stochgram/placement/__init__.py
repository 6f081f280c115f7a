"""Gramian-based sensor selection and placement (paper Sec. 5), for any system.

:func:`select` chooses r of p candidate outputs from their per-output Gramian ensembles
(:func:`stochgram.empirical_gramian` with ``per_output=True``) by any registered method,
with a certified bound; :func:`pso_ipm` places sensors anywhere in a continuous
:class:`Domain`. :mod:`.objectives` holds the costs, :mod:`.relax` the convex relaxations,
:mod:`.pso` and :mod:`.refine` the continuous search.
"""

from .continuous import Domain, pso_ipm
from .objectives import Objective, make_objective
from .pso import SwarmOptions
from .select import REGISTRY, Selection, select

__all__ = [
    "REGISTRY",
    "Domain",
    "Objective",
    "Selection",
    "SwarmOptions",
    "make_objective",
    "pso_ipm",
    "select",
]
