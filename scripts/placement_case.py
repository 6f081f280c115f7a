"""Rule placement_case: optimise one (r, w_nu) case and score the baselines."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.sweep import run_case
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
p = snakemake.params.placement
r, w = int(snakemake.wildcards.r), float(snakemake.wildcards.w)
ens = read_netcdf(snakemake.input.ensemble, variables=["xi_center", "xi_halfdiff"])
problem = PlacementProblem.from_ensemble(
    ens, w_nu=w, d_allowed=p["d_allowed"], penalty=p["penalty"]
)
Wn = problem.stored_node_gramians(read_netcdf(snakemake.input.nodes, ["W"])["W"])
pso = p["pso"]
out = run_case(
    problem,
    r,
    seed=job_seed(snakemake.params.seed, "placement", f"r={r}", f"w={w:g}"),
    random_seed=job_seed(snakemake.params.seed, "placement", f"r={r}", f"w={w:g}", "random"),
    runs=pso["runs"],
    particles=pso["particles"],
    iterations=pso["iterations"],
    inertia=pso["inertia"],
    c1=pso["c1"],
    c2=pso["c2"],
    vmax=pso["vmax"],
    patience=pso["patience"],
    seed_with_grid=pso["seed_with_grid"],
    seed_with_random=pso["seed_with_random"],
    refine_maxiter=p["refine"]["maxiter"],
    random_count=p["random_layouts"],
    Wn=Wn,
)
write_json(out, snakemake.output[0])
log.info("r=%d w_nu=%g: cost %.6g in %.1f s", r, w, out["cost"], out["runtime_s"])
