# Local runs: snakemake --profile workflow/profiles/default
# (2 cores, the size of the project's machines; every rule is one process on one core).
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
latency-wait: 5
default-resources:
  mem_mb: 1000
  runtime: 10
