# Optimal sensor placement on the wing (paper Sec. 5 and 6.2): one job per (r, w_nu).
# What a case depends on besides its wildcards is PLACEMENT_JOB (common.smk).


rule placement_node_gramians:
    """The Gramians of a sensor at every node of one ensemble (the discrete form's
    candidates), computed once for the cases and the evaluation."""
    input:
        ensemble="results/wing/{ensemble}.nc",
        lib=lib("placement_node_gramians.py"),
    output:
        "results/placement/nodes/{ensemble}.nc",
    log:
        "results/logs/placement/nodes_{ensemble}.log",
    benchmark:
        "results/benchmarks/placement_node_gramians/{ensemble}.tsv"
    wildcard_constraints:
        ensemble="ensemble|ensemble_test",
    params:
        sensors=SENSORS,
    script:
        "../../scripts/placement_node_gramians.py"


rule placement_case:
    """Optimise the r-sensor cases of every w_nu on the training builds, one job per r.

    The cases of one r share a process: its start (imports, numba's first call, about 2 s)
    costs more than a small case. Each case keeps its own seeds, so adding a weight reruns
    each r's job with the same results for the weights it had.
    """
    input:
        ensemble="results/wing/ensemble.nc",
        nodes="results/placement/nodes/ensemble.nc",
        lib=lib("placement_case.py"),
    output:
        placement_cases(r=["{r}"], stage="train"),
    log:
        "results/logs/placement/r{r}.log",
    benchmark:
        "results/benchmarks/placement_case/r{r}.tsv"
    priority: layout_case_priority
    params:
        placement=PLACEMENT_JOB,
        seed=config["seed"],
    script:
        "../../scripts/placement_case.py"


rule placement_summary:
    input:
        cases=placement_cases(),
        maps="results/wing/maps.nc",
        lib=lib("placement_summary.py"),
    output:
        summary=report(
            "results/placement/summary.csv",
            caption="../report/placement_summary.rst",
            category="Placement",
        ),
        claims="results/placement/claims.json",
    log:
        "results/logs/placement/summary.log",
    benchmark:
        "results/benchmarks/placement_summary/summary.tsv"
    params:
        layout_r=config["placement"]["layout_r"],
    script:
        "../../scripts/placement_summary.py"


rule placement_qr_basis:
    """PySensors' SVD basis of the training ensemble's perturbation signals and its GQR
    pivots, computed once for the GQR layouts of every r."""
    input:
        ensemble="results/wing/ensemble.nc",
        lib=lib("placement_qr_basis.py"),
    output:
        "results/placement/qr_basis.nc",
    log:
        "results/logs/placement/qr_basis.log",
    benchmark:
        "results/benchmarks/placement_qr_basis/qr_basis.tsv"
    params:
        sensors=SENSORS,
        qr_modes=config["placement"]["baselines"]["qr_modes"],
    script:
        "../../scripts/placement_qr_basis.py"


rule placement_layouts:
    """Complete the r-sensor cases with PySensors' GQR layout, which does not depend on w_nu
    (computed once per r, on the training builds)."""
    input:
        cases=lambda wc: placement_cases(r=[int(wc.r)], stage="train"),
        ensemble="results/wing/ensemble.nc",
        basis="results/placement/qr_basis.nc",
        lib=lib("placement_layouts.py"),
    output:
        expand(
            "results/placement/layouts/r{{r}}_w{w}.json",
            w=[qlabel(w) for w in config["placement"]["w_nu"]],
        ),
    log:
        "results/logs/placement/layouts_r{r}.log",
    benchmark:
        "results/benchmarks/placement_layouts/layouts_r{r}.tsv"
    params:
        sensors=SENSORS,
        qr_modes=config["placement"]["baselines"]["qr_modes"],
    script:
        "../../scripts/placement_layouts.py"


rule placement_evaluate:
    """Score the layouts of the r-sensor cases on the held-out builds and certify them.

    The only reader of the test ensemble (with the estimation stage, which reads nothing
    of it but its noise-free sensitivity).
    """
    input:
        cases=lambda wc: placement_cases(r=[int(wc.r)], stage="layouts"),
        ensemble="results/wing/ensemble.nc",
        ensemble_test="results/wing/ensemble_test.nc",
        nodes="results/placement/nodes/ensemble.nc",
        nodes_test="results/placement/nodes/ensemble_test.nc",
        lib=lib("placement_evaluate.py"),
    output:
        cases=expand(
            "results/placement/r{{r}}_w{w}.json",
            w=[qlabel(w) for w in config["placement"]["w_nu"]],
        ),
        certificates="results/placement/certificates/r{r}.csv",
    log:
        "results/logs/placement/evaluate_r{r}.log",
    benchmark:
        "results/benchmarks/placement_evaluate/evaluate_r{r}.tsv"
    params:
        sensors=SENSORS,
    script:
        "../../scripts/placement_evaluate.py"


rule placement_certificates:
    input:
        parts=expand(
            "results/placement/certificates/r{r}.csv", r=config["placement"]["sensors"]
        ),
    output:
        report(
            "results/placement/certificates.csv",
            caption="../report/placement_certificates.rst",
            category="Placement",
        ),
    log:
        "results/logs/placement/certificates.log",
    benchmark:
        "results/benchmarks/placement_certificates/certificates.tsv"
    script:
        "../../scripts/placement_certificates.py"
