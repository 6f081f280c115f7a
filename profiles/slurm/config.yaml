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
  docs_results:  # measured 1 s, 76 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_designs:  # measured 83 s, 1794 MB (largest of 2)
    mem_mb: 3600
    runtime: 5
  estimation_figures:  # measured 7 s, 139 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_judge:  # measured 295 s, 830 MB (largest of 2)
    mem_mb: 1700
    runtime: 15
  estimation_placement:  # measured 36 s, 546 MB (largest of 1)
    mem_mb: 1100
    runtime: 5
  estimation_runs:  # measured 604 s, 1050 MB (largest of 1)
    mem_mb: 2200
    runtime: 31
  estimation_truth:  # measured 68 s, 354 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  estimation_uav:  # measured 14 s, 78 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_wing:  # measured 53 s, 1119 MB (largest of 1)
    mem_mb: 2300
    runtime: 5
  literature_figure:  # measured 4 s, 139 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  literature_mohren2018:  # measured 76 s, 1065 MB (largest of 1)
    mem_mb: 2200
    runtime: 5
  literature_trials:  # measured 138 s, 715 MB (largest of 1)
    mem_mb: 1500
    runtime: 7
  literature_veins:  # measured 32 s, 818 MB (largest of 1)
    mem_mb: 1700
    runtime: 5
  literature_weber:  # measured 1 s, 55 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  literature_weber_profile:  # measured 294 s, 1183 MB (largest of 2)
    mem_mb: 2400
    runtime: 15
  noise_study_uav:  # measured 26 s, 274 MB (largest of 2)
    mem_mb: 600
    runtime: 5
  noise_study_uav_summary:  # measured 6 s, 152 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  noise_study_wing:  # measured 29 s, 1554 MB (largest of 1)
    mem_mb: 3200
    runtime: 5
  placement_case:  # measured 23 s, 369 MB (largest of 20)
    mem_mb: 800
    runtime: 5
  placement_certificates:  # measured 1 s, 76 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_evaluate:  # measured 12 s, 766 MB (largest of 20)
    mem_mb: 1600
    runtime: 5
  placement_figures:  # measured 6 s, 163 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_gap_figure:  # measured 4 s, 136 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_layouts:  # measured 1 s, 76 MB (largest of 20)
    mem_mb: 500
    runtime: 5
  placement_node_gramians:  # measured 6 s, 544 MB (largest of 2)
    mem_mb: 1100
    runtime: 5
  placement_qr_basis:  # measured 18 s, 1271 MB (largest of 1)
    mem_mb: 2600
    runtime: 5
  placement_summary:  # measured 1 s, 90 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_aggregate:  # measured 1 s, 73 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_deterministic:  # measured 3 s, 230 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_figure:  # measured 3 s, 131 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_gramians:  # measured 5 s, 238 MB (largest of 5)
    mem_mb: 500
    runtime: 5
  wing_chunk:  # measured 58 s, 268 MB (largest of 11)
    mem_mb: 600
    runtime: 5
  wing_deterministic:  # measured 7 s, 259 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_figures:  # measured 11 s, 383 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  wing_full_order:  # measured 108 s, 649 MB (largest of 1)
    mem_mb: 1300
    runtime: 6
  wing_maps:  # measured 4 s, 252 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_merge:  # measured 4 s, 684 MB (largest of 4)
    mem_mb: 1400
    runtime: 5
  wing_mesh_convergence:  # measured 7 s, 222 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_mesh_variant:  # measured 178 s, 5371 MB (largest of 5)
    mem_mb: 8000
    runtime: 9
  wing_model:  # measured 71 s, 920 MB (largest of 1)
    mem_mb: 1900
    runtime: 5
  wing_model_figures:  # measured 18 s, 288 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nominal:  # measured 32 s, 237 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_nonlinearity:  # measured 124 s, 276 MB (largest of 1)
    mem_mb: 600
    runtime: 7
  wing_pod_convergence:  # measured 5 s, 217 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_pod_variant:  # measured 184 s, 2611 MB (largest of 3)
    mem_mb: 5300
    runtime: 10
  wing_stiffness:  # measured 108 s, 960 MB (largest of 1)
    mem_mb: 2000
    runtime: 6
  wing_verification:  # measured 9 s, 554 MB (largest of 1)
    mem_mb: 1200
    runtime: 5
# END set-resources
