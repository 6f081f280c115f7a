"""Rule uav_gramians: the K stochastic Gramians of the UAV model at one noise level."""

from stochgram.io import write_netcdf
from stochgram.models.uav.model import gramian_ensemble
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
q = float(snakemake.wildcards.q)
p = dict(snakemake.params.uav)
seed = job_seed(snakemake.params.seed, "uav", f"Q={q:g}")
log.info(
    "UAV q=%g: %d builds, t1=%g s, dt=%g s, seed entropy %s",
    q,
    p["builds"],
    p["t1"],
    p["dt"],
    seed.entropy,
)
W = gramian_ensemble(q, seed=seed, **p)
write_netcdf(
    W, snakemake.output[0], attrs={"experiment": "uav", "seed_root": snakemake.params.seed}
)
log.info("wrote %s", snakemake.output[0])
