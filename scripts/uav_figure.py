"""Rule uav_figure: the paper's Fig. 2 from results/uav/measures.csv."""

import pandas as pd

from stochgram.models.uav.figures import uav_measures
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
fig = uav_measures(pd.read_csv(snakemake.input.measures))
save(fig, snakemake.output.pdf, snakemake.output.png)
log.info("wrote %s, %s", snakemake.output.pdf, snakemake.output.png)
