"""Rule literature_trials: the trials of the rotation-classification benchmark (Mohren 2018)."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.rotation_trials import RotationTrials, rotation_trials
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_from_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
setup = setup_from_config(snakemake.params.wing)
trials = RotationTrials.from_config(
    snakemake.params.protocol, setup.simulation.dt, setup.encoder.N
)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
ds = rotation_trials(
    model, setup, nominal, trials, seed=job_seed(snakemake.params.seed, "literature", "trials")
)
write_netcdf(ds, snakemake.output[0], compress=False, attrs={"seed_label": "literature/trials"})
log.info("%d trials of %g s", ds.sizes["trial"], trials.window)
