"""Rule placement_qr_basis: PySensors' SVD basis of the training ensemble's perturbation
signals, which GQR needs for every r (computed once; the layouts of each r read it)."""

import xarray as xr

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.placement.baselines import qr_basis, qr_modes
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
train = PlacementProblem.from_ensemble(
    read_netcdf(snakemake.input.ensemble, ["xi_center", "xi_halfdiff"])
)
modes = snakemake.params.qr_modes
basis = qr_basis(train, qr_modes(train, 1, modes))  # the basis of every r <= qr_modes
out = xr.DataArray(basis, dims=("node", "mode"), name="basis", attrs={"qr_modes": modes})
write_netcdf(out, snakemake.output[0], compress=False)
log.info("SVD basis: %d nodes x %d modes", *basis.shape)
