"""Rule wing_model: FE assembly, membrane prestress and reduction -> results/wing/model.nc."""

import time

from stochgram.io import write_netcdf
from stochgram.models.wing.model import build_wing_model
from stochgram.models.wing.setup import model_params, second_order_from
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
plate, basis, loads = model_params(snakemake.params.wing)
second_order = second_order_from(snakemake.params.wing)
start = time.perf_counter()
model = build_wing_model(plate, basis, loads, second_order=second_order)
log.info(
    "model: %d Ritz vectors, %s, built in %.1f s",
    model.dim,
    model.nonlinear,
    time.perf_counter() - start,
)
log.info("natural frequencies (Hz): %s", (model.natural_omega / 6.283185307179586).round(3))
write_netcdf(model.to_dataset(), snakemake.output[0], attrs={"experiment": "wing"})
