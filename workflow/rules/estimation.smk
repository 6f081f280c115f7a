# Does a better Gramian measure give a better estimator? (beyond the paper, Sec. 7)


rule estimation_truth:
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("estimation_truth.py"),
    output:
        "results/estimation/wing_truth.nc",
    log:
        "results/logs/estimation/truth.log",
    benchmark:
        "results/benchmarks/estimation_truth/truth.tsv"
    params:
        est=canonical(
            {k: config["estimation"]["wing"][k] for k in ("delta", "realisations")}
        ),
        wing=WING_RUN,
        seed=config["seed"],
    script:
        "../../scripts/estimation_truth.py"


rule estimation_wing:
    input:
        truth="results/estimation/wing_truth.nc",
        nominal="results/wing/nominal.nc",
        deterministic="results/wing/deterministic.nc",
        common="results/wing/ensemble_common.nc",
        independent="results/wing/ensemble.nc",
        cases=placement_cases(stage="layouts"),  # every layout, never the test scores
        lib=lib("estimation_wing.py"),
    output:
        table="results/estimation/wing.csv",
        summary="results/estimation/wing_summary.json",
    log:
        "results/logs/estimation/wing.log",
    benchmark:
        "results/benchmarks/estimation_wing/wing.tsv"
    params:
        est=canonical(config["estimation"]["wing"]),
        seed=config["seed"],
    script:
        "../../scripts/estimation_wing.py"


rule estimation_uav:
    input:
        measures="results/uav/measures.csv",
        lib=lib("estimation_uav.py"),
    output:
        "results/estimation/uav.csv",
    log:
        "results/logs/estimation/uav.log",
    benchmark:
        "results/benchmarks/estimation_uav/uav.tsv"
    params:
        est=canonical(config["estimation"]["uav"]),
        uav=UAV_JOB,
        levels=config["uav"]["noise_levels"],
        seed=config["seed"],
    script:
        "../../scripts/estimation_uav.py"
