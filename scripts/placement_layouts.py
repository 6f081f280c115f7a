"""Rule placement_layouts: the r-sensor cases completed with PySensors' GQR layout, which
does not depend on w_nu (once per r, on the training builds; for r <= qr_modes the first r of
the stored GQR pivots, so PySensors is not imported)."""

import json

from stochgram.io import read_arrays, write_json
from stochgram.models.wing.placement.baselines import node_layout, qr_ranking
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.placement.sweep import add_baseline, case_weight
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
r = int(snakemake.wildcards.r)
train = PlacementProblem.from_file(snakemake.input.ensemble, **snakemake.params.sensors)
qr = read_arrays(snakemake.input.basis, ["basis", "pivots"], mmap=False).data
nodes = qr_ranking(train, r, snakemake.params.qr_modes, qr["basis"], qr["pivots"]).outputs
cases = {}
for src in snakemake.input.cases:
    case = json.loads(open(src).read())
    base = node_layout(train.with_weight(case["w_nu"]), nodes, method="pysensors_qr")
    cases[case["w_nu"]] = add_baseline(case, base)
    log.info("r=%d w_nu=%g pysensors_qr: %.6g (nodes %s)", r, case["w_nu"], base.cost, nodes)
for dst in snakemake.output:
    write_json(cases[case_weight(dst)], dst)
