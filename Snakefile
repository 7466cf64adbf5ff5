# replicate: every result of three papers on passivity-based control of flexible
# manipulators, rebuilt from published parameters. This file is the table of contents.
from snakemake.utils import validate


include: "workflow/rules/preflight.smk"


configfile: "workflow/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/results.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/robustness.smk"


save_scan_cache()  # the import scans of this build, for the next one (replicate.dag.SCAN_CACHE)


onsuccess:
    on_success()  # common.smk: the report's failure line; a named run's runs/NAME/run.json


rule all:
    input:
        all_targets(),
    default_target: True
