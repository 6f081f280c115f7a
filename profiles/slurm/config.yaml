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
# each fits any node of at least 2 CPUs and 8 GB (requests capped at 8 GB where 1.25x the
# measured peak fits: the refined meshes' second-order builds in wing_mesh_variant peak at
# 4 GB). On a cluster with larger nodes, groups can be added back with `groups:` and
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
# core, with margins (memory x2 up to the node's 8 GB, runtime x3, at least 500 MB and 5 min); regenerate with
# `python scripts/slurm_resources.py` after a run. They are per job, so they hold for a
# larger Monte Carlo as long as the builds per wing chunk and per UAV level stay as in
# config/config.yaml (docs/running.md: scale-out).
# BEGIN set-resources (scripts/slurm_resources.py)
set-resources:
  docs_results:  # measured 1 s, 77 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_designs:  # measured 85 s, 1849 MB (largest of 2)
    mem_mb: 3700
    runtime: 5
  estimation_figures:  # measured 3 s, 139 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_judge:  # measured 125 s, 812 MB (largest of 2)
    mem_mb: 1700
    runtime: 7
  estimation_placement:  # measured 34 s, 546 MB (largest of 1)
    mem_mb: 1100
    runtime: 5
  estimation_runs:  # measured 271 s, 893 MB (largest of 1)
    mem_mb: 1800
    runtime: 14
  estimation_truth:  # measured 60 s, 355 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  estimation_uav:  # measured 9 s, 78 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_wing:  # measured 64 s, 1123 MB (largest of 1)
    mem_mb: 2300
    runtime: 5
  literature_figure:  # measured 4 s, 139 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  literature_mohren2018:  # measured 64 s, 1083 MB (largest of 1)
    mem_mb: 2200
    runtime: 5
  literature_trials:  # measured 72 s, 373 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  literature_veins:  # measured 30 s, 723 MB (largest of 1)
    mem_mb: 1500
    runtime: 5
  literature_weber:  # measured 0.4 s, memory not sampled (jobs under a second; 1)
    mem_mb: 500
    runtime: 5
  literature_weber_profile:  # measured 112 s, 908 MB (largest of 2)
    mem_mb: 1900
    runtime: 6
  noise_study_uav:  # measured 19 s, 274 MB (largest of 2)
    mem_mb: 600
    runtime: 5
  noise_study_uav_summary:  # measured 4 s, 152 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  noise_study_wing:  # measured 35 s, 1324 MB (largest of 1)
    mem_mb: 2700
    runtime: 5
  placement_case:  # measured 19 s, 369 MB (largest of 20)
    mem_mb: 800
    runtime: 5
  placement_certificates:  # measured 1 s, 73 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_evaluate:  # measured 8 s, 771 MB (largest of 20)
    mem_mb: 1600
    runtime: 5
  placement_figures:  # measured 5 s, 163 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_gap_figure:  # measured 4 s, 136 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_layouts:  # measured 0.4 s, memory not sampled (jobs under a second; 20)
    mem_mb: 500
    runtime: 5
  placement_node_gramians:  # measured 4 s, 544 MB (largest of 2)
    mem_mb: 1100
    runtime: 5
  placement_qr_basis:  # measured 10 s, 1254 MB (largest of 1)
    mem_mb: 2600
    runtime: 5
  placement_summary:  # measured 1 s, 104 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_aggregate:  # measured 1 s, 99 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_deterministic:  # measured 3 s, 230 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_figure:  # measured 2 s, 130 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_gramians:  # measured 5 s, 238 MB (largest of 5)
    mem_mb: 500
    runtime: 5
  wing_chunk:  # measured 36 s, 268 MB (largest of 11)
    mem_mb: 600
    runtime: 5
  wing_deterministic:  # measured 8 s, 260 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_figures:  # measured 10 s, 382 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  wing_full_order:  # measured 117 s, 642 MB (largest of 1)
    mem_mb: 1300
    runtime: 6
  wing_maps:  # measured 4 s, 252 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_merge:  # measured 2 s, 585 MB (largest of 4)
    mem_mb: 1200
    runtime: 5
  wing_mesh_convergence:  # measured 6 s, 222 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_mesh_variant:  # measured 153 s, 5552 MB (largest of 5)
    mem_mb: 8000
    runtime: 8
  wing_model:  # measured 36 s, 908 MB (largest of 1)
    mem_mb: 1900
    runtime: 5
  wing_model_figures:  # measured 5 s, 288 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nominal:  # measured 10 s, 253 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nonlinearity:  # measured 112 s, 275 MB (largest of 1)
    mem_mb: 600
    runtime: 6
  wing_pod_convergence:  # measured 3 s, 217 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_pod_variant:  # measured 87 s, 2474 MB (largest of 3)
    mem_mb: 5000
    runtime: 5
  wing_profile_model:  # measured 51 s, 2108 MB (largest of 1)
    mem_mb: 4300
    runtime: 5
  wing_profile_nominal:  # measured 8 s, 263 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_stiffness:  # measured 22 s, 608 MB (largest of 1)
    mem_mb: 1300
    runtime: 5
  wing_verification:  # measured 7 s, 554 MB (largest of 1)
    mem_mb: 1200
    runtime: 5
# END set-resources
