"""Rule docs_results: the documentation's results pages, rendered from the result files."""

import json

import pandas as pd

from stochgram.io import write_text
from stochgram.pipeline.docs import literature_page, placement_page, uav_page
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
inp = snakemake.input
made_by = f"*Rendered from the result files of a run by stochgram {snakemake.params.version}.*"
pages = {
    "uav": uav_page(pd.read_csv(inp.uav), made_by),
    "placement": placement_page(pd.read_csv(inp.placement), snakemake.params.r, made_by),
    "literature": literature_page(
        pd.read_csv(inp.mohren),
        json.loads(open(inp.weber).read()),
        json.loads(open(inp.veins).read()),
        made_by,
    ),
}
for name, text in pages.items():
    write_text(text, getattr(snakemake.output, name))
    log.info("wrote %s (%d characters)", name, len(text))
