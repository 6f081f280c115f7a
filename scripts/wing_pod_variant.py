"""Rule wing_pod_variant: the second-order terms with r POD vectors, on the workflow's mesh,
evaluated at the common points (the workflow's own r reuses its model and builds)."""

from stochgram.io import write_netcdf
from stochgram.models.wing.mesh_study import mesh_variant, reused_runs, weighted_layouts
from stochgram.models.wing.pod_study import pod_setup
from stochgram.models.wing.setup import setup_from_config
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
r = int(snakemake.wildcards.r)
setup = pod_setup(setup_from_config(cfg), r)
ds = mesh_variant(
    setup,
    builds=int(snakemake.params.builds),
    seed=job_seed(snakemake.params.seed, "wing"),  # the ensemble's noise streams
    layouts=weighted_layouts(snakemake.input.cases),
    sensor_size=snakemake.params.sensors["sensor_size"],
    **reused_runs(snakemake.input),
)
write_netcdf(ds, snakemake.output[0], attrs={"pod_modes": r, "mesh": cfg["mesh"]})
log.info("r = %d: %s", r, ds.attrs)
