"""Rule wing_nominal: the shared nominal run (state at t0, C_xi) -> results/wing/nominal.nc."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_dataset
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
ds = nominal_dataset(model, setup)
write_netcdf(ds, snakemake.output[0])
log.info("C_xi = %.6g strain s, %d RK4 substeps per dt", ds.attrs["C_xi"], ds.attrs["substeps"])
