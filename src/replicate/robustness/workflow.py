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


def result_files(config: dict, data_dir="data/robustness", results_dir=None, out: str = "") -> list[str]:
    """``results/...`` files the swept controllers' adapters read (their ``needs``): the
    systems.json of the results that designed them. ``out``: the run's output prefix
    (:func:`replicate.project.run_prefix`; the names returned are ``<out>results/...``);
    ``results_dir``: where they are looked for (default ``<out>results``).

    A needed result this DAG builds (its paper in ``papers``, not excluded) must be declared
    with a systems.json in the registry; one it does not build must exist already (it is then
    an input like a data file: a sweep of designs built elsewhere). Every needed file that
    exists is checked for what the adapter reads (its ``check_systems``), so a stale,
    truncated or hand-edited design stops the build. Each problem is a one-line
    ParameterError naming the file, before any job runs.
    """
    import json
    from pathlib import Path

    from replicate import registry

    results_dir = f"{out}results" if results_dir is None else results_dir
    files = set()
    papers, exclude = set(config.get("papers", [])), set(config.get("exclude", []))
    for c in sweep(config, data_dir).controllers:
        mod = adapter(c.adapter)
        for f in mod.needs(c.settings_dict):
            paper, result = f.split("/")[:2]
            path = Path(results_dir) / f
            built = paper in papers and f"{paper}/{result}" not in exclude
            if built and (not f.endswith("/systems.json") or not registry.entry(paper, result).systems):
                raise params.ParameterError(
                    f"robustness controller {c.name} needs {out}results/{f}, which no result writes (registry entry "
                    f"{paper}/{result} declares no systems.json)")
            if not built and not path.is_file():
                why = f"'{paper}' is not in papers" if paper not in papers else f"'{paper}/{result}' is excluded"
                raise params.ParameterError(
                    f"robustness controller {c.name} needs {out}results/{f}, but {why} and the file does not exist: "
                    f"build it, or list the controllers to sweep in options robustness/montecarlo: controllers")
            if path.is_file():
                try:
                    doc = json.loads(path.read_text())
                except (OSError, ValueError) as exc:  # JSONDecodeError is a ValueError
                    raise params.ParameterError(f"{path}: unreadable ({type(exc).__name__}: {str(exc)[:120]}; "
                                                f"robustness controller {c.name}; rebuild {paper}/{result})") from None
                try:
                    mod.check_systems(doc, c.settings_dict)
                except (params.ParameterError, TypeError, ValueError, KeyError, AttributeError, IndexError) as exc:
                    msg = str(exc) if isinstance(exc, params.ParameterError) else f"malformed ({type(exc).__name__})"
                    raise params.ParameterError(f"{path}: {msg} (robustness controller {c.name}; rebuild "
                                                f"{paper}/{result})") from None
            files.add(f"{out}results/{f}")
    return sorted(files)


def n_shards(config: dict, data_dir="data/robustness") -> int:
    """K: ``options: {robustness/montecarlo: {n_shards}}`` of the config, else montecarlo.yaml."""
    opts = config.get("options", {}).get("robustness/montecarlo", {})
    return int(opts.get("n_shards", params.load(data_dir).n_shards))


def shard_files(config: dict, data_dir="data/robustness", out: str = "") -> list[str]:
    """``<out>results/robustness/montecarlo/shards/<k>_of_<K>.json`` for k < K (``out``: the
    run's output prefix, :func:`replicate.project.run_prefix`)."""
    K = n_shards(config, data_dir)
    return [f"{out}results/robustness/montecarlo/shards/{k}_of_{K}.json" for k in range(K)]


def data_files(data_dir="data/robustness") -> list[str]:
    """Files under ``data/`` that the swept controllers' adapters read (their ``DATA``)."""
    sweep = params.load(data_dir)
    mods = sorted({c.adapter for c in sweep.controllers})
    files = {f"data/{d}" for m in mods for d in adapter(m).DATA}
    return sorted(files)
