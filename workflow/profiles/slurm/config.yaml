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

# Per-rule resources where a rule needs more. A Monte Carlo shard evaluates N/K samples of
# every controller: ~1.7 ms per sample of all 15 (batched), so 30 min covers ~10^6 samples.
set-resources:
  robustness_shard:
    runtime: 30
    mem_mb: 1000
  robustness_aggregate:         # a local rule (robustness.smk): on the host running Snakemake
    runtime: 20
    mem_mb: 4000                # every sample's columns in memory: a few hundred bytes each

# Plugin options.
# squeue, not sacct: without an accounting database (the local Slurm, many small
# clusters) sacct fails and a finished job is never seen. squeue forgets a job MinJobAge
# (default 300 s) after it ends; the plugin silently returns to sacct when MinJobAge is
# under 3 x the first status delay below, so keep MinJobAge at its default.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 1
# ^ the first status check 1 s after the previous one; the plugin adds 10 s after every
# check that finds nothing finished, so checks follow a submission at ~0.5, 11.5, 32.5,
# 63.5, 104.5 s: a short job is seen ~11.5 s after submission (README: what a wave costs)
slurm-keep-successful-logs: true  # the Slurm log of each job stays in .snakemake/slurm_logs
