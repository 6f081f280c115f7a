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
# many of its jobs go into one cluster job. A group must not be left and re-entered along a
# path of the DAG, so "figures" holds only the terminal figure rules (nothing reads their
# outputs); the few aggregating jobs between stages are submitted alone.
groups:
  uav_gramians: uav
  uav_deterministic: uav
  noise_study_uav: uav
  wing_chunk: chunks
  placement_case: cases
  placement_layouts: layouts
  placement_evaluate: evaluate
  uav_figure: figures
  wing_figures: figures
  wing_model_figures: figures
  placement_figures: figures
  placement_gap_figure: figures
  estimation_figures: figures
group-components:
  uav: 8
  chunks: 6
  cases: 4
  layouts: 4
  evaluate: 4
  figures: 6
# Per-rule resources from the measured results/benchmarks/ of the default config on one
# core, with margins (memory x2, runtime x3, at least 500 MB and 5 min); regenerate with
# `python scripts/slurm_resources.py` after a run. They are per job, so they hold for a
# larger Monte Carlo as long as the builds per wing chunk and per UAV level stay as in
# config/config.yaml (README: scale-out).
# BEGIN set-resources (scripts/slurm_resources.py)
set-resources:
  estimation_figures:  # measured 5 s, 174 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_truth:  # measured 17 s, 486 MB (largest of 1)
    mem_mb: 1000
    runtime: 5
  estimation_uav:  # measured 13 s, 87 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_wing:  # measured 8 s, 904 MB (largest of 1)
    mem_mb: 1900
    runtime: 5
  noise_study_uav:  # measured 31 s, 270 MB (largest of 2)
    mem_mb: 600
    runtime: 5
  noise_study_uav_summary:  # measured 5 s, 186 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  noise_study_wing:  # measured 19 s, 1749 MB (largest of 1)
    mem_mb: 3500
    runtime: 5
  placement_case:  # measured 7 s, 387 MB (largest of 40)
    mem_mb: 800
    runtime: 5
  placement_certificates:  # measured 1 s, 73 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_evaluate:  # measured 9 s, 780 MB (largest of 20)
    mem_mb: 1600
    runtime: 5
  placement_figures:  # measured 5 s, 196 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_gap_figure:  # measured 5 s, 179 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_layouts:  # measured 2 s, 270 MB (largest of 20)
    mem_mb: 600
    runtime: 5
  placement_node_gramians:  # measured 5 s, 585 MB (largest of 2)
    mem_mb: 1200
    runtime: 5
  placement_qr_basis:  # measured 5 s, 1171 MB (largest of 1)
    mem_mb: 2400
    runtime: 5
  placement_summary:  # measured 1 s, 119 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_aggregate:  # measured 1 s, 80 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_deterministic:  # measured 3 s, 235 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_figure:  # measured 4 s, 174 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_gramians:  # measured 5 s, 246 MB (largest of 5)
    mem_mb: 500
    runtime: 5
  wing_chunk:  # measured 10 s, 582 MB (largest of 11)
    mem_mb: 1200
    runtime: 5
  wing_deterministic:  # measured 3 s, 212 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_figures:  # measured 7 s, 384 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  wing_full_order:  # measured 120 s, 512 MB (largest of 1)
    mem_mb: 1100
    runtime: 7
  wing_maps:  # measured 1 s, 69 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_merge:  # measured 2 s, 492 MB (largest of 4)
    mem_mb: 1000
    runtime: 5
  wing_mesh_convergence:  # measured 4 s, 221 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_mesh_variant:  # measured 68 s, 1141 MB (largest of 5)
    mem_mb: 2300
    runtime: 5
  wing_model:  # measured 18 s, 844 MB (largest of 1)
    mem_mb: 1700
    runtime: 5
  wing_model_figures:  # measured 5 s, 254 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nominal:  # measured 4 s, 207 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_verification:  # measured 7 s, 552 MB (largest of 1)
    mem_mb: 1200
    runtime: 5
# END set-resources
