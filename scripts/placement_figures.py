"""Rule placement_figures: Fig. 5 (cost vs r, and the layouts of one r)."""

import json

import pandas as pd

from stochgram.io import read_netcdf
from stochgram.models.wing.placement.figures import placement_cost, placement_layouts
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
out = snakemake.output
save(placement_cost(pd.read_csv(snakemake.input.summary)), out.cost_pdf, out.cost_png)
cases = [json.loads(open(p).read()) for p in snakemake.input.layouts]
maps = read_netcdf(snakemake.input.maps)
save(placement_layouts(maps, cases), out.layout_pdf, out.layout_png)
log.info("wrote the placement figures")
