"""Rule placement_gap_figure: gaps of every method to the relaxation bounds."""

import pandas as pd

from stochgram import plots
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
fig = plots.placement_gap(pd.read_csv(snakemake.input.certificates))
plots.save(fig, snakemake.output.pdf, snakemake.output.png)
log.info("wrote %s", snakemake.output.png)
