"""Rule placement_score: every layout of every case scored on the held-out test ensemble."""

import json

from stochgram.io import read_netcdf, write_json
from stochgram.logs import job_logger
from stochgram.placement.objective import PlacementProblem
from stochgram.placement.score import score_case

log = job_logger(snakemake.log[0])
variables = ["xi_center", "xi_halfdiff"]
train = PlacementProblem.from_ensemble(read_netcdf(snakemake.input.ensemble, variables))
test = PlacementProblem.from_ensemble(read_netcdf(snakemake.input.ensemble_test, variables))
for src, dst in zip(snakemake.input.cases, snakemake.output, strict=True):
    case = json.loads(open(src).read())
    w = case["w_nu"]
    out = score_case(case, train.with_weight(w), test.with_weight(w))
    write_json(out, dst)
    s = out["scores"]["pso_ipm"]
    log.info(
        "r=%d w_nu=%g pso_ipm: train %.6g, test %.6g +- %.2g",
        case["r"],
        w,
        s["cost_train"],
        s["cost_test"],
        s["cost_test_se"],
    )
