"""Rule estimation_judge: every layout of one output model scored by held-out simulated
estimation (the designs at their horizon, the paper's at every horizon, random layouts at
the first horizon and noise level)."""

import json

import numpy as np
import pandas as pd
import xarray as xr

from stochgram.io import atomic_path, read_netcdf, write_json, write_netcdf
from stochgram.models.wing.design import EstimationProblem, random_population
from stochgram.models.wing.estimation import layout_id
from stochgram.models.wing.judge import ESTIMATORS, error_stats, estimate, noise_free_error
from stochgram.models.wing.readout import Readout
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e, sensors, seed = snakemake.params.est, snakemake.params.sensors, snakemake.params.seed
output = snakemake.wildcards.output
runs = read_netcdf(snakemake.input.runs)
problem = EstimationProblem(
    runs, Readout.from_dataset(runs, sensors["sensor_size"]), e["spike_bin"]
)
truth = runs["truth"].values
horizons, sigmas = e["horizons"], e["sigma_y"] if output == "probability" else [None]

layouts = []  # (objective, population, r, positions, horizons judged, sigmas judged)
for d in json.loads(open(snakemake.input.designs).read())["designs"]:
    judged_sigmas = [d["sigma_y"]] if d.get("sigma_y") is not None else sigmas
    layouts.append(
        (d["objective"], "design", d["r"], d["positions"], [d["horizon_s"]], judged_sigmas)
    )
for path in snakemake.input.paper:
    case = json.loads(open(path).read())
    name = f"paper_w{case['w_nu']:g}"
    layouts.append((name, "paper", case["r"], case["positions"], horizons, sigmas))
if output == "probability":  # the populations of the correlation tables
    for population, scale in (("uniform", None), ("root_biased", e["root_scale"])):
        for r in snakemake.params.r:
            rng = np.random.default_rng(job_seed(seed, "estimation", "random", population, r))
            bounds = (problem.lo, problem.hi)
            for pos in random_population(
                r, e["random_layouts"], bounds, sensors["d_allowed"], rng, root_scale=scale
            ):
                layouts.append((population, population, r, pos.tolist(), horizons[:1], sigmas[:1]))

rows, errors, judged = [], [], {}
for objective, population, r, pos, hs, ss in layouts:
    pos = np.asarray(pos, dtype=float)
    lid = layout_id(pos)
    judged.setdefault(lid, {"r": r, "positions": pos.tolist(), "found_by": []})
    judged[lid]["found_by"].append({"objective": objective, "population": population})
    for h in hs:
        bias = noise_free_error(problem, pos, h) if output == "probability" else {}
        for sigma in ss:
            label = ("estimation", "noise", output, f"{h:g}", f"{sigma}", lid)
            rng = np.random.default_rng(job_seed(seed, *label))
            est = estimate(problem, truth, pos, output, h, rng, sigma_y=sigma)
            for name in ESTIMATORS[output]:
                row = {
                    "objective": objective,
                    "population": population,
                    "output_model": output,
                    "estimator": name,
                    "horizon_s": h,
                    "sigma_y": np.nan if sigma is None else sigma,
                    "r": r,
                    "layout_id": lid,
                    **error_stats(est[name], problem.delta),
                }
                if name in bias:
                    row["noise_free_error_phidot"], row["noise_free_error_omega"] = bias[name]
                if output == "spikes":
                    row["expected_spikes"] = float(problem.expected_spikes(pos, h).sum())
                rows.append(row)
                errors.append((est[name] - problem.delta).astype(np.float32))
    log.info("%s %s r=%d judged", objective, output, r)

table = pd.DataFrame(rows)
with atomic_path(snakemake.output.table) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
err = xr.Dataset(
    {"error": (("row", "realisation", "state"), np.array(errors), {"units": "rad/s"})},
    coords={"row": np.arange(len(rows)), "state": ["phidot", "omega"]},
    attrs={"delta": list(problem.delta), "output_model": output},
)
write_netcdf(err, snakemake.output.errors, compress=False)
write_json(judged, snakemake.output.layouts)
log.info("%d rows, %d layouts", len(rows), table["layout_id"].nunique())
