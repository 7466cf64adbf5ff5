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

EXCLUDE = set(config.get("exclude", []))
ENTRIES = [e for e in registry.entries(config["papers"]) if f"{e.paper}/{e.result}" not in EXCLUDE]
SHARED_CODE = sorted(
    str(p) for d in ("src/replicate/core", "src/replicate/io") for p in Path(d).glob("*.py")
) + ["src/replicate/cli.py", "src/replicate/params.py"]


def result_dir(e):
    return f"results/{e.paper}/{e.result}"


def result_outputs(e):
    out = [f"{result_dir(e)}/summary.json"] + [f"{result_dir(e)}/{name}.mcap" for name in e.logs]
    if e.systems:
        out.append(f"{result_dir(e)}/systems.json")
    return out


def result_code(e):
    pkg = Path("src/replicate") / e.paper
    own = [pkg / f"{e.module_name or e.result}.py", pkg / "params.py", pkg / "model.py"]
    own += [Path("src/replicate") / c for c in e.code]
    return sorted({str(p) for p in own if p.is_file()}) + SHARED_CODE


def result_data(e):
    return [f"data/{e.paper}/{name}" for name in e.data] + [
        f"results/{e.paper}/{name}/summary.json" for name in e.needs
    ]


def result_options(e):
    return json.dumps(config.get("options", {}).get(f"{e.paper}/{e.result}", {}), sort_keys=True)


def figure_inputs(paper, fig):
    by_name = {e.result: e for e in ENTRIES if e.paper == paper}
    files = [f for r in fig.results if r in by_name for f in result_outputs(by_name[r])]
    return files + [f"src/replicate/{paper}/figures/{fig.module}.py", "src/replicate/figures_common.py"]


FIGURES = [(p, f) for p, f in registry.figures(config["papers"])
           if all(f"{p}/{r}" not in EXCLUDE for r in f.results)]


def all_targets():
    targets = [f"{result_dir(e)}/check.json" for e in ENTRIES]
    targets += [f"figures/{p}/{f.name}.{ext}" for p, f in FIGURES for ext in ("png", "pdf")]
    targets += report_targets()
    return targets


def report_targets():
    return ["results/report.json", "results/report.md", "results/report.html"] if REPORT else []


REPORT = Path("src/replicate/report.py").is_file()


# inputs of the replication report (workflow/rules/report.smk)
REPORT_CODE = ["src/replicate/report.py", "src/replicate/check.py", "workflow/schemas/report.schema.json"]


def report_inputs():
    checks = [f"{result_dir(e)}/check.json" for e in ENTRIES]
    figures = [f"figures/{p}/{f.name}.png" for p, f in FIGURES]
    data = [str(p) for paper in registry.PAPERS for name in ("published.yaml", "errata.yaml", "parameters.yaml")
            for p in [Path("data") / paper / name] if p.is_file()]
    return {"checks": checks, "figures": figures, "data": data, "code": REPORT_CODE}
