# One compute rule and one check rule per registry entry (src/replicate/registry.py).
# Compute writes results/<paper>/<result>/{summary.json, *.mcap, systems.json};
# check compares the summary with data/<paper>/published.yaml and never fails the DAG.
for e in ENTRIES:

    rule:
        name:
            f"compute_{e.paper}_{e.result}"
        input:
            code=result_code(e),
            data=result_data(e),
        output:
            result_outputs(e),
        log:
            f"results/logs/{e.paper}/{e.result}.log",
        priority: PRIORITY[f"{e.paper}/{e.result}"]
        params:
            py=PY,
            paper=e.paper,
            result=e.result,
            options=result_options(e),
        shell:
            "PYTHONPATH=src {params.py} -m replicate compute {params.paper} {params.result} --options {params.options:q}"
            " > {log} 2>&1"

    rule:
        name:
            f"check_{e.paper}_{e.result}"
        input:
            summary=f"{result_dir(e)}/summary.json",
            reads=check_reads(e),
            published=f"data/{e.paper}/published.yaml",
            code=CHECK_CODE,
        output:
            f"{result_dir(e)}/check.json",
        log:
            f"results/logs/{e.paper}/{e.result}.check.log",
        params:
            py=PY,
            paper=e.paper,
            result=e.result,
        shell:
            "PYTHONPATH=src {params.py} -m replicate check {params.paper} {params.result} > {log} 2>&1"
