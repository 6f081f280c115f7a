"""Rule wing_maps: per-node ensemble statistics of nu and kappa -> results/wing/maps.nc."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.maps import maps_dataset
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
ens = read_netcdf(snakemake.input.ensemble, variables=["W"])
det = read_netcdf(snakemake.input.deterministic, variables=["W"])
write_netcdf(maps_dataset(ens, det), snakemake.output[0])
log.info("wrote %s", snakemake.output[0])
