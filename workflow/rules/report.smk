# The replication report (results/report.{json,md,html}; runs/NAME/results/... for a named
# run), built by replicate.report from the registry, every check, every figure and each
# paper's published/errata/parameters files: it reruns whenever any of them changes. Last
# target of rule all (common.smk). A run whose report has failed rows names them at its end
# (the Snakefile's onsuccess, common.smk's on_success: the report's first line,
# replicate.report.failure_line); the run still exits 0, report --check is the gate.
if REPORT:

    rule replication_report:
        input:
            **report_inputs(),
        output:
            json=f"{OUT}results/report.json",
            md=f"{OUT}results/report.md",
            html=report(
                f"{OUT}results/report.html",
                caption="../report/report.rst",
                category="Replication report",
                labels={"file": "report.html"},
            ),
        log:
            f"{OUT}results/logs/report.log",
        params:
            py=PY,
        shell:
            f"PYTHONPATH=src {{params.py}} -m replicate report --build --into {INTO} > {{log}} 2>&1"
