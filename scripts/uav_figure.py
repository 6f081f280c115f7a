"""Rule uav_figure: the paper's Fig. 2 from results/uav/measures.csv."""

import pandas as pd

from stochgram import plots
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
fig = plots.uav_measures(pd.read_csv(snakemake.input.measures))
plots.save(fig, snakemake.output.pdf, snakemake.output.png)
log.info("wrote %s, %s", snakemake.output.pdf, snakemake.output.png)
