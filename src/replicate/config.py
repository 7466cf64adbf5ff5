"""The workflow config (``workflow/config.yaml``, ``--configfile`` overlays, ``--config``)
against its JSON Schema, and one result's options as a job receives them.

What a compute job needs to read its options, and nothing more: it imports no paper other
than the one whose result names an option, and none of the report, check or claims code
(those are :mod:`replicate.validate`'s, at DAG-build time). Each problem is one line naming
the file, the key and what is wrong (:class:`~replicate.params.ParameterError`).
"""
from __future__ import annotations

import math
from pathlib import Path

from replicate.params import ParameterError, load_yaml

__all__ = ["SCHEMA", "load_config", "validate_config", "validate_options", "coerce_overrides"]

SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


def validate_config(cfg, path, schema_path=SCHEMA, *, partial: bool = False) -> dict:
    """Check a config mapping against the schema, and each result's options against the
    options that result declares (:attr:`replicate.registry.Entry.options`); one-line error
    naming the key.

    ``partial=True`` checks an overlay (a ``--configfile`` that extends the main config):
    every key it has must be valid, but required keys may be missing.
    """
    from replicate import registry

    schema = load_yaml(schema_path)
    # the papers a config may name are the registry's (discovered: replicate.registry.papers)
    schema["properties"]["papers"]["items"]["enum"] = list(registry.papers())
    if partial:
        schema = {k: v for k, v in schema.items() if k != "required"}
    if not isinstance(cfg, dict):
        raise ParameterError(f"{path}: top level must be a mapping, got {type(cfg).__name__}")
    _finite(cfg, path, "")
    if cfg.get("run") is not None:  # before the schema: one line saying what a run name is
        from replicate.project import run_name_problem

        problem = run_name_problem(cfg["run"])
        if problem:
            raise ParameterError(f"{path}: key 'run': {problem}")
    _schema_errors(cfg, schema, path)
    for key in list(cfg.get("exclude", [])):
        _entry(key, path)
    for key, opts in cfg.get("options", {}).items():
        _check_options(opts, _entry(key, path), path)
    if not partial:  # an excluded result that a kept one reads would be a MissingInputException
        excluded = set(cfg.get("exclude", []))
        for e in registry.entries(cfg["papers"]):
            if f"{e.paper}/{e.result}" in excluded:
                continue
            for need in getattr(e, "needs", ()):
                if f"{e.paper}/{need}" in excluded:
                    raise ParameterError(f"{path}: key 'exclude': {e.paper}/{need} is needed by "
                                         f"{e.paper}/{e.result} (exclude both or neither)")
            for inp in getattr(e, "inputs", ()):
                parts = inp.split("/")
                if parts[0] != "results":
                    continue
                other = f"{parts[1]}/{parts[2]}"
                if parts[1] not in cfg["papers"] or other in excluded:
                    raise ParameterError(f"{path}: key '{'exclude' if other in excluded else 'papers'}': "
                                         f"{e.paper}/{e.result} reads {other} (build it, or exclude "
                                         f"{e.paper}/{e.result} too)")
    return cfg


def _schema_errors(doc, schema, path, prefix: str = "") -> None:
    import jsonschema

    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(doc), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        where = ".".join([prefix] * bool(prefix) + [str(p) for p in err.absolute_path]) or "top level"
        raise ParameterError(f"{path}: key '{where}': {err.message.splitlines()[0][:200]}")


def _entry(key: str, path):
    """The registry entry of ``"paper/result"`` ``key``; unknown: a one-line error naming the key."""
    from replicate import registry

    paper, _, result = str(key).partition("/")
    try:
        return registry.entry(paper, result)
    except registry.UnknownResult as exc:
        raise ParameterError(f"{path}: key '{key}': {exc}") from None


def _check_options(opts, e, path) -> None:
    """``opts`` against the options result ``e`` declares: an option it does not declare is
    refused, naming the result and what it takes."""
    where = f"options.{e.key}"
    if not isinstance(opts, dict):
        raise ParameterError(f"{path}: key '{where}': options of {e.key} must be a mapping, got "
                             f"{type(opts).__name__}")
    for name in opts:
        if name not in e.options:
            takes = ", ".join(sorted(e.options)) or "no options"
            raise ParameterError(f"{path}: key '{where}.{name}': {e.key} takes no option {name!r} (it takes: "
                                 f"{takes})")
    _schema_errors(opts, e.options_schema(), path, where)


def validate_options(opts, key: str, path) -> dict:
    """One result's options (``key`` = ``"paper/result"``) against the options it declares,
    as the DAG hands them to its job; returns them as a dict. Loads only that result's paper."""
    if not isinstance(opts, dict):
        raise ParameterError(f"{path}: options of {key} must be a mapping, got {type(opts).__name__}")
    _finite(opts, path, f"options.{key}")
    _check_options(opts, _entry(key, path), path)
    return dict(opts)


#: JSON Schema types that Snakemake's ``--config`` delivers as strings below the top level
#: (its YAML BaseLoader), and how to read them back
_COERCE = {"integer": int, "number": float,
           "boolean": lambda s: {"true": True, "false": False}[s.strip().lower()]}


def coerce_overrides(overrides, cfg, schema_path=SCHEMA) -> None:
    """Snakemake's ``--config`` convention: ``--config 'options={"damaren2000/fig4":
    {"periods": 2}}'`` parses nested values with YAML's BaseLoader, so ``2`` arrives as the
    string ``"2"``. Read each option value back as the type its result declares for it
    (integer, number, boolean), in ``overrides`` and in the merged ``cfg`` (in place), so the
    rules' params and the jobs see typed values. A string that does not parse, or an option
    of an unknown result, is left as is (the validation then names it)."""
    from replicate import registry

    if not isinstance(overrides, dict) or not isinstance(overrides.get("options"), dict):
        return
    for key, opts in overrides["options"].items():
        if not isinstance(opts, dict):
            continue
        paper, _, result = str(key).partition("/")
        try:
            props = registry.entry(paper, result).options
        except registry.UnknownResult:
            continue
        for name, val in list(opts.items()):
            conv = _COERCE.get(props.get(name, {}).get("type"))
            if conv is None or not isinstance(val, str):
                continue
            try:
                typed = conv(val)
            except (ValueError, KeyError):
                continue
            opts[name] = typed
            merged = cfg.get("options", {}).get(key) if isinstance(cfg, dict) else None
            if isinstance(merged, dict) and name in merged:
                merged[name] = typed


def _finite(node, path, where) -> None:
    """NaN and infinity pass JSON Schema's number bounds (inf > 0); reject them anywhere."""
    if isinstance(node, dict):
        for k, v in node.items():
            _finite(v, path, f"{where}.{k}" if where else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            _finite(v, path, f"{where}.{i}")
    elif isinstance(node, float) and not math.isfinite(node):
        raise ParameterError(f"{path}: key '{where}': must be finite, got {node}")


def load_config(path) -> dict:
    return validate_config(load_yaml(path), path)
