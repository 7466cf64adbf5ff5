"""What one job of the DAG (``python -m replicate compute``, a robustness shard) needs around
its computation: its result's options, checked against the config schema, and the record
of which project files the process loaded (``provenance.modules_loaded``, which the DAG's
code inputs must cover: tests/test_dag_code_inputs.py). Used by :mod:`replicate.cli` and
:mod:`replicate.robustness.__main__`, so neither imports the other."""
from __future__ import annotations

import sys
from pathlib import Path

__all__ = ["result_options", "modules_loaded"]


def result_options(config_path: Path, paper: str, result: str, given: str | None = None) -> dict:
    """The result's own options: ``given`` (a JSON object, what the DAG's rule holds: the
    merged ``--configfile``/``--config`` options of this result) checked against the config
    schema, else the ``options`` entry of ``config_path`` (checked the same way: only this
    result's options, so the job loads only its own paper's package)."""
    from replicate.config import validate_options
    from replicate.params import ParameterError, load_yaml

    if given is not None:
        import json

        try:
            opts = json.loads(given)
        except json.JSONDecodeError as exc:
            raise ParameterError(f"--options: not JSON ({exc.msg} at character {exc.pos})") from None
        return validate_options(opts, f"{paper}/{result}", "--options")
    doc = load_yaml(config_path)
    options = doc.get("options") if isinstance(doc, dict) else None
    if options is not None and not isinstance(options, dict):
        raise ParameterError(f"{config_path}: key 'options' must be a mapping, got {type(options).__name__}")
    return validate_options((options or {}).get(f"{paper}/{result}", {}), f"{paper}/{result}", config_path)


def modules_loaded(root=None) -> list[str]:
    """Project source files this process has loaded, relative to the project root ``root``
    (default :data:`replicate.project.ROOT`; ``src/replicate/...py``), the entry point
    (``__main__``, ``cli``) and what its forked workers loaded
    (:data:`replicate.runtime.parallel.WORKER_MODULES`) included."""
    if root is None:
        from replicate.project import ROOT as root
    out = set()
    src = (Path(root) / "src").resolve()
    files = [getattr(mod, "__file__", None) for name, mod in list(sys.modules.items())
             if name in ("replicate", "__main__") or name.startswith("replicate.")]
    workers = sys.modules.get("replicate.runtime.parallel")  # what forked workers loaded (forked_map)
    files += list(getattr(workers, "WORKER_MODULES", {}).values())
    for f in files:
        if f:
            try:
                out.add("src/" + Path(f).resolve().relative_to(src).as_posix())
            except ValueError:
                continue
    return sorted(out)
