# Targets from the package registry (src/replicate/registry.py), input lists, and the
# DAG-build-time validation of config and parameters (bad input stops here, before any job).
import json
import os
import sys
from pathlib import Path

# the package runs from src/ (jobs get PYTHONPATH=src in their shell command)
sys.path.insert(0, str(Path(workflow.basedir) / "src"))

from replicate import registry  # noqa: E402
from replicate.params import ParameterError  # noqa: E402
from replicate.validate import validate_workflow  # noqa: E402

PY = sys.executable

try:
    # every config file (workflow/config.yaml and --configfile overlays), the merged config,
    # and every enabled paper's parameters: one line naming file, key and problem
    validate_workflow(config, workflow.configfiles, os.path.relpath(workflow.basedir),
                      overrides=workflow.config_settings.config)
except ParameterError as exc:
    sys.stderr.write(f"replicate: error: {exc}\n")
    sys.exit(1)

from replicate.project import WORKSPACE, run_prefix  # noqa: E402

# the run (README "Runs"): without `run`, the workspace (results/, figures/); with
# `--config run=NAME`, everything under runs/NAME/ (its results/, figures/ and report, and
# runs/NAME/run.json at the end). OUT prefixes every output path of every rule, once; each
# job gets its run as `--into INTO` in its shell command (it never re-reads the config; a run
# name, spelled into the command rather than a param: as a param, `snakemake --lint` takes the
# workspace's name `results` for a hard-coded path prefix). data/ and src/ are shared.
RUN = config.get("run")
OUT = run_prefix(RUN)
INTO = RUN or WORKSPACE

EXCLUDE = set(config.get("exclude", []))
ENTRIES = [e for e in registry.entries(config["papers"]) if f"{e.paper}/{e.result}" not in EXCLUDE]
from replicate.dag import check_code, check_inputs, figure_outputs, priorities, report_code, result_code, result_data, result_dir, result_outputs, save_scan_cache  # noqa: E402

PRIORITY = priorities(ENTRIES)


def result_options(e):
    return json.dumps(config.get("options", {}).get(f"{e.paper}/{e.result}", {}), sort_keys=True)


def check_reads(e):
    return check_inputs(e, ENTRIES, out=OUT)


def figure_inputs(paper, fig):
    from replicate.dag import figure_inputs as inputs

    return inputs(paper, fig, ENTRIES, out=OUT)


FIGURES = [(p, f) for p, f in registry.figures(config["papers"])
           if all(f"{p}/{r}" not in EXCLUDE for r in f.results)]


def all_targets():
    targets = [f"{result_dir(e, OUT)}/check.json" for e in ENTRIES]
    targets += [out for p, f in FIGURES for out in figure_outputs(p, f, OUT)]
    targets += report_targets()
    return targets


def report_targets():
    return [f"{OUT}results/report.json", f"{OUT}results/report.md", f"{OUT}results/report.html"] if REPORT else []


REPORT = Path("src/replicate/report/__init__.py").is_file()  # the report package (replicate.report)


# inputs of the replication report (workflow/rules/report.smk): the files its job loads
REPORT_CODE = report_code() + ["workflow/schemas/report.schema.json"]
CHECK_CODE = check_code()


def report_inputs():
    checks = [f"{result_dir(e, OUT)}/check.json" for e in ENTRIES]
    figures = [f"{OUT}figures/{p}/{f.name}.png" for p, f in FIGURES]
    # every paper's declared data files (replicate.registry.Paper.data_files) that exist,
    # e.g. synthesis's solver table (benchmarks/bench_synthesis.py --write)
    data = [str(p) for paper in registry.papers() for name in registry.paper(paper).data_files
            for p in [Path("data") / paper / name] if p.is_file()]
    return {"checks": checks, "figures": figures, "data": data, "code": REPORT_CODE}


def on_success():
    """The Snakefile's ``onsuccess`` hook (not run by a dry run, nor when nothing was to be
    done): the report's failure line (replicate.report.failure_line), and for a named run its
    record runs/NAME/run.json (replicate.runs.record)."""
    if REPORT:
        from replicate.report import announce_failures

        announce_failures(f"{OUT}results/report.json")  # prints nothing without a report (partial target)
    if RUN:
        from replicate.runs import record

        record(RUN, config, "workflow/config.yaml", ".", configfiles=[str(f) for f in workflow.configfiles])
