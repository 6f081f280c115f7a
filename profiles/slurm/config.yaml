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
# No job groups. A group asks SLURM for the summed CPUs and memory of the jobs it may run in
# parallel (8 UAV levels: 8 CPUs), and a group larger than every node stays PENDING for ever
# without a message; without groups every job asks only for its own resources below, so
# each fits any node of at least 2 CPUs and 4 GB (the largest entry: noise_study_wing's
# 3.5 GB). On a cluster with larger nodes, groups can be added back with `groups:` and
# `group-components:` so that a group's jobs sum to at most one node.
#
# Job status: squeue, which works on clusters without an accounting database (sacct, the
# plugin's default wherever the sacct command exists, fails there and the run hangs). squeue
# forgets a finished job after the cluster's MinJobAge (default 300 s), so keep that above
# the status interval. The first check 2 s after a submission, not the plugin's 40: the
# workflow's jobs take seconds (scripts/slurm_smoke.sh measures a run).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 2
# Per-rule resources from the measured results/benchmarks/ of the default config on one
# core, with margins (memory x2, runtime x3, at least 500 MB and 5 min); regenerate with
# `python scripts/slurm_resources.py` after a run. They are per job, so they hold for a
# larger Monte Carlo as long as the builds per wing chunk and per UAV level stay as in
# config/config.yaml (README: scale-out).
# BEGIN set-resources (scripts/slurm_resources.py)
set-resources:
  estimation_figures:  # measured 3 s, 136 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_truth:  # measured 14 s, 750 MB (largest of 1)
    mem_mb: 1500
    runtime: 5
  estimation_uav:  # measured 12 s, 77 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_runs:  # measured 67 s, 479 MB (largest of 1)
    mem_mb: 958
    runtime: 5
  estimation_designs:  # measured 48 s, 1573 MB (largest of 2)
    mem_mb: 3146
    runtime: 5
  estimation_judge:  # measured 132 s, 499 MB (largest of 2)
    mem_mb: 998
    runtime: 7
  estimation_placement:  # measured 24 s, 545 MB (largest of 1)
    mem_mb: 1090
    runtime: 5
  estimation_wing:  # measured 7 s, 904 MB (largest of 1)
    mem_mb: 1900
    runtime: 5
  noise_study_uav:  # measured 22 s, 281 MB (largest of 2)
    mem_mb: 600
    runtime: 5
  noise_study_uav_summary:  # measured 4 s, 152 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  noise_study_wing:  # measured 14 s, 1712 MB (largest of 1)
    mem_mb: 3500
    runtime: 5
  placement_case:  # measured 9 s, 371 MB (largest of 20)
    mem_mb: 800
    runtime: 5
  placement_certificates:  # measured 1 s, 76 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_evaluate:  # measured 6 s, 616 MB (largest of 20)
    mem_mb: 1300
    runtime: 5
  placement_figures:  # measured 4 s, 163 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_gap_figure:  # measured 3 s, 135 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_layouts:  # measured 0.4 s, memory not sampled (jobs under a second; 20)
    mem_mb: 500
    runtime: 5
  placement_node_gramians:  # measured 4 s, 555 MB (largest of 2)
    mem_mb: 1200
    runtime: 5
  placement_qr_basis:  # measured 5 s, 1452 MB (largest of 1)
    mem_mb: 3000
    runtime: 5
  placement_summary:  # measured 1 s, 87 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_aggregate:  # measured 1 s, 82 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_deterministic:  # measured 3 s, 235 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_figure:  # measured 2 s, 130 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_gramians:  # measured 4 s, 238 MB (largest of 5)
    mem_mb: 500
    runtime: 5
  wing_chunk:  # measured 8 s, 636 MB (largest of 11)
    mem_mb: 1300
    runtime: 5
  wing_deterministic:  # measured 3 s, 212 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_figures:  # measured 7 s, 383 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  wing_full_order:  # measured 107 s, 514 MB (largest of 1)
    mem_mb: 1100
    runtime: 6
  wing_maps:  # measured 1 s, 79 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_merge:  # measured 1 s, 493 MB (largest of 4)
    mem_mb: 1000
    runtime: 5
  wing_mesh_convergence:  # measured 4 s, 220 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_mesh_variant:  # measured 50 s, 862 MB (largest of 5)
    mem_mb: 1800
    runtime: 5
  wing_nonlinearity:  # not yet measured: estimate
    mem_mb: 1000
    runtime: 5
  wing_stiffness:  # not yet measured: estimate
    mem_mb: 3000
    runtime: 10
  wing_model:  # measured 10 s, 840 MB (largest of 1)
    mem_mb: 1700
    runtime: 5
  wing_model_figures:  # measured 5 s, 253 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nominal:  # measured 4 s, 207 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_verification:  # measured 5 s, 552 MB (largest of 1)
    mem_mb: 1200
    runtime: 5
# END set-resources
