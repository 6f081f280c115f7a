"""Rule placement_evaluate: the r-sensor layouts scored on the held-out test builds, and
their certified gaps on both ensembles."""

import json

from stochgram.io import atomic_path, write_json
from stochgram.models.wing.placement.certify import certificates
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.score import score_case
from stochgram.models.wing.placement.sweep import case_weight
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
r = int(snakemake.wildcards.r)
# memory-mapped: scoring r sensors reads only the rows of their nodes
problems = {
    name: PlacementProblem.from_file(path, **snakemake.params.sensors)
    for name, path in (
        ("train", snakemake.input.ensemble),
        ("test", snakemake.input.ensemble_test),
    )
}
node_gramians = {
    name: problems[name].read_node_gramians(path)
    for name, path in (("train", snakemake.input.nodes), ("test", snakemake.input.nodes_test))
}
cases = {}
for src in snakemake.input.cases:
    case = json.loads(open(src).read())
    w = case["w_nu"]
    cases[w] = score_case(case, problems["train"].with_weight(w), problems["test"].with_weight(w))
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
    w = case_weight(dst)
    write_json(cases[w], dst)
table = certificates(problems, r, list(cases.values()), node_gramians)
with atomic_path(snakemake.output.certificates) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
log.info("r=%d bounds: %s", r, table.groupby(["ensemble", "objective"])["bound"].first().to_dict())
