"""Gramian-based sensor selection and placement (paper Sec. 5), for any system.

:func:`select` chooses r of p candidate outputs from their per-output Gramian ensembles
(:func:`stochgram.empirical_gramian` with ``per_output=True``) by any registered method,
with a certified bound; :mod:`.objectives` holds the costs, :mod:`.relax` the convex
relaxations, :mod:`.pso` and :mod:`.refine` the continuous search.
"""

from .objectives import Objective, make_objective
from .select import REGISTRY, Selection, select

__all__ = ["REGISTRY", "Objective", "Selection", "make_objective", "select"]
