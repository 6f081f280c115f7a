"""Rule wing_verification: frequencies, Southwell coefficient, the paper's claims on Fig. 4."""

import time

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing import verify
from stochgram.models.wing.setup import plate_from
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
plate = plate_from(snakemake.params.wing)
report = {}
for name, fn in (
    ("frequencies", lambda: verify.frequencies(plate)),
    ("southwell", lambda: verify.southwell(plate)),
    ("graded_strip", lambda: verify.graded_strip_check(plate)),
    ("claims", lambda: verify.claims(read_netcdf(snakemake.input.maps))),
):
    start = time.perf_counter()
    report[name] = fn()
    log.info("%s done in %.1f s: %s", name, time.perf_counter() - start, report[name])
write_json(report, snakemake.output[0])
