"""Rule estimation_wing: LS estimation error of every layout on simulated measurements,
against the candidate measures of every Gramian variant."""

import json

from stochgram.io import atomic_path, read_netcdf, write_json
from stochgram.models.wing.estimation import LayoutEstimation, layout_table, spearman_summary
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
e = snakemake.params.est
variables = ["xi_center", "xi_halfdiff"]
problems = {
    name: PlacementProblem.from_ensemble(
        read_netcdf(getattr(snakemake.input, name), variables), **snakemake.params.sensors
    )
    for name in ("deterministic", "common", "independent")
}
problems["corrected"] = problems["independent"]  # its mean minus its noise floor
nominal = read_netcdf(snakemake.input.nominal)
truth = read_netcdf(snakemake.input.truth)
det = problems["deterministic"]
study = LayoutEstimation(truth, nominal["xi"].values, det, det.c, det.d, e["sigma_y"])
cases = [json.loads(open(p).read()) for p in snakemake.input.cases]
table = layout_table(
    study, problems, cases, seed=job_seed(snakemake.params.seed, "estimation", "wing")
)
with atomic_path(snakemake.output.table) as tmp:
    table.to_csv(tmp, index=False, float_format="%.10g")
measures = [c for c in table.columns if "/" in c] + ["crb_trace"]
summary = {
    "data_model": "simulated",
    "realisations": int(truth.sizes["realisation"]),
    "layouts": int(len(table)),
    "measures_from": "the training ensembles (the optimiser's builds)",
    "estimator": "least squares on the deterministic sensitivity",
    "sigma_y": e["sigma_y"],
    "delta": e["delta"],
    "spearman": spearman_summary(table, measures),
    "error_over_crb_median": float((table["err_trace"] / table["crb_trace"]).median()),
    "error_over_fisher_median": float((table["err_trace"] / table["fisher/trace_inv"]).median()),
}
write_json(summary, snakemake.output.summary)
log.info("%s", summary["spearman"]["rho"])
