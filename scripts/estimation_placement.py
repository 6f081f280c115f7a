"""Rule estimation_placement: the placement-for-estimation tables, claims, correlations and
figures from the judge's scores (results/estimation/)."""

import json

import numpy as np
import pandas as pd

from stochgram.io import atomic_path, read_netcdf, write_json
from stochgram.models.wing.estimation_figures import estimation_layouts, mse_against_r
from stochgram.models.wing.judge_report import (
    claims,
    correlation_measures,
    correlations,
    main_table,
)
from stochgram.models.wing.placement.domain import PlacementProblem
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save

log = job_logger(snakemake.log[0])
e, sensors, out = snakemake.params.est, snakemake.params.sensors, snakemake.output
tables, errors, layouts = [], {}, {}
for path, err_path, lay_path in zip(
    snakemake.input.tables, snakemake.input.errors, snakemake.input.layouts, strict=True
):
    t = pd.read_csv(path)
    t.index = t.index + sum(len(x) for x in tables)
    err = read_netcdf(err_path)["error"].values.astype(float)
    errors.update(dict(zip(t.index, err, strict=True)))
    tables.append(t)
    for lid, v in json.loads(open(lay_path).read()).items():
        layouts.setdefault(lid, {**v, "found_by": [], "sensor_size": sensors["sensor_size"]})
        output = t["output_model"].iloc[0]
        layouts[lid]["found_by"] += [{**f, "output_model": output} for f in v["found_by"]]
table = pd.concat(tables)
design_files = [json.loads(open(p).read()) for p in snakemake.input.designs]
designs = [d for f in design_files for d in f["designs"]]
r_values = sorted(int(r) for r in table["r"].unique())

with atomic_path(out.table) as tmp:
    main_table(table).to_csv(tmp, index=False, float_format="%.10g")
write_json(layouts, out.layouts)

variables = ["xi_center", "xi_halfdiff"]
problems = {
    name: PlacementProblem.from_ensemble(
        read_netcdf(getattr(snakemake.input, name), variables), **sensors
    )
    for name in ("deterministic", "test")
}
rows, measure_columns = correlation_measures(
    table, layouts, problems, e["horizons"][0], e["sigma_y"][0]
)
corr = correlations(rows, measure_columns)
with atomic_path(out.correlations) as tmp:
    corr.to_csv(tmp, index=False, float_format="%.6g")
result = claims(table, errors, designs, r_values)
result["correlations"] = {
    "setting": {
        "output_model": "probability",
        "estimator": "ml",
        "horizon_s": e["horizons"][0],
        "sigma_y": e["sigma_y"][0],
    },  # fmt: skip
    "measures_from": "the test ensemble (independent noise, own seed label) and the "
    "noise-free ensemble; duplicate layouts removed within each population",
    "rho": {
        pop: dict(zip(g["measure"], g["rho"], strict=True))
        for pop, g in corr.groupby("population")
    },
    "layouts": {pop: int(g["layouts"].max()) for pop, g in corr.groupby("population")},
}
prob = table[(table["output_model"] == "probability") & table["noise_free_error_phidot"].notna()]
result["noise_free_bias"] = {
    est: {
        "phidot_median_abs": float(g["noise_free_error_phidot"].abs().median()),
        "omega_median_abs": float(g["noise_free_error_omega"].abs().median()),
    }
    for est, g in prob[prob["population"] == "design"].groupby("estimator")
}
spikes = table[table["output_model"] == "spikes"]
if not spikes.empty:
    result["expected_spikes_per_layout"] = {
        f"h={h:g}s": float(g["expected_spikes"].median()) for h, g in spikes.groupby("horizon_s")
    }
result["delta"], result["sensor_size"] = e["delta"], sensors["sensor_size"]
# how far the noise-free stimulus with the true delta is from the ML model's linear one
result["stimulus_linearity"] = design_files[0]["stimulus_linearity"]
write_json(result, out.claims)

save(mse_against_r(table), out.mse_pdf, out.mse_png)
r12 = snakemake.params.layout_r
first = table[(table["r"] == r12) & (table["output_model"] == "probability")]
first = first[np.isclose(first["horizon_s"], e["horizons"][0])]
chosen = {o: layouts[g["layout_id"].iloc[0]]["positions"] for o, g in first.groupby("objective")}
wing = problems["test"]
span, chord = wing.xs[-1] - wing.xs[0], wing.ys[-1] - wing.ys[0]
save(
    estimation_layouts(chosen, span, chord, sensors["sensor_size"]),
    out.layouts_pdf,
    out.layouts_png,
)
log.info("claims: %s", result["targets"])
