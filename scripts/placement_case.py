"""Rule placement_case: optimise the r-sensor cases of every w_nu and score the baselines."""

from stochgram.io import write_json
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.sweep import CaseOptions, case_seeds, case_weight, run_case
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
p = snakemake.params.placement
r = int(snakemake.wildcards.r)
problem = PlacementProblem.from_file(
    snakemake.input.ensemble,
    d_allowed=p["d_allowed"],
    sensor_size=p["sensor_size"],
    penalty=p["penalty"],
)
Wn = problem.read_node_gramians(snakemake.input.nodes)
options = CaseOptions.from_config(p["pso"], p["refine"], p["random_layouts"])
for dst in snakemake.output:
    w = case_weight(dst)
    seed, random_seed = case_seeds(snakemake.params.seed, r, w)
    out = run_case(
        problem.with_weight(w), r, seed=seed, random_seed=random_seed, options=options, Wn=Wn
    )
    write_json(out, dst)
    log.info("r=%d w_nu=%g: cost %.6g in %.1f s", r, w, out["cost"], out["runtime_s"])
