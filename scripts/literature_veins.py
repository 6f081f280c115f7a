"""Rule literature_veins: the r-sensor layouts with every sensor on a vein, against the free
wing's (the paper's objective and an information design)."""

import json

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.design import EstimationProblem
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.models.wing.readout import Readout
from stochgram.models.wing.vein_network import vein_network
from stochgram.models.wing.veins import information_on_veins, paper_on_veins, veins_figure
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
v, p, plate = snakemake.params.veins, snakemake.params.placement, snakemake.params.plate
network = vein_network(v["curves"], plate["span"], plate["chord"], p["sensor_size"])
kw = {k: p[k] for k in ("sensor_size", "d_allowed", "penalty")}
train = PlacementProblem.from_file(snakemake.input.ensemble, **kw)
test = PlacementProblem.from_file(snakemake.input.test, **kw)
free = {}
for path in snakemake.input.cases:
    case = json.loads(open(path).read())
    free[float(case["w_nu"])] = case["positions"]
r = len(next(iter(free.values())))
paper = paper_on_veins(
    train,
    test,
    network,
    free,
    r=r,
    arc_step=v["arc_step"],
    seed=snakemake.params.seed,
    pso=p["pso"],
    refine_maxiter=p["refine"]["maxiter"],
)
runs = read_netcdf(snakemake.input.runs)
problem = EstimationProblem(
    runs, Readout.from_dataset(runs, p["sensor_size"]), snakemake.params.spike_bin
)
info = information_on_veins(
    problem,
    runs["truth"].values,
    network,
    r=r,
    arc_step=v["arc_step"],
    design=v["design"],
    horizon=v["horizon"],
    sigma_y=v["sigma_y"],
    d_allowed=p["d_allowed"],
    seed=snakemake.params.seed,
)
report = {
    "r": r,
    "venation": v["venation"],
    "curves": {name: pts.tolist() for name, pts in network.curves.items()},
    "vein_length_m": network.total_length,
    "arc_step_m": v["arc_step"],
    "paper": paper,
    "information": info,
}
write_json(report, snakemake.output.json)
fig = veins_figure(report, network, plate["span"], plate["chord"])
save(fig, snakemake.output.pdf, snakemake.output.png)
for name, entry in paper.items():
    log.info(
        "%s: veins %.5g free %.5g, test ratio %s",
        name,
        entry["veins"]["cost"],
        entry["free"]["cost"],
        entry["test_cost_ratio"],
    )
log.info("%s: MSE ratio %s", v["design"], info["mse_ratio"])
