"""Validation at DAG-build time: the config against its JSON Schema and every paper's
parameter files through its dataclass constructors (``replicate.<paper>.params.load``).

Each problem is one line naming the file, the key and what is wrong
(:class:`~replicate.params.ParameterError`); the Snakefile prints it and stops before any
job runs.
"""
from __future__ import annotations

import importlib
from pathlib import Path

from replicate.params import ParameterError, load_yaml

__all__ = ["load_config", "validate_config", "validate_all", "SCHEMA"]

SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


def validate_config(cfg, path, schema_path=SCHEMA) -> dict:
    """Check a config mapping against the schema; one-line error naming the key."""
    import jsonschema

    from replicate import registry

    schema = load_yaml(schema_path)
    if not isinstance(cfg, dict):
        raise ParameterError(f"{path}: top level must be a mapping, got {type(cfg).__name__}")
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
    return cfg


def load_config(path) -> dict:
    return validate_config(load_yaml(path), path)


def validate_all(config_path, root) -> dict:
    """Validate the config and every enabled paper's parameters; returns the config."""
    cfg = load_config(config_path)
    for paper in cfg["papers"]:
        params = importlib.import_module(f"replicate.{paper}.params")
        params.validate(Path(root) / "data" / paper)
    return cfg
