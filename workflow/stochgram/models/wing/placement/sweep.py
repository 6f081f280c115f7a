"""One case of the placement sweep (r sensors, weight w_nu): PSO runs, interior-point
refinement and the baselines that depend on the weight, all scored by the same
ensemble-mean objective. PySensors' GQR does not depend on the weight: it is computed once
per r and added with :func:`add_baseline` (the workflow's ``placement_layouts`` job)."""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from ....geometry import far_enough, max_sensors, min_distance
from ....placement.continuous import pso_ipm
from ....placement.pso import SwarmOptions
from ....placement.select import REGISTRY, Selection
from ....seeds import job_seed
from .baselines import greedy, grid, random_layouts
from .domain import PlacementProblem

__all__ = [
    "CaseOptions",
    "add_baseline",
    "case_seeds",
    "case_weight",
    "check_feasible",
    "run_case",
]

log = logging.getLogger(__name__)


def check_feasible(problem: PlacementProblem, r: int) -> None:
    """Raise if ``r`` sensors cannot be ``d_allowed`` apart on the wing (see max_sensors)."""
    lb, ub = problem.bounds
    d = problem.d_allowed
    if r < 1:
        raise ValueError(f"the number of sensors must be >= 1, got {r}")
    if d <= 0:
        raise ValueError(f"d_allowed must be > 0, got {d}")
    bound = max_sensors(*(ub - lb), d)
    if r > bound:
        raise ValueError(
            f"cannot place {r} sensors at least d_allowed = {d * 1e3:g} mm apart on the "
            f"wing: at most {bound} fit"
        )
    if r > problem.nodes().shape[0]:
        raise ValueError(f"r = {r} exceeds the {problem.nodes().shape[0]} candidate nodes")


def case_seeds(seed, r: int, w_nu: float) -> tuple[np.random.SeedSequence, ...]:
    """The seeds of case (r, w_nu) from the config's ``seed``: the PSO runs' and the random
    baseline's (:func:`stochgram.seeds.job_seed` labels), as the workflow draws them."""
    label = ("placement", f"r={r}", f"w={w_nu:g}")
    return job_seed(seed, *label), job_seed(seed, *label, "random")


def case_weight(path) -> float:
    """w_nu of a case file named as the workflow names them (``.../r{r}_w{w_nu}.json``)."""
    return float(str(path).rsplit("_w", 1)[1].removesuffix(".json"))


@dataclass(frozen=True)
class CaseOptions:
    """How :func:`run_case` optimises a case.

    Attributes
    ----------
    swarm : SwarmOptions
        The settings of each PSO run.
    runs : int
        PSO runs per case.
    seed_with_grid, seed_with_random : bool
        Whether the first run's swarm holds the grid layout and the best random layout.
    refine_maxiter : int
        Iterations of the interior-point refinement.
    random_count : int
        Random layouts drawn for the random baseline.
    """

    swarm: SwarmOptions
    runs: int
    seed_with_grid: bool
    seed_with_random: bool
    refine_maxiter: int
    random_count: int

    @classmethod
    def from_config(cls, pso: Mapping, refine: Mapping, random_layouts: int) -> CaseOptions:
        """From the config's ``placement.pso`` and ``placement.refine`` sections and its
        number of random layouts (each key read once, here and in
        :meth:`SwarmOptions.from_config`)."""
        return cls(
            swarm=SwarmOptions.from_config(pso),
            runs=int(pso["runs"]),
            seed_with_grid=bool(pso["seed_with_grid"]),
            seed_with_random=bool(pso["seed_with_random"]),
            refine_maxiter=int(refine["maxiter"]),
            random_count=int(random_layouts),
        )


def run_case(
    problem: PlacementProblem,
    r: int,
    *,
    seed: np.random.SeedSequence,
    random_seed: np.random.SeedSequence,
    options: CaseOptions,
    Wn: np.ndarray | None = None,
) -> dict:
    """Optimise one case (:class:`CaseOptions`); return a JSON-ready dict (positions in m).

    PSO run k draws from child k of ``seed``; the random baseline from ``random_seed``, so
    that neither depends on the other's settings (e.g. the number of runs). The first run's
    swarm holds the grid layout and the best random layout (``seed_with_grid``,
    ``seed_with_random``): a swarm seeded with the grid layout alone converges to it and can
    miss a better region between the nodes that random draws find (r = 1, w_nu = 0).
    ``Wn`` are the node Gramians (p, K, 2, 2) if already computed
    (:meth:`PlacementProblem.node_gramians`).
    """
    check_feasible(problem, r)
    if problem.compiled is None:  # many small batches of point Gramians: the compiled loop
        problem = replace(problem, compiled=True)
    start = time.perf_counter()
    Wn = problem.node_gramians() if Wn is None else Wn
    first = greedy(problem, r, Wn)  # also the grid search's start
    base = {"greedy": first, "grid": grid(problem, r, Wn, start=first.outputs)}
    o = options
    rngs = [np.random.default_rng(s) for s in seed.spawn(o.runs)]  # PSO run k: child k
    base["random"] = random_layouts(problem, r, o.random_count, np.random.default_rng(random_seed))
    log.info(
        "r=%d w_nu=%g baselines: %s",
        r,
        problem.w_nu,
        {k: round(v.cost, 4) for k, v in base.items()},
    )

    chosen = {"grid": o.seed_with_grid, "random": o.seed_with_random}
    seeds = [base[k].positions for k, on in chosen.items() if on]
    init = np.stack(seeds) if seeds else None
    sel = pso_ipm(
        problem.domain(),
        r,
        rngs,
        swarm=o.swarm,
        init=init,
        refine_maxiter=o.refine_maxiter,
        log=log.info,
    )
    if not far_enough(min_distance(sel.positions[None]), problem.d_allowed)[0]:
        raise ValueError(
            f"r = {r}, w_nu = {problem.w_nu:g}: the optimised layout violates the spacing "
            f"d_allowed = {problem.d_allowed:g} m with cost {sel.cost:.6g}; config key "
            f"'placement.penalty' ({problem.penalty:g}) is below the feasible costs (greedy: "
            f"{first.cost:.6g}); leave it infinite (.inf) or raise it"
        )
    info = sel.info
    return {
        "r": r,
        "w_nu": problem.w_nu,
        "d_allowed": problem.d_allowed,
        "positions": sel.positions.tolist(),
        "cost": sel.cost,
        "build_costs": sel.build_costs.tolist(),
        **{k: info[k] for k in ("pso_cost", "pso_run_costs", "pso_history", "pso_evaluations")},
        "pso_positions": info["pso_positions"].tolist(),
        "pso_seeded_with_grid": o.seed_with_grid,
        "pso_seeded_with_random": o.seed_with_random,
        "refinement": info["refinement"],
        "baselines": {k: _baseline_entry(v) for k, v in base.items()},
        "runtime_s": time.perf_counter() - start,
    }


def _baseline_entry(result: Selection) -> dict:
    return {"cost": result.cost, "positions": np.asarray(result.positions).tolist()}


def add_baseline(case: dict, result: Selection) -> dict:
    """The case (a :func:`run_case` dict) with one more baseline, stored under its method's
    registry key: ``result`` holds its positions (r, 2) in m and its cost on the training
    builds at the case's weight."""
    if result.method not in REGISTRY:
        raise ValueError(
            f"baseline {result.method!r} is not a registered method: {list(REGISTRY)}"
        )
    if np.asarray(result.positions).shape[0] != case["r"]:
        raise ValueError(
            f"baseline {result.method!r} has {len(result.positions)} sensors, not {case['r']}"
        )
    return {**case, "baselines": {**case["baselines"], result.method: _baseline_entry(result)}}
