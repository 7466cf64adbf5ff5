# Cluster runs: snakemake --profile workflow/profiles/slurm
# with snakemake-executor-plugin-slurm (pinned in environment.lock). Every rule becomes one
# Slurm job; see workflow/profiles/README.md (how to run on a cluster, what to set K to).
executor: slurm
jobs: 50                        # jobs queued at once
latency-wait: 30                # shared file systems may show outputs late
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
printshellcmds: true
show-failed-logs: true

# Defaults for every rule. Override on the command line or here for your site:
# --default-resources slurm_partition=<yours> slurm_account=<yours>
default-resources:
  slurm_partition: debug        # the local one-node Slurm's partition (workflow/scripts/local-slurm.sh)
  slurm_account: replicate      # plugin 2.8 always passes -A; without accounting nothing checks it
  runtime: 10                   # [min]
  mem_mb: 1000
  cpus_per_task: 1

# Per-rule resources where a rule needs more. A Monte Carlo shard holds N*C/K samples
# (C controllers); at ~3 ms per sample, 10 min covers 200000 samples per shard.
set-resources:
  robustness_shard:
    runtime: 30
    mem_mb: 1000
  robustness_aggregate:
    runtime: 20
    mem_mb: 4000                # all rows of the sweep in memory: ~1 kB per sample

# Plugin options.
# squeue, not sacct: without an accounting database (the local Slurm, many small
# clusters) sacct fails and a finished job is never seen. squeue forgets a job MinJobAge
# (default 300 s) after it ends; the plugin silently returns to sacct when MinJobAge is
# under 3 x the first status delay below, so keep MinJobAge at its default.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 1
slurm-keep-successful-logs: true  # the Slurm log of each job stays in .snakemake/slurm_logs
