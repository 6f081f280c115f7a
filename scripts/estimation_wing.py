"""Rule estimation_wing: LS estimation error of every placement layout vs its measures."""

import json

from stochgram.estimation import ranking_summary, wing_table
from stochgram.io import atomic_path, read_netcdf, write_json
from stochgram.logs import job_logger
from stochgram.placement.objective import PlacementProblem
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e = snakemake.params.est
ens = read_netcdf(snakemake.input.ensemble, variables=["xi_center", "xi_halfdiff"])
problem = PlacementProblem.from_ensemble(ens)
cases = [json.loads(open(p).read()) for p in snakemake.input.cases]
table = wing_table(
    problem,
    cases,
    sigma_y=e["sigma_y"],
    delta=e["delta"],
    draws=e["draws"],
    seed=job_seed(snakemake.params.seed, "estimation", "wing"),
)
with atomic_path(snakemake.output.table) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
summary = ranking_summary(table)
write_json(summary, snakemake.output.summary)
log.info("%s", summary)
