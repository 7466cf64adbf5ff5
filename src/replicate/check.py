"""Compare a result's summary with the numbers its paper printed (``published.yaml``).

``data/<paper>/published.yaml`` has the form::

    paper: damaren2000
    entries:
      - id: table2_mu_star_1          # unique within the paper
        result: table2                # results/<paper>/<result>/summary.json
        key: mu_star                  # key under "values"
        index: 0                      # optional: element of a list value (a string: key of a mapping;
                                      # a list: one step per level, e.g. ["converged_delay1", 0])
        quantity: "mu* (row 1)"
        value: 0.973                  # as printed, SI unless the unit says otherwise
        printed: "0.973"              # the digits exactly as printed
        unit: ""
        source: "Table 2, row 1"
        kind: prediction              # prediction | experimental | calibrated | design input | by construction
        fit: damaren2000/table2       # calibrated only: the result (or module) that fitted this number
        compare: value                # value (default) | bool | le | ge
        tolerance: {abs: 0.0005, rel: 0}
        tolerance_rule: half-unit     # where the tolerance comes from (replicate.tolerance; docs/formats.md):
                                      # half-unit | approximately | truncated | exact | echo | {reason: ...}
        digits: "0.973"               # optional: the printed number(s) as a string, when printed is not bare
        reason: "printed to three decimals"
        deviation: "..."              # optional: the written explanation of a known deviation

A row's status is ``reproduced`` (|r - p| <= abs + rel |p|), ``deviation`` (outside the
tolerance with a written explanation), ``failed`` (outside, unexplained, or the
computation failed) or ``missing`` (the result has no summary yet). Checking never raises
for a number outside its tolerance: that is a status (DESIGN.md, Contracts).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

__all__ = ["PublishedError", "load_published", "pick", "check_entry", "check_result", "apply_errata", "STATUSES", "KINDS",
           "PREDICTIVE"]

from replicate.errors import InputError
from replicate.vocabulary import KINDS, PREDICTIVE, STATUSES  # noqa: E402  (defined once, re-exported)

COMPARES = ("value", "bool", "le", "ge")
REQUIRED = ("id", "result", "key", "quantity", "value", "printed", "source", "kind", "tolerance", "reason")


class PublishedError(InputError):
    """A malformed published.yaml (one-line message naming file and key)."""


def load_published(path) -> list[dict]:
    """Load and validate ``published.yaml``; returns its entries."""
    import yaml

    from replicate.params import load_yaml

    path = Path(path)
    doc = load_yaml(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("entries"), list):
        raise PublishedError(f"{path}: top level must be a mapping with a list 'entries'")
    seen = set()
    for i, e in enumerate(doc["entries"]):
        where = f"{path}: entries[{i}]"
        if not isinstance(e, dict):
            raise PublishedError(f"{where}: must be a mapping")
        where = f"{path}: entry '{e.get('id', i)}'"
        for k in REQUIRED:
            if k not in e:
                raise PublishedError(f"{where}: missing '{k}'")
        if e["id"] in seen:
            raise PublishedError(f"{where}: duplicate id")
        seen.add(e["id"])
        if e["kind"] not in KINDS:
            raise PublishedError(f"{where}: kind {e['kind']!r} not one of {', '.join(KINDS)}")
        if e["kind"] == "calibrated":
            _check_fit(e.get("fit"), where)
        elif "fit" in e:
            raise PublishedError(f"{where}: 'fit' is for kind calibrated only (kind is {e['kind']!r})")
        if e.get("compare", "value") not in COMPARES:
            raise PublishedError(f"{where}: compare {e['compare']!r} not one of {', '.join(COMPARES)}")
        tol = e["tolerance"]
        if not isinstance(tol, dict) or set(tol) - {"abs", "rel"} or not all(
                isinstance(tol.get(k, 0), (int, float)) and tol.get(k, 0) >= 0 for k in ("abs", "rel")):
            raise PublishedError(f"{where}: tolerance must be {{abs: >=0, rel: >=0}}")
        if "tolerance_rule" in e:  # the one tolerance rule (issue 27, item 9)
            _check_tolerance_rule(e, where)
        if isinstance(e["value"], str):
            try:
                float(e["value"])
            except ValueError:
                pass
            else:
                raise PublishedError(f"{where}: value {e['value']!r} is text to YAML; write it with a decimal point "
                                     f"(e.g. 1.0e-3)")
        if not str(e["reason"]).strip():
            raise PublishedError(f"{where}: empty 'reason'")
    del yaml
    return doc["entries"]


def _check_tolerance_rule(e: dict, where: str) -> None:
    """``tolerance`` is the one ``tolerance_rule`` gives (:func:`replicate.tolerance.check_rule`)."""
    from replicate.tolerance import RuleError, check_rule

    digits = e.get("digits")
    if digits is not None and not (isinstance(digits, str) or (
            isinstance(digits, list) and digits and all(isinstance(d, str) for d in digits))):
        raise PublishedError(f"{where}: digits must be the printed number as a string (a list of strings "
                             f"for a list value), got {digits!r}")
    try:
        check_rule(e)
    except RuleError as exc:
        raise PublishedError(f"{where}: {exc}") from None


def _check_fit(fit, where) -> None:
    """``fit`` of a calibrated entry: ``paper/result`` of a registered result, or
    ``paper/module`` of a fitting module run by hand (``replicate.<paper>.<module>``)."""
    from replicate import registry

    if not isinstance(fit, str) or not fit.strip():
        raise PublishedError(f"{where}: kind calibrated needs 'fit': the result that fitted it (e.g. damaren2000/table2)")
    paper, _, name = fit.partition("/")
    if paper not in registry.names() or not name:  # a text scan: a compute job loads no other paper
        raise PublishedError(f"{where}: fit {fit!r} is not '<paper>/<result>' (papers: {', '.join(registry.names())})")
    if name in {e.result for e in registry.entries((paper,))}:
        return
    pkg = Path(__file__).resolve().parent / paper
    if (pkg / f"{name.replace('.', '/')}.py").is_file():
        return
    raise PublishedError(f"{where}: fit {fit!r} names neither a result of {paper} nor a module "
                         f"replicate.{paper}.{name}")


def pick(values: dict, e: dict, summary_path="values") -> Any:
    """The value a published entry names: ``values[key]``, then one step per ``index``
    (an integer into a list, a string into a mapping)."""
    return _pick(values, e, summary_path)


def _pick(values: dict, e: dict, summary_path) -> Any:
    key = e["key"]
    if key not in values:
        raise PublishedError(f"{summary_path}: values has no key '{key}' (named by published entry '{e['id']}')")
    v = values[key]
    idx = e.get("index")
    if idx is None:
        return v
    for j in ([idx] if isinstance(idx, (int, str)) else idx):
        if isinstance(j, str) and isinstance(v, dict) and j in v:
            v = v[j]
            continue
        if isinstance(j, bool) or not isinstance(j, int) or not isinstance(v, list) or not -len(v) <= j < len(v):
            raise PublishedError(f"{summary_path}: values['{key}'] has no index {idx} (published entry '{e['id']}')")
        v = v[j]
    return v


def _num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check_entry(e: dict, reproduced: Any) -> dict:
    """Compare one published entry with its reproduced value; returns a report row."""
    p = e["value"]
    tol = {"abs": float(e["tolerance"].get("abs", 0.0)), "rel": float(e["tolerance"].get("rel", 0.0))}
    mode = e.get("compare", "value")
    abs_diff = rel_diff = None
    if mode == "bool":
        ok = isinstance(reproduced, bool) and reproduced == p
    elif p is None:  # printed "infinite": JSON null on both sides
        ok = reproduced is None
    elif isinstance(p, list):
        ok = isinstance(reproduced, list) and len(reproduced) == len(p) and all(
            _num(r) and _num(q) and abs(r - q) <= tol["abs"] + tol["rel"] * abs(q) for r, q in zip(reproduced, p))
        if isinstance(reproduced, list) and len(reproduced) == len(p) and all(map(_num, reproduced)):
            abs_diff = max((abs(r - q) for r, q in zip(reproduced, p)), default=0.0)
    elif _num(p) and _num(reproduced) and math.isfinite(reproduced):
        abs_diff = abs(reproduced - p)
        rel_diff = abs_diff / abs(p) if p != 0 else None
        bound = tol["abs"] + tol["rel"] * abs(p)
        if mode == "le":
            ok = reproduced <= p + bound
        elif mode == "ge":
            ok = reproduced >= p - bound
        else:
            ok = abs_diff <= bound
    else:
        ok = False
    if ok:
        status = "reproduced"
    elif str(e.get("deviation", "")).strip():
        status = "deviation"
    else:
        status = "failed"
    return {
        "id": e["id"], "result": e["result"], "quantity": e["quantity"], "source": e["source"],
        "kind": e["kind"], "fit": e.get("fit"), "published": p, "printed": str(e["printed"]), "reproduced": reproduced,
        "unit": e.get("unit", ""), "compare": mode, "tolerance": tol, "reason": e["reason"],
        "deviation": e.get("deviation", ""), "abs_diff": abs_diff, "rel_diff": rel_diff, "status": status,
    }


def check_result(paper: str, result: str, published_path, summary_path, entries=None) -> list[dict]:
    """Rows for every published entry of ``paper/result`` against its summary.

    A missing summary gives ``missing`` rows; a summary with ``status: failed`` gives
    ``failed`` rows carrying its message. ``entries`` (already loaded from
    ``published_path``) spares a caller that checks many results re-parsing the file.
    """
    from replicate.io.tables import read_summary

    rows = []
    if entries is None:
        entries = load_published(published_path)
    ents = [e for e in entries if e["result"] == result]
    summary_path = Path(summary_path)
    summary = read_summary(summary_path) if summary_path.is_file() else None
    for e in ents:
        if summary is None:
            row = check_entry(e, None)
            row.update(status="missing", reproduced=None, abs_diff=None, rel_diff=None)
        elif summary["status"] == "failed":
            row = check_entry(e, None)
            row.update(status="failed", reproduced=None, deviation=f"computation failed: {summary.get('message', '')}")
        else:
            row = check_entry(e, _pick(summary["values"], e, summary_path))
        row["paper"] = paper
        rows.append(row)
    return rows


def apply_errata(row: dict, erratum: dict | None) -> dict:
    """The errata rule: a row outside its tolerance (``failed`` with a computed value) that an
    erratum explains (:meth:`replicate.paperdata.PaperData.erratum_of`) is a ``deviation``
    whose explanation is the erratum (printed, right, source); ``row["erratum"]`` names it
    (None when no erratum explains the row). Returns the row, changed in place."""
    row["erratum"] = erratum["id"] if erratum else None
    if row["status"] == "failed" and erratum and row["reproduced"] is not None:
        row["status"] = "deviation"
        row["deviation"] = (f"erratum {erratum['id']} ({erratum['source']}): printed {erratum['printed']}; "
                            f"right: {erratum['right']}")
    return row
