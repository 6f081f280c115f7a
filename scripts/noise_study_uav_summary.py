"""Rule noise_study_uav_summary: Table 1 rows per variant, and Fig. 2 with every variant."""

import pandas as pd

from stochgram.io import write_json
from stochgram.models.uav.figures import noise_study_figure
from stochgram.models.uav.noise_study import variant_summary
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
table = pd.concat([pd.read_csv(p) for p in snakemake.input.tables], ignore_index=True)
w_nu = snakemake.params.w_nu
summary = {scenario: variant_summary(g, w_nu) for scenario, g in table.groupby("scenario")}
write_json(summary, snakemake.output.summary)
save(noise_study_figure(table), snakemake.output.pdf, snakemake.output.png)
log.info("%s", {s: list(v) for s, v in summary.items()})
