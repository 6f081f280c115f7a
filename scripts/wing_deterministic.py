"""Rule wing_deterministic: the noise-free (Q = 0) per-node Gramians of the wing."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import ensemble_dataset, nominal_from_dataset
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
ds = ensemble_dataset(model, setup, nominal, builds=1, stochastic=False)
write_netcdf(ds, snakemake.output[0])
log.info("wrote %s", snakemake.output[0])
