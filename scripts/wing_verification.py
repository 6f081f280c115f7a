"""Rule wing_verification: frequencies, Southwell coefficient, modal convergence, claims."""

import time

from stochgram.io import read_netcdf, write_json
from stochgram.logs import job_logger
from stochgram.models.wing import verify
from stochgram.models.wing.config import setup_from_config
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg = snakemake.params.wing
setup = setup_from_config(cfg)
report = {}
for name, fn in (
    ("frequencies", lambda: verify.frequencies(setup)),
    ("southwell", lambda: verify.southwell(setup)),
    (
        "modal_convergence",
        lambda: verify.modal_convergence(
            setup,
            cfg["convergence"]["builds"],
            job_seed(snakemake.params.seed, "wing-convergence"),
        ),
    ),
    ("claims", lambda: verify.claims(read_netcdf(snakemake.input.maps))),
):
    start = time.perf_counter()
    report[name] = fn()
    log.info("%s done in %.1f s: %s", name, time.perf_counter() - start, report[name])
write_json(report, snakemake.output[0])
