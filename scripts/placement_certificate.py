"""Rule placement_certificate: relaxation bounds and every method's gap for one r."""

import json

from stochgram.io import atomic_path, read_netcdf
from stochgram.logs import job_logger
from stochgram.placement.certify import certificates
from stochgram.placement.objective import PlacementProblem

log = job_logger(snakemake.log[0])
r = int(snakemake.wildcards.r)
variables = ["xi_center", "xi_halfdiff"]
problems = {
    name: PlacementProblem.from_ensemble(
        read_netcdf(path, variables), d_allowed=snakemake.params.d_allowed
    )
    for name, path in (
        ("train", snakemake.input.ensemble),
        ("test", snakemake.input.ensemble_test),
    )
}
cases = [json.loads(open(p).read()) for p in snakemake.input.cases]
table = certificates(problems, r, cases)
with atomic_path(snakemake.output[0]) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
log.info("r=%d bounds: %s", r, table.groupby(["ensemble", "objective"])["bound"].first().to_dict())
