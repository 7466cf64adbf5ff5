"""Validation of the files the pipeline writes against ``workflow/schemas/*.schema.json``.

One schema per kind of file (DESIGN.md, File formats): ``summary.json``, ``systems.json`` and
``check.json``. :func:`replicate.io.tables.write_json` validates every file of these names
before it writes anything (atomic write: a refused document leaves no file behind);
:func:`replicate.io.systems.read_systems` validates what it reads. Each validator is
compiled once per process.

Beyond what JSON Schema can say, the checks here also require that

* summary: every key of ``values`` has a unit in ``units`` (a :class:`replicate.runtime.result.Result`
  already refuses a value without one when it is built);
* systems: ``A`` is n x n, ``B`` n x m, ``C`` p x n, ``D`` p x m (rows of equal length),
  and a generalized plant's partition adds up (``w + u`` = columns of ``B``, ``z + y`` =
  rows of ``C``).

Errors are one line naming the file, the key (a dotted path) and the problem.
"""
from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

from replicate.errors import InputError

__all__ = ["SummaryError", "SchemaError", "SCHEMA_DIR", "KINDS", "kind_of", "load_json", "validator", "validate", "validate_parameters", "parameter_files"]

SCHEMA_DIR = Path(__file__).resolve().parents[3] / "workflow" / "schemas"

#: file name -> schema kind (``workflow/schemas/<kind>.schema.json``)
KINDS = {"summary.json": "summary", "systems.json": "systems", "check.json": "check"}

class SummaryError(InputError):
    """A malformed or unreadable results file (summary.json, systems.json, check.json); one line."""


class SchemaError(SummaryError):
    """A document that does not match its schema (one line: file, key, problem)."""


def load_json(path):
    """The JSON document in ``path``; one-line :class:`SummaryError` if it is missing or not JSON."""
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise SummaryError(f"{path}: no such file") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise SummaryError(f"{path}: not valid JSON ({exc})") from None


def kind_of(path) -> str | None:
    """Schema kind of a file path by its name (None: no schema)."""
    return KINDS.get(Path(path).name)


@functools.lru_cache(maxsize=None)
def validator(kind: str):
    """Compiled Draft 2020-12 validator of ``workflow/schemas/<kind>.schema.json`` (cached)."""
    import jsonschema

    path = SCHEMA_DIR / f"{kind}.schema.json"
    return jsonschema.Draft202012Validator(json.loads(path.read_text()))


@functools.lru_cache(maxsize=None)
def _parameters_parts() -> tuple[dict, dict]:
    """``(schema, {file: part})`` of ``parameters.schema.json`` (its ``x-files`` map)."""
    schema = json.loads((SCHEMA_DIR / "parameters.schema.json").read_text())
    return schema, dict(schema["x-files"])


def parameter_files(paper: str) -> list[str]:
    """The files under ``data/<paper>/`` that ``parameters.schema.json`` has a part for."""
    return [f for f in _parameters_parts()[1] if f.split("/", 1)[0] == paper]


@functools.lru_cache(maxsize=None)
def _parameters_validator(part: str):
    import jsonschema

    schema, _ = _parameters_parts()
    return jsonschema.Draft202012Validator({**schema, "$ref": f"#/$defs/{part}"})


def validate_parameters(doc: Any, rel: str, path=None) -> None:
    """Raise :class:`SchemaError` unless ``doc`` (a parsed ``data/<rel>``, e.g.
    ``forbes2011/twolink.yaml``) matches its part of ``parameters.schema.json``: one line
    naming the file, the key and the problem (an unknown or missing section or parameter, a
    parameter without ``value`` or without ``source``/``reason``)."""
    from jsonschema.exceptions import best_match

    part = _parameters_parts()[1].get(rel)
    if part is None:
        raise SchemaError(f"{path or rel}: parameters.schema.json has no part for data/{rel}")
    err = best_match(_parameters_validator(part).iter_errors(doc))
    if err is None:
        return
    msg = err.message
    if err.validator == "required" and isinstance(err.instance, dict):
        missing = [k for k in err.validator_value if k not in err.instance]
        msg = "missing key" + ("s " if len(missing) > 1 else " ") + ", ".join(f"'{k}'" for k in missing)
    elif err.validator == "additionalProperties" and isinstance(err.instance, dict):
        known = set(err.schema.get("properties", {}))
        extra = sorted(k for k in err.instance if k not in known)
        msg = f"unknown key '{extra[0]}'" + (f" (allowed: {', '.join(sorted(known))})" if known else "")
    elif err.validator == "anyOf" and isinstance(err.instance, dict) and "value" in err.instance:
        msg = "a parameter needs 'source' (where the paper prints it) or 'reason' (why this value)"
    raise SchemaError(f"{path or 'data/' + rel}: does not match parameters.schema.json at "
                      f"'{_where(err.absolute_path)}': {_short(msg)}")


def _where(parts) -> str:
    return ".".join(str(p) for p in parts) or "(top level)"


def _short(msg: str, n: int = 200) -> str:
    msg = " ".join(msg.split())
    return msg if len(msg) <= n else msg[: n - 3] + "..."


def validate(kind: str, doc: Any, path="<document>") -> None:
    """Raise :class:`SchemaError` unless ``doc`` (plain JSON values) is a valid ``kind`` file.

    Parameters
    ----------
    kind : {"summary", "systems", "check"}
    doc : JSON value
        The document as it would be written (after :func:`replicate.io.tables.jsonable`).
    path : str or Path
        Named in the error message.
    """
    from jsonschema.exceptions import best_match

    err = best_match(validator(kind).iter_errors(doc))
    if err is not None:
        msg = err.message
        if err.validator == "required" and isinstance(err.instance, dict):
            missing = [k for k in err.validator_value if k not in err.instance]
            msg = "missing key" + ("s " if len(missing) > 1 else " ") + ", ".join(f"'{k}'" for k in missing)
        raise SchemaError(f"{path}: does not match {kind}.schema.json at '{_where(err.absolute_path)}': "
                          f"{_short(msg)}")
    extra = {"summary": _check_summary, "systems": _check_systems}.get(kind)
    if extra is not None:
        extra(doc, path)


def _check_summary(doc: dict, path) -> None:
    for key in doc["values"]:
        if key not in doc["units"]:
            raise SchemaError(f"{path}: at 'values.{key}': no unit (add units['{key}']; '' or '-' for a pure number)")


def _shape(m) -> tuple[int, int] | None:
    cols = {len(r) for r in m}
    return (len(m), cols.pop()) if len(cols) == 1 else None


def _check_systems(doc: dict, path) -> None:
    def walk(node, where):
        if isinstance(node, list):
            for i, x in enumerate(node):
                walk(x, where + [i])
        elif "A" in node:
            _check_system(node, where, path)
        else:
            for k, x in node.items():
                walk(x, where + [k])

    for name, node in doc.items():
        walk(node, [name])


def _check_system(s: dict, where: list, path) -> None:
    shapes = {}
    for k in "ABCD":
        shapes[k] = _shape(s[k])
        if shapes[k] is None:
            raise SchemaError(f"{path}: at '{_where(where + [k])}': rows of unequal length")
    (na, na2), (nb, m), (p, nc), (pd, md) = (shapes[k] for k in "ABCD")
    checks = ((na == na2, f"A is {na} x {na2}, not square", "A"),
              (nb == na, f"B has {nb} rows, A has {na}", "B"),
              (nc == na, f"C has {nc} columns, A has {na}", "C"),
              ((pd, md) == (p, m), f"D is {pd} x {md}, C and B need {p} x {m}", "D"))
    for ok, msg, k in checks:
        if not ok:
            raise SchemaError(f"{path}: at '{_where(where + [k])}': {msg}")
    if "inputs" in s:
        w, u = s["inputs"]["w"], s["inputs"]["u"]
        if w + u != m:
            raise SchemaError(f"{path}: at '{_where(where + ['inputs'])}': w + u = {w} + {u} = {w + u}, "
                              f"but B and D have {m} columns")
        z, y = s["outputs"]["z"], s["outputs"]["y"]
        if z + y != p:
            raise SchemaError(f"{path}: at '{_where(where + ['outputs'])}': z + y = {z} + {y} = {z + y}, "
                              f"but C and D have {p} rows")
