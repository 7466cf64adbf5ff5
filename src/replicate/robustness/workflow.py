"""DAG-build-time helpers of ``workflow/rules/robustness.smk`` (kept here so the rules
file holds rules only): the shard files for K and the data files the sweep reads."""
from __future__ import annotations


from replicate.robustness import params
from replicate.robustness.adapters import adapter

__all__ = ["n_shards", "shard_files", "data_files", "result_files", "sweep"]


def sweep(config: dict, data_dir="data/robustness") -> params.Sweep:
    """The sweep as configured (montecarlo.yaml with the config's options)."""
    return params.with_options(params.load(data_dir),
                               dict(config.get("options", {}).get("robustness/montecarlo", {})))


def result_files(config: dict, data_dir="data/robustness") -> list[str]:
    """``results/...`` files the swept controllers' adapters read (their ``needs``).

    Raises ParameterError when a needed result's paper is not built (not in ``papers``).
    """
    out = set()
    papers = set(config.get("papers", []))
    for c in sweep(config, data_dir).controllers:
        mod = adapter(c.adapter)
        for f in getattr(mod, "needs", lambda s: ())(c.settings_dict):
            paper = f.split("/", 1)[0]
            if paper not in papers:
                raise params.ParameterError(
                    f"robustness controller {c.name} needs results/{f}, but '{paper}' is not in papers: add it, "
                    f"or list the controllers to sweep in options robustness/montecarlo: controllers")
            result = "/".join(f.split("/")[:2])
            if result in set(config.get("exclude", [])):
                raise params.ParameterError(
                    f"robustness controller {c.name} needs results/{f}, but '{result}' is excluded: include it, "
                    f"or list the controllers to sweep in options robustness/montecarlo: controllers")
            out.add(f"results/{f}")
    return sorted(out)


def n_shards(config: dict, data_dir="data/robustness") -> int:
    """K: ``options: {robustness/montecarlo: {n_shards}}`` of the config, else montecarlo.yaml."""
    opts = config.get("options", {}).get("robustness/montecarlo", {})
    return int(opts.get("n_shards", params.load(data_dir).n_shards))


def shard_files(config: dict, data_dir="data/robustness") -> list[str]:
    """``results/robustness/montecarlo/shards/<k>_of_<K>.json`` for k < K."""
    K = n_shards(config, data_dir)
    return [f"results/robustness/montecarlo/shards/{k}_of_{K}.json" for k in range(K)]


def data_files(data_dir="data/robustness") -> list[str]:
    """Files under ``data/`` that the swept controllers' adapters read (their ``DATA``)."""
    sweep = params.load(data_dir)
    mods = sorted({c.adapter for c in sweep.controllers})
    files = {f"data/{d}" for m in mods for d in adapter(m).DATA}
    return sorted(files)
