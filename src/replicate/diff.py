"""Compare two logged runs: MCAP files, results trees, summaries or reports.

``python -m replicate diff A B`` decides the mode from its arguments:

- two MCAP files (any MCAP with JSON messages, not only this project's): every channel
  and field of the decoded messages, ``log_time`` included, sample by sample in log
  order; the first divergence is reported as its index and side A's log time [s];
- two directories (results trees): every matching ``*.mcap`` and ``summary.json`` below
  them (figures, reports, logs, check files, provenance and MCAP metadata are ignored); a
  file present on one side only is a difference;
- two ``summary.json`` files: ``status`` and every element of ``values``;
- two ``report.json`` files: rows (keyed by paper and published id) whose status changed
  or whose reproduced value moved beyond the tolerance, plus rows added or removed.

Two numbers ``a`` and ``b`` agree when ``|a - b| <= atol + rtol * max(|a|, |b|)`` (the
symmetric form, so ``diff A B`` and ``diff B A`` agree); ``null``/NaN agrees only with
``null``/NaN. The defaults (``rtol = 1e-9``, ``atol = 1e-12``) flag any real change
(DESIGN.md, Contracts). Bytes and metadata are never compared.

``--html OUT.html`` (:mod:`replicate.diff_html`) also writes one self-contained page of the
same comparison (verdict and status changes, summary values, overlays of the changed time
series, provenance), from the same single read of each file; the terminal output and the
exit code do not change.

When the numerical environments of the two sides differ (``provenance.numerics`` of the
summaries in tree and summary mode, of the logs' ``provenance`` metadata in MCAP mode, of the
reports in report mode: BLAS library, kernel and threads, NumPy's CPU features, the
``OPENBLAS_*``/``NPY_*`` variables), one line before the verdict says so (``note: numerics
differ: A ..., B ...; values may differ at round-off``; ``--json``: ``numerics_note``). It
never changes the exit code.

``--tolerances FILE`` (:func:`load_tolerances`; ``workflow/diff-tolerances.yaml``, schema
``workflow/schemas/diff-tolerances.schema.json``) declares tolerances per field: rules
``{key, rtol, atol, reason}`` whose key globs match the field keys below. The first rule that
matches a numeric element is its rule, and the element is equal when it is within that rule's
tolerances or within ``--rtol``/``--atol`` (a rule only widens); an element no rule matches
keeps ``--rtol``/``--atol``. A field key is ``<file>:<field path>`` with ``<file>`` the last
three components of the file's path on side A (``<paper>/<result>/<name>`` in a results tree):

- a summary value, element by element: ``forbes2011/table2/summary.json:values.h_optimized[2][0]``
  (``[i]`` a list index, ``.name`` a mapping key: ``values.starts.eq7.J2``);
- an MCAP field, the whole column: ``forbes2011/table2/responses_optimized.mcap:/n5_nominal.u``
  (``<topic>.<field>``, the topic verbatim, e.g. ``/forbes2011.forbes2011_full_order_alpha``).

In a key glob ``*`` matches any run of characters (``/``, ``.``, ``[`` and ``]`` included) and
``?`` one character; every other character is literal. Never toleranced: strings, booleans,
``null``/NaN against a number, integers on both sides (counts), shapes and lengths, a
summary's ``status``, ``log_time`` (an MCAP reader decodes booleans as 0/1: a rule on such a
field would treat it as a number), and in tree mode the trees' ``report.json``, whose row
statuses and claim verdicts ``--tolerances`` also compares, exactly. The table says how many
fields were within a declared tolerance and by which rule (``--json``: each row's
``tolerance_rules`` and ``absorbed``, the document's ``tolerances``). Without ``--tolerances``
the comparison is unchanged; two ``report.json`` files take no tolerances file.

Exit codes: 0 within tolerance, 1 a difference, 2 bad input (one line on stderr).
"""
from __future__ import annotations

import functools
import json
import math
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from replicate.errors import InputError

__all__ = ["DiffError", "Rule", "Tolerances", "load_tolerances", "glob_regex", "diff_logs", "diff_summaries",
           "diff_reports", "diff_trees", "diff_paths", "walk_paths", "compare_report_rows", "row_changes", "row_key",
           "read_report", "numerics_of", "numerics_core", "label_options", "fmt", "numerics_note", "format_table",
           "print_doc", "main"]

#: Directory names a tree walk never enters (outputs that are not results).
IGNORED_DIRS = {"logs", "figures", ".snakemake", "__pycache__"}


class DiffError(InputError):
    """Bad input to ``diff`` (missing, truncated or unrecognized file); one line."""


# --------------------------------------------------------------------------- tolerances file
#: JSON Schema of a ``--tolerances`` file
TOLERANCES_SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "diff-tolerances.schema.json"


def glob_regex(pattern: str) -> re.Pattern:
    """The regular expression of a key glob: ``*`` any run of characters (separators and
    brackets included), ``?`` one character, every other character literal."""
    return re.compile("".join(".*" if c == "*" else "." if c == "?" else re.escape(c) for c in pattern) + r"\Z",
                      re.S)


@dataclass(frozen=True)
class Rule:
    """One rule of a tolerances file.

    Attributes
    ----------
    index : int
        Position in the file's ``rules`` (from 0), as messages and ``--json`` name it.
    key : str
        Glob over field keys (``<paper>/<result>/<file>:<field path>``).
    rtol : float
        Relative tolerance [-] of the symmetric test ``|a - b| <= atol + rtol max(|a|, |b|)``.
    atol : float
        Absolute tolerance [unit of the field].
    reason : str
        Why the field may differ by that much.
    """

    index: int
    key: str
    rtol: float
    atol: float
    reason: str
    pattern: re.Pattern = field(repr=False, compare=False)
    undetermined: bool = False
    """An ``undetermined: true`` rule: the fields record what the method does not determine,
    an optimizer's path (iteration and evaluation counts, its messages, a history and its
    length) or a property of the one member of a flat valley the search returned; they are
    not compared at all (values, counts, texts or lengths). Statuses and verdicts still are."""


@dataclass
class Tolerances:
    """The rules of a tolerances file (:func:`load_tolerances`); :meth:`match` gives the first
    rule whose key glob matches a field key."""

    path: str
    rules: tuple[Rule, ...]
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def match(self, key: str) -> Rule | None:
        """The first rule whose glob matches ``key`` (None: the command-line tolerances apply)."""
        try:
            return self._cache[key]
        except KeyError:
            rule = self._cache[key] = next((r for r in self.rules if r.pattern.match(key)), None)
            return rule


@functools.lru_cache(maxsize=1)
def _tolerances_validator():
    import jsonschema

    return jsonschema.Draft202012Validator(json.loads(TOLERANCES_SCHEMA.read_text()))


def _schema_problem(doc) -> str | None:
    """The first problem of ``doc`` against the tolerances schema, as ``where: what`` (None: valid).
    Of several, the one in the earliest rule is named."""
    from jsonschema.exceptions import best_match

    errors = list(_tolerances_validator().iter_errors(doc))
    if not errors:
        return None

    def rule_of(e):
        p = list(e.absolute_path)
        return p[1] if len(p) >= 2 and p[0] == "rules" and isinstance(p[1], int) else -1

    first = min(map(rule_of, errors))
    err = best_match(e for e in errors if rule_of(e) == first)
    path = list(err.absolute_path)
    if first >= 0:
        key = doc["rules"][first].get("key") if isinstance(doc["rules"][first], dict) else None
        where = f"rule {first}" + (f" ({key})" if isinstance(key, str) else "")
        name = ".".join(map(str, path[2:]))
    else:
        where, name = "top level", ".".join(map(str, path))
    inst = err.instance
    if err.validator == "required" and isinstance(inst, dict):
        missing = [k for k in err.validator_value if k not in inst]
        what = "missing key" + ("s " if len(missing) > 1 else " ") + ", ".join(f"'{k}'" for k in missing)
    elif err.validator == "additionalProperties" and isinstance(inst, dict):
        known = sorted(err.schema.get("properties", {}))
        extra = sorted(k for k in inst if k not in known)
        what = f"unknown key '{extra[0]}' (allowed: {', '.join(known)})"
    elif err.validator == "type" and not path:
        what = f"needs a mapping {{rules: [{{key, rtol, atol, reason}}, ...]}}, not a {type(inst).__name__}"
    elif err.validator == "type" and isinstance(inst, str) and _parses_as_float(inst):
        what = f"{name} is the text '{inst}', not a number (YAML reads 1e-5 as text: write 1.0e-5)"
    elif err.validator == "pattern" and name == "key":
        what = (f"key '{inst}' is not '<paper>/<result>/<file>:<field path>' with <file> summary.json or "
                "<name>.mcap (a glob: * any characters, ? one)")
    elif err.validator == "minLength" and name == "reason":
        what = "reason too short: say why (round-off level and its measured size, or the flat-valley coordinate)"
    else:
        what = (f"{name}: " if name else "") + " ".join(err.message.split())[:200]
    return f"{where}: {what}"


def _parses_as_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def load_tolerances(path) -> Tolerances:
    """Read and check a ``--tolerances`` file (``workflow/diff-tolerances.yaml``).

    Parameters
    ----------
    path : path-like
        YAML file ``{rules: [{key, rtol, atol, reason}, ...]}``, checked against
        ``workflow/schemas/diff-tolerances.schema.json``.

    Returns
    -------
    Tolerances
        Its rules in file order (the first matching rule wins).

    Raises
    ------
    DiffError
        One line naming the file, the rule (its index from 0 and key) and the problem: a YAML
        error, a missing or unknown key, a negative or non-finite tolerance, a number written
        as text, a key that is not ``<file>:<field path>``, a summary key outside ``values``,
        a key that repeats an earlier rule's (it could never apply).
    """
    from replicate.params import ParameterError, load_yaml

    path = Path(path)
    try:
        doc = load_yaml(path)
    except ParameterError as exc:
        raise DiffError(str(exc)) from None
    problem = _schema_problem(doc)
    if problem is not None:
        raise DiffError(f"{path}: {problem}")
    rules, seen = [], {}
    for i, r in enumerate(doc["rules"]):
        where = f"{path}: rule {i} ({r['key']})"
        for k in ("rtol", "atol"):
            if not math.isfinite(r[k]):
                raise DiffError(f"{where}: {k} must be finite, got {r[k]}")
        file_part, _, field_part = r["key"].partition(":")
        if file_part.endswith("summary.json") and not field_part.startswith("values"):
            raise DiffError(f"{where}: a summary.json key addresses 'values...' (a summary's status is never "
                            "toleranced)")
        if r["key"] in seen:
            raise DiffError(f"{where}: repeats the key of rule {seen[r['key']]} (the first matching rule wins: "
                            "this one would never apply)")
        seen[r["key"]] = i
        if r.get("undetermined") and (r["rtol"] or r["atol"]):
            raise DiffError(f"{where}: an undetermined rule compares nothing, so its rtol and atol are 0")
        rules.append(Rule(i, r["key"], float(r["rtol"]), float(r["atol"]), r["reason"], glob_regex(r["key"]),
                          bool(r.get("undetermined", False))))
    return Tolerances(str(path), tuple(rules))


def _key_file(root, rel: str = "") -> str:
    """The ``<file>`` part of a field key: the last three components of side A's path
    (``<paper>/<result>/<name>`` for a file of a results tree)."""
    p = Path(os.path.abspath(root))
    if rel:
        p = p / rel
    return "/".join(p.parts[1:][-3:])


def _element_path(key: str, el: str) -> str:
    """``values.<key>`` followed by a flattened element (``[0][1]`` or ``a.b``)."""
    return f"values.{key}" + (el if not el or el.startswith("[") else f".{el}")


# --------------------------------------------------------------------------- numbers
def _close(a: float, b: float, rtol: float, atol: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= atol + rtol * max(abs(a), abs(b))


def _field_stats(a, b, t_ns, rtol: float, atol: float, widen: tuple[float, float] | None = None) -> dict:
    """Max abs / rel difference and first divergence of two aligned numeric arrays.

    ``a`` and ``b`` are numpy arrays of equal shape ``(N,)`` or ``(N, k)``; ``t_ns`` the
    log times [ns] of side A (or None). NaN on both sides is equal; NaN on one side is a
    divergence with an infinite difference. ``widen`` (a rule's ``(rtol, atol)``) also lets
    pass a sample within it.
    """
    import numpy as np

    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    both_nan = nan_a & nan_b
    one_nan = nan_a ^ nan_b
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.abs(a - b)
        inf_eq = np.isinf(a) & np.isinf(b) & (a == b)
        d = np.where(both_nan | inf_eq, 0.0, d)
        d = np.where(one_nan, np.inf, d)
        scale = np.maximum(np.abs(np.where(nan_a, 0, a)), np.abs(np.where(nan_b, 0, b)))
        bound = atol + rtol * scale
        if widen is not None:
            bound = np.maximum(bound, widen[1] + widen[0] * scale)
        bad = d > bound
        rel = np.where(d == 0, 0.0, d / np.where(scale > 0, scale, np.inf))
        rel = np.where(one_nan, np.inf, rel)
    rows_bad = bad.reshape(bad.shape[0], -1).any(axis=1) if bad.ndim > 1 else bad
    n_bad = int(rows_bad.sum())
    first = int(np.argmax(rows_bad)) if n_bad else None
    out = {
        "max_abs": float(d.max()) if d.size else 0.0,
        "max_rel": float(rel.max()) if rel.size else 0.0,
        "n_diverged": n_bad,
        "first_index": first,
        "first_time_s": None,
    }
    if first is not None and t_ns is not None and len(t_ns) > first:
        out["first_time_s"] = float(t_ns[first]) * 1e-9
    return out


def _equal_objects(a, b) -> dict:
    """Stats for non-numeric (object) fields: exact equality per sample."""
    bad = [i for i, (x, y) in enumerate(zip(a, b)) if x != y]
    return {"max_abs": None, "max_rel": None, "n_diverged": len(bad),
            "first_index": bad[0] if bad else None, "first_time_s": None}


def _row(file, channel, field, n_a, n_b, stats, note="") -> dict:
    equal = stats.get("n_diverged", 0) == 0 and n_a == n_b and not note
    return dict({"file": file, "channel": channel, "field": field, "n_a": n_a, "n_b": n_b}, **stats,
                note=note, equal=equal)


def _missing_row(file, channel, field, side: str, n_a=0, n_b=0) -> dict:
    return _row(file, channel, field, n_a, n_b,
                {"max_abs": None, "max_rel": None, "n_diverged": None, "first_index": None,
                 "first_time_s": None}, note=f"only in {side}")


# --------------------------------------------------------------------------- MCAP
MAGIC = b"\x89MCAP0\r\n"


def _read_log(path: Path, metadata: bool = False):
    from replicate.io.mcaplog import LogError, read_log

    path = Path(path)
    if path.is_file():
        with open(path, "rb") as fh:
            head = fh.read(len(MAGIC))
            fh.seek(max(0, path.stat().st_size - len(MAGIC)))
            tail = fh.read()
        if head != MAGIC:
            raise DiffError(f"{path}: not an MCAP file (bad magic)")
        if tail != MAGIC or path.stat().st_size < 2 * len(MAGIC):
            raise DiffError(f"{path}: truncated MCAP file (no closing magic: the write did not finish)")
    try:
        return read_log(path, metadata=metadata)
    except LogError as exc:
        raise DiffError(str(exc)) from None


def diff_logs(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, label: str | None = None,
              tolerances: Tolerances | None = None) -> list[dict]:
    """Field-by-field comparison of two MCAP logs with JSON messages.

    Returns one row per (channel, field), ``log_time`` included: ``max_abs``, ``max_rel``,
    ``n_diverged`` (samples beyond tolerance), ``first_index`` and ``first_time_s`` (the
    log time [s] on side A of the first divergent sample), ``equal``. With ``tolerances``
    (:func:`load_tolerances`) a numeric field matched by a rule is compared with that rule's
    ``rtol``/``atol``, and each row also has ``tolerance_rules`` and ``absorbed`` (see
    :func:`diff_paths`).
    """
    a, b = Path(a), Path(b)
    return _compare_logs(_read_log(a), _read_log(b), label if label is not None else a.name, rtol, atol,
                         tolerances, _key_file(a))


def _tolerance_fields(rules: dict, equal: bool) -> dict:
    """``tolerance_rules`` (``[{rule, key, absorbed}]``: the rules that decided an element that
    differs, with how many elements or samples each let pass that ``--rtol``/``--atol`` would
    not) and ``absorbed`` (equal only thanks to a rule) of one row."""
    used = [{"rule": r.index, "key": r.key, "absorbed": n}
            for r, n in sorted(rules.items(), key=lambda kv: kv[0].index)]
    return {"tolerance_rules": used, "absorbed": equal and any(u["absorbed"] for u in used)}


def _compare_logs(la, lb, label: str, rtol: float, atol: float, tol: Tolerances | None = None,
                  prefix: str = "") -> list[dict]:
    """The rows of :func:`diff_logs` for two decoded logs (:class:`replicate.io.mcaplog.Log`);
    ``tol`` the rules of a tolerances file, ``prefix`` the ``<file>`` part of the field keys."""
    rows = []
    for topic in sorted(set(la.channels) | set(lb.channels)):
        ca, cb = la.channels.get(topic), lb.channels.get(topic)
        if ca is None or cb is None:
            side = "B" if ca is None else "A"
            n = len((ca or cb)["log_time"])
            rows.append(_missing_row(label, topic, "*", side, n if ca else 0, n if cb else 0))
            continue
        t_a = ca["log_time"]
        for name in sorted(set(ca) | set(cb), key=lambda k: (k != "log_time", k)):
            fa, fb = ca.get(name), cb.get(name)
            if fa is None or fb is None:
                rows.append(_missing_row(label, topic, name, "B" if fa is None else "A",
                                         len(fa) if fa is not None else 0, len(fb) if fb is not None else 0))
                continue
            n_a, n_b = len(fa), len(fb)
            n = min(n_a, n_b)
            note = "" if n_a == n_b else f"{n_a} vs {n_b} samples (compared the first {n})"
            xa, xb = fa[:n], fb[:n]
            if name == "log_time":
                xa, xb = xa.astype(float) * 1e-9, xb.astype(float) * 1e-9  # compare in seconds
            if xa.shape[1:] != xb.shape[1:]:
                rows.append(_row(label, topic, name, n_a, n_b,
                                 {"max_abs": None, "max_rel": None, "n_diverged": None, "first_index": None,
                                  "first_time_s": None}, note=f"shape {xa.shape[1:]} vs {xb.shape[1:]}"))
                continue
            used = {}
            if xa.dtype == object or xb.dtype == object:
                stats = _equal_objects(list(xa), list(xb))
            else:
                stats = _field_stats(xa, xb, t_a, rtol, atol)
                rule = tol.match(f"{prefix}:{topic}.{name}") if tol is not None and name != "log_time" else None
                if rule is not None and stats["max_abs"] != 0:  # log_time (the time base) is never toleranced
                    n_default = stats["n_diverged"]
                    stats = _field_stats(xa, xb, t_a, rtol, atol, widen=(rule.rtol, rule.atol))
                    used[rule] = max(0, n_default - stats["n_diverged"])
            if n_a != n_b and stats["first_index"] is None:
                longer = t_a if n_a > n_b else cb["log_time"]
                stats["first_index"] = n
                stats["first_time_s"] = float(longer[n]) * 1e-9 if n < len(longer) else None
            rows.append(_row(label, topic, name, n_a, n_b, stats, note))
            if tol is not None:
                rows[-1].update(_tolerance_fields(used, rows[-1]["equal"]))
    if tol is not None:
        for r in rows:
            r.setdefault("tolerance_rules", [])
            r.setdefault("absorbed", False)
    return rows


# --------------------------------------------------------------------------- summaries
def _flatten(x, prefix: str, out: dict) -> None:
    """``{"k": [[1, 2]]}`` -> ``{"k[0][0]": 1, "k[0][1]": 2}`` (dict keys joined by '.')."""
    if isinstance(x, dict):
        for k in sorted(x):
            _flatten(x[k], f"{prefix}.{k}" if prefix else str(k), out)
    elif isinstance(x, list):
        if not x:
            out[prefix] = []
        for i, v in enumerate(x):
            _flatten(v, f"{prefix}[{i}]", out)
    else:
        out[prefix] = x


def _num(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _compare_values(va: dict, vb: dict, label: str, channel: str, rtol: float, atol: float,
                    tol: Tolerances | None = None, prefix: str = "") -> list[dict]:
    """One row per top-level key of two ``values`` mappings (elements flattened); ``tol`` the
    rules of a tolerances file, ``prefix`` the ``<file>`` part of the field keys."""
    rows = []
    for key in sorted(set(va) | set(vb)):
        if key not in va or key not in vb:
            rows.append(_missing_row(label, channel, key, "B" if key not in va else "A"))
            if tol is not None:
                rows[-1].update(tolerance_rules=[], absorbed=False)
            continue
        used: dict = {}
        fa, fb = {}, {}
        _flatten(va[key], "", fa)
        _flatten(vb[key], "", fb)
        stats = {"max_abs": 0.0, "max_rel": 0.0, "n_diverged": 0, "first_index": None, "first_time_s": None}
        notes = []

        def undetermined(el):
            r = tol.match(f"{prefix}:{_element_path(key, el)}") if tol is not None else None
            return r if r is not None and r.undetermined else None

        extra = set(fa) ^ set(fb)
        undetermined_only = bool(extra) and all(undetermined(el) is not None for el in extra)
        if extra and not undetermined_only:
            notes.append(f"shape differs ({len(fa)} vs {len(fb)} elements)")
        for el in extra if undetermined_only else ():
            rule = undetermined(el)
            used[rule] = used.get(rule, 0) + 1
        for i, el in enumerate(k for k in fa if k in fb):
            x, y = fa[el], fb[el]
            rule = undetermined(el) if x != y or type(x) is not type(y) else None
            if rule is not None:  # not determined: not compared
                used[rule] = used.get(rule, 0) + 1
                continue
            xn = float("nan") if x is None else x
            yn = float("nan") if y is None else y
            if _num(xn) and _num(yn):
                ok = _close(float(xn), float(yn), rtol, atol)
                # a rule decides a float that differs; a count (int on both sides) and null never
                rule = (tol.match(f"{prefix}:{_element_path(key, el)}")
                        if tol is not None and x != y and x is not None and y is not None
                        and not (isinstance(x, int) and isinstance(y, int)) else None)
                if rule is not None:  # a rule widens: what --rtol/--atol let pass stays equal
                    within = ok or _close(float(xn), float(yn), rule.rtol, rule.atol)
                    used[rule] = used.get(rule, 0) + int(within and not ok)
                    ok = within
                if not (math.isnan(xn) and math.isnan(yn)):
                    d = math.inf if (math.isnan(xn) or math.isnan(yn)) else (
                        0.0 if xn == yn else abs(xn - yn))
                    s = max(abs(xn), abs(yn)) if not (math.isnan(xn) or math.isnan(yn)) else 0.0
                    r = 0.0 if d == 0 else (d / s if s > 0 else math.inf)
                    stats["max_abs"] = max(stats["max_abs"], d)
                    stats["max_rel"] = max(stats["max_rel"], r)
            else:
                ok = x == y and type(x) is type(y)
            if not ok:
                stats["n_diverged"] += 1
                if stats["first_index"] is None:
                    stats["first_index"] = i
                    if el:
                        notes.append(f"first at {key}{el}")
        rows.append(_row(label, channel, key, len(fa), len(fb), stats, "; ".join(notes)))
        if undetermined_only and stats["n_diverged"] == 0 and not notes:
            rows[-1]["equal"] = True  # lengths differ only in what is declared undetermined
        if tol is not None:
            rows[-1].update(_tolerance_fields(used, rows[-1]["equal"]))
    return rows


def _read_json(path: Path) -> Any:
    if not path.is_file():
        raise DiffError(f"{path}: no such file")
    try:
        return json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DiffError(f"{path}: not valid JSON ({str(exc).splitlines()[0]})") from None


def _summary(path: Path) -> dict:
    from replicate.io.tables import SummaryError, read_summary

    try:
        return read_summary(path)
    except SummaryError as exc:
        raise DiffError(str(exc)) from None


def diff_summaries(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, label: str | None = None,
                   tolerances: Tolerances | None = None) -> list[dict]:
    """Compare ``status`` and every element of ``values`` of two summaries (never provenance);
    ``tolerances`` as in :func:`diff_logs` (never for ``status``)."""
    a, b = Path(a), Path(b)
    return _compare_summaries(_summary(a), _summary(b), label if label is not None else a.name, rtol, atol,
                              tolerances, _key_file(a))


def _compare_summaries(sa: dict, sb: dict, label: str, rtol: float, atol: float, tol: Tolerances | None = None,
                       prefix: str = "") -> list[dict]:
    """The rows of :func:`diff_summaries` for two loaded summaries."""
    rows = []
    st = {"max_abs": None, "max_rel": None, "n_diverged": int(sa["status"] != sb["status"]),
          "first_index": None, "first_time_s": None}
    rows.append(_row(label, "summary", "status", 1, 1, st,
                     "" if sa["status"] == sb["status"] else f"{sa['status']} vs {sb['status']}"))
    if tol is not None:
        rows[-1].update(tolerance_rules=[], absorbed=False)
    rows += _compare_values(sa["values"], sb["values"], label, "values", rtol, atol, tol, prefix)
    return rows


# --------------------------------------------------------------------------- reports
def read_report(path: Path) -> dict:
    doc = _read_json(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("rows"), list) or not all(
            isinstance(r, dict) and "paper" in r and "status" in r for r in doc["rows"]):
        raise DiffError(f"{path}: not a report.json (needs 'rows': [{{paper, status, ...}}])")
    return doc


def row_key(r: dict) -> str:
    return f"{r['paper']}/{r.get('id') or (r.get('result', '') + ':' + r.get('quantity', ''))}"


def _beyond_row_tolerance(row: dict, max_abs) -> bool | None:
    """Whether a change of ``max_abs`` exceeds the row's own tolerance (abs + rel |published|);
    None when that cannot be said (non-numeric value or no tolerance in the row)."""
    tol, p = row.get("tolerance"), row.get("published")
    if not isinstance(tol, dict) or max_abs is None:
        return None
    scale = max((abs(q) for q in (p if isinstance(p, list) else [p]) if _num(q)), default=None)
    if scale is None:
        return None
    return max_abs > float(tol.get("abs", 0)) + float(tol.get("rel", 0)) * scale


def diff_reports(a, b, *, rtol: float = 1e-9, atol: float = 1e-12) -> list[dict]:
    """Rows of two ``report.json`` files whose status or reproduced value changed.

    Returns one entry per row present in either report: ``key``, ``status_a``,
    ``status_b``, ``reproduced_a``, ``reproduced_b``, ``max_abs``, ``max_rel``,
    ``changed`` (status changed, value moved beyond ``atol``/``rtol``, or the row is on
    one side only), ``beyond_row_tolerance`` (whether the move also exceeds the row's
    published tolerance; None where that is not defined) and ``note``.
    """
    return compare_report_rows(read_report(Path(a))["rows"], read_report(Path(b))["rows"], rtol=rtol, atol=atol)


def row_changes(sides: dict, rtol: float, atol: float) -> dict:
    """The row and verdict changes between two sides' report rows and claims (``sides``:
    ``{"A": {"rows", "claims"}, "B": ...}``): ``{"status": rows whose status changed,
    "beyond": rows changed beyond their published tolerance, "within": changed within it
    (each largest relative change first), "claims": claims whose verdict changed, with the
    moved rows among their evidence}``. What ``diff --html`` shows first."""
    rows_a, rows_b = sides["A"].get("rows", []), sides["B"].get("rows", [])
    entries = compare_report_rows(rows_a, rows_b, rtol=rtol, atol=atol)
    ref = {row_key(r): r for r in rows_a}
    ref.update({row_key(r): r for r in rows_b})
    status, beyond, within = [], [], []
    for e in entries:
        e = dict(e, row=ref[e["key"]])
        if e["status_a"] != e["status_b"]:
            status.append(e)
        elif e["changed"]:
            (within if e.get("beyond_row_tolerance") is False else beyond).append(e)
    moved = {e["key"]: e for e in status + beyond + within}
    for group in (beyond, within):
        group.sort(key=lambda e: (-(e["max_rel"] if e["max_rel"] is not None else math.inf), e["key"]))
    ca = {f"{c['paper']}/{c['id']}": c for c in sides["A"].get("claims", [])}
    cb = {f"{c['paper']}/{c['id']}": c for c in sides["B"].get("claims", [])}
    claims = []
    for key in sorted(set(ca) | set(cb)):
        x, y = ca.get(key), cb.get(key)
        if (x or {}).get("verdict") != (y or {}).get("verdict"):
            c = y or x
            ev = [moved[f"{c['paper']}/{r}"] for r in c.get("evidence", []) if f"{c['paper']}/{r}" in moved]
            claims.append({"key": key, "claim": c, "verdict_a": x and x["verdict"], "verdict_b": y and y["verdict"],
                           "why_a": (x or {}).get("why", ""), "why_b": (y or {}).get("why", ""), "evidence": ev})
    return {"claims": claims, "status": status, "beyond": beyond, "within": within}


def compare_report_rows(rows_a: list[dict], rows_b: list[dict], *, rtol: float = 1e-9,
                        atol: float = 1e-12) -> list[dict]:
    """The entries of :func:`diff_reports` for two lists of report rows (``report.json``
    ``rows``, or :func:`replicate.report.collect` ``rows``)."""
    ra = {row_key(r): r for r in rows_a}
    rb = {row_key(r): r for r in rows_b}
    out = []
    for key in sorted(set(ra) | set(rb)):
        x, y = ra.get(key), rb.get(key)
        if x is None or y is None:
            r = x or y
            out.append({"key": key, "quantity": r.get("quantity", ""), "status_a": x and x["status"],
                        "status_b": y and y["status"], "reproduced_a": x and x.get("reproduced"),
                        "reproduced_b": y and y.get("reproduced"), "max_abs": None, "max_rel": None,
                        "changed": True, "note": f"only in {'A' if y is None else 'B'}"})
            continue
        vrows = _compare_values({"v": x.get("reproduced")}, {"v": y.get("reproduced")}, "", "", rtol, atol)
        v = vrows[0]
        notes = []
        if x["status"] != y["status"]:
            notes.append(f"status {x['status']} -> {y['status']}")
        material = _beyond_row_tolerance(y, v["max_abs"])
        if not v["equal"]:
            notes.append("value changed beyond --atol/--rtol" + {
                True: " and by more than the row's published tolerance",
                False: " (by less than the row's published tolerance)", None: ""}[material])
        out.append({"key": key, "quantity": x.get("quantity", ""), "status_a": x["status"],
                    "status_b": y["status"], "reproduced_a": x.get("reproduced"),
                    "reproduced_b": y.get("reproduced"), "max_abs": v["max_abs"], "max_rel": v["max_rel"],
                    "beyond_row_tolerance": material if not v["equal"] else False,
                    "changed": bool(notes), "note": "; ".join(notes)})
    return out


# --------------------------------------------------------------------------- trees
def _tree_files(root: Path) -> dict[str, str]:
    """``{relative path: "mcap" | "summary"}`` of the comparable files under ``root``
    (hidden directories and :data:`IGNORED_DIRS` are not entered)."""
    import os

    found = {}
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d not in IGNORED_DIRS and not d.startswith("."))
        for name in sorted(filenames):
            if name.startswith("."):
                continue
            rel = (Path(dirpath) / name).relative_to(root).as_posix()
            if name.endswith(".mcap"):
                found[rel] = "mcap"
            elif name == "summary.json":
                found[rel] = "summary"
    return found


def diff_trees(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, tolerances: Tolerances | None = None) -> list[dict]:
    """Compare every matching ``*.mcap`` and ``summary.json`` under two results trees; with
    ``tolerances`` also the row statuses and claim verdicts of their ``report.json``
    (:func:`diff_paths`)."""
    return _diff_trees(Path(a), Path(b), rtol, atol, tol=tolerances)


def _read_pair(read, a: Path, b: Path, rel: str, errors: list | None):
    """``read(a), read(b)``; with ``errors`` (a list), an unreadable side is appended to it as
    ``{"file", "side", "message"}`` and ``None`` returned instead of raising."""
    out = []
    for side, path in (("A", a), ("B", b)):
        try:
            out.append(read(path))
        except DiffError as exc:
            if errors is None:
                raise
            errors.append({"file": rel, "side": side, "message": str(exc)})
            out.append(None)
    return None if None in out else tuple(out)


def _claims(doc: dict, path: Path) -> list[dict]:
    claims = doc.get("claims", [])
    if not isinstance(claims, list) or not all(isinstance(c, dict) and {"paper", "id", "verdict"} <= set(c)
                                               for c in claims):
        raise DiffError(f"{path}: not a report.json (its 'claims' need paper, id and verdict)")
    return claims


#: The file name of a tree's report (compared by status and verdict with ``--tolerances``).
REPORT = "report.json"


def _compare_statuses(a: Path, b: Path, errors: list | None = None) -> list[dict]:
    """Rows of the row statuses and claim verdicts of two trees' ``report.json``: one row
    ``report.json / rows / status`` and one ``report.json / claims / verdict``, each different
    when any row or claim changed or is on one side only (never toleranced). A report on one
    side only is a difference; none on either side gives no rows."""
    pa, pb = a / REPORT, b / REPORT
    if not pa.is_file() and not pb.is_file():
        return []
    if not pa.is_file() or not pb.is_file():
        return [dict(_missing_row(REPORT, "*", "*", "B" if not pa.is_file() else "A"), tolerance_rules=[],
                     absorbed=False)]
    pair = _read_pair(read_report, pa, pb, REPORT, errors)
    if pair is None:
        return []
    ra, rb = pair
    out = []
    for channel, attr, xs, ys, keyf in (
            ("rows", "status", ra["rows"], rb["rows"], row_key),
            ("claims", "verdict", _claims(ra, pa), _claims(rb, pb), lambda c: f"{c['paper']}/{c['id']}")):
        va, vb = {keyf(x): x.get(attr) for x in xs}, {keyf(y): y.get(attr) for y in ys}
        bad = [f"{k}: {va[k]} -> {vb[k]}" for k in sorted(set(va) & set(vb)) if va[k] != vb[k]]
        bad += [f"{k}: only in {'A' if k in va else 'B'}" for k in sorted(set(va) ^ set(vb))]
        note = "; ".join(bad[:3]) + (f"; and {len(bad) - 3} more" if len(bad) > 3 else "")
        stats = {"max_abs": None, "max_rel": None, "n_diverged": len(bad), "first_index": None, "first_time_s": None}
        out.append(dict(_row(REPORT, channel, attr, len(va), len(vb), stats, note), tolerance_rules=[],
                        absorbed=False))
    return out


def _diff_trees(a: Path, b: Path, rtol: float, atol: float, *, visit=None, errors: list | None = None,
                metadata: bool = False, tol: Tolerances | None = None) -> list[dict]:
    """:func:`diff_trees`, reading each file once: ``visit(rel, kind, obj_a, obj_b, rows)``
    (when given) sees the decoded pair (``Log`` or summary dict) and its rows; ``errors``
    collects unreadable files instead of raising (see :func:`_read_pair`); ``tol`` the rules
    of a tolerances file (then the reports' statuses and verdicts are compared too)."""
    fa, fb = _tree_files(a), _tree_files(b)
    if not fa and not fb:
        raise DiffError(f"{a} and {b}: no *.mcap or summary.json files to compare")
    rows = [] if tol is None else _compare_statuses(a, b, errors)
    for rel in sorted(set(fa) | set(fb)):
        if rel not in fa or rel not in fb:
            rows.append(_missing_row(rel, "*", "*", "B" if rel not in fa else "A"))
            if tol is not None:
                rows[-1].update(tolerance_rules=[], absorbed=False)
            continue
        kind = fa[rel]
        read = (lambda p: _read_log(p, metadata)) if kind == "mcap" else _summary
        pair = _read_pair(read, a / rel, b / rel, rel, errors)
        if pair is None:
            continue
        compare = _compare_logs if kind == "mcap" else _compare_summaries
        file_rows = compare(*pair, rel, rtol, atol) if tol is None else compare(*pair, rel, rtol, atol, tol,
                                                                                  _key_file(a, rel))
        if visit is not None:
            visit(rel, kind, *pair, file_rows)
        rows += file_rows
    return rows


# --------------------------------------------------------------------------- numerics
#: Keys of ``provenance.numerics`` that decide whether two sides computed alike.
NUMERICS_KEYS = ("libraries", "numpy_simd", "env")


def numerics_of(kind: str, x) -> dict | None:
    """``provenance.numerics`` of a decoded summary, report or MCAP log (None: not recorded)."""
    if kind == "mcap":
        n = ((getattr(x, "metadata", None) or {}).get("provenance") or {}).get("numerics")
        if isinstance(n, str):
            try:
                n = json.loads(n)
            except ValueError:
                return None
    else:
        n = ((x or {}).get("provenance") or {}).get("numerics") if isinstance(x, dict) else None
    return n if isinstance(n, dict) else None


def numerics_core(n: dict | None):
    return None if n is None else {k: n.get(k) for k in NUMERICS_KEYS}


def label_options(a: dict | None, b: dict | None) -> dict:
    """What :func:`replicate.io.provenance.numerics_label` should add to tell ``a`` from ``b``:
    NumPy's CPU features when they differ, the variables that differ."""
    if not (a and b):
        return {}
    ea, eb = a.get("env") or {}, b.get("env") or {}
    return {"simd": a.get("numpy_simd") != b.get("numpy_simd"),
            "env": sorted(k for k in set(ea) | set(eb) if ea.get(k) != eb.get(k))}


def numerics_note(pairs: list[tuple[str, dict | None, dict | None]], *, count: bool = False) -> str | None:
    """The one-line note on two sides' numerics, or None when they agree.

    ``pairs`` holds ``(file, numerics A, numerics B)`` (None: not recorded); pairs with
    nothing recorded on either side are left out. The first pair that differs is described
    (its libraries; NumPy's CPU features and the variables too when those differ); ``count``
    adds how many of the pairs differ (tree mode).
    """
    from replicate.io.provenance import numerics_label

    known = [(rel, a, b) for rel, a, b in pairs if a is not None or b is not None]
    differ = [(rel, a, b) for rel, a, b in known if numerics_core(a) != numerics_core(b)]
    if not differ:
        return None
    _, a, b = differ[0]
    opts = label_options(a, b)
    where = f" in {len(differ)} of {len(known)} files" if count else ""
    return (f"note: numerics differ{where}: A {numerics_label(a, **opts)}, B {numerics_label(b, **opts)}; "
            "values may differ at round-off")


# --------------------------------------------------------------------------- dispatch
def _kind(p: Path) -> str:
    if p.is_dir():
        return "tree"
    if not p.exists():
        raise DiffError(f"{p}: no such file or directory")
    with open(p, "rb") as fh:
        head = fh.read(8)
    if head.startswith(b"\x89MCAP"):
        return "mcap"
    if p.suffix == ".mcap":
        raise DiffError(f"{p}: not an MCAP file (bad magic)")
    if p.suffix == ".json":
        doc = _read_json(p)
        if isinstance(doc, dict) and "rows" in doc:
            return "report"
        if isinstance(doc, dict) and "values" in doc:
            return "summary"
        raise DiffError(f"{p}: JSON that is neither a summary.json nor a report.json")
    raise DiffError(f"{p}: not an MCAP file, results tree, summary.json or report.json")


def diff_paths(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, tolerances=None) -> dict:
    """Compare two paths of the same kind; returns the JSON document ``--json`` prints.

    Parameters
    ----------
    a, b : path-like
        Two MCAP files, results trees, ``summary.json`` or ``report.json`` files.
    rtol, atol : float
        Tolerances [-], [unit of each value] of every field no rule decides.
    tolerances : path-like or Tolerances, optional
        A tolerances file (:func:`load_tolerances`). Its rules decide the numeric fields they
        match; in tree mode the row statuses and claim verdicts of both ``report.json`` are
        compared too. Each row then carries ``tolerance_rules`` (``[{rule, key, absorbed}]``)
        and ``absorbed`` (equal only thanks to a rule), and the document ``tolerances``:
        ``file``, ``n_rules``, ``n_absorbed`` (fields within a declared tolerance), ``by_rule``
        (``[{rule, key, rtol, atol, fields, elements}]``: absorbed fields and elements or
        samples per rule) and ``report`` (what was compared of the reports).

    Returns
    -------
    dict
        ``mode``, ``a``, ``b``, ``rtol``, ``atol``, ``rows``, ``equal``, ``n_compared``,
        ``n_different``, ``numerics_note`` (and ``tolerances``).

    Raises
    ------
    DiffError
        Bad input (one line); ``tolerances`` with two ``report.json`` files.
    """
    return walk_paths(a, b, rtol, atol, tol=tolerances)


def walk_paths(a, b, rtol: float, atol: float, *, visit=None, errors: list | None = None,
                metadata: bool = False, tol=None) -> dict:
    """:func:`diff_paths` with the hooks of :func:`_diff_trees` in every mode (``visit``
    sees the pair of decoded logs, summaries or report documents)."""
    if not (rtol >= 0 and atol >= 0):
        raise DiffError(f"tolerances must be >= 0 (rtol={rtol}, atol={atol})")
    if tol is not None and not isinstance(tol, Tolerances):
        tol = load_tolerances(tol)
    a, b = Path(a), Path(b)
    ka, kb = _kind(a), _kind(b)
    if ka != kb:
        raise DiffError(f"cannot compare a {ka} ({a}) with a {kb} ({b})")
    if ka == "report" and tol is not None:
        raise DiffError(f"--tolerances {tol.path}: two report.json files are compared by status and by each row's "
                        "published tolerance; declared tolerances apply to results trees, summaries and MCAP logs")
    doc = {"mode": ka, "a": str(a), "b": str(b), "rtol": rtol, "atol": atol}
    numerics: list = []  # (file, numerics A, numerics B): the summaries' in a tree, else the inputs'

    def seen(rel, kind, xa, xb, rows):
        if ka != "tree" or kind == "summary":  # a tree's logs carry their summary's numerics
            numerics.append((rel, numerics_of(kind, xa), numerics_of(kind, xb)))
        if visit is not None:
            visit(rel, kind, xa, xb, rows)

    if ka == "report":
        ra, rb = read_report(a), read_report(b)
        rows = compare_report_rows(ra["rows"], rb["rows"], rtol=rtol, atol=atol)
        seen(a.name, "report", ra, rb, rows)
        doc.update(rows=rows, equal=not any(r["changed"] for r in rows),
                   n_compared=len(rows), n_different=sum(r["changed"] for r in rows),
                   numerics_note=numerics_note(numerics))
        return doc
    if ka == "tree":
        rows = _diff_trees(a, b, rtol, atol, visit=seen, errors=errors, metadata=metadata, tol=tol)
    else:
        # an MCAP pair is read with its metadata: the numerics are in its provenance record
        read = (lambda p: _read_log(p, True)) if ka == "mcap" else _summary
        pair = _read_pair(read, a, b, a.name, errors)
        compare = _compare_logs if ka == "mcap" else _compare_summaries
        extra = () if tol is None else (tol, _key_file(a))
        rows = [] if pair is None else compare(*pair, a.name, rtol, atol, *extra)
        if pair is not None:
            seen(a.name, ka, *pair, rows)
    doc.update(rows=rows, equal=all(r["equal"] for r in rows), n_compared=len(rows),
               n_different=sum(not r["equal"] for r in rows),
               numerics_note=numerics_note(numerics, count=ka == "tree"))
    if tol is not None:
        doc["tolerances"] = _tolerance_summary(tol, rows, a, b, ka)
    return doc


def _tolerance_summary(tol: Tolerances, rows: list[dict], a: Path, b: Path, mode: str) -> dict:
    """The document's ``tolerances`` entry (:func:`diff_paths`)."""
    by = {r.index: {"rule": r.index, "key": r.key, "rtol": r.rtol, "atol": r.atol, "fields": 0, "elements": 0}
          for r in tol.rules}
    for row in rows:
        for u in row.get("tolerance_rules", []):
            by[u["rule"]]["elements"] += u["absorbed"]
            by[u["rule"]]["fields"] += int(row["absorbed"] and u["absorbed"] > 0)
    if mode != "tree":
        report = "not compared (no report.json in summary or MCAP mode)"
    elif any(r["file"] == REPORT for r in rows):
        st = {r["channel"]: r for r in rows if r["file"] == REPORT}
        report = (f"compared exactly: {st['rows']['n_a']} row statuses and {st['claims']['n_a']} claim verdicts"
                  if "rows" in st else "report.json on one side only")
    else:
        report = f"not compared: no {REPORT} in {a} or {b}"
    return {"file": tol.path, "n_rules": len(tol.rules), "n_absorbed": sum(r.get("absorbed", False) for r in rows),
            "by_rule": list(by.values()), "report": report}


def fmt(x, spec=".3g") -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return "inf" if math.isinf(x) else format(x, spec)
    if isinstance(x, list):
        s = json.dumps(x)
        return s if len(s) <= 40 else s[:37] + "..."
    return str(x)


def _table(header: list[str], body: list[list[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h) for i, h in enumerate(header)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths)),
             "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in body]
    return "\n".join(line.rstrip() for line in lines)


#: Above this many rows the table lists only the differing ones (``--json`` lists all).
MAX_TABLE_ROWS = 50


def format_table(doc: dict) -> str:
    """A readable table of :func:`diff_paths` output, then the numerics note (when the two
    sides' numerics differ) and a one-line verdict.

    Long comparisons (more than :data:`MAX_TABLE_ROWS` rows) list only the rows that
    differ and say how many equal rows were left out.
    """
    key = "changed" if doc["mode"] == "report" else "equal"
    rows = doc["rows"]
    hidden = 0
    if len(rows) > MAX_TABLE_ROWS:
        keep = [r for r in rows if (r[key] if key == "changed" else not r[key])]
        hidden = len(rows) - len(keep)
        doc = dict(doc, rows=keep)
    lines = [_format_rows(doc)] if doc["rows"] else []
    if hidden:
        lines.append(f"({hidden} equal rows not shown; --json lists every row)")
    tol = doc.get("tolerances")
    if tol is not None:
        lines += _format_tolerances(tol, doc["n_compared"])
    if doc.get("numerics_note"):
        lines.append(doc["numerics_note"])
    lines.append(f"{'equal' if doc['equal'] else 'DIFFERENT'}: {doc['n_different']} of {doc['n_compared']} "
                 f"{'rows' if doc['mode'] == 'report' else 'fields'} differ beyond atol={doc['atol']:g}, "
                 f"rtol={doc['rtol']:g}{' or their declared tolerance' if tol is not None else ''} "
                 f"({doc['mode']} mode)")
    return "\n".join(lines)


def _format_tolerances(tol: dict, n: int) -> list[str]:
    """The lines on a tolerances file: how many fields were within a declared tolerance,
    then each rule that let a field or element pass (its index, tolerances, count, key)."""
    used = [r for r in tol["by_rule"] if r["fields"] or r["elements"]]
    lines = [f"within a declared tolerance ({tol['file']}, {tol['n_rules']} rules): {tol['n_absorbed']} of {n} "
             f"fields, by {len(used)} rule{'s' if len(used) != 1 else ''}" + (":" if used else "")]
    if used:
        body = [[f"rule {r['rule']}", f"rtol={r['rtol']:g}", f"atol={r['atol']:g}",
                 f"{r['fields']} field{'s' if r['fields'] != 1 else ''}",
                 f"({r['elements']} elements)" if r["elements"] != r["fields"] else "", r["key"]] for r in used]
        widths = [max(len(row[i]) for row in body) for i in range(len(body[0]))]
        lines += ["  " + "  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in body]
    if len(used) > 1:
        lines.append("  (a field within several rules counts under each; elements: values or samples let pass)")
    lines.append(f"report.json: {tol['report']}")
    return lines


def _format_rows(doc: dict) -> str:
    if doc["mode"] == "report":
        header = ["row", "status A", "status B", "reproduced A", "reproduced B", "max abs", "max rel", "", "note"]
        body = [[r["key"], fmt(r["status_a"]), fmt(r["status_b"]), fmt(r["reproduced_a"], ".6g"),
                 fmt(r["reproduced_b"], ".6g"), fmt(r["max_abs"]), fmt(r["max_rel"]),
                 "DIFF" if r["changed"] else "ok", r["note"]] for r in doc["rows"]]
    else:
        header = ["file", "channel", "field", "n A", "n B", "max abs", "max rel", "first diverges", "", "note"]
        body = []
        for r in doc["rows"]:
            if r["first_time_s"] is not None:
                first = f"t={r['first_time_s']:.9g} s (#{r['first_index']})"
            elif r["first_index"] is not None:
                first = f"#{r['first_index']}"
            else:
                first = "-"
            verdict = "ok" if r["equal"] else "DIFF"
            if r.get("absorbed"):  # equal within the rules named
                verdict = "rule " + ",".join(str(u["rule"]) for u in r["tolerance_rules"] if u["absorbed"])
            body.append([r["file"], r["channel"], r["field"], str(r["n_a"]), str(r["n_b"]), fmt(r["max_abs"]),
                         fmt(r["max_rel"]), first, verdict, r["note"]])
    return _table(header, body)


def main(args, root=None) -> int:
    """``python -m replicate diff A B [--rtol R] [--atol A] [--tolerances FILE] [--json]
    ``; exit 0/1/2. With ``--html`` the command line runs :func:`replicate.diff_html.main`
    instead (the page, which reads ``root``'s ``data/`` for the report rows of a tree without
    a current ``report.json``; it changes nothing else)."""
    try:
        tol = load_tolerances(args.tolerances) if getattr(args, "tolerances", None) else None
        doc = diff_paths(args.a, args.b, rtol=args.rtol, atol=args.atol, tolerances=tol)
    except DiffError as exc:
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    return print_doc(doc, args.json)


def print_doc(doc: dict, as_json: bool) -> int:
    """Print :func:`diff_paths` output (the table, or ``--json``); returns the exit code (0 or 1)."""
    if as_json:
        from replicate.io.tables import jsonable

        print(json.dumps(jsonable(_json_safe(doc)), indent=2, sort_keys=True, allow_nan=False))
    else:
        print(format_table(doc))
    return 0 if doc["equal"] else 1


def _json_safe(x):
    """Infinite differences (NaN on one side) become the string "inf" in JSON."""
    if isinstance(x, dict):
        return {k: _json_safe(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_json_safe(v) for v in x]
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return x
