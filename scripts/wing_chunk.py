"""Rule wing_chunk: stochastic Gramian builds [first, first + count) of the wing ensemble."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.logs import job_logger
from stochgram.models.wing.config import chunk_range, setup_from_config
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.study import ensemble_dataset, nominal_from_dataset
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
first, count = chunk_range(setup.builds, setup.chunks, int(snakemake.wildcards.c))
log.info("wing chunk %s: builds %d..%d", snakemake.wildcards.c, first, first + count - 1)
seed = job_seed(snakemake.params.seed, "wing")
ds = ensemble_dataset(model, setup, nominal, builds=count, first_build=first, seed=seed)
write_netcdf(ds, snakemake.output[0])
log.info("wrote %s", snakemake.output[0])
