# Snakemake workflow profile for a SLURM cluster (snakemake-executor-plugin-slurm, see
# requirements-slurm.txt):  snakemake --workflow-profile profiles/slurm
# Resources are measured from results/benchmarks/ (max_rss, s) on the default config and
# given with a margin (memory x2, runtime x3, at least 5 min). They are per job, so they
# hold for a larger Monte Carlo as long as the builds per wing chunk (builds / chunks) and
# the builds per UAV level stay as in config/config.yaml; see README "Scale-out".
executor: slurm
jobs: 200
latency-wait: 60
retries: 1
rerun-incomplete: true
default-resources:
  mem_mb: 1000
  runtime: 5
  cpus_per_task: 1
set-resources:
  uav_gramians:        # measured 1.4 s, 91 MB (100 builds, t1 = 150 s)
    mem_mb: 500
    runtime: 5
  wing_model:          # measured 12.8 s, 359 MB
    mem_mb: 1000
    runtime: 5
  wing_chunk:          # measured 8.3 s, 312 MB (10 builds)
    mem_mb: 1000
    runtime: 5
  wing_deterministic:  # measured 6.2 s, 184 MB
    mem_mb: 500
    runtime: 5
  wing_merge:          # holds all chunks: K = 40 is 69 MB of float32 stimuli (~2 MB per build)
    mem_mb: 1000
    runtime: 5
  wing_verification:   # measured 134 s, 452 MB
    mem_mb: 1500
    runtime: 10
