"""Rule estimation_uav: EKF wind errors per noise level vs the Gramian measures."""

import pandas as pd

from stochgram.io import atomic_path
from stochgram.models.uav.estimation import uav_table
from stochgram.models.uav.model import initial_state
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e, u = snakemake.params.est, snakemake.params.uav
table = uav_table(
    snakemake.params.levels,
    pd.read_csv(snakemake.input.measures),
    airspeed=u["airspeed"],
    x0=initial_state(u["x0"]),
    seed=job_seed(snakemake.params.seed, "estimation", "uav"),
    sigma_position=e["sigma_position"],
    dt=e["dt"],
    t1=e["t1"],
    runs=e["runs"],
    wind_std=e["wind_std"],
    heading_std=e["heading_std"],
)
with atomic_path(snakemake.output[0]) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
log.info("\n%s", table.to_string())
