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
        sensors=SENSORS,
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


# Placement for estimation (issue 26): information objectives, held-out judge.
EST_PLACEMENT = config["estimation"]["placement"]
EST_OUTPUTS = EST_PLACEMENT["output_models"]


rule estimation_runs:
    """The wing over the longest horizon: nominal, +/- eps, the true delta noise-free, and
    the held-out realisations (own seed label), as filtered output coordinates."""
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("estimation_runs.py"),
    output:
        "results/estimation/runs.nc",
    log:
        "results/logs/estimation/runs.log",
    benchmark:
        "results/benchmarks/estimation_runs/runs.tsv"
    priority: LONG_JOB_PRIORITY
    params:
        est=canonical(
            {
                k: EST_PLACEMENT[k]
                for k in (
                    "horizons",
                    "delta",
                    "realisations",
                    "process_builds",
                    "model_range",
                )
            }
        ),
        wing=WING_RUN,
        seed=config["seed"],
    script:
        "../../scripts/estimation_runs.py"


rule estimation_designs:
    """The A-, D- and E-optimal layouts of every r and horizon for one output model, from
    the noise-free sensitivity (the judge's realisations are not read)."""
    input:
        runs="results/estimation/runs.nc",
        lib=lib("estimation_designs.py"),
    output:
        "results/estimation/designs/{output}.json",
    log:
        "results/logs/estimation/designs_{output}.log",
    benchmark:
        "results/benchmarks/estimation_designs/{output}.tsv"
    wildcard_constraints:
        output="probability|spikes",
    params:
        est=canonical(
            {
                k: EST_PLACEMENT[k]
                for k in ("horizons", "spike_bin", "certify", "sigma_y")
            }
        ),
        sensors=SENSORS,
        r=config["placement"]["sensors"],
    script:
        "../../scripts/estimation_designs.py"


rule estimation_judge:
    """Score every layout (the designs, the paper's, random populations) by held-out
    simulated estimation, for one output model."""
    input:
        runs="results/estimation/runs.nc",
        designs="results/estimation/designs/{output}.json",
        paper=placement_cases(stage="layouts"),
        lib=lib("estimation_judge.py"),
    output:
        table="results/estimation/judge/{output}.csv",
        errors="results/estimation/judge/{output}_errors.nc",
        layouts="results/estimation/judge/{output}_layouts.json",
    log:
        "results/logs/estimation/judge_{output}.log",
    benchmark:
        "results/benchmarks/estimation_judge/{output}.tsv"
    wildcard_constraints:
        output="probability|spikes",
    params:
        est=canonical(EST_PLACEMENT),
        sensors=SENSORS,
        r=config["placement"]["sensors"],
        seed=config["seed"],
    script:
        "../../scripts/estimation_judge.py"


rule estimation_placement:
    """The study's tables, claims and figures, and the correlations of the Gramian
    measures (from the test ensemble) with the held-out error, per population."""
    input:
        tables=expand("results/estimation/judge/{output}.csv", output=EST_OUTPUTS),
        errors=expand("results/estimation/judge/{output}_errors.nc", output=EST_OUTPUTS),
        designs=expand("results/estimation/designs/{output}.json", output=EST_OUTPUTS),
        layouts=expand(
            "results/estimation/judge/{output}_layouts.json", output=EST_OUTPUTS
        ),
        test="results/wing/ensemble_test.nc",
        deterministic="results/wing/deterministic.nc",
        lib=lib("estimation_placement.py"),
    output:
        table=report(
            "results/estimation/placement_for_estimation.csv",
            caption="../report/placement_for_estimation.rst",
            category="Estimation",
        ),
        layouts="results/estimation/layouts.json",
        claims="results/estimation/claims.json",
        correlations="results/estimation/correlations.csv",
        mse_pdf="results/figures/placement_for_estimation.pdf",
        mse_png=report(
            "results/figures/placement_for_estimation.png",
            caption="../report/placement_for_estimation.rst",
            category="Estimation",
        ),
        layouts_pdf="results/figures/placement_for_estimation_layouts.pdf",
        layouts_png=report(
            "results/figures/placement_for_estimation_layouts.png",
            caption="../report/placement_for_estimation_layouts.rst",
            category="Estimation",
        ),
    log:
        "results/logs/estimation/placement.log",
    benchmark:
        "results/benchmarks/estimation_placement/placement.tsv"
    params:
        est=canonical(EST_PLACEMENT),
        sensors=SENSORS,
        layout_r=config["placement"]["layout_r"],
    script:
        "../../scripts/estimation_placement.py"
