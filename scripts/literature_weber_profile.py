"""Rule literature_weber_profile: one stiffness profile's held-out data for Weber's claims."""

from stochgram.io import read_netcdf, write_json
from stochgram.models.wing.model import WingModel
from stochgram.models.wing.protocols import RotationTrials, WeberProtocol
from stochgram.models.wing.rotation_trials import rotation_trials
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.study import nominal_from_dataset
from stochgram.models.wing.weber import profile_study
from stochgram.pipeline.logs import job_logger
from stochgram.seeds import job_seed

log = job_logger(snakemake.log[0])
profile = snakemake.wildcards.profile
setup = setup_from_config({**snakemake.params.wing, "stiffness": profile})
mohren, est, sensors = snakemake.params.mohren, snakemake.params.est, snakemake.params.sensors
protocol = WeberProtocol.from_config(snakemake.params.weber, setup.simulation.dt)
model = WingModel.from_dataset(read_netcdf(snakemake.input.model))
nominal = read_netcdf(snakemake.input.nominal)
if "trials" in snakemake.input.keys():  # the workflow's own profile: its trials
    trials = read_netcdf(snakemake.input.trials)
else:  # the same trials' disturbances (seed label) on the other wing
    trials = rotation_trials(
        model,
        setup,
        nominal_from_dataset(nominal),
        RotationTrials.from_config(mohren, setup.simulation.dt, setup.encoder.N),
        seed=job_seed(snakemake.params.seed, "literature", "trials"),
    )
    log.info("%s: simulated %d trials", profile, trials.sizes["trial"])
out = profile_study(
    model,
    setup,
    nominal_from_dataset(nominal),
    trials,
    protocol,
    delta=est["delta"],
    model_range=est["model_range"],
    spike_bin=est["spike_bin"],
    folds=mohren["folds"],
    pca_modes=mohren["pca_modes"],
    sensor_size=sensors["sensor_size"],
    d_allowed=sensors["d_allowed"],
    seed=snakemake.params.seed,
)
write_json({"profile": profile, **out}, snakemake.output[0])
log.info("%s: SNR of the A designs %s", profile, out["snr_design"])
