"""Rule placement_evaluate: PySensors' GQR layout of r sensors (it does not depend on the
weight), every r-sensor layout scored on the held-out test builds, and their certified
gaps on both ensembles."""

import json

from stochgram.io import atomic_path, read_netcdf, write_json
from stochgram.models.wing.placement.baselines import node_layout, qr_ranking
from stochgram.models.wing.placement.certify import certificates
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.score import score_case
from stochgram.models.wing.placement.sweep import add_baseline
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
r = int(snakemake.wildcards.r)
variables = ["xi_center", "xi_halfdiff"]
problems = {
    name: PlacementProblem.from_ensemble(
        read_netcdf(path, variables), d_allowed=snakemake.params.d_allowed
    )
    for name, path in (
        ("train", snakemake.input.ensemble),
        ("test", snakemake.input.ensemble_test),
    )
}
qr = qr_ranking(problems["train"], r, snakemake.params.qr_modes)["nodes"]  # on training builds
cases = {}
for src in snakemake.input.cases:
    case = json.loads(open(src).read())
    w = case["w_nu"]
    train = problems["train"].with_weight(w)
    case = add_baseline(case, "pysensors_qr", node_layout(train, qr))
    cases[w] = score_case(case, train, problems["test"].with_weight(w))
    s = cases[w]["scores"]["pso_ipm"]
    log.info(
        "r=%d w_nu=%g pso_ipm: train %.6g, test %.6g +- %.2g",
        r,
        w,
        s["cost_train"],
        s["cost_test"],
        s["cost_test_se"],
    )
for dst in snakemake.output.cases:
    w = float(dst.rsplit("_w", 1)[1].removesuffix(".json"))
    write_json(cases[w], dst)
table = certificates(problems, r, list(cases.values()))
with atomic_path(snakemake.output.certificates) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
log.info("r=%d bounds: %s", r, table.groupby(["ensemble", "objective"])["bound"].first().to_dict())
