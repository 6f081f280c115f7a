"""Rule wing_full_order: the reduced model against the full FE model -> full_order.json."""

import numpy as np

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.full_order import compare_full_order, full_order_ensemble
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import linear_reference, nominal_from_dataset
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
setup = setup_from_config(cfg)
fo = cfg["full_order"]
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
ens = read_netcdf(snakemake.input.ensemble, variables=["W"])
builds = int(fo["builds"])
if builds > ens.sizes["build"]:
    raise ValueError(f"wing.full_order.builds = {builds} exceeds the ensemble's builds")
seed = job_seed(snakemake.params.seed, "wing")  # the ensemble's noise streams
if model.second_order is None:
    nominal = nominal_from_dataset(read_netcdf(snakemake.input.nominal))
    det = read_netcdf(snakemake.input.deterministic, variables=["W"])
    W = np.concatenate([det["W"].values, ens["W"].sel(build=np.arange(builds)).values])
else:  # the full-order model is linear: compare it with the reduced model's linear theory
    nominal, W = linear_reference(model, setup, builds, seed)
full = full_order_ensemble(setup, nominal, builds=builds, seed=seed, substeps=int(fo["substeps"]))
report = compare_full_order(full, W, nominal.xi, ens["x"].values)
report.update(
    {
        "substeps": int(fo["substeps"]),
        "reduced_model": "linear theory of the model (the full-order model is linear; the "
        "second-order terms are checked against the exact beam in nonlinearity.json)"
        if model.second_order is not None
        else "the model",
        "cg_iterations_max": int(full["iterations"].max()),
        "cg_iterations_total": int(full["iterations"].sum()),
        "runtime_s": full["runtime_s"],
    }
)
write_json(report, snakemake.output[0])
log.info("%s", report)
