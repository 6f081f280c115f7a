"""Rule wing_nonlinearity: nonlinear against linear theory on the wing's beam."""

import json

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.nonlinearity import nonlinearity_study, plate_strain
from stochgram.models.wing.physics_figures import nonlinearity_figure
from stochgram.models.wing.setup import setup_from_config
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
study = cfg["nonlinearity"]
layouts = {}
for path in snakemake.input.cases:
    case = json.loads(open(path).read())
    layouts[f"w_nu = {case['w_nu']:g}"] = case["positions"]
setup = setup_from_config(cfg)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
plate_strains = {"linear": (plate_strain(model.linear(), setup), "linear")}
if model.second_order is not None:
    plate_strains["second_order"] = (plate_strain(model, setup), "nonlinear")
    plate_strains["linear_vs_nonlinear"] = (plate_strains["linear"][0], "nonlinear")
report, series = nonlinearity_study(
    setup.plate,
    setup.kinematics,
    setup.simulation,
    setup.encoder,
    elements=int(study["elements"]),
    substeps=int(study["substeps"]),
    window=float(study["window"]),
    delta=float(study["delta"]),
    layouts=layouts,
    plate_strains=plate_strains,  # the plate model against the beam
    ladder_elements=int(study["ladder_elements"]),
)
write_json(report, snakemake.output.json)
save(nonlinearity_figure(series, layouts), snakemake.output.pdf, snakemake.output.png)
log.info("%s", report)
