"""Rule estimation_truth: simulated measurements of the wing (true delta, own noise)."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_from_dataset, truth_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e = snakemake.params.est
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
ds = truth_dataset(
    model,
    setup,
    nominal,
    delta=e["delta"],
    realisations=e["realisations"],
    seed=job_seed(snakemake.params.seed, "estimation", "truth"),
)
write_netcdf(ds, snakemake.output[0], compress=False)  # large float fields
log.info("%d realisations of delta = %s", ds.sizes["realisation"], e["delta"])
