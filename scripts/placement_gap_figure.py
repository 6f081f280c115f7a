"""Rule placement_gap_figure: gaps of every method to the relaxation bounds."""

import pandas as pd

from stochgram.models.wing.placement.figures import placement_gap
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
fig = placement_gap(pd.read_csv(snakemake.input.certificates))
save(fig, snakemake.output.pdf, snakemake.output.png)
log.info("wrote %s", snakemake.output.png)
