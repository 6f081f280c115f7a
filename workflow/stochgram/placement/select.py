"""Sensor selection for any system: choose r of p candidate outputs by their Gramians.

A problem is a set of candidate outputs (sensors, :class:`~.candidates.Candidates`), each
with an ensemble of per-output Gramians, shape (p, K, n, n) (e.g.
:func:`stochgram.empirical_gramian` with ``per_output=True``); a layout's Gramian is the
sum over its outputs, and its cost the ensemble mean of an :class:`~.objectives.Objective`.
Optional coordinates (p, d) with the smallest allowed spacing ``d_allowed`` restrict the
layouts (the library's spacing rule, :func:`stochgram.geometry.far_enough`).

Every method has one interface, ``fn(candidates, r, objective, **options) -> (indices,
info)``, and one registry entry (:class:`Method`; its key is the name every results file
uses, and the figures' styles are in :mod:`stochgram.plotting`); :func:`select` runs any of them
and returns a :class:`Selection` with the certificate (the relaxation bound and the gap).
Continuous domains (sensors anywhere in a box, e.g. the wing) have their own method, the
registry's ``pso_ipm`` (:func:`stochgram.placement.continuous.pso_ipm` on a
:class:`~stochgram.placement.continuous.Domain`).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..checks import integer, one_of, require
from .candidates import Candidates, candidate_gramians
from .objectives import RELAXABLE, Objective, make_objective

__all__ = [
    "REGISTRY",
    "Candidates",
    "Method",
    "Selection",
    "certificate_bound",
    "exhaustive",
    "greedy",
    "methods",
    "register",
    "round_relaxed",
    "select",
    "swap_search",
]


def greedy(c: Candidates, r: int, objective: Objective, **_) -> tuple[list[int], dict]:
    """Add the candidate that lowers the cost most, keeping the spacing, r times."""
    chosen: list[int] = []
    W = np.zeros(c.gramians.shape[1:])
    for _ in range(r):
        cand = np.flatnonzero(c.allowed(chosen))
        if cand.size == 0:
            raise ValueError(f"no feasible candidate left for sensor {len(chosen) + 1} of {r}")
        k = int(cand[np.argmin(objective(W[None] + c.gramians[cand]))])
        chosen.append(k)
        W = W + c.gramians[k]
    return chosen, {}


def swap_search(
    c: Candidates, r: int, objective: Objective, start=None, max_passes: int = 20, **_
) -> tuple[list[int], dict]:
    """1-swap local search from ``start`` (greedy by default): replace a chosen candidate by
    the best feasible one while that lowers the cost."""
    chosen = list(greedy(c, r, objective)[0] if start is None else start)
    cost = float(objective(c.layout_gramians(chosen)))
    passes = 0
    for _ in range(max_passes):
        passes += 1
        improved = False
        for i in range(r):
            rest = chosen[:i] + chosen[i + 1 :]
            W_rest = c.layout_gramians(rest) if rest else np.zeros(c.gramians.shape[1:])
            cand = np.flatnonzero(c.allowed(rest))
            if cand.size == 0:
                continue
            vals = objective(W_rest[None] + c.gramians[cand])
            j = int(np.argmin(vals))
            if vals[j] < cost * (1 - 1e-12) - 1e-300 and cand[j] not in chosen:
                chosen[i], cost, improved = int(cand[j]), float(vals[j]), True
        if not improved:
            break
    return chosen, {"passes": passes}


def exhaustive(
    c: Candidates, r: int, objective: Objective, limit: int = 2_000_000, batch: int = 4096, **_
) -> tuple[list[int], dict]:
    """Every feasible r-subset (at most ``limit`` of them), in batches."""
    from math import comb

    total = comb(c.p, r)
    if total > limit:
        raise ValueError(f"exhaustive search of {total} subsets exceeds limit = {limit}")
    best, best_cost, feasible = None, np.inf, 0
    combos = itertools.combinations(range(c.p), r)
    while True:
        block = np.array(list(itertools.islice(combos, batch)), dtype=int)
        if block.size == 0:
            break
        if c.coords is not None and c.d_allowed > 0 and r > 1:
            from ..geometry import far_enough, min_distance

            block = block[far_enough(min_distance(c.coords[block]), c.d_allowed)]
        if block.size == 0:
            continue
        feasible += block.shape[0]
        vals = objective(c.gramians[block].sum(axis=1))
        j = int(np.argmin(vals))
        if vals[j] < best_cost:
            best, best_cost = block[j].tolist(), float(vals[j])
    if best is None:
        raise ValueError(f"no feasible layout of {r} candidates")
    return best, {"subsets": int(feasible)}


def round_relaxed(
    c: Candidates, gamma: np.ndarray, r: int, objective: Objective
) -> tuple[list[int], dict]:
    """Round a relaxed design: the r largest weights ``gamma`` that keep the spacing, then
    1-swaps (:func:`swap_search`)."""
    chosen: list[int] = []
    free = c.allowed([])
    for k in np.argsort(-np.asarray(gamma)):
        if len(chosen) == r:
            break
        if free[k]:
            chosen.append(int(k))
            free &= c.allowed([int(k)])
    if len(chosen) < r:
        raise ValueError(f"cannot round to {r} candidates that keep the spacing")
    return swap_search(c, r, objective, start=chosen)


def relaxation(c: Candidates, r: int, objective: Objective, **_) -> tuple[list[int], dict]:
    """Convex relaxation of a relaxable objective (:data:`RELAXABLE`), then
    :func:`round_relaxed`."""
    if objective.name not in RELAXABLE:
        raise ValueError(f"no convex relaxation of {objective.name!r}; use one of {RELAXABLE}")
    require("cvxpy", "placement", "method='relaxation'")
    from .relax import relax

    # the spacing's cliques as in certificate_bound (not for nu, whose relaxation the cliques
    # do not tighten there), so that the relaxed design sees the spacing and its bound is the
    # certificate every other method reports
    cliques = None if objective.name == "nu" else c.cliques()
    rel = relax(c.gramians, r, objective.name, cliques=cliques)
    if rel["gamma"] is None:
        raise RuntimeError(f"the relaxation ended {rel['status']}")
    chosen, info = round_relaxed(c, rel["gamma"], r, objective)
    return chosen, {**info, "bound": rel["bound"]}


@dataclass(frozen=True)
class Method:
    """A registered selection method.

    Attributes
    ----------
    name : str
        The registry key: the name results files use for the method.
    label : str
        What figures and tables call it.
    fn : callable or None
        ``fn(candidates, r, objective, **options) -> (indices, info)``; None for a method
        run elsewhere (the continuous sweep and its baselines).
    kind : str
        ``"discrete"`` (candidate outputs) or ``"continuous"`` (positions in a domain).
    stage_of : str or None
        The method this one is an intermediate stage of (``pso`` of ``pso_ipm``): scored
        and stored, but not a method to compare against.
    """

    name: str
    label: str
    fn: Callable | None = None
    kind: str = "discrete"
    stage_of: str | None = None


REGISTRY: dict[str, Method] = {}


def register(
    name: str, label: str, fn=None, kind: str = "discrete", stage_of: str | None = None
) -> Method:
    """Add a method to the registry (see :class:`Method`) and return its entry."""
    one_of(kind, ("discrete", "continuous"), "kind")
    REGISTRY[name] = Method(name, label, fn, kind, stage_of)
    return REGISTRY[name]


def methods(present=None, stages: bool = False) -> list[str]:
    """Registry keys in registration order: those in ``present`` (any iterable of names, e.g.
    a results table's method column) if given, intermediate stages only if ``stages``."""
    keep = None if present is None else set(present)
    return [
        k
        for k, m in REGISTRY.items()
        if (keep is None or k in keep) and (stages or m.stage_of is None)
    ]


register("greedy", "greedy", greedy)
register("grid", "grid (greedy + 1-swaps)", swap_search)
register("exhaustive", "exhaustive", exhaustive)
register("relaxation", "relaxation + rounding", relaxation)
# continuous domains (stochgram.placement.continuous) and the wing sweep's other entries
register("pso_ipm", "PSO + interior point", kind="continuous")
register("pso", "PSO", kind="continuous", stage_of="pso_ipm")
register("random", "best random", kind="continuous")
register("pysensors_qr", "PySensors GQR")


def certificate_bound(c: Candidates, r: int, objective: Objective) -> float | None:
    """A lower bound on the cost of every r-candidate layout (None if no solver proved one).

    nu, det_root, log_det, trace_inv: the convex relaxation (with the spacing's cliques,
    :meth:`.candidates.Candidates.cliques`, except for nu); kappa: the mean over builds of
    each build's relaxed minimum; combined (kappa + w_nu nu): the sum of both bounds (the
    minimum of a sum is at least the sum of the minima). Only the 2 x 2 kappa bound needs no
    cvxpy.
    """
    from .kappa import kappa_bounds

    kappa_only = objective.name == "kappa" or (objective.name == "combined" and not objective.w_nu)
    if not kappa_only or c.gramians.shape[-1] > 2:
        require("cvxpy", "placement", "the certificate (certify=True)")

    def kappa():
        try:
            return float(np.mean(kappa_bounds(c.gramians, r)))
        except RuntimeError:
            return None

    if objective.name in RELAXABLE:
        from .relax import relax

        cliques = None if objective.name == "nu" else c.cliques()
        return relax(c.gramians, r, objective.name, cliques=cliques)["bound"]
    if objective.name == "kappa":
        return kappa()
    k = kappa()
    nu = 0.0
    if objective.w_nu:
        from .relax import relax

        nu = relax(c.gramians, r, "nu")["bound"]
    return None if k is None or nu is None else k + objective.w_nu * nu


@dataclass
class Selection:
    """The result of a selection method.

    Attributes
    ----------
    method : str
    outputs : list of int
        Indices of the chosen candidates.
    positions : ndarray or None
        Their coordinates (when the candidates have some).
    cost : float
        Ensemble-mean cost of the layout.
    build_costs : (K,) ndarray
        Per-build costs.
    bound : float or None
        Certified lower bound on every r-candidate layout's cost (``certify``).
    gap : float or None
        ``(cost - bound) / |bound|``.
    info : dict
        Method details.
    """

    method: str
    outputs: list
    positions: np.ndarray | None
    cost: float
    build_costs: np.ndarray
    bound: float | None = None
    gap: float | None = None
    info: dict = field(default_factory=dict)


def select(
    W,
    r: int,
    *,
    objective: str | Objective | None = None,
    w_nu: float | None = None,
    method: str = "greedy",
    coords=None,
    d_allowed: float = 0.0,
    certify: bool = True,
    dims: tuple[str, ...] | None = None,
    allow_indefinite: bool = False,
    **options,
) -> Selection:
    """Choose r candidate outputs by ``method`` (a key of :data:`REGISTRY`).

    Parameters
    ----------
    W : xarray.DataArray or array_like
        Per-output Gramians: :func:`stochgram.empirical_gramian` with ``per_output=True``
        (dims build, output, row, col; any order; ``candidate`` may stand for ``output``),
        or a plain array whose axes ``dims`` names. A plain array without ``dims`` is
        refused: (build, output, ...) and (output, build, ...) cannot be told apart.
        Each Gramian must be symmetric and positive semi-definite
        (:func:`stochgram.checks.symmetric_psd`).
    r : int
        Number of outputs to choose, 1..p.
    objective, w_nu
        :func:`~.objectives.make_objective`: ``"kappa"``, ``"nu"``, ``"det_root"``,
        ``"log_det"``, or ``w_nu`` alone for the combined kappa + w_nu nu.
    method : str
        ``"greedy"``, ``"grid"`` (greedy + 1-swaps), ``"exhaustive"`` (small p) or
        ``"relaxation"``.
    coords, d_allowed
        Candidate positions (p, d) and the smallest allowed distance between chosen ones.
    certify : bool
        Compute the certified bound and the gap (needs cvxpy, the ``placement`` extra;
        without it, pass ``certify=False``).
    dims : tuple of str, optional
        Names of the axes of a plain array ``W``, e.g. ``("candidate", "build", "row",
        "col")``.
    allow_indefinite : bool
        Accept candidate Gramians that are not positive semi-definite (see
        :class:`~.candidates.Candidates`).
    options
        Passed to the method (e.g. ``limit`` of exhaustive).
    """
    obj = make_objective(objective, w_nu)
    if method in REGISTRY and REGISTRY[method].kind == "continuous":
        raise ValueError(
            f"{method!r} places sensors in a continuous domain; use "
            "stochgram.placement.continuous.pso_ipm on a Domain"
        )
    if method not in REGISTRY or REGISTRY[method].fn is None:
        usable = [k for k, v in REGISTRY.items() if v.fn is not None]
        raise ValueError(f"unknown method {method!r}; choose one of {usable}")
    c = Candidates(candidate_gramians(W, dims), coords, d_allowed, allow_indefinite)
    r = integer(r, "r", 1, c.p)
    indices, info = REGISTRY[method].fn(c, r, obj, **options)
    Wl = c.layout_gramians(indices)
    build = obj.build_values(Wl)
    cost = float(build.mean())
    bound = info.pop("bound", None) if obj.name != "combined" else None
    if certify and bound is None:
        bound = certificate_bound(c, r, obj)
    gap = None if bound is None else (cost - bound) / abs(bound)
    return Selection(
        method,
        [int(k) for k in indices],
        None if c.coords is None else c.coords[indices],
        cost,
        build,
        bound,
        gap,
        info,
    )
