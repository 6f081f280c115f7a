"""Rule placement_summary: tidy cost table of every method and the paper's claims."""

import json

from stochgram.io import atomic_path, read_netcdf, write_json
from stochgram.models.wing.placement.report import claims, summary_frame
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
cases = [json.loads(open(p).read()) for p in snakemake.input.cases]
with atomic_path(snakemake.output.summary) as tmp:
    summary_frame(cases).to_csv(tmp, index=False, float_format="%.10g")
maps = read_netcdf(snakemake.input.maps, variables=["energy_mean"])
write_json(claims(cases, maps, snakemake.params.layout_r), snakemake.output.claims)
for c in sorted(cases, key=lambda c: (c["w_nu"], c["r"])):
    log.info(
        "r=%2d w_nu=%g cost %.6g runtime %.1f s", c["r"], c["w_nu"], c["cost"], c["runtime_s"]
    )
