# Used automatically by `snakemake` in this directory (local run, e.g. `snakemake -j2`).
rerun-incomplete: true
rerun-triggers: [mtime, params, input, software-env, code]
show-failed-logs: true
