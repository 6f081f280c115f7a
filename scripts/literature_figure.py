"""Rule literature_figure: accuracy against r beside Mohren et al. 2018, and the statistics
of Weber et al.'s claims."""

import json

import pandas as pd

from stochgram.models.wing.literature import literature_figure
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
weber = json.loads(open(snakemake.input.weber).read())
fig = literature_figure(pd.read_csv(snakemake.input.table), weber)
save(fig, snakemake.output.pdf, snakemake.output.png)
log.info("wrote %s", snakemake.output.png)
