"""Rule literature_weber: Weber et al.'s claims judged on both stiffness profiles."""

import json

from stochgram.io import write_json
from stochgram.models.wing.weber_report import weber_report
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
profiles = {}
for path in snakemake.input.profiles:
    data = json.loads(open(path).read())
    profiles[data["profile"]] = data
report = weber_report(
    profiles,
    bootstrap=snakemake.params.weber["bootstrap"],
    seed=job_seed(snakemake.params.seed, "literature", "weber", "bootstrap"),
)
write_json(report, snakemake.output[0])
for name, claim in report["claims"].items():
    log.info("%s: %.4g +/- %.2g -> %s", name, claim["value"], claim["se"], claim["holds"])
