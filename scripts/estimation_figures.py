"""Rule estimation_figures: estimation error vs the Gramian measures (wing, UAV)."""

import pandas as pd

from stochgram import plots
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
out = snakemake.output
plots.save(plots.estimation_wing(pd.read_csv(snakemake.input.wing)), out.wing_pdf, out.wing_png)
plots.save(plots.estimation_uav(pd.read_csv(snakemake.input.uav)), out.uav_pdf, out.uav_png)
log.info("wrote the estimation figures")
