"""Rule wing_deterministic: the noise-free (Q = 0) per-node Gramians of the wing."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.logs import job_logger
from stochgram.models.wing.config import setup_from_config
from stochgram.models.wing.plate import WingModel
from stochgram.models.wing.study import ensemble_dataset

log = job_logger(snakemake.log[0])
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
write_netcdf(ensemble_dataset(model, setup, builds=1, stochastic=False), snakemake.output[0])
log.info("wrote %s", snakemake.output[0])
