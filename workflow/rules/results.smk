# One compute rule and one check rule per registry entry (src/replicate/registry.py).
# Compute writes results/<paper>/<result>/{summary.json, *.mcap, systems.json} (under
# runs/NAME/ for a named run: OUT and INTO, common.smk);
# check compares the summary with data/<paper>/published.yaml and never fails the DAG.
for e in ENTRIES:

    rule:
        name:
            f"compute_{e.paper}_{e.result}"
        input:
            code=result_code(e),
            data=result_data(e, OUT),
        output:
            result_outputs(e, OUT),
        log:
            f"{OUT}results/logs/{e.paper}/{e.result}.log",
        priority: PRIORITY[f"{e.paper}/{e.result}"]
        params:
            py=PY,
            paper=e.paper,
            result=e.result,
            options=result_options(e),
        shell:
            "PYTHONPATH=src {params.py} -m replicate compute {params.paper} {params.result}"
            f" --into {INTO} --options {{params.options:q}}"
            " > {log} 2>&1"

    rule:
        name:
            f"check_{e.paper}_{e.result}"
        input:
            summary=f"{result_dir(e, OUT)}/summary.json",
            reads=check_reads(e),
            published=f"data/{e.paper}/published.yaml",
            code=CHECK_CODE,
        output:
            f"{result_dir(e, OUT)}/check.json",
        log:
            f"{OUT}results/logs/{e.paper}/{e.result}.check.log",
        params:
            py=PY,
            paper=e.paper,
            result=e.result,
        shell:
            f"PYTHONPATH=src {{params.py}} -m replicate check {{params.paper}} {{params.result}} --into {INTO}"
            " > {log} 2>&1"
