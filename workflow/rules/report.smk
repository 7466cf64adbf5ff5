# The replication report (results/report.{json,md,html}), built by replicate.report from
# the registry, every check, every figure and each paper's published/errata/parameters
# files: it reruns whenever any of them changes. Last target of rule all (common.smk).
# A run whose report has failed rows names them at its end (onsuccess: the report's first
# line, replicate.report.failure_line); the run still exits 0, report --check is the gate.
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
        params:
            py=PY,
        shell:
            "PYTHONPATH=src {params.py} -m replicate report --build > {log} 2>&1"

    onsuccess:
        from replicate.report import announce_failures

        announce_failures("results/report.json")  # prints nothing without a report (dry run, partial target)
