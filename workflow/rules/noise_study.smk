# Information, not noise: the Gramian variants of the UAV and the wing side by side.


NOISE_STUDY = config["noise_study"]
NOISE_SCENARIOS = ["positions", "heading"]


rule noise_study_uav:
    input:
        ensembles=lambda wc: (
            expand("results/uav/gramians_Q{q}.nc", q=UAV_LEVELS)
            if wc.scenario == "positions"
            else []
        ),
        lib=lib("noise_study_uav.py"),
    output:
        "results/noise_study/uav_{scenario}.csv",
    log:
        "results/logs/noise_study/uav_{scenario}.log",
    benchmark:
        "results/benchmarks/noise_study_uav/uav_{scenario}.tsv"
    wildcard_constraints:
        scenario="|".join(NOISE_SCENARIOS),
    params:
        study=canonical(NOISE_STUDY["uav"]),
        uav=UAV_JOB,
        levels=config["uav"]["noise_levels"],
        seed=config["seed"],
    script:
        "../../scripts/noise_study_uav.py"


rule noise_study_uav_summary:
    input:
        tables=expand(
            "results/noise_study/uav_{scenario}.csv", scenario=NOISE_SCENARIOS
        ),
        lib=lib("noise_study_uav_summary.py"),
    output:
        summary="results/noise_study/uav_summary.json",
        pdf="results/figures/noise_study_uav.pdf",
        png=report(
            "results/figures/noise_study_uav.png",
            caption="../report/noise_study_uav.rst",
            category="Noise study",
        ),
    log:
        "results/logs/noise_study/uav_summary.log",
    benchmark:
        "results/benchmarks/noise_study_uav_summary/uav_summary.tsv"
    params:
        w_nu=config["uav"]["w_nu"],
    script:
        "../../scripts/noise_study_uav_summary.py"


rule noise_study_wing:
    input:
        deterministic="results/wing/deterministic.nc",
        common="results/wing/ensemble_common.nc",
        independent="results/wing/ensemble.nc",
        per_step="results/wing/ensemble_per_step.nc",
        lib=lib("noise_study_wing.py"),
    output:
        maps="results/noise_study/wing_maps.nc",
        summary="results/noise_study/wing_summary.json",
        pdf="results/figures/noise_study_wing.pdf",
        png=report(
            "results/figures/noise_study_wing.png",
            caption="../report/noise_study_wing.rst",
            category="Noise study",
        ),
    log:
        "results/logs/noise_study/wing.log",
    benchmark:
        "results/benchmarks/noise_study_wing/wing.tsv"
    params:
        r=config["placement"]["layout_r"],
        w_nu=config["placement"]["w_nu"],
        sensors=SENSORS,
    script:
        "../../scripts/noise_study_wing.py"
