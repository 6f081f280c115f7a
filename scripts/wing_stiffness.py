"""Rule wing_stiffness: uniform against graded stiffness -> stiffness.json and a figure."""

import numpy as np

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.fe import youngs_modulus_field
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.physics_figures import stiffness_figure
from stochgram.models.wing.placement.sweep import CaseOptions
from stochgram.models.wing.setup import STIFFNESS, setup_from_config
from stochgram.models.wing.stiffness_study import stiffness_report, stiffness_variant
from stochgram.pipeline.logs import job_logger
from stochgram.plotting import save
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
cfg, p = snakemake.params.wing, snakemake.params.placement
study = cfg["stiffness_study"]
others = dict(
    zip(
        [name for name in STIFFNESS if name != cfg["stiffness"]],
        zip(snakemake.input.profile_models, snakemake.input.profile_nominals, strict=True),
        strict=True,
    )
)
variants, modulus = {}, {}
for profile in STIFFNESS:
    setup = setup_from_config({**cfg, "stiffness": profile})
    if profile == cfg["stiffness"]:  # the workflow's own profile: its model and builds
        given = {
            "model": WingModel.from_dataset(read_netcdf(snakemake.input.model)),
            "nominal": read_netcdf(snakemake.input.nominal),
            "ensemble": read_netcdf(snakemake.input.ensemble),
        }
    else:  # the other profile's (wing_profile_model, wing_profile_nominal)
        model_path, nominal_path = others[profile]
        given = {
            "model": WingModel.from_dataset(read_netcdf(model_path)),
            "nominal": read_netcdf(nominal_path),
        }
    maps, cases = stiffness_variant(
        setup,
        builds=int(study["builds"]),
        seed=job_seed(snakemake.params.seed, "wing"),  # the training ensemble's streams
        case_seed=snakemake.params.seed,
        r=int(study["r"]),
        weights=[float(w) for w in p["w_nu"]],
        options=CaseOptions.from_config(p["pso"], p["refine"], p["random_layouts"]),
        sensor_size=p["sensor_size"],
        d_allowed=p["d_allowed"],
        penalty=p["penalty"],
        **given,
    )
    variants[profile] = (maps, cases)
    pts = np.stack([maps["px"].values, maps["py"].values])
    modulus[profile] = youngs_modulus_field(setup.plate, pts)
    log.info("%s: %s", profile, {c["w_nu"]: round(c["cost"], 5) for c in cases})
report = stiffness_report(variants, span=cfg["plate"]["span"])
report["builds"] = int(study["builds"])
write_json(report, snakemake.output.json)
save(stiffness_figure(variants, modulus), snakemake.output.pdf, snakemake.output.png)
log.info("%s", report.get("graded_vs_uniform"))
