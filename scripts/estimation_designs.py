"""Rule estimation_designs: A-, D- and E-optimal layouts of every r and horizon for one
output model, with the certified gaps of the objectives in ``certify``."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.design import (
    DESIGN_OBJECTIVES,
    EstimationProblem,
    design_layouts,
    process_greedy,
)
from stochgram.models.wing.readout import Readout
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
e, sensors = snakemake.params.est, snakemake.params.sensors
output = snakemake.wildcards.output
runs = read_netcdf(snakemake.input.runs, ["nominal", "plus", "minus", "shifted", "output_matrix"])
problem = EstimationProblem(
    runs, Readout.from_dataset(runs, sensors["sensor_size"]), e["spike_bin"]
)
info = problem.candidate_information(problem.candidates, output, e["horizons"])
designs = []
for h, horizon in enumerate(e["horizons"]):
    for d in design_layouts(
        info[:, h],
        problem.candidates,
        snakemake.params.r,
        DESIGN_OBJECTIVES,
        sensors["d_allowed"],
        certify=tuple(e["certify"]),
    ):
        d.update(output_model=output, horizon_s=horizon)
        if output == "spikes":
            d["expected_spikes"] = problem.expected_spikes(d["positions"], horizon).tolist()
        designs.append(d)
        log.info(
            "%s h=%g %s r=%d: cost %.6g gap %s",
            output,
            horizon,
            d["objective"],
            d["r"],
            d["cost"],
            d["gap"],
        )
    if output == "probability":  # the process-aware design, per measurement noise
        parts = problem.process_statistics(problem.candidates, horizon)
        r_max = max(snakemake.params.r)
        for sigma in e["sigma_y"]:
            found = process_greedy(parts, problem.candidates, r_max, sigma, sensors["d_allowed"])
            for d in found:
                if d["r"] in snakemake.params.r:
                    designs.append(
                        {**d, "output_model": output, "horizon_s": horizon, "sigma_y": sigma}
                    )
            log.info(
                "%s h=%g P sigma_y=%g: r=%d cost %.6g", output, horizon, sigma, r_max, d["cost"]
            )
write_json(
    {
        "output_model": output,
        "sensor_size": sensors["sensor_size"],
        "candidates": int(problem.candidates.shape[0]),
        "stimulus_linearity": problem.linearity(problem.candidates),
        "information_units": "1/(rad/s)^2"
        + (" per sigma_y^-2" if output == "probability" else ""),
        "designs": designs,
    },
    snakemake.output[0],
)
