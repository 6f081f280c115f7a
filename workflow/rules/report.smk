# Figures (redrawn by stochgram.plots from the tables and NetCDF files).


rule uav_figure:
    input:
        measures="results/uav/measures.csv",
        lib=lib("plots"),
    output:
        pdf="results/figures/uav_measures.pdf",
        png=report(
            "results/figures/uav_measures.png",
            caption="../report/uav_measures.rst",
            category="UAV",
        ),
    log:
        "results/logs/figures/uav_measures.log",
    script:
        "../../scripts/uav_figure.py"
