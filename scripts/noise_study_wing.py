"""Rule noise_study_wing: maps and r-sensor layouts of every Gramian variant of the wing."""

from stochgram.io import read_netcdf, write_json, write_netcdf
from stochgram.models.wing.figures import noise_study_maps
from stochgram.models.wing.noise_study import variant_report
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
variables = ["xi_center", "xi_halfdiff"]
problems = {
    name: PlacementProblem.from_ensemble(read_netcdf(path, variables), **snakemake.params.sensors)
    for name, path in snakemake.input.items()
    if name != "lib"
}
maps, summary = variant_report(problems, r=snakemake.params.r, w_nu=snakemake.params.w_nu)
write_netcdf(maps, snakemake.output.maps)
write_json(summary, snakemake.output.summary)
save(noise_study_maps(maps), snakemake.output.pdf, snakemake.output.png)
log.info("%s", {k: (v["nu_map_median"], v["kappa_map_median"]) for k, v in summary.items()})
