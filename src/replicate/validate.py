"""Validation at DAG-build time: the config against its JSON Schema and every paper's
parameter files through its dataclass constructors (``replicate.<paper>.params.load``).

Each problem is one line naming the file, the key and what is wrong
(:class:`~replicate.params.ParameterError`); the Snakefile prints it and stops before any
job runs.
"""
from __future__ import annotations

import importlib
import math
from pathlib import Path

from replicate.params import ParameterError, load_yaml

__all__ = ["load_config", "validate_config", "validate_options", "coerce_overrides", "validate_all", "validate_params", "validate_verdict_files",
           "validate_workflow", "preflight", "SCHEMA"]

SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


def validate_config(cfg, path, schema_path=SCHEMA, *, partial: bool = False) -> dict:
    """Check a config mapping against the schema; one-line error naming the key.

    ``partial=True`` checks an overlay (a ``--configfile`` that extends the main config):
    every key it has must be valid, but required keys may be missing.
    """
    import jsonschema

    from replicate import registry

    schema = load_yaml(schema_path)
    if partial:
        schema = {k: v for k, v in schema.items() if k != "required"}
    if not isinstance(cfg, dict):
        raise ParameterError(f"{path}: top level must be a mapping, got {type(cfg).__name__}")
    _finite(cfg, path, "")
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        where = ".".join(str(p) for p in err.absolute_path) or "top level"
        raise ParameterError(f"{path}: key '{where}': {err.message.splitlines()[0][:200]}")
    for key in list(cfg.get("options", {})) + list(cfg.get("exclude", [])):
        paper, _, result = key.partition("/")
        try:
            registry.entry(paper, result)
        except registry.UnknownResult as exc:
            raise ParameterError(f"{path}: key '{key}': {exc}") from None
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


def validate_options(opts, key: str, path) -> dict:
    """One result's options (``key`` = ``"paper/result"``) against the config schema, as the
    DAG hands them to its job; returns them as a dict. Loads only that result's paper."""
    if not isinstance(opts, dict):
        raise ParameterError(f"{path}: options of {key} must be a mapping, got {type(opts).__name__}")
    validate_config({"options": {key: opts}}, path, partial=True)
    return dict(opts)


#: JSON Schema types that Snakemake's ``--config`` delivers as strings below the top level
#: (its YAML BaseLoader), and how to read them back
_COERCE = {"integer": int, "number": float,
           "boolean": lambda s: {"true": True, "false": False}[s.strip().lower()]}


def coerce_overrides(overrides, cfg, schema_path=SCHEMA) -> None:
    """Snakemake's ``--config`` convention: ``--config 'options={"damaren2000/fig4":
    {"periods": 2}}'`` parses nested values with YAML's BaseLoader, so ``2`` arrives as the
    string ``"2"``. Read each option value back as the type the config schema gives it
    (integer, number, boolean), in ``overrides`` and in the merged ``cfg`` (in place), so the
    rules' params and the jobs see typed values. A string that does not parse is left as is
    (the schema then names it)."""
    if not isinstance(overrides, dict) or not isinstance(overrides.get("options"), dict):
        return
    props = load_yaml(schema_path)["properties"]["options"]["additionalProperties"]["properties"]
    for key, opts in overrides["options"].items():
        if not isinstance(opts, dict):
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


def preflight(path="workflow/config.yaml") -> None:
    """What the Snakefile runs before Snakemake reads ``path`` (``workflow/rules/preflight.smk``):
    strict YAML (syntax, empty file, duplicate keys) and a mapping at the top level."""
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise ParameterError(f"{path}: top level must be a mapping, got {type(doc).__name__}")


def load_config(path) -> dict:
    return validate_config(load_yaml(path), path)


def validate_params(cfg, root) -> None:
    """Load every enabled paper's parameter files through its dataclasses, and its
    ``published.yaml`` and ``claims.yaml`` (kinds, ``fit``, evidence ids, verdicts)."""
    for paper in cfg["papers"]:
        params = importlib.import_module(f"replicate.{paper}.params")
        params.validate(Path(root) / "data" / paper)
        validate_verdict_files(Path(root) / "data" / paper)


def validate_verdict_files(data_dir) -> None:
    """``published.yaml``, ``claims.yaml`` and ``errata.yaml`` of one paper; a problem is a
    :class:`~replicate.params.ParameterError` naming file, entry and problem."""
    from replicate.check import PublishedError, load_published
    from replicate.claims import ClaimsError, load_claims
    from replicate.report import ReportError, load_errata

    data_dir = Path(data_dir)
    try:
        pub = data_dir / "published.yaml"
        ids = {e["id"] for e in load_published(pub)} if pub.is_file() else set()
        load_claims(data_dir / "claims.yaml", ids)
        load_errata(data_dir / "errata.yaml")
    except (PublishedError, ClaimsError, ReportError) as exc:
        raise ParameterError(str(exc)) from None


def validate_all(config_path, root) -> dict:
    """Validate the config and every enabled paper's parameters; returns the config."""
    cfg = load_config(config_path)
    validate_params(cfg, root)
    return cfg


def validate_workflow(cfg, config_files, root, overrides=None) -> dict:
    """What the Snakefile runs at DAG-build time (``workflow/rules/common.smk``).

    Each config file is re-read strictly (duplicate keys, which Snakemake's own loader
    accepts silently, are errors) and checked on its own, so an error names the file it
    is in; then the merged ``cfg`` (files plus ``--config``) is checked against the full
    schema, and every enabled paper's parameters are loaded.

    Parameters
    ----------
    cfg : dict
        Snakemake's merged ``config``.
    config_files : sequence of path-like
        ``workflow.configfiles``: the ``--configfile`` overlays and ``workflow/config.yaml``.
    root : path-like
        The workflow directory (holds ``data/``).
    overrides : dict, optional
        The command line's ``--config key=value`` settings (checked on their own first).
    """
    files = [str(f) for f in config_files]
    coerce_overrides(overrides, cfg)
    for f in files:
        validate_config(load_yaml(f), f, partial=True)  # relative to the working directory, as Snakemake reads it
    if overrides:
        validate_config(dict(overrides), "--config", partial=True)
    validate_config(cfg, " + ".join(files) if files else "config")
    validate_params(cfg, root)
    return cfg
