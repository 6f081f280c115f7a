"""Rule placement_certificates: the per-r certificate tables -> certificates.csv."""

import pandas as pd

from stochgram.io import atomic_path
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
table = pd.concat([pd.read_csv(p) for p in snakemake.input.parts], ignore_index=True)
table = table.sort_values(["ensemble", "objective", "r", "method"])
with atomic_path(snakemake.output[0]) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
log.info("%d rows", len(table))
