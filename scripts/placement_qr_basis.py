"""Rule placement_qr_basis: PySensors' SVD basis of the training ensemble's perturbation
signals and its GQR pivots, which give the GQR layout of every r <= qr_modes (computed once;
the layouts of each r read them)."""

import xarray as xr

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.placement.baselines import qr_basis, qr_modes, qr_pivots
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
train = PlacementProblem.from_ensemble(
    read_netcdf(snakemake.input.ensemble, ["xi_center", "xi_halfdiff"]),
    **snakemake.params.sensors,
)
modes = snakemake.params.qr_modes
basis = qr_basis(train, qr_modes(train, 1, modes))  # the basis of every r <= qr_modes
pivots = qr_pivots(train, basis)
out = xr.Dataset(
    {
        "basis": (("node", "mode"), basis),
        "pivots": ("pivot", pivots, {"long_name": "node index of each GQR pivot, in order"}),
    },
    attrs={"qr_modes": modes, **snakemake.params.sensors},
)
write_netcdf(out, snakemake.output[0], compress=False)
log.info("SVD basis: %d nodes x %d modes; GQR pivots %s", *basis.shape, pivots.tolist())
