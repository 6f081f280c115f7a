# UAV wind estimation (paper Sec. 3 and 6.1): one Gramian-ensemble job per noise level.


# Parameters a per-level job depends on (not the list of levels, so that adding a level
# does not rerun the others).
UAV_JOB = canonical(
    {
        k: config["uav"][k]
        for k in (
            "airspeed",
            "eps",
            "dt",
            "substeps",
            "t1",
            "builds",
            "x0",
            "states_of_interest",
            "compiled",
        )
    }
)


rule uav_gramians:
    input:
        lib("uav_gramians.py"),
    output:
        "results/uav/gramians_Q{q}.nc",
    log:
        "results/logs/uav/gramians_Q{q}.log",
    benchmark:
        "results/benchmarks/uav_gramians/gramians_Q{q}.tsv"
    params:
        uav=UAV_JOB,
        seed=config["seed"],
    script:
        "../../scripts/uav_gramians.py"


rule uav_deterministic:
    input:
        lib("uav_deterministic.py"),
    output:
        "results/uav/gramian_deterministic.nc",
    log:
        "results/logs/uav/gramian_deterministic.log",
    benchmark:
        "results/benchmarks/uav_deterministic/gramian_deterministic.tsv"
    params:
        uav=UAV_JOB,
    script:
        "../../scripts/uav_deterministic.py"


rule uav_aggregate:
    input:
        ensembles=expand("results/uav/gramians_Q{q}.nc", q=UAV_LEVELS),
        deterministic="results/uav/gramian_deterministic.nc",
        lib=lib("uav_aggregate.py"),
    output:
        measures="results/uav/measures.csv",
        costs=report(
            "results/uav/cost_table.csv",
            caption="../report/uav_cost_table.rst",
            category="UAV",
        ),
        tex="results/uav/cost_table.tex",
        summary="results/uav/summary.json",
    log:
        "results/logs/uav/aggregate.log",
    benchmark:
        "results/benchmarks/uav_aggregate/aggregate.tsv"
    params:
        w_nu=config["uav"]["w_nu"],
        paper=canonical(config["uav"].get("paper")),
    script:
        "../../scripts/uav_aggregate.py"
