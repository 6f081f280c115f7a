"""Rule wing_model_figures: Fig. 1 (structural model, mesh, strain) and Fig. 3 (encoder)."""

import numpy as np

from stochgram.io import read_netcdf
from stochgram.models.wing import figures
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.simulate import output_matrix
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
out, cfg = snakemake.output, snakemake.params.wing
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = read_netcdf(snakemake.input.nominal)
# the nominal strain over the filter history before t0; show its most strained instant
strain = nominal["before"].values @ output_matrix(model, nominal.attrs["strain"]).T
k = int(np.argmax(np.abs(strain).max(axis=1)))
sim, enc = cfg["simulation"], cfg["encoder"]
t = sim["t0"] - enc["N"] + k * sim["dt"]
save(figures.wing_model_figure(model.x, model.y, strain[k], t), out.model_pdf, out.model_png)
fig = figures.encoder_figure(
    enc["a"], enc["b"], enc["omega_sta"], enc["N"], enc["c"], enc["d"], nominal["xi"].values
)
save(fig, out.encoder_pdf, out.encoder_png)
log.info("strain shown at t = %.4f s", t)
