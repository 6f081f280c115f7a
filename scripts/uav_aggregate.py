"""Rule uav_aggregate: measures, cost table (CSV + LaTeX) and summary of the UAV study."""

import pandas as pd

from stochgram.io import atomic_path, read_netcdf, write_json, write_text
from stochgram.models.uav.ensemble import measures_frame
from stochgram.models.uav.summary import cost_frame, noise_shares, uav_summary
from stochgram.models.uav.tables import cost_table_tex
from stochgram.pipeline.logs import job_logger

log = job_logger(snakemake.log[0])
ensembles, arrays, frames = {}, {}, []
for path in snakemake.input.ensembles:
    ds = read_netcdf(path, variables=["W"])
    q = float(ds["W"].attrs["q"])
    ensembles[q], arrays[q] = ds["W"].values, ds["W"]
    frames.append(measures_frame(ds["W"].values, ds["build"].values).assign(q=q))
table = pd.concat(frames)[["q", "build", "nu", "kappa", "det_root", "inv_det_root"]]
costs = cost_frame(ensembles, snakemake.params.w_nu)
W_det = read_netcdf(snakemake.input.deterministic, variables=["W"])["W"].values[0]
summary = uav_summary(table, costs, W_det, snakemake.params.paper)
summary["noise_share"] = noise_shares(W_det, arrays)

for frame, path in ((table, snakemake.output.measures), (costs, snakemake.output.costs)):
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.10g")
write_text(cost_table_tex(costs), snakemake.output.tex)
write_json(summary, snakemake.output.summary)
log.info("pooled corr(nu, 1/det^(1/n)) = %.3f", summary["pooled_corr_nu_invdet"])
