# Stochastic empirical observability Gramians and Gramian-based sensor placement.
# Reproduce every result:  snakemake -j2      (tiny test variant: --configfile config/quick.yaml)
# `snakemake --lint` asks for a conda environment or container per rule: every rule runs in
# the one pip environment of environment.txt (its scripts import this checkout's library), and
# the project's machines have neither conda nor a container engine (see .ci/snakemake_lint.py).


import os

from snakemake.utils import min_version

min_version("9.0")


report: "workflow/report/workflow.rst"


# the checkout's default config, found from any working directory (--directory)
configfile: os.path.join(str(workflow.current_basedir), "config", "config.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/uav.smk"
include: "workflow/rules/wing.smk"
include: "workflow/rules/placement.smk"
include: "workflow/rules/noise_study.smk"
include: "workflow/rules/estimation.smk"
include: "workflow/rules/literature.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/docs.smk"


# Rules that run no model, only read results into merged files, figures, tables and pages
# (each measured at most 10 s and 600 MB in the default run: profiles/slurm/config.yaml).
# On a cluster they run on the submit host, from the Snakemake process, instead of as SLURM
# jobs: a SLURM job starts Snakemake twice (the job and its step), about 3 s, and waits for
# a status check, which is most of such a job's time. Locally (-j2) this changes nothing.
localrules:
    uav_aggregate,
    uav_figure,
    wing_merge,
    wing_model_figures,
    wing_figures,
    wing_mesh_convergence,
    wing_maps,
    wing_pod_convergence,
    placement_layouts,
    placement_summary,
    placement_certificates,
    placement_figures,
    placement_gap_figure,
    noise_study_uav_summary,
    estimation_figures,
    literature_weber,
    literature_figure,
    docs_results,


rule all:
    default_target: True
    input:
        uav_outputs(),
        wing_outputs(),
        placement_outputs(),
        noise_study_outputs(),
        estimation_outputs(),
        literature_outputs(),
        figure_outputs(),
        docs_outputs(),
