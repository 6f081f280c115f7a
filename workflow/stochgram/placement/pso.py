"""A compact, vectorised global-best particle swarm optimiser (Kennedy & Eberhart 1995).

Every iteration evaluates the whole swarm in one call of the objective, which is where
the time goes for the placement problem. Constriction coefficients of Clerc & Kennedy
(inertia 0.7298, c1 = c2 = 1.49618) by default; positions are clipped to the bounds and
the velocity component that pushed a particle out is set to zero.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field, fields

import numpy as np

__all__ = ["PSOResult", "SwarmOptions", "pso"]


@dataclass(frozen=True)
class SwarmOptions:
    """The settings of one swarm run of :func:`pso` (the config's ``placement.pso``, apart
    from the number of runs and the seeding, which belong to the caller).

    Attributes
    ----------
    particles, iterations : int
        Swarm size and iterations.
    inertia, c1, c2 : float
        Inertia, cognitive and social coefficients (Clerc-Kennedy constriction by default).
    vmax : float
        Velocity limit as a fraction of the box size per coordinate.
    patience : int or None
        Stop after this many iterations without a lower best cost; None: never.
    """

    particles: int = 40
    iterations: int = 100
    inertia: float = 0.7298
    c1: float = 1.49618
    c2: float = 1.49618
    vmax: float = 0.2
    patience: int | None = None

    @classmethod
    def from_config(cls, section: Mapping) -> SwarmOptions:
        """The options from a config section that holds every field (other keys, e.g.
        ``runs``, are the caller's); a missing one is refused by name."""
        missing = [f.name for f in fields(cls) if f.name not in section]
        if missing:
            raise KeyError(f"the PSO settings lack {missing}")
        return cls(**{f.name: section[f.name] for f in fields(cls)})

    def kwargs(self) -> dict:
        """The options as :func:`pso`'s keyword arguments."""
        return asdict(self)


@dataclass
class PSOResult:
    """Best position and cost, and the best cost after every iteration."""

    x: np.ndarray
    cost: float
    history: list[float] = field(default_factory=list)
    evaluations: int = 0


def pso(
    f: Callable[[np.ndarray], np.ndarray],
    lb: np.ndarray,
    ub: np.ndarray,
    *,
    particles: int = 40,
    iterations: int = 100,
    rng: np.random.Generator,
    inertia: float = 0.7298,
    c1: float = 1.49618,
    c2: float = 1.49618,
    vmax: float = 0.2,
    init: np.ndarray | None = None,
    callback: Callable[[int, float], None] | None = None,
    patience: int | None = None,
) -> PSOResult:
    """Minimise ``f`` over the box ``[lb, ub]``.

    Parameters
    ----------
    f : callable
        ``f(X) -> costs`` for a swarm ``X`` of shape (particles, n).
    lb, ub : (n,) array_like
        Bounds.
    particles, iterations : int
        Swarm size and number of iterations.
    rng : numpy.random.Generator
        Source of every random number (seeded by the caller).
    inertia, c1, c2 : float
        Velocity update ``v <- inertia v + c1 r1 (pbest - x) + c2 r2 (gbest - x)``.
    vmax : float
        Velocity limit as a fraction of the box size.
    init : (k, n) array_like, optional
        Positions for the first k particles (the rest uniform in the box).
    callback : callable, optional
        ``callback(iteration, best_cost)`` after every iteration.
    patience : int, optional
        Stop after this many consecutive iterations without a lower best cost (None: run
        all ``iterations``). The draws are those of the full run, so the result equals the
        full run's whenever the best would not have improved later.
    """
    lb, ub = np.asarray(lb, float), np.asarray(ub, float)
    if lb.shape != ub.shape or np.any(ub <= lb):
        raise ValueError("need lb < ub of equal shapes")
    if particles < 2 or iterations < 1:
        raise ValueError("need at least 2 particles and 1 iteration")
    if patience is not None and patience < 1:
        raise ValueError(f"patience must be >= 1 or None, got {patience}")
    span = ub - lb
    x = lb + rng.random((particles, lb.size)) * span
    if init is not None:
        init = np.clip(np.atleast_2d(init), lb, ub)[:particles]
        x[: init.shape[0]] = init
    v = (rng.random(x.shape) - 0.5) * span * vmax
    fx = np.asarray(f(x), dtype=float)
    pbest, pcost = x.copy(), fx.copy()
    g = int(np.argmin(pcost))
    history = [float(pcost[g])]
    stale = 0
    for it in range(iterations):
        r1, r2 = rng.random(x.shape), rng.random(x.shape)
        v = inertia * v + c1 * r1 * (pbest - x) + c2 * r2 * (pbest[g] - x)
        v = np.clip(v, -vmax * span, vmax * span)
        x = x + v
        out = (x < lb) | (x > ub)
        x = np.clip(x, lb, ub)
        v[out] = 0.0
        fx = np.asarray(f(x), dtype=float)
        better = fx < pcost
        pbest[better], pcost[better] = x[better], fx[better]
        g = int(np.argmin(pcost))
        history.append(float(pcost[g]))
        if callback is not None:
            callback(it + 1, history[-1])
        stale = stale + 1 if history[-1] >= history[-2] else 0
        if patience is not None and stale >= patience:
            break
    return PSOResult(pbest[g].copy(), float(pcost[g]), history, particles * len(history))
