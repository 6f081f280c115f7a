"""Rule literature_mohren2018: accuracies of SSPOC, random and this project's layouts."""

import json

import pandas as pd

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.classification import mohren_benchmark
from stochgram.models.wing.literature import comparison, project_layouts
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
p = snakemake.params.protocol
layouts = project_layouts(
    snakemake.input.cases,
    pd.read_csv(snakemake.input.designs),
    json.loads(open(snakemake.input.layouts).read()),
    designs=p["designs"],
    output_model=p["design_output_model"],
    horizon=p["design_horizon"],
)
table, chosen = mohren_benchmark(
    read_netcdf(snakemake.input.trials),
    layouts,
    sensor_size=snakemake.params.sensors["sensor_size"],
    folds=p["folds"],
    pca_modes=p["pca_modes"],
    max_sensors=p["max_sensors"],
    random_layouts=p["random_layouts"],
    seed=job_seed(snakemake.params.seed, "literature", "layouts"),
)
table.to_csv(snakemake.output.table, index=False)
comparison(table).to_csv(snakemake.output.comparison, index=False)
write_json(chosen, snakemake.output.layouts)
log.info("%d rows, methods %s", len(table), sorted(set(table["method"])))
