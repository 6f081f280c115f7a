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
# each fits any node of at least 2 CPUs and 4 GB (requests capped at 4 GB where 1.25x the
# measured peak fits: wing_mesh_variant). On a cluster with larger nodes, groups can be added back with `groups:` and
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
# core, with margins (memory x2 up to the node's 4 GB, runtime x3, at least 500 MB and 5 min); regenerate with
# `python scripts/slurm_resources.py` after a run. They are per job, so they hold for a
# larger Monte Carlo as long as the builds per wing chunk and per UAV level stay as in
# config/config.yaml (README: scale-out).
# BEGIN set-resources (scripts/slurm_resources.py)
set-resources:
  estimation_designs:  # measured 179 s, 1856 MB (largest of 2)
    mem_mb: 3800
    runtime: 9
  estimation_figures:  # measured 5 s, 140 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_judge:  # measured 203 s, 826 MB (largest of 2)
    mem_mb: 1700
    runtime: 11
  estimation_placement:  # measured 44 s, 546 MB (largest of 1)
    mem_mb: 1100
    runtime: 5
  estimation_runs:  # measured 171 s, 1001 MB (largest of 1)
    mem_mb: 2100
    runtime: 9
  estimation_truth:  # measured 41 s, 346 MB (largest of 1)
    mem_mb: 700
    runtime: 5
  estimation_uav:  # measured 16 s, 78 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  estimation_wing:  # measured 77 s, 1161 MB (largest of 1)
    mem_mb: 2400
    runtime: 5
  noise_study_uav:  # measured 68 s, 271 MB (largest of 2)
    mem_mb: 600
    runtime: 5
  noise_study_uav_summary:  # measured 7 s, 153 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  noise_study_wing:  # measured 41 s, 826 MB (largest of 1)
    mem_mb: 1700
    runtime: 5
  placement_case:  # measured 41 s, 369 MB (largest of 20)
    mem_mb: 800
    runtime: 5
  placement_certificates:  # measured 1 s, 77 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_evaluate:  # measured 12 s, 767 MB (largest of 20)
    mem_mb: 1600
    runtime: 5
  placement_figures:  # measured 5 s, 169 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_gap_figure:  # measured 4 s, 135 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  placement_layouts:  # measured 1 s, 76 MB (largest of 20)
    mem_mb: 500
    runtime: 5
  placement_node_gramians:  # measured 4 s, 541 MB (largest of 2)
    mem_mb: 1100
    runtime: 5
  placement_qr_basis:  # measured 16 s, 1323 MB (largest of 1)
    mem_mb: 2700
    runtime: 5
  placement_summary:  # measured 1 s, 104 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_aggregate:  # measured 1 s, 73 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_deterministic:  # measured 5 s, 230 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_figure:  # measured 4 s, 131 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  uav_gramians:  # measured 13 s, 238 MB (largest of 5)
    mem_mb: 500
    runtime: 5
  wing_chunk:  # measured 30 s, 740 MB (largest of 11)
    mem_mb: 1500
    runtime: 5
  wing_deterministic:  # measured 6 s, 244 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_figures:  # measured 10 s, 383 MB (largest of 1)
    mem_mb: 800
    runtime: 5
  wing_full_order:  # measured 161 s, 612 MB (largest of 1)
    mem_mb: 1300
    runtime: 9
  wing_maps:  # measured 3 s, 251 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_merge:  # measured 3 s, 726 MB (largest of 4)
    mem_mb: 1500
    runtime: 5
  wing_mesh_convergence:  # measured 8 s, 222 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_mesh_variant:  # measured 177 s, 2572 MB (largest of 5)
    mem_mb: 4000
    runtime: 9
  wing_model:  # measured 26 s, 706 MB (largest of 1)
    mem_mb: 1500
    runtime: 5
  wing_model_figures:  # measured 8 s, 281 MB (largest of 1)
    mem_mb: 600
    runtime: 5
  wing_nominal:  # measured 6 s, 243 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_nonlinearity:  # measured 43 s, 178 MB (largest of 1)
    mem_mb: 500
    runtime: 5
  wing_stiffness:  # measured 76 s, 752 MB (largest of 1)
    mem_mb: 1600
    runtime: 5
  wing_verification:  # measured 8 s, 552 MB (largest of 1)
    mem_mb: 1200
    runtime: 5
# END set-resources
