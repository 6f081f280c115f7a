# Snakemake workflow profile for a SLURM cluster (snakemake-executor-plugin-slurm, see
# requirements-slurm.txt):  snakemake --workflow-profile profiles/slurm
#
# Account and partition: set them for your cluster, here or on the command line
# (--default-resources slurm_account=<account> slurm_partition=<partition>); the values
# below are placeholders that a real cluster rejects.
executor: slurm
jobs: 200
latency-wait: 60
retries: 1
rerun-incomplete: true
default-resources:
  slurm_account: "<your-account>"
  slurm_partition: "<your-partition>"
  mem_mb: 1000
  runtime: 5
  cpus_per_task: 1
# Short jobs share a submission: `groups` names each rule's group, `group-components` how
# many of its jobs go into one cluster job.
groups:
  uav_gramians: uav
  uav_deterministic: uav
  noise_study_uav: uav
  wing_chunk: chunks
  placement_case: cases
  placement_evaluate: evaluate
  uav_aggregate: aggregates
  uav_figure: aggregates
  wing_maps: aggregates
  wing_figures: aggregates
  wing_model_figures: aggregates
  placement_summary: aggregates
  placement_figures: aggregates
  placement_certificates: aggregates
  placement_gap_figure: aggregates
  noise_study_uav_summary: aggregates
  estimation_figures: aggregates
group-components:
  uav: 8
  chunks: 6
  cases: 4
  evaluate: 4
  aggregates: 12
# Per-rule resources from the measured results/benchmarks/ of the default config on one
# core, with margins (memory x2, runtime x3, at least 500 MB and 5 min); regenerate with
# `python scripts/slurm_resources.py` after a run. They are per job, so they hold for a
# larger Monte Carlo as long as the builds per wing chunk and per UAV level stay as in
# config/config.yaml (README: scale-out).
# BEGIN set-resources (scripts/slurm_resources.py)
set-resources: {}
# END set-resources
