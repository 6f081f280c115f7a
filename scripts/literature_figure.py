"""Rule literature_figure: accuracy against r beside Mohren et al. 2018."""

import pandas as pd

from stochgram.models.wing.literature import literature_figure
from stochgram.pipeline.logs import job_logger
from stochgram.plots import save

log = job_logger(snakemake.log[0])
save(
    literature_figure(pd.read_csv(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png
)
log.info("wrote %s", snakemake.output.png)
