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
