"""Rule wing_model: FE assembly, membrane prestress and reduction -> results/wing/model.nc."""

import time

from stochgram.io import write_netcdf
from stochgram.models.wing.model import build_wing_model
from stochgram.models.wing.setup import model_params
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
plate, basis, loads = model_params(snakemake.params.wing)
start = time.perf_counter()
model = build_wing_model(plate, basis, loads)
log.info("model: %d Ritz vectors, built in %.1f s", model.dim, time.perf_counter() - start)
log.info("natural frequencies (Hz): %s", (model.natural_omega / 6.283185307179586).round(3))
write_netcdf(model.to_dataset(), snakemake.output[0], attrs={"experiment": "wing"})
