# How the Snakemake workflow catalog (https://snakemake.github.io/snakemake-workflow-catalog)
# shows this workflow. The root Snakefile and scripts/ are kept by the project's design; the
# workflow runs in the one pip environment of environment.txt (no conda, no container).
usage:
  mandatory-flags:
    desc: >-
      None beyond the cores: `snakemake -j2` reproduces every result into results/ (the README states the
      run's cost); add `--configfile config/quick.yaml` for the tiny test variant (a few
      minutes). Install first with `pip install -r environment.txt` in a Python >= 3.11 venv.
    flags: ""
  software-stack-deployment:
    conda: false
    singularity: false
    singularity+conda: false
  report: true
