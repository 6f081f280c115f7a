"""Rule wing_maps: per-node ensemble statistics of nu and kappa -> results/wing/maps.nc, for
sensors of the configured size centred at each node (patches clipped to the wing at its
edges; the simulation's own point Gramians for point sensors)."""

import numpy as np

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.maps import maps_dataset
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
size = snakemake.params.sensors["sensor_size"]
variables = ["W"] + (["xi_center", "xi_halfdiff"] if size > 0 else [])
ens, det = (
    read_netcdf(p, variables=variables)
    for p in (snakemake.input.ensemble, snakemake.input.deterministic)
)
if size > 0:
    for ds in (ens, det):
        xy = np.column_stack([ds["x"].values, ds["y"].values])
        W = PlacementProblem.from_ensemble(ds, sensor_size=size).point_gramians(xy)
        ds["W"] = (ds["W"].dims, np.ascontiguousarray(np.swapaxes(W, 0, 1)), ds["W"].attrs)
maps = maps_dataset(ens, det)
maps.attrs["sensor_size"] = size
write_netcdf(maps, snakemake.output[0])
log.info("wrote %s (sensor size %g m)", snakemake.output[0], size)
