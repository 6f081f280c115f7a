# The documentation's results pages, rendered from the result files (docs/conf.py reads them).


rule docs_results:
    """Markdown pages of the results (tables from the JSON and CSV files) for the docs."""
    input:
        uav="results/uav/cost_table.csv",
        placement="results/placement/summary.csv",
        mohren="results/literature/mohren2018_comparison.csv",
        weber="results/literature/weber.json",
        veins="results/literature/veins.json",
        figures=docs_figures(),
        lib=lib("docs_results.py"),
    output:
        uav="results/docs/uav.md",
        placement="results/docs/placement.md",
        literature="results/docs/literature.md",
    log:
        "results/logs/docs/results.log",
    benchmark:
        "results/benchmarks/docs_results/results.tsv"
    params:
        version=config["made_by"]["version"],
        r=config["placement"]["layout_r"],
    script:
        "../../scripts/docs_results.py"
