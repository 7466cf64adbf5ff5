"""Validation at DAG-build time: the config against its JSON Schema (:mod:`replicate.config`,
re-exported here) and every paper's parameter files through its dataclass constructors
(``replicate.<paper>.params.load``), ``published.yaml``, ``claims.yaml`` and ``errata.yaml``.

Each problem is one line naming the file, the key and what is wrong
(:class:`~replicate.params.ParameterError`); the Snakefile prints it and stops before any
job runs.
"""
from __future__ import annotations

import importlib
from pathlib import Path

from replicate.config import SCHEMA, coerce_overrides, load_config, validate_config, validate_options
from replicate.params import ParameterError, load_yaml

__all__ = ["load_config", "validate_config", "validate_options", "coerce_overrides", "validate_all",
           "validate_params", "validate_verdict_files", "validate_workflow", "preflight", "SCHEMA"]


def preflight(path="workflow/config.yaml") -> None:
    """What the Snakefile runs before Snakemake reads ``path`` (``workflow/rules/preflight.smk``):
    strict YAML (syntax, empty file, duplicate keys) and a mapping at the top level."""
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise ParameterError(f"{path}: top level must be a mapping, got {type(doc).__name__}")


#: where the DAG build records the inputs of its last successful parameter validation
STAMP = Path(".snakemake") / "replicate" / "validated.json"


def _stamp_key(cfg, root) -> str:
    """A digest of everything :func:`validate_params` reads: the enabled papers, the bytes of
    every file under their ``data/<paper>/`` and, by modification time and size, every
    project module (the validating code). Equal digests: the same files, the same verdict."""
    import hashlib
    import json

    root = Path(root)
    h = hashlib.sha256(json.dumps(list(cfg["papers"])).encode())
    for paper in cfg["papers"]:
        for f in sorted((root / "data" / paper).rglob("*")):
            if f.is_file():
                h.update(f"{f.relative_to(root)}\0".encode())
                h.update(f.read_bytes())
    for f in sorted((root / "src" / "replicate").rglob("*.py")):
        st = f.stat()
        h.update(f"{f.relative_to(root)} {st.st_mtime_ns} {st.st_size}\0".encode())
    return h.hexdigest()


def validate_params(cfg, root, *, stamp: bool = False) -> None:
    """Load every enabled paper's parameter files through its dataclasses, and its
    ``published.yaml`` and ``claims.yaml`` (kinds, ``fit``, evidence ids, verdicts).

    With ``stamp`` (the DAG build), a validation whose inputs (:func:`_stamp_key`) equal
    those of the last successful one, recorded in ``<root>/.snakemake/replicate/validated.json``,
    is skipped: a no-op ``snakemake -n`` parses no YAML. Any change to a data file or a module
    validates again; a failure records nothing."""
    key = _stamp_key(cfg, root) if stamp else None
    stamp_file = Path(root) / STAMP
    if key is not None:
        try:
            if stamp_file.read_text() == key:
                return
        except OSError:
            pass
    from replicate.io.schemas import SchemaError, parameter_files, validate_parameters

    for paper in cfg["papers"]:
        pkg = importlib.import_module(f"replicate.{paper}")
        for name in getattr(pkg, "PARAMETER_MODULES", ("params",)):  # values, units, ranges (best messages)
            importlib.import_module(f"replicate.{paper}.{name}").validate(Path(root) / "data" / paper)
        for rel in parameter_files(paper):  # then the shape (workflow/schemas/parameters.schema.json)
            data_file = Path(root) / "data" / rel
            if data_file.is_file():
                try:
                    validate_parameters(load_yaml(data_file), rel, data_file)
                except SchemaError as exc:
                    raise ParameterError(str(exc)) from None
        validate_verdict_files(Path(root) / "data" / paper)
    if key is not None:
        from replicate.io.atomic import atomic_write_bytes

        try:
            atomic_write_bytes(stamp_file, key.encode())  # a killed build leaves the old stamp or none
        except OSError:
            pass  # a read-only tree validates every time


def validate_verdict_files(data_dir) -> None:
    """``published.yaml``, ``claims.yaml`` and ``errata.yaml`` of one paper; a problem is a
    :class:`~replicate.params.ParameterError` naming file, entry and problem."""
    from replicate import paperdata
    from replicate.check import PublishedError
    from replicate.claims import ClaimsError

    try:
        paperdata.load(Path(data_dir))  # the one loader check, claims and the report use
    except (PublishedError, ClaimsError, paperdata.DataError) as exc:
        raise ParameterError(str(exc)) from None
    from replicate import criteria
    criteria.check(Path(data_dir))  # criteria fixed first, against git log (docs/formats.md)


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
    validate_params(cfg, root, stamp=True)
    return cfg
