"""Rule placement_node_gramians: the Gramians of a sensor at every node of one ensemble, per
build (the discrete form's candidates), computed once for the cases and the evaluation."""

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
ens = read_netcdf(snakemake.input.ensemble, ["xi_center", "xi_halfdiff"])
W = PlacementProblem.from_ensemble(ens, **snakemake.params.sensors).node_gramian_array()
write_netcdf(W, snakemake.output[0], compress=False)
log.info("%d nodes x %d builds", W.sizes["node"], W.sizes["build"])
