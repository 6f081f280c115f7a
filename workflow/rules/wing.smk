# Flapping wing (paper Sec. 4 and 6.2): FE model, chunked Gramian ensembles, maps.


# The structural model depends on the plate and (for the tension levels of its basis) the
# kinematics only; the ensembles on everything but the convergence study.
WING_MODEL = canonical(
    {"plate": config["wing"]["plate"], "kinematics": config["wing"]["kinematics"]}
)
WING_RUN = canonical({k: v for k, v in config["wing"].items() if k != "convergence"})
WING_CHUNKS = list(range(config["wing"]["simulation"]["chunks"]))
WING_LIB = lib(
    "models/wing/plate", "models/wing/kinematics", "models/wing/simulate", "models/wing/study"
)


rule wing_model:
    input:
        lib("io", "models/wing/plate", "models/wing/kinematics", "models/wing/study"),
    output:
        "results/wing/model.nc",
    params:
        wing=WING_MODEL,
    log:
        "results/logs/wing/model.log",
    benchmark:
        "results/benchmarks/wing/model.tsv"
    script:
        "../../scripts/wing_model.py"


rule wing_chunk:
    input:
        model="results/wing/model.nc",
        lib=WING_LIB + lib("io", "seeds", "encoder", "simulate"),
    output:
        "results/wing/chunks/chunk{c}.nc",
    params:
        wing=WING_RUN,
        seed=config["seed"],
    log:
        "results/logs/wing/chunk{c}.log",
    benchmark:
        "results/benchmarks/wing/chunk{c}.tsv"
    script:
        "../../scripts/wing_chunk.py"


rule wing_deterministic:
    input:
        model="results/wing/model.nc",
        lib=WING_LIB + lib("io", "encoder", "simulate"),
    output:
        "results/wing/deterministic.nc",
    params:
        wing=WING_RUN,
    log:
        "results/logs/wing/deterministic.log",
    benchmark:
        "results/benchmarks/wing/deterministic.tsv"
    script:
        "../../scripts/wing_deterministic.py"


rule wing_merge:
    input:
        chunks=expand("results/wing/chunks/chunk{c}.nc", c=WING_CHUNKS),
        lib=lib("io", "models/wing/study"),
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
        lib=lib("io", "measures", "models/wing/study"),
    output:
        "results/wing/maps.nc",
    log:
        "results/logs/wing/maps.log",
    script:
        "../../scripts/wing_maps.py"


rule wing_verification:
    input:
        maps="results/wing/maps.nc",
        lib=WING_LIB + lib("io", "seeds", "encoder", "simulate", "measures", "models/wing/verify"),
    output:
        "results/wing/verification.json",
    params:
        wing=canonical(config["wing"]),
        seed=config["seed"],
    log:
        "results/logs/wing/verification.log",
    benchmark:
        "results/benchmarks/wing/verification.tsv"
    script:
        "../../scripts/wing_verification.py"
