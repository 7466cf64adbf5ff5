"""JSON files of results: ``summary.json``, ``systems.json``, ``check.json`` (DESIGN.md, File formats).

:func:`write_json` is the one writer of these files; it validates each against its schema
(:mod:`replicate.io.schemas`, chosen by the file name) before anything is written.
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any

from replicate.io import schemas
from replicate.io.atomic import atomic_write_bytes
from replicate.io.schemas import SummaryError, load_json

__all__ = ["SummaryError", "jsonable", "write_json", "read_summary"]


def jsonable(x: Any) -> Any:
    """Plain JSON value: numpy to Python, complex to [re, im], non-finite to None.

    numpy is not imported for this: a process that never imported it (a check job) holds
    no numpy values, so only the Python types are tested then."""
    np = sys.modules.get("numpy")
    if np is None:
        arrays, bools, ints, complexes, floats = (), (bool,), (int,), (complex,), (float,)
    else:
        arrays, bools, ints = (np.ndarray,), (bool, np.bool_), (int, np.integer)
        complexes, floats = (complex, np.complexfloating), (float, np.floating)

    def plain(v):
        if isinstance(v, dict):
            return {str(k): plain(w) for k, w in v.items()}
        if isinstance(v, (list, tuple)):
            return [plain(w) for w in v]
        if arrays and isinstance(v, arrays):
            return plain(v.tolist())
        if isinstance(v, bools):
            return bool(v)
        if isinstance(v, ints):
            return int(v)
        if isinstance(v, complexes):
            return [plain(v.real), plain(v.imag)]
        if isinstance(v, floats):
            return float(v) if math.isfinite(v) else None
        return v

    return plain(x)


def write_json(path, obj, *, schema: str | None = "auto") -> None:
    """Write ``obj`` as sorted, indented JSON, atomically, after validating it.

    Parameters
    ----------
    path : str or Path
        Output file.
    obj : mapping
        The document (numpy values are converted by :func:`jsonable`).
    schema : str or None
        Schema kind to validate against (``workflow/schemas/<schema>.schema.json``);
        ``"auto"`` (default) takes it from the file name (``summary.json``, ``systems.json``,
        ``check.json``; other names are not validated), None skips validation.

    Raises
    ------
    replicate.io.schemas.SchemaError
        The document does not match its schema (one line naming file and key); nothing is
        written.
    """
    doc = jsonable(obj)
    if schema is not None:
        kind = schemas.kind_of(path) if schema == "auto" else schema
        if kind is not None:
            schemas.validate(kind, doc, path)
    text = json.dumps(doc, indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write_bytes(Path(path), text.encode())


def read_summary(path) -> dict:
    """Read a ``summary.json`` and check the keys its readers use; one-line
    :class:`SummaryError` if bad (the full schema is checked when it is written)."""
    path = Path(path)
    obj = load_json(path)
    if not isinstance(obj, dict):
        raise SummaryError(f"{path}: top level must be an object")
    for key, kind in (("paper", str), ("result", str), ("status", str), ("values", dict), ("units", dict)):
        if not isinstance(obj.get(key), kind):
            raise SummaryError(f"{path}: key '{key}' missing or not a {kind.__name__}")
    if obj["status"] not in ("ok", "failed"):
        raise SummaryError(f"{path}: key 'status' must be 'ok' or 'failed', not {obj['status']!r}")
    return obj
