# Stochastic empirical observability Gramians and Gramian-based sensor placement.
# Reproduce every result:  snakemake -j2      (tiny test variant: --configfile config/quick.yaml)


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/uav.smk"
include: "workflow/rules/wing.smk"
include: "workflow/rules/placement.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        uav_outputs(),
        wing_outputs(),
        placement_outputs(),
        figure_outputs(),
