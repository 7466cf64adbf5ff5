# The replication report (results/report.{json,md,html}); built by replicate.report.
