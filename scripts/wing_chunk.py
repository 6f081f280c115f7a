"""Rule wing_chunk: stochastic Gramian builds [first, first + count) of a wing ensemble."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import chunk_range, setup_from_config
from stochgram.models.wing.study import ensemble_dataset, nominal_from_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
spec = snakemake.params.ensemble  # label (the seed's), builds, chunks, simulation overrides
cfg = dict(snakemake.params.wing)
cfg["simulation"] = {**cfg["simulation"], **spec["simulation"]}
setup = setup_from_config(cfg)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
first, count = chunk_range(spec["builds"], spec["chunks"], int(snakemake.wildcards.c))
log.info(
    "%s chunk %s: builds %d..%d", spec["label"], snakemake.wildcards.c, first, first + count - 1
)
seed = job_seed(snakemake.params.seed, spec["label"])
ds = ensemble_dataset(model, setup, nominal, builds=count, first_build=first, seed=seed)
ds.attrs["seed_label"] = spec["label"]
write_netcdf(ds, snakemake.output[0], compress=False)  # large float fields
log.info("wrote %s", snakemake.output[0])
