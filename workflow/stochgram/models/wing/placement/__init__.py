"""Sensor placement on the wing (paper Sec. 5): the continuous problem and its sweep.

:mod:`.domain` holds the objective of sensors anywhere on the wing (bilinearly interpolated
stimuli), :mod:`.baselines` the layouts it is compared with, :mod:`.sweep` one case of the
sweep (PSO + interior point), :mod:`.score` the held-out scoring, :mod:`.certify` the
relaxation bounds and :mod:`.report` the summary and the paper's claims. The methods
themselves are generic (:mod:`stochgram.placement`).
"""

from .domain import PlacementProblem

__all__ = ["PlacementProblem"]
