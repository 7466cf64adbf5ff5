# The robustness Monte Carlo (src/replicate/robustness), sharded: K robustness_shard jobs
# (one per wildcard value, the unit of work a cluster schedules) and one aggregate that
# merges them into results/robustness/montecarlo/{summary.json, samples.mcap} through
# `python -m replicate compute`. The figure and check rules come from the registry
# (figures.smk, results.smk); the registry's single-process compute rule for the same
# outputs is shadowed by the ruleorder below. Shard files are named with K, so changing K
# reruns the shards; the merged result is identical for any K (seed per sample).
from replicate.robustness import params as robustness_params  # noqa: E402

ROBUSTNESS = [e for e in ENTRIES if e.paper == "robustness" and e.result == "montecarlo"]
# small-matrix linear algebra: one BLAS thread per job (two threads per job on a shared
# 2-core machine make scipy.linalg.expm ~100x slower, and the thread count must not
# change a single bit of the result)
BLAS1 = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1"


def robustness_n_shards():
    opts = config.get("options", {}).get("robustness/montecarlo", {})
    return int(opts.get("n_shards", robustness_params.load("data/robustness").n_shards))


def robustness_data():
    """montecarlo.yaml and the parameter files its controllers' adapters read."""
    import importlib

    sweep = robustness_params.load("data/robustness")
    mods = sorted({c.adapter for c in sweep.controllers})
    files = [f"data/{d}" for m in mods for d in importlib.import_module(f"replicate.robustness.adapters.{m}").DATA]
    return result_data(ROBUSTNESS[0]) + sorted(set(files))


def robustness_shards():
    K = robustness_n_shards()
    return [f"results/robustness/montecarlo/shards/{k}_of_{K}.json" for k in range(K)]


if ROBUSTNESS:

    rule robustness_shard:
        input:
            code=result_code(ROBUSTNESS[0]),
            data=robustness_data(),
        output:
            "results/robustness/montecarlo/shards/{k}_of_{K}.json",
        log:
            "results/logs/robustness/montecarlo_shard_{k}_of_{K}.log",
        params:
            py=PY,
            blas=BLAS1,
            options=result_options(ROBUSTNESS[0]),
        wildcard_constraints:
            k=r"\d+",
            K=r"\d+",
        shell:
            "PYTHONPATH=src {params.blas} {params.py} -m replicate.robustness shard {wildcards.k} {wildcards.K}"
            " --out {output} > {log} 2>&1"

    rule robustness_aggregate:
        input:
            shards=robustness_shards(),
            code=result_code(ROBUSTNESS[0]),
        output:
            result_outputs(ROBUSTNESS[0]),
        log:
            "results/logs/robustness/montecarlo.log",
        params:
            py=PY,
            blas=BLAS1,
            options=result_options(ROBUSTNESS[0]),
        shell:
            "PYTHONPATH=src {params.blas} REPLICATE_ROBUSTNESS_SHARDS='{input.shards}'"
            " {params.py} -m replicate compute robustness montecarlo > {log} 2>&1"

    ruleorder: robustness_aggregate > compute_robustness_montecarlo
