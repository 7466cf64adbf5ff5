# The robustness Monte Carlo (src/replicate/robustness), sharded: K robustness_shard jobs
# (one per wildcard value, the unit of work a cluster schedules) and one aggregate that
# merges them into results/robustness/montecarlo/{summary.json, samples.mcap} (the run's: OUT) through
# `python -m replicate compute`. The figure and check rules come from the registry
# (figures.smk, results.smk); the registry's single-process compute rule for the same
# outputs is shadowed by the ruleorder below. Shard files are named with K, so changing K
# reruns the shards; the merged result is identical for any K (seed per sample).
# The aggregate is a local rule: merging the shard files and writing the log is seconds of
# I/O (about 40 s at N = 100000), and as a cluster job it would cost a second scheduling
# wave (workflow/profiles/README.md: the status polling of the Slurm plugin).
from replicate.dag import import_closure  # noqa: E402
from replicate.robustness import workflow as robustness_workflow  # noqa: E402

ROBUSTNESS = [e for e in ENTRIES if e.paper == "robustness" and e.result == "montecarlo"]
# small-matrix linear algebra: one BLAS thread per job (two threads per job on a shared
# 2-core machine make scipy.linalg.expm ~100x slower, and the thread count must not
# change a single bit of the result)
BLAS1 = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1"


ROBUSTNESS_SHARDS = robustness_workflow.shard_files(config, out=OUT) if ROBUSTNESS else []
ROBUSTNESS_DATA = robustness_workflow.data_files() if ROBUSTNESS else []
try:
    ROBUSTNESS_RESULTS = robustness_workflow.result_files(config, out=OUT) if ROBUSTNESS else []
except ParameterError as exc:
    sys.stderr.write(f"replicate: error: {exc}\n")
    sys.exit(1)

if ROBUSTNESS:

    rule robustness_shard:
        input:
            # the shard entry point (python -m replicate.robustness) and what it loads
            code=sorted(set(result_code(ROBUSTNESS[0])) | import_closure("replicate.robustness.__main__")),
            data=result_data(ROBUSTNESS[0], OUT) + ROBUSTNESS_DATA,
            designs=ROBUSTNESS_RESULTS,
        output:
            f"{OUT}results/robustness/montecarlo/shards/{{k}}_of_{{K}}.json",
        log:
            f"{OUT}results/logs/robustness/montecarlo_shard_{{k}}_of_{{K}}.log",
        params:
            py=PY,
            blas=BLAS1,
            options=result_options(ROBUSTNESS[0]),
        wildcard_constraints:
            k=r"\d+",
            K=r"\d+",
        shell:
            "PYTHONPATH=src {params.blas} {params.py} -m replicate.robustness shard {wildcards.k} {wildcards.K}"
            f" --out {{output}} --into {INTO} --options {{params.options:q}} > {{log}} 2>&1"

    rule robustness_aggregate:
        input:
            shards=ROBUSTNESS_SHARDS,
            code=result_code(ROBUSTNESS[0]),
        output:
            result_outputs(ROBUSTNESS[0], OUT),
        log:
            f"{OUT}results/logs/robustness/montecarlo.log",
        params:
            py=PY,
            blas=BLAS1,
            options=result_options(ROBUSTNESS[0]),
        shell:
            "PYTHONPATH=src {params.blas} REPLICATE_ROBUSTNESS_SHARDS='{input.shards}'"
            " {params.py} -m replicate compute robustness montecarlo"
            f" --into {INTO} --options {{params.options:q}} > {{log}} 2>&1"

    ruleorder: robustness_aggregate > compute_robustness_montecarlo

    localrules: robustness_aggregate
