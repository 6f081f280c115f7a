"""Rule estimation_runs: the wing over the longest horizon, for the placement-for-estimation
study (nominal, +/- eps, the true delta noise-free, and the held-out realisations)."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.readout import JUDGE_LABEL, PROCESS_LABEL, estimation_runs
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_from_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e = snakemake.params.est
setup = setup_from_config(snakemake.params.wing)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = read_netcdf(snakemake.input.nominal)
ds = estimation_runs(
    model,
    setup,
    horizon=max(e["horizons"]),
    delta=e["delta"],
    realisations=e["realisations"],
    nominal=nominal_from_dataset(nominal),
    seed=job_seed(snakemake.params.seed, *JUDGE_LABEL),
    process_builds=e["process_builds"],
    model_range=e["model_range"],
    process_seed=job_seed(snakemake.params.seed, *PROCESS_LABEL),
)
write_netcdf(ds, snakemake.output[0], compress=False, attrs={"seed_label": "/".join(JUDGE_LABEL)})
log.info(
    "%d realisations over %g s, delta = %s", e["realisations"], max(e["horizons"]), e["delta"]
)
