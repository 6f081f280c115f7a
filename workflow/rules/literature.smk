# Checks against other groups' published results (issue 28).
from stochgram.models.wing.rotation_protocol import RotationTrials

MOHREN = config["literature"]["mohren2018"]
# bad trial settings are refused here, naming the key, before any job
RotationTrials.from_config(MOHREN, WING["simulation"]["dt"], WING["encoder"]["N"])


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
        protocol=canonical(
            {
                k: MOHREN[k]
                for k in (
                    "rotation",
                    "disturbance",
                    "disturbance_band",
                    "disturbance_frequencies",
                    "trials",
                    "settle",
                    "window",
                    "sample_dt",
                )
            }
        ),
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


rule literature_figure:
    """Accuracy against r beside Mohren et al.'s values."""
    input:
        "results/literature/mohren2018.csv",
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
