"""Rule wing_full_order: the reduced model against the full FE model -> full_order.json."""

import numpy as np

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.full_order import compare_full_order, full_order_ensemble
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_from_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
setup = setup_from_config(cfg)
fo = cfg["full_order"]
nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
ens = read_netcdf(snakemake.input.ensemble, variables=["W"])
det = read_netcdf(snakemake.input.deterministic, variables=["W"])
builds = int(fo["builds"])
if builds > ens.sizes["build"]:
    raise ValueError(f"wing.full_order.builds = {builds} exceeds the ensemble's builds")
full = full_order_ensemble(
    setup,
    nominal,
    builds=builds,
    seed=job_seed(snakemake.params.seed, "wing"),  # the ensemble's noise streams
    substeps=int(fo["substeps"]),
)
W = np.concatenate([det["W"].values, ens["W"].sel(build=np.arange(builds)).values])
report = compare_full_order(full, W, nominal.xi, ens["x"].values)
report.update(
    {
        "substeps": int(fo["substeps"]),
        "cg_iterations_max": int(full["iterations"].max()),
        "cg_iterations_total": int(full["iterations"].sum()),
        "runtime_s": full["runtime_s"],
    }
)
write_json(report, snakemake.output[0])
log.info("%s", report)
