# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm):
#
#   pip install snakemake snakemake-executor-plugin-slurm
#   cargo build --release --example scene        # on the login node, once
#   snakemake --profile workflow/profiles/slurm  # from the repository root
#
# Every member is one single-core Slurm job (rule `run`; its minutes from the
# ensemble's `runtime` in workflow/config.yaml); building, templating and
# aggregating run on the login node (the Snakefile's localrules). The
# repository must be on a file system the compute nodes share. Set
# slurm_partition and slurm_account to your cluster's. keep-going: a member
# that fails (its log, RUNS/logs/, says why) does not stop the others.
# Run here on a one-node Slurm only (workflow/tests/test_workflow_slurm.py,
# with snakemake-executor-plugin-slurm 2.8.0, the partition `one_node` and
# `--slurm-status-command squeue`), never on a real multi-node cluster.
executor: slurm
jobs: 200
latency-wait: 60
rerun-incomplete: true
retries: 1
keep-going: true
default-resources:
  slurm_partition: "compute"
  slurm_account: "your_account"
  cpus_per_task: 1
  mem_mb: 1000
  runtime: 60
