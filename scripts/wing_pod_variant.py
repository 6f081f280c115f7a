"""Rule wing_pod_variant: the second-order terms with r POD vectors, on the workflow's mesh,
evaluated at the common points (the workflow's own r reuses its model and builds)."""

import json

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.mesh_study import mesh_variant
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.pod_study import pod_setup
from stochgram.models.wing.setup import setup_from_config
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
r = int(snakemake.wildcards.r)
setup = pod_setup(setup_from_config(cfg), r)
layouts = {}
for path in snakemake.input.cases:
    case = json.loads(open(path).read())
    layouts[f"w{case['w_nu']:g}"] = case["positions"]
given = {}
if "model" in snakemake.input.keys():
    given["model"] = WingModel.from_dataset(read_netcdf(snakemake.input.model))
    given["nominal"] = read_netcdf(snakemake.input.nominal)
    given["ensemble"] = read_netcdf(snakemake.input.ensemble)
ds = mesh_variant(
    setup,
    builds=int(snakemake.params.builds),
    seed=job_seed(snakemake.params.seed, "wing"),  # the ensemble's noise streams
    layouts=layouts,
    sensor_size=snakemake.params.sensors["sensor_size"],
    **given,
)
write_netcdf(ds, snakemake.output[0], attrs={"pod_modes": r, "mesh": cfg["mesh"]})
log.info("r = %d: %s", r, ds.attrs)
