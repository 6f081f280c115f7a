"""Rule placement_case: optimise one (r, w_nu) case and score the baselines."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.sweep import case_options, case_seeds, run_case
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
p = snakemake.params.placement
r, w = int(snakemake.wildcards.r), float(snakemake.wildcards.w)
ens = read_netcdf(snakemake.input.ensemble, variables=["xi_center", "xi_halfdiff"])
problem = PlacementProblem.from_ensemble(
    ens, w_nu=w, d_allowed=p["d_allowed"], penalty=p["penalty"]
)
Wn = problem.stored_node_gramians(read_netcdf(snakemake.input.nodes, ["W"])["W"])
seed, random_seed = case_seeds(snakemake.params.seed, r, w)
options = case_options(p["pso"], p["refine"], p["random_layouts"])
out = run_case(problem, r, seed=seed, random_seed=random_seed, Wn=Wn, **options)
write_json(out, snakemake.output[0])
log.info("r=%d w_nu=%g: cost %.6g in %.1f s", r, w, out["cost"], out["runtime_s"])
