# Figures (redrawn by stochgram.plots from the tables and NetCDF files).


rule uav_figure:
    input:
        measures="results/uav/measures.csv",
        lib=lib("uav_figure.py"),
    output:
        pdf="results/figures/uav_measures.pdf",
        png=report(
            "results/figures/uav_measures.png",
            caption="../report/uav_measures.rst",
            category="UAV",
        ),
    log:
        "results/logs/figures/uav_measures.log",
    benchmark:
        "results/benchmarks/uav_figure/uav_measures.tsv"
    script:
        "../../scripts/uav_figure.py"


rule wing_figures:
    input:
        maps="results/wing/maps.nc",
        ensemble="results/wing/ensemble.nc",
        lib=lib("wing_figures.py"),
    output:
        maps_pdf="results/figures/wing_maps.pdf",
        maps_png=report(
            "results/figures/wing_maps.png",
            caption="../report/wing_maps.rst",
            category="Wing",
        ),
        conv_pdf="results/figures/wing_convergence.pdf",
        conv_png=report(
            "results/figures/wing_convergence.png",
            caption="../report/wing_convergence.rst",
            category="Wing",
        ),
    log:
        "results/logs/figures/wing.log",
    benchmark:
        "results/benchmarks/wing_figures/wing.tsv"
    script:
        "../../scripts/wing_figures.py"


rule wing_model_figures:
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("wing_model_figures.py"),
    output:
        model_pdf="results/figures/wing_model.pdf",
        model_png=report(
            "results/figures/wing_model.png",
            caption="../report/wing_model.rst",
            category="Wing",
        ),
        encoder_pdf="results/figures/encoder.pdf",
        encoder_png=report(
            "results/figures/encoder.png",
            caption="../report/encoder.rst",
            category="Wing",
        ),
    log:
        "results/logs/figures/wing_model.log",
    benchmark:
        "results/benchmarks/wing_model_figures/wing_model.tsv"
    params:
        wing=canonical({k: config["wing"][k] for k in ("simulation", "encoder")}),
    script:
        "../../scripts/wing_model_figures.py"


rule placement_figures:
    input:
        summary="results/placement/summary.csv",
        maps="results/wing/maps.nc",
        layouts=placement_cases(r=[config["placement"]["layout_r"]]),
        lib=lib("placement_figures.py"),
    output:
        cost_pdf="results/figures/placement_cost.pdf",
        cost_png=report(
            "results/figures/placement_cost.png",
            caption="../report/placement_cost.rst",
            category="Placement",
        ),
        layout_pdf=f"results/figures/placement_r{config['placement']['layout_r']}.pdf",
        layout_png=report(
            f"results/figures/placement_r{config['placement']['layout_r']}.png",
            caption="../report/placement_layouts.rst",
            category="Placement",
        ),
    log:
        "results/logs/figures/placement.log",
    benchmark:
        "results/benchmarks/placement_figures/placement.tsv"
    script:
        "../../scripts/placement_figures.py"


rule placement_gap_figure:
    input:
        certificates="results/placement/certificates.csv",
        lib=lib("placement_gap_figure.py"),
    output:
        pdf="results/figures/placement_gap.pdf",
        png=report(
            "results/figures/placement_gap.png",
            caption="../report/placement_gap.rst",
            category="Placement",
        ),
    log:
        "results/logs/figures/placement_gap.log",
    benchmark:
        "results/benchmarks/placement_gap_figure/placement_gap.tsv"
    script:
        "../../scripts/placement_gap_figure.py"


rule estimation_figures:
    input:
        wing="results/estimation/wing.csv",
        uav="results/estimation/uav.csv",
        lib=lib("estimation_figures.py"),
    output:
        wing_pdf="results/figures/estimation_wing.pdf",
        wing_png=report(
            "results/figures/estimation_wing.png",
            caption="../report/estimation_wing.rst",
            category="Estimation",
        ),
        uav_pdf="results/figures/estimation_uav.pdf",
        uav_png=report(
            "results/figures/estimation_uav.png",
            caption="../report/estimation_uav.rst",
            category="Estimation",
        ),
    log:
        "results/logs/figures/estimation.log",
    benchmark:
        "results/benchmarks/estimation_figures/estimation.tsv"
    script:
        "../../scripts/estimation_figures.py"
