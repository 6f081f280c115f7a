# Flapping wing (paper Sec. 4 and 6.2): FE model, chunked Gramian ensembles, maps.


# The structural model depends on the plate and (for the tension levels of its basis) the
# kinematics only; the ensembles on everything but the convergence study.
WING_MODEL = canonical(
    {"plate": config["wing"]["plate"], "kinematics": config["wing"]["kinematics"]}
)
WING_RUN = canonical({k: v for k, v in config["wing"].items() if k != "convergence"})
WING_CHUNKS = list(range(config["wing"]["simulation"]["chunks"]))


rule wing_model:
    input:
        lib("wing_model.py"),
    output:
        "results/wing/model.nc",
    log:
        "results/logs/wing/model.log",
    benchmark:
        "results/benchmarks/wing/model.tsv"
    params:
        wing=WING_MODEL,
    script:
        "../../scripts/wing_model.py"


rule wing_chunk:
    input:
        model="results/wing/model.nc",
        lib=lib("wing_chunk.py"),
    output:
        "results/wing/chunks/chunk{c}.nc",
    log:
        "results/logs/wing/chunk{c}.log",
    benchmark:
        "results/benchmarks/wing/chunk{c}.tsv"
    params:
        wing=WING_RUN,
        seed=config["seed"],
    script:
        "../../scripts/wing_chunk.py"


rule wing_deterministic:
    input:
        model="results/wing/model.nc",
        lib=lib("wing_deterministic.py"),
    output:
        "results/wing/deterministic.nc",
    log:
        "results/logs/wing/deterministic.log",
    benchmark:
        "results/benchmarks/wing/deterministic.tsv"
    params:
        wing=WING_RUN,
    script:
        "../../scripts/wing_deterministic.py"


rule wing_merge:
    input:
        chunks=expand("results/wing/chunks/chunk{c}.nc", c=WING_CHUNKS),
        lib=lib("wing_merge.py"),
    output:
        "results/wing/ensemble.nc",
    log:
        "results/logs/wing/merge.log",
    script:
        "../../scripts/wing_merge.py"


rule wing_maps:
    input:
        ensemble="results/wing/ensemble.nc",
        deterministic="results/wing/deterministic.nc",
        lib=lib("wing_maps.py"),
    output:
        "results/wing/maps.nc",
    log:
        "results/logs/wing/maps.log",
    script:
        "../../scripts/wing_maps.py"


rule wing_verification:
    input:
        maps="results/wing/maps.nc",
        lib=lib("wing_verification.py"),
    output:
        report(
            "results/wing/verification.json",
            caption="../report/wing_verification.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/verification.log",
    benchmark:
        "results/benchmarks/wing/verification.tsv"
    params:
        wing=canonical(config["wing"]),
        seed=config["seed"],
    script:
        "../../scripts/wing_verification.py"
