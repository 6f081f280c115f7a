"""Rule uav_deterministic: the noise-free (Q = 0) Gramian of the UAV model."""

from stochgram.io import write_netcdf
from stochgram.models.uav.model import gramian_ensemble
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
W = gramian_ensemble(None, **dict(snakemake.params.uav))
write_netcdf(W, snakemake.output[0], attrs={"experiment": "uav"})
log.info("wrote %s", snakemake.output[0])
