"""Rule wing_mesh_variant: one mesh of the mesh study, evaluated at the common points."""

import json

from stochgram.io import read_netcdf, write_netcdf
from stochgram.models.wing.mesh_study import mesh_variant, refined
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.setup import setup_from_config
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
mesh, factor = snakemake.wildcards.mesh, int(snakemake.wildcards.f)
setup = refined(setup_from_config({**cfg, "mesh": mesh}), factor)
layouts = {}
for path in snakemake.input.cases:
    case = json.loads(open(path).read())
    layouts[f"w{case['w_nu']:g}"] = case["positions"]
given = {}  # the workflow's own mesh: reuse its model (and, with its strain, its builds)
inputs = snakemake.input.keys()
if "model" in inputs:
    given["model"] = WingModel.from_dataset(read_netcdf(snakemake.input.model))
if "ensemble" in inputs:
    given["nominal"] = read_netcdf(snakemake.input.nominal)
    given["ensemble"] = read_netcdf(snakemake.input.ensemble)
ds = mesh_variant(
    setup,
    builds=int(cfg["mesh_study"]["builds"]),
    seed=job_seed(snakemake.params.seed, "wing"),  # the ensemble's noise streams
    layouts=layouts,
    sensor_size=snakemake.params.sensors["sensor_size"],
    **given,
)
name = mesh + snakemake.wildcards.strain
write_netcdf(
    ds, snakemake.output[0], attrs={"mesh": name, "refine": factor, "strain": setup.strain}
)
log.info("mesh %s x%d: %s", mesh, factor, ds.attrs)
