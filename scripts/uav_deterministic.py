"""Rule uav_deterministic: the noise-free (Q = 0) Gramian of the UAV model."""

from stochgram.io import write_netcdf
from stochgram.logs import job_logger
from stochgram.models.uav.model import gramian_ensemble

log = job_logger(snakemake.log[0])
W = gramian_ensemble(None, **dict(snakemake.params.uav))
write_netcdf(W, snakemake.output[0], attrs={"experiment": "uav"})
log.info("wrote %s", snakemake.output[0])
