"""Rule wing_mesh_convergence: every mesh against its refinement -> mesh_convergence.json."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.figures import wing_mesh_convergence
from stochgram.models.wing.mesh_study import mesh_report
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
variants = {
    f"{d.attrs['mesh']}_x{int(d.attrs['refine'])}": d
    for d in map(read_netcdf, snakemake.input.variants)
}
report = mesh_report(variants, default=snakemake.params.default, refine=snakemake.params.refine)
write_json(report, snakemake.output.json)
save(wing_mesh_convergence(variants), snakemake.output.pdf, snakemake.output.png)
log.info("%s", report["default_vs_refined"])
