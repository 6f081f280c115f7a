"""Rule noise_study_uav: every Gramian variant of one scenario at every noise level."""

import pandas as pd

from stochgram.io import atomic_path, read_netcdf
from stochgram.models.uav.noise_study import level_measures
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
scenario = snakemake.wildcards.scenario
ns = snakemake.params.study
heading = ns["heading_noise"] if scenario == "heading" else 0.0
given = {float(read_netcdf(p)["W"].attrs["q"]): p for p in snakemake.input.ensembles}
frames = []
for q in snakemake.params.levels:
    # the paper's scenario reuses the main study's ensembles (same seeds)
    independent = read_netcdf(given[q])["W"] if q in given else None
    label = f"Q={q:g}" if scenario == "positions" else f"Q={q:g}-heading"
    table = level_measures(
        q,
        snakemake.params.uav,
        heading_noise=heading,
        sigma_position=ns["sigma_position"],
        seed=job_seed(snakemake.params.seed, "uav", label),
        independent=independent,
    )
    log.info("q=%g: noise share of the independent diagonal %s", q, table.attrs["noise_share"])
    frames.append(table.assign(scenario=scenario))
out = pd.concat(frames, ignore_index=True)
with atomic_path(snakemake.output[0]) as tmp:
    out.to_csv(tmp, index=False, float_format="%.10g")
