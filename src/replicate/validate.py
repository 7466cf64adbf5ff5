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

from replicate import registry
from replicate.config import SCHEMA, coerce_overrides, load_config, validate_config, validate_options
from replicate.params import ParameterError, check_printed, load_yaml

__all__ = ["load_config", "validate_config", "validate_options", "coerce_overrides", "validate_all",
           "validate_params", "validate_verdict_files", "validate_published_keys", "template_leftovers",
           "warn_template_leftovers", "validate_workflow", "preflight", "SCHEMA"]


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
        for name in registry.paper(paper).parameter_modules:  # values, units, ranges (best messages)
            importlib.import_module(f"replicate.{paper}.{name}").validate(Path(root) / "data" / paper)
        for rel in parameter_files(paper):  # then the shape (workflow/schemas/parameters.schema.json)
            data_file = Path(root) / "data" / rel
            if data_file.is_file():
                doc = load_yaml(data_file)
                try:
                    validate_parameters(doc, rel, data_file)
                except SchemaError as exc:
                    raise ParameterError(str(exc)) from None
                check_printed(doc, data_file)  # printed digits against the SI values (issue 31, item 1)
        validate_published_keys(paper, validate_verdict_files(Path(root) / "data" / paper))
    warn_template_leftovers(cfg["papers"], root)
    if key is not None:
        from replicate.io.atomic import atomic_write_bytes

        try:
            atomic_write_bytes(stamp_file, key.encode())  # a killed build leaves the old stamp or none
        except OSError:
            pass  # a read-only tree validates every time


def validate_verdict_files(data_dir):
    """``published.yaml``, ``claims.yaml`` and ``errata.yaml`` of one paper, returned as its
    :class:`~replicate.paperdata.PaperData`; a problem is a
    :class:`~replicate.params.ParameterError` naming file, entry and problem."""
    from replicate import paperdata
    from replicate.check import PublishedError
    from replicate.claims import ClaimsError
    from replicate.findings import FindingsError

    try:
        pdata = paperdata.load(Path(data_dir))  # the one loader check, claims and the report use
    except (PublishedError, ClaimsError, FindingsError, paperdata.DataError) as exc:
        raise ParameterError(str(exc)) from None
    from replicate import criteria

    criteria.check(Path(data_dir))  # criteria fixed first, against git log (docs/formats.md)
    return pdata


def validate_published_keys(paper: str, pdata) -> None:
    """Every ``published.yaml`` row of ``paper`` names a result the paper declares and a
    summary key that result declares (:attr:`replicate.registry.Entry.summary`; ``pdata``: its
    :class:`~replicate.paperdata.PaperData`): a wrong
    ``key:`` is a one-line error at DAG-build time, not a ``missing`` row after the run."""
    import difflib

    path = pdata.published_path
    for row in pdata.published:
        where = f"{path}: entry '{row['id']}'"
        try:
            e = registry.entry(paper, row["result"])
        except registry.UnknownResult as exc:
            raise ParameterError(f"{where}: key 'result': {exc}") from None
        if not registry.key_declared(e, row["key"]):
            near = difflib.get_close_matches(row["key"], [k for k in e.summary if "*" not in k], n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise ParameterError(f"{where}: key 'key': {row['key']!r} is not a summary key of {e.key}{hint}; "
                                 f"its keys are declared in src/replicate/{paper}/__init__.py (Entry.summary)")
        if "counterfactual" in row:
            validate_counterfactual(paper, row, where, path)


def validate_counterfactual(paper: str, row: dict, where: str, published_path) -> None:
    """A row's ``counterfactual`` declaration (issue 31) against the paper: every dotted path
    names a number of ``data/<paper>/parameters.yaml`` (or of another parameter file of the paper,
    ``params.paper_path``) and the evaluating result declares an
    evaluation (``Entry.counterfactual``); one line otherwise."""
    from replicate.params import paper_path, resolve_path

    decl = row["counterfactual"]
    evaluator = decl.get("evaluator", row["result"])
    try:
        e = registry.entry(paper, evaluator)
    except registry.UnknownResult as exc:
        raise ParameterError(f"{where}: counterfactual evaluator: {exc}") from None
    if not e.counterfactual:
        raise ParameterError(f"{where}: counterfactual: result {e.key} declares no evaluation "
                             f"(Entry(counterfactual='module:function') in src/replicate/{paper}/__init__.py)")
    docs = {}
    for dotted in decl["parameters"]:
        try:
            doc, inner, params_file = paper_path(Path(published_path).parent, dotted, docs)
            resolve_path(doc, inner, str(params_file))
        except ParameterError as exc:
            raise ParameterError(f"{where}: counterfactual parameters: {exc}") from None


def template_leftovers(paper: str, root) -> list[str]:
    """Where paper ``paper`` still holds a ``TEMPLATE`` placeholder of ``python -m replicate
    new``: ``"data/<paper>/<file> (N)"`` per data file and ``"citation"``. Shown as a warning
    by ``validate`` and in the report; never an error (a new paper builds at once)."""
    out = []
    decl = registry.paper(paper)
    if "TEMPLATE" in decl.citation:
        out.append("citation")
    data_dir = Path(root) / "data" / paper
    for name in decl.data_files:
        f = data_dir / name
        if f.is_file() and f.suffix in (".yaml", ".yml", ".json"):
            n = f.read_text(errors="replace").count("TEMPLATE")
            if n:
                out.append(f"data/{paper}/{name} ({n})")
    return out


def warn_template_leftovers(papers, root) -> None:
    import sys

    for paper in papers:
        left = template_leftovers(paper, root)
        if left:
            sys.stderr.write(f"replicate: warning: {paper}: TEMPLATE placeholders left in {', '.join(left)} "
                             f"(replace them with the paper's own)\n")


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
