"""Rule wing_merge: the chunks -> results/wing/ensemble.nc."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.maps import merge_ensembles
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
ds = merge_ensembles(
    [read_netcdf(p, variables=["W", "xi_center"]) for p in snakemake.input.chunks]
)
write_netcdf(ds, snakemake.output[0], compress=False)  # large float fields
log.info("merged %d builds into %s", ds.sizes["build"], snakemake.output[0])
