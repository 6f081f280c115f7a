"""Rule wing_nonlinearity: nonlinear against linear theory on the wing's beam."""

import json

from stochgram import plots
from stochgram.io import write_json
from stochgram.models.wing.figures import nonlinearity_figure
from stochgram.models.wing.nonlinearity import nonlinearity_study
from stochgram.models.wing.setup import (
    encoder_from,
    kinematics_from,
    plate_from,
    simulation_from,
)
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
study = cfg["nonlinearity"]
layouts = {}
for path in snakemake.input.cases:
    case = json.loads(open(path).read())
    layouts[f"w_nu = {case['w_nu']:g}"] = case["positions"]
report, series = nonlinearity_study(
    plate_from(cfg),
    kinematics_from(cfg["kinematics"]),
    simulation_from(cfg["simulation"]),
    encoder_from(cfg["encoder"]),
    elements=int(study["elements"]),
    substeps=int(study["substeps"]),
    window=float(study["window"]),
    delta=float(study["delta"]),
    layouts=layouts,
)
write_json(report, snakemake.output.json)
plots.save(nonlinearity_figure(series, layouts), snakemake.output.pdf, snakemake.output.png)
log.info("%s", report)
