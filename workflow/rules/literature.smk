# Checks against other groups' published results (issue 28).
from stochgram.models.wing.protocols import RotationTrials, WeberProtocol
from stochgram.models.wing.vein_network import vein_network

MOHREN = config["literature"]["mohren2018"]
WEBER = config["literature"]["weber"]
# bad trial settings are refused here, naming the key, before any job
RotationTrials.from_config(MOHREN, WING["simulation"]["dt"], WING["encoder"]["N"])
WeberProtocol.from_config(WEBER, WING["simulation"]["dt"])
VEINS = config["literature"]["veins"]
vein_network(
    VEINS["curves"],
    WING["plate"]["span"],
    WING["plate"]["chord"],
    config["placement"]["sensor_size"],
)
if min(abs(h - VEINS["horizon"]) for h in EST_PLACEMENT["horizons"]) > 1e-12:
    raise ValueError(
        f"literature.veins.horizon: {VEINS['horizon']} s is not one of "
        f"estimation.placement.horizons {EST_PLACEMENT['horizons']}"
    )
_TRIAL_KEYS = (
    "rotation",
    "disturbance",
    "disturbance_band",
    "disturbance_frequencies",
    "trials",
    "settle",
    "window",
    "sample_dt",
)


rule literature_trials:
    """The rotation-classification trials of Mohren et al. 2018 on this wing: flapping only
    and with a body rotation, each trial its own band-limited disturbance."""
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("literature_trials.py"),
    output:
        "results/literature/mohren2018_trials.nc",
    log:
        "results/logs/literature/trials.log",
    benchmark:
        "results/benchmarks/literature_trials/trials.tsv"
    priority: LONG_JOB_PRIORITY
    params:
        wing=WING_RUN,
        protocol=canonical({k: MOHREN[k] for k in _TRIAL_KEYS}),
        seed=config["seed"],
    script:
        "../../scripts/literature_trials.py"


rule literature_mohren2018:
    """Cross-validated accuracy against r of SSPOC, random layouts and this project's
    layouts (the paper's objective and the information designs), encoded and raw."""
    input:
        trials="results/literature/mohren2018_trials.nc",
        cases=placement_cases(),
        designs="results/estimation/placement_for_estimation.csv",
        layouts="results/estimation/layouts.json",
        lib=lib("literature_mohren2018.py"),
    output:
        table=report(
            "results/literature/mohren2018.csv",
            caption="../report/literature.rst",
            category="Literature",
        ),
        comparison=report(
            "results/literature/mohren2018_comparison.csv",
            caption="../report/literature_comparison.rst",
            category="Literature",
        ),
        layouts="results/literature/mohren2018_layouts.json",
    log:
        "results/logs/literature/mohren2018.log",
    benchmark:
        "results/benchmarks/literature_mohren2018/mohren2018.tsv"
    params:
        protocol=canonical(
            {
                k: MOHREN[k]
                for k in (
                    "folds",
                    "pca_modes",
                    "max_sensors",
                    "random_layouts",
                    "designs",
                    "design_output_model",
                    "design_horizon",
                )
            }
        ),
        sensors=SENSORS,
        seed=config["seed"],
    script:
        "../../scripts/literature_mohren2018.py"


rule literature_weber_profile:
    """One stiffness profile's held-out data for Weber et al.'s claims: estimation errors
    and classification accuracies of optimal and random layouts, spiking designs."""
    input:
        unpack(weber_profile_inputs),
    output:
        "results/literature/weber/{profile}.json",
    log:
        "results/logs/literature/weber_{profile}.log",
    benchmark:
        "results/benchmarks/literature_weber_profile/{profile}.tsv"
    wildcard_constraints:
        profile="|".join(STIFFNESS),
    priority: LONG_JOB_PRIORITY
    params:
        wing=WING_RUN,
        weber=canonical({k: v for k, v in WEBER.items() if k != "bootstrap"}),
        mohren=canonical({k: MOHREN[k] for k in (*_TRIAL_KEYS, "folds", "pca_modes")}),
        est=canonical(
            {k: EST_PLACEMENT[k] for k in ("delta", "model_range", "spike_bin")}
        ),
        sensors=SENSORS,
        seed=config["seed"],
    script:
        "../../scripts/literature_weber_profile.py"


rule literature_weber:
    """Weber et al.'s claims (2021, 2023) judged on both stiffness profiles."""
    input:
        profiles=expand("results/literature/weber/{profile}.json", profile=STIFFNESS),
        lib=lib("literature_weber.py"),
    output:
        report(
            "results/literature/weber.json",
            caption="../report/literature_weber.rst",
            category="Literature",
        ),
    log:
        "results/logs/literature/weber.log",
    benchmark:
        "results/benchmarks/literature_weber/weber.tsv"
    params:
        weber=canonical({"bootstrap": WEBER["bootstrap"]}),
        seed=config["seed"],
    script:
        "../../scripts/literature_weber.py"


rule literature_veins:
    """The r-sensor layouts with every sensor on a vein (an illustrative venation) against
    the free wing's: the paper's objective (training and held-out test builds) and an
    information design (its cost and held-out estimation)."""
    input:
        ensemble="results/wing/ensemble.nc",
        test="results/wing/ensemble_test.nc",
        cases=placement_cases(r=[config["placement"]["layout_r"]], stage="train"),
        runs="results/estimation/runs.nc",
        lib=lib("literature_veins.py"),
    output:
        json=report(
            "results/literature/veins.json",
            caption="../report/literature_veins.rst",
            category="Literature",
        ),
        pdf="results/figures/veins.pdf",
        png=report(
            "results/figures/veins.png",
            caption="../report/literature_veins.rst",
            category="Literature",
        ),
    log:
        "results/logs/literature/veins.log",
    benchmark:
        "results/benchmarks/literature_veins/veins.tsv"
    params:
        veins=canonical(VEINS),
        placement=canonical(
            {
                **{
                    k: config["placement"][k]
                    for k in ("sensor_size", "d_allowed", "penalty")
                },
                "pso": config["placement"]["pso"],
                "refine": config["placement"]["refine"],
            }
        ),
        plate=canonical({k: WING["plate"][k] for k in ("span", "chord")}),
        spike_bin=EST_PLACEMENT["spike_bin"],
        seed=config["seed"],
    script:
        "../../scripts/literature_veins.py"


rule literature_figure:
    """Accuracy against r beside Mohren et al.'s values, and Weber et al.'s statistics."""
    input:
        table="results/literature/mohren2018.csv",
        weber="results/literature/weber.json",
        lib=lib("literature_figure.py"),
    output:
        pdf="results/figures/literature.pdf",
        png=report(
            "results/figures/literature.png",
            caption="../report/literature.rst",
            category="Literature",
        ),
    log:
        "results/logs/literature/figure.log",
    benchmark:
        "results/benchmarks/literature_figure/figure.tsv"
    script:
        "../../scripts/literature_figure.py"
