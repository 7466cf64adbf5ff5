# The replication report (results/report.{json,md,html}), built by replicate.report from
# the registry, every check, every figure and each paper's published/errata/parameters
# files: it reruns whenever any of them changes. Last target of rule all (common.smk).
REPORT_CODE = ["src/replicate/report.py", "src/replicate/check.py", "workflow/schemas/report.schema.json"]


def report_inputs():
    checks = [f"{result_dir(e)}/check.json" for e in ENTRIES]
    figures = [f"figures/{p}/{f.name}.png" for p, f in FIGURES]
    data = [str(p) for paper in registry.PAPERS for name in ("published.yaml", "errata.yaml", "parameters.yaml")
            for p in [Path("data") / paper / name] if p.is_file()]
    return {"checks": checks, "figures": figures, "data": data, "code": REPORT_CODE}


if REPORT:

    rule replication_report:
        input:
            **report_inputs(),
        output:
            json="results/report.json",
            md="results/report.md",
            html=report(
                "results/report.html",
                caption="../report/report.rst",
                category="Replication report",
                labels={"file": "report.html"},
            ),
        log:
            "results/logs/report.log",
        shell:
            "{PY} -m replicate report --build > {log} 2>&1"
