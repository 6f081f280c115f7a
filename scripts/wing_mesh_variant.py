"""Rule wing_mesh_variant: one mesh of the mesh study, evaluated at the common points."""

from stochgram.io import write_netcdf
from stochgram.models.wing.mesh_study import mesh_variant, refined, reused_runs, weighted_layouts
from stochgram.models.wing.setup import setup_from_config
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
mesh, factor = snakemake.wildcards.mesh, int(snakemake.wildcards.f)
setup = refined(setup_from_config({**cfg, "mesh": mesh}), factor)
# the workflow's own mesh reuses its model (and, with its strain, its builds)
ds = mesh_variant(
    setup,
    builds=int(cfg["mesh_study"]["builds"]),
    seed=job_seed(snakemake.params.seed, "wing"),  # the ensemble's noise streams
    layouts=weighted_layouts(snakemake.input.cases),
    sensor_size=snakemake.params.sensors["sensor_size"],
    **reused_runs(snakemake.input),
)
name = mesh + snakemake.wildcards.strain
write_netcdf(
    ds, snakemake.output[0], attrs={"mesh": name, "refine": factor, "strain": setup.strain}
)
log.info("mesh %s x%d: %s", mesh, factor, ds.attrs)
