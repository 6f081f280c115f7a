"""Rule wing_pod_convergence: every POD size against the largest -> pod_convergence.json."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.physics_figures import pod_figure
from stochgram.models.wing.pod_study import pod_report
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
variants = {int(d.attrs["pod_modes"]): d for d in map(read_netcdf, snakemake.input.variants)}
report = pod_report(variants, default=int(snakemake.params.default))
write_json(report, snakemake.output.json)
save(pod_figure(report), snakemake.output.pdf, snakemake.output.png)
log.info(
    "r = %s against r = %s: %s",
    report["default_r"],
    report["reference_r"],
    report["default_vs_reference"],
)
