"""Rule wing_figures: Fig. 4 (maps) and the convergence of the means with K."""

from stochgram.io import read_netcdf
from stochgram.models.wing import figures
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
out = snakemake.output
save(figures.wing_maps(read_netcdf(snakemake.input.maps)), out.maps_pdf, out.maps_png)
ens = read_netcdf(snakemake.input.ensemble, variables=["W"])
save(figures.wing_convergence(ens), out.conv_pdf, out.conv_png)
log.info("wrote the wing figures")
