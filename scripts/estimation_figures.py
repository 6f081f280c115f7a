"""Rule estimation_figures: estimation error vs the Gramian measures (wing, UAV)."""

import pandas as pd

from stochgram.models.uav.figures import estimation_uav
from stochgram.models.wing.estimation_figures import estimation_wing
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
out = snakemake.output
save(estimation_wing(pd.read_csv(snakemake.input.wing)), out.wing_pdf, out.wing_png)
save(estimation_uav(pd.read_csv(snakemake.input.uav)), out.uav_pdf, out.uav_png)
log.info("wrote the estimation figures")
