"""Compare two logged runs: run directories, MCAP files, results trees, summaries or reports.

``python -m replicate diff A B`` opens, as ``dvc metrics diff`` does, with what changed in the
report (:func:`metrics`): the claims whose verdict changed, the rows whose status changed, the
rows whose value moved beyond their own published tolerance (before, after, tolerance), and
how many moved within it. Then (tree mode) the PNG figures whose bytes differ
(:func:`compare_figures`), then the raw fields of the comparison below, summarized: how many
differ per result and the :data:`MAX_FIELD_ROWS` largest changes (``--fields``: every field).
``--json`` prints the whole document (:func:`diff_paths`; keys ``claims``, ``rows``,
``figures``, ``fields``, ...; docs/formats.md, "Diff"). The rows and claims of a tree are its
``report.json`` when that is at least as new as its summaries, otherwise computed from them with
the project's ``data/`` (:func:`tree_report`); two ``report.json`` give theirs.

The mode follows from the arguments:

- two run directories, each holding ``results/`` and ``figures/`` (the repository root, a
  named run ``runs/NAME``): tree mode on their ``results/``, and their figures compared byte
  by byte (:func:`run_dirs`); a results tree given directly has its parent's ``figures/``;
- two MCAP files (any MCAP with JSON messages, not only this project's): every channel
  and field of the decoded messages, ``log_time`` included, sample by sample in log
  order; the first divergence is reported as its index and side A's log time [s];
- two directories (results trees): every matching ``*.mcap`` and ``summary.json`` below
  them are the fields (figures, reports, logs, check files, provenance and MCAP metadata are
  not); a file present on one side only is a difference;
- two ``summary.json`` files: ``status`` and every element of ``values``;
- two ``report.json`` files: rows (keyed by paper and published id) whose status changed
  or whose reproduced value moved beyond the tolerance, plus rows added or removed.

Two numbers ``a`` and ``b`` agree when ``|a - b| <= atol + rtol * max(|a|, |b|)`` (the
symmetric form, so ``diff A B`` and ``diff B A`` agree); ``null``/NaN agrees only with
``null``/NaN. The defaults (``rtol = 1e-9``, ``atol = 1e-12``) flag any real change
(DESIGN.md, Contracts). The bytes and metadata of logs and summaries are never compared; a
figure's bytes are (a figure is equal when its bytes are).

``--html OUT.html`` (:mod:`replicate.diff_html`) also writes one self-contained page of the
same comparison (verdict and status changes, the changed figures beside each other with their
pixel difference, summary values, overlays of the changed time series, provenance), from the
same single read of each file; the terminal output and the exit code do not change.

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

Exit codes: 0 within tolerance, 1 a difference (a field, a claim's verdict, a row, a figure;
with ``--tolerances`` a row whose status stays is left to its fields), 2 bad input (one line on
stderr).
"""
from __future__ import annotations

import functools
import io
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
           "diff_reports", "diff_trees", "diff_paths", "walk_paths", "compare_report_rows", "metrics", "row_key",
           "read_report", "run_dirs", "tree_report", "report_sides", "png_size", "decode_png", "pixel_difference",
           "compare_figures", "numerics_of", "numerics_core", "label_options", "fmt", "field_score", "numerics_note",
           "verdict_line", "format_table", "print_doc", "main"]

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


def metrics(sides: dict, rtol: float, atol: float) -> dict:
    """What ``diff`` opens with, from two sides' report rows and claims (``sides``: ``{"A":
    {"rows", "claims"}, "B": ...}``, as :func:`report_sides` gives them).

    Returns
    -------
    dict
        ``claims``: the claims whose verdict changed (``key``, ``paper``, ``id``, ``claim`` (the
        statement), ``source``, ``verdict_a``, ``verdict_b``, ``why_a``, ``why_b`` and ``evidence``:
        the rows among its evidence that moved, ``[{key, status_a, status_b, reproduced_a,
        reproduced_b}]``); ``rows``: the rows that changed, those whose status changed first
        (``change`` ``"status"``; a row on one side only is one), then those whose value moved
        beyond their own published tolerance (``"beyond_tolerance"``), then within it
        (``"within_tolerance"``), each group but the first largest relative change first. Each
        row: the entry of :func:`compare_report_rows` plus ``change``, ``paper``, ``id``,
        ``result``, ``unit``, ``published``, ``compare`` (``value``, or ``le``/``ge`` for a
        one-sided row) and ``tolerance`` (the row's own, ``{abs, rel}``);
        ``n_claims``, ``n_rows``: how many claims and rows either side has.
    """
    rows_a, rows_b = sides["A"].get("rows", []), sides["B"].get("rows", [])
    ref = {row_key(r): r for r in rows_a}
    ref.update({row_key(r): r for r in rows_b})
    groups: dict[str, list[dict]] = {"status": [], "beyond_tolerance": [], "within_tolerance": []}
    for e in compare_report_rows(rows_a, rows_b, rtol=rtol, atol=atol):
        if e["status_a"] != e["status_b"]:
            change = "status"
        elif not e["changed"]:
            continue
        else:
            change = "within_tolerance" if e.get("beyond_row_tolerance") is False else "beyond_tolerance"
        r = ref[e["key"]]
        groups[change].append(dict(e, change=change, paper=r["paper"], id=r.get("id"), result=r.get("result"),
                                   unit=r.get("unit", ""), published=r.get("published"),
                                   compare=r.get("compare", "value"), tolerance=r.get("tolerance")))
    for change in ("beyond_tolerance", "within_tolerance"):
        groups[change].sort(key=lambda e: (-(e["max_rel"] if e["max_rel"] is not None else math.inf), e["key"]))
    rows = [e for g in groups.values() for e in g]
    moved = {e["key"]: e for e in rows}
    ca = {f"{c['paper']}/{c['id']}": c for c in sides["A"].get("claims", [])}
    cb = {f"{c['paper']}/{c['id']}": c for c in sides["B"].get("claims", [])}
    claims = []
    for key in sorted(set(ca) | set(cb)):
        x, y = ca.get(key), cb.get(key)
        if (x or {}).get("verdict") == (y or {}).get("verdict"):
            continue
        c = y or x
        ev = [moved[k] for k in (f"{c['paper']}/{r}" for r in c.get("evidence", [])) if k in moved]
        claims.append({"key": key, "paper": c["paper"], "id": c["id"], "claim": c.get("claim", ""),
                       "source": c.get("source", ""), "verdict_a": x and x["verdict"], "verdict_b": y and y["verdict"],
                       "why_a": (x or {}).get("why", ""), "why_b": (y or {}).get("why", ""),
                       "evidence": [{k: e[k] for k in ("key", "status_a", "status_b", "reproduced_a", "reproduced_b")}
                                    for e in ev]})
    return {"claims": claims, "rows": rows, "n_claims": len(set(ca) | set(cb)), "n_rows": len(ref)}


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
    return None if any(x is None for x in out) else tuple(out)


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


# --------------------------------------------------------------------------- runs: report rows and figures
def run_dirs(path) -> tuple[Path, Path | None]:
    """``(results tree, figures directory or None)`` of a directory given as A or B.

    A run directory, one holding ``results/`` (the repository root, ``runs/NAME``), gives its
    ``results/`` and ``figures/``; any other directory is a results tree, whose figures are its
    parent's ``figures/``. The figures directory is None when it does not exist."""
    p = Path(path)
    if (p / "results").is_dir():
        tree, figures = p / "results", p / "figures"
    else:
        tree, figures = p, Path(os.path.normpath(p / os.pardir)) / "figures"
    return tree, (figures if figures.is_dir() else None)


def _newest_summary(tree: Path) -> float:
    return max((p.stat().st_mtime for p in tree.rglob("summary.json")), default=0.0)


def _read_report_doc(path: Path) -> dict:
    """:func:`read_report` with its ``claims`` checked too (paper, id and verdict each)."""
    doc = read_report(path)
    _claims(doc, path)
    return doc


def tree_report(tree: Path, root, papers: tuple) -> tuple[dict | None, str]:
    """``(report document or None, where its rows come from)`` of one results tree.

    Its ``report.json`` when that is at least as new as every ``summary.json`` of the tree;
    otherwise (absent, older, or not a report) the rows and claims :func:`replicate.report.collect`
    computes from the tree's summaries with ``root``'s ``data/`` (in a temporary directory, never
    next to the tree), paper by paper: one paper's bad input leaves the others' rows. None
    without ``root`` or without a paper of the registry."""
    rpath = tree / REPORT
    why = f"no {REPORT}"
    if rpath.is_file():
        if rpath.stat().st_mtime >= _newest_summary(tree):
            try:
                return _read_report_doc(rpath), f"its {REPORT}"
            except DiffError as exc:
                why = f"{REPORT} unusable ({exc})"
        else:
            why = f"{REPORT} older than its newest summary.json"
    if root is None:
        return None, f"{why}; rows not computed (no project data/ to check against)"
    if not papers:
        return None, f"{why}; no paper of the registry in either tree"
    import tempfile

    from replicate import report

    doc: dict = {"rows": [], "claims": []}
    failed = []
    with tempfile.TemporaryDirectory(prefix="replicate-diff-") as tmp:
        (Path(tmp) / "data").symlink_to(Path(root).resolve() / "data")
        (Path(tmp) / "results").symlink_to(tree.resolve())
        for paper in papers:
            try:
                d = report.collect(tmp, (paper,))
            except InputError as exc:  # named by the tree's path, not the temporary one
                failed.append(f"{paper}: rows could not be computed: "
                              + str(exc).replace(str(Path(tmp) / "results"), str(tree)))
                continue
            doc["rows"] += d["rows"]
            doc["claims"] += d["claims"]
    return doc, f"computed from its summaries and {Path(root) / 'data'} ({why})" + "".join(f"; {f}" for f in failed)


def report_sides(a: Path, b: Path, root) -> dict:
    """Both results trees' report rows and claims (:func:`tree_report`) and where they come
    from: ``{"A": doc, "B": doc, "source": {"A": text, "B": text}}`` (a side without rows
    gives empty ``rows`` and ``claims``)."""
    from replicate import registry

    papers = tuple(p for p in registry.papers() if (a / p).is_dir() or (b / p).is_dir())
    (ra, sa), (rb, sb) = tree_report(a, root, papers), tree_report(b, root, papers)
    return {"A": ra or {"rows": [], "claims": []}, "B": rb or {"rows": [], "claims": []},
            "source": {"A": sa, "B": sb}}


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(data: bytes) -> list[int] | None:
    """``[width, height]`` [px] of PNG bytes from their IHDR chunk (None: not a PNG)."""
    if not data.startswith(PNG_SIGNATURE) or len(data) < 24 or data[12:16] != b"IHDR":
        return None
    return [int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")]


def decode_png(data: bytes, name: str = "PNG"):
    """The RGBA pixels of PNG bytes, a ``(height, width, 4)`` uint8 array; a file that does not
    decode is a :class:`DiffError` naming ``name``."""
    import numpy as np
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as im:
            return np.asarray(im.convert("RGBA"))
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise DiffError(f"{name}: not a readable PNG ({exc})") from None


def pixel_difference(ia, ib):
    """``(d, stats)`` of two decoded figures of one size: ``d`` the per-pixel difference, the
    largest absolute difference over the RGBA channels (``(height, width)`` uint8), and
    ``stats`` ``{pixels, pixels_differ, max_abs, box}`` (``box``: ``[x0, y0, x1, y1]``, the
    smallest rectangle holding every differing pixel, inclusive; None when none differs)."""
    import numpy as np

    d = np.abs(ia.astype(np.int16) - ib.astype(np.int16)).max(axis=2).astype(np.uint8)
    ys, xs = np.nonzero(d)
    box = [int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())] if len(xs) else None
    return d, {"pixels": int(d.size), "pixels_differ": int(len(xs)), "max_abs": int(d.max()) if d.size else 0,
               "box": box}


def _png_files(d: Path) -> dict[str, Path]:
    """``{path relative to d: path}`` of the PNG files under ``d`` (hidden entries skipped)."""
    rels = {p.relative_to(d).as_posix(): p for p in sorted(d.rglob("*.png"))}
    return {rel: p for rel, p in rels.items() if not any(part.startswith(".") for part in rel.split("/"))}


def compare_figures(fa: Path | None, fb: Path | None, *, visit=None,
                    errors: list | None = None) -> tuple[list[dict], int, str | None]:
    """The PNG figures of two figures directories whose bytes differ.

    Returns ``(figures, n, note)``: one entry per figure whose bytes differ or that is on one
    side only, ``{file, change ("differs", "only in A", "only in B"), bytes_a, bytes_b,
    size_a, size_b ([width, height] px), pixels, pixels_differ, max_abs, box}`` (the pixel
    fields from :func:`pixel_difference`, None when the sizes differ or one side is absent);
    ``n`` the figures compared (both sides' union); ``note`` why no figure was compared (None
    when they were). ``visit(rel, "figure", bytes A or None, bytes B or None, [entry])`` sees
    each entry; ``errors`` collects a figure that does not decode (as :func:`_read_pair`).
    """
    if fa is None or fb is None:
        missing = " and ".join(s for s, f in (("A", fa), ("B", fb)) if f is None)
        return [], 0, f"not compared: no figures/ beside {missing} (a run directory holds results/ and figures/)"
    if fa.resolve() == fb.resolve():
        return [], 0, f"not compared: A and B share {fa}"
    pa, pb = _png_files(fa), _png_files(fb)
    out = []
    for rel in sorted(set(pa) | set(pb)):
        xa = pa[rel].read_bytes() if rel in pa else None
        xb = pb[rel].read_bytes() if rel in pb else None
        if xa == xb:
            continue
        entry = {"file": rel, "change": "differs" if xa is not None and xb is not None else
                 f"only in {'A' if xb is None else 'B'}", "bytes_a": None if xa is None else len(xa),
                 "bytes_b": None if xb is None else len(xb), "size_a": None if xa is None else png_size(xa),
                 "size_b": None if xb is None else png_size(xb), "pixels": None, "pixels_differ": None,
                 "max_abs": None, "box": None}
        sizes = (entry["size_a"], entry["size_b"])
        if entry["change"] == "differs" and (sizes[0] == sizes[1] or None in sizes):  # no size: decode to say why
            data = {pa[rel]: xa, pb[rel]: xb}
            pair = _read_pair(lambda p: decode_png(data[p], str(p)), pa[rel], pb[rel], f"figures/{rel}", errors)
            if pair is None:
                continue
            entry["size_a"], entry["size_b"] = ([int(x.shape[1]), int(x.shape[0])] for x in pair)
            if pair[0].shape == pair[1].shape:
                entry.update(pixel_difference(*pair)[1])
        out.append(entry)
        if visit is not None:
            visit(rel, "figure", xa, xb, [entry])
    return out, len(set(pa) | set(pb)), None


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


def diff_paths(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, tolerances=None, root=None) -> dict:
    """Compare two paths of the same kind; returns the JSON document ``--json`` prints.

    Parameters
    ----------
    a, b : path-like
        Two run directories or results trees (:func:`run_dirs`), MCAP files, ``summary.json``
        or ``report.json`` files.
    rtol, atol : float
        Tolerances [-], [unit of each value] of every field no rule decides.
    tolerances : path-like or Tolerances, optional
        A tolerances file (:func:`load_tolerances`). Its rules decide the numeric fields they
        match; in tree mode the row statuses and claim verdicts of both ``report.json`` are
        compared too, and a report row whose value moved without changing status is listed but
        no longer a difference (the declared tolerances decide the values). Each field then
        carries ``tolerance_rules`` (``[{rule, key, absorbed}]``) and ``absorbed`` (equal only
        thanks to a rule), and the document ``tolerances``: ``file``, ``n_rules``, ``n_absorbed``
        (fields within a declared tolerance), ``by_rule`` (``[{rule, key, rtol, atol, fields,
        elements}]``: absorbed fields and elements or samples per rule) and ``report`` (what was
        compared of the reports).
    root : path-like, optional
        Project root whose ``data/`` checks a results tree without a current ``report.json``
        (:func:`tree_report`; ``cli`` passes its ``ROOT``); without it such a tree has no rows.

    Returns
    -------
    dict
        ``claims`` (verdicts that changed), ``rows`` (report rows that changed) (both
        :func:`metrics`), ``figures`` (:func:`compare_figures`), ``fields`` (every field
        compared: one row per summary value or MCAP channel field), then ``mode``, ``a``,
        ``b``, ``rtol``, ``atol``, ``equal``, ``n_compared``, ``n_different`` (fields; report
        rows in report mode), ``n_claims``, ``n_rows``, ``n_figures``, ``figures_note``,
        ``sides`` (tree and report modes: each side's ``results``, ``figures`` and ``report``,
        where its rows come from), ``numerics_note`` (and ``tolerances``).

    Raises
    ------
    DiffError
        Bad input (one line); ``tolerances`` with two ``report.json`` files.
    """
    return walk_paths(a, b, rtol, atol, tol=tolerances, root=root)


def walk_paths(a, b, rtol: float, atol: float, *, visit=None, errors: list | None = None,
               metadata: bool = False, tol=None, root=None) -> dict:
    """:func:`diff_paths` with the hooks of :func:`_diff_trees` in every mode (``visit``
    sees the pair of decoded logs, summaries or report documents, and each figure entry of
    :func:`compare_figures`)."""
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
    doc = {"mode": ka, "a": str(a), "b": str(b), "rtol": rtol, "atol": atol, "claims": [], "rows": [],
           "figures": [], "fields": [], "n_claims": 0, "n_rows": 0, "n_figures": 0, "figures_note": None}
    numerics: list = []  # (file, numerics A, numerics B): the summaries' in a tree, else the inputs'

    def seen(rel, kind, xa, xb, rows):
        if ka != "tree" or kind == "summary":  # a tree's logs carry their summary's numerics
            numerics.append((rel, numerics_of(kind, xa), numerics_of(kind, xb)))
        if visit is not None:
            visit(rel, kind, xa, xb, rows)

    if ka == "report":
        ra, rb = _read_report_doc(a), _read_report_doc(b)
        m = metrics({"A": ra, "B": rb}, rtol, atol)
        seen(a.name, "report", ra, rb, m["rows"])
        doc.update(m, equal=not (m["rows"] or m["claims"]), n_compared=m["n_rows"], n_different=len(m["rows"]),
                   sides={s: {"results": None, "figures": None, "report": str(p)} for s, p in (("A", a), ("B", b))},
                   figures_note="not compared (report mode)", numerics_note=numerics_note(numerics))
        return doc
    if ka == "tree":
        (ta, fa), (tb, fb) = run_dirs(a), run_dirs(b)
        rows = _diff_trees(ta, tb, rtol, atol, visit=seen, errors=errors, metadata=metadata, tol=tol)
        sides = report_sides(ta, tb, root)
        doc.update(metrics(sides, rtol, atol))
        figures, n_figures, note = compare_figures(fa, fb, visit=visit, errors=errors)
        doc.update(figures=figures, n_figures=n_figures, figures_note=note,
                   sides={s: {"results": str(t), "figures": None if f is None else str(f), "report": sides["source"][s]}
                          for s, t, f in (("A", ta, fa), ("B", tb, fb))})
    else:
        # an MCAP pair is read with its metadata: the numerics are in its provenance record
        read = (lambda p: _read_log(p, True)) if ka == "mcap" else _summary
        pair = _read_pair(read, a, b, a.name, errors)
        compare = _compare_logs if ka == "mcap" else _compare_summaries
        extra = () if tol is None else (tol, _key_file(a))
        rows = [] if pair is None else compare(*pair, a.name, rtol, atol, *extra)
        if pair is not None:
            seen(a.name, ka, *pair, rows)
        doc["figures_note"] = f"not compared ({ka} mode)"
    # with declared tolerances a report row's value is the fields' to judge; its status never is
    moved = [r for r in doc["rows"] if tol is None or r["change"] == "status"]
    doc.update(fields=rows, equal=all(r["equal"] for r in rows) and not (moved or doc["claims"] or doc["figures"]),
               n_compared=len(rows), n_different=sum(not r["equal"] for r in rows),
               numerics_note=numerics_note(numerics, count=ka == "tree"))
    if tol is not None:
        doc["tolerances"] = _tolerance_summary(tol, rows, *((ta, tb) if ka == "tree" else (a, b)), ka)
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


def _table(header: list[str], body: list[list[str]], indent: str = "") -> str:
    widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h) for i, h in enumerate(header)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths)),
             "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in body]
    return "\n".join((indent + line).rstrip() for line in lines)


#: Results listed in the terminal's summary of the fields (those with the most differing fields)
MAX_FIELD_GROUPS = 12
#: Differing fields listed there, the largest relative change first (``--fields`` lists every field)
MAX_FIELD_ROWS = 10


def field_score(r: dict) -> float:
    """How much a field moved: its max relative difference; a change that has none (one side
    only, other length or shape, text) ranks first."""
    x = r.get("max_rel")
    return math.inf if x is None or (r["n_a"] != r["n_b"]) else float(x)


def _plural(n: int, word: str, many: str | None = None) -> str:
    return f"{n} {word if n == 1 else many or word + 's'}"


def verdict_line(doc: dict) -> str:
    """The diff's last line: equal or DIFFERENT, how many fields (report rows in report mode)
    differ and, in tree mode, the claims, rows and figures that changed."""
    tol = doc.get("tolerances")
    line = (f"{'equal' if doc['equal'] else 'DIFFERENT'}: {doc['n_different']} of {doc['n_compared']} "
            f"{'rows' if doc['mode'] == 'report' else 'fields'} differ beyond atol={doc['atol']:g}, "
            f"rtol={doc['rtol']:g}{' or their declared tolerance' if tol is not None else ''} ({doc['mode']} mode)")
    if doc["mode"] == "tree":
        status = sum(r["change"] == "status" for r in doc["rows"])
        beyond = sum(r["change"] == "beyond_tolerance" for r in doc["rows"])
        also = [x for n, x in ((len(doc["claims"]), _plural(len(doc["claims"]), "claim verdict")),
                               (status, _plural(status, "row status", "row statuses")),
                               (beyond, f"{_plural(beyond, 'row')} beyond tolerance"),
                               (len(doc["figures"]), _plural(len(doc["figures"]), "figure"))) if n]
        if also:
            line += "; changed: " + ", ".join(also)
    return line


def format_table(doc: dict, all_fields: bool = False) -> str:
    """The terminal output of :func:`diff_paths`, metrics first (as ``dvc metrics diff``): the
    claims whose verdict changed, the rows whose status changed, the rows that moved beyond
    their own tolerance (and how many within it), where the rows come from; then the figures
    whose bytes differ; then the fields, summarized (how many differ per result, the
    :data:`MAX_FIELD_ROWS` largest changes), or every one of them with ``all_fields``; then
    the tolerances file's use, the numerics note (when the two sides' numerics differ) and
    the one-line verdict (:func:`verdict_line`). MCAP and summary pairs have no report rows
    and no figures: their output starts with the fields."""
    lines: list[str] = []
    if doc["mode"] in ("tree", "report"):
        lines += _format_metrics(doc)
    if doc["mode"] == "tree":
        lines += _format_figures(doc)
    if doc["mode"] != "report":
        lines += _format_fields(doc, all_fields)
    tol = doc.get("tolerances")
    if tol is not None:
        lines += _format_tolerances(tol, doc["n_compared"])
    if doc.get("numerics_note"):
        lines.append(doc["numerics_note"])
    lines.append(verdict_line(doc))
    return "\n".join(lines)


def _format_metrics(doc: dict) -> list[str]:
    """The claims whose verdict changed, the rows whose status changed, the rows beyond and
    within their tolerance, and (tree mode) where each side's rows come from."""
    from replicate.report.kit import cmp_word, fmt_tol, fmt_value

    def val(x):
        return "-" if x is None else fmt_value(x)

    def short(key: str) -> str:  # a row of the claim's own paper, by its id
        return key.split("/", 1)[-1]

    claims, rows = doc["claims"], doc["rows"]
    lines = [f"claims whose verdict changed: {len(claims)} of {doc['n_claims']}"]
    if claims:
        body = [[c["key"], c["verdict_a"] or "absent", c["verdict_b"] or "absent",
                 "; ".join(f"{short(e['key'])} {e['status_a'] or 'absent'} -> {e['status_b'] or 'absent'}"
                           for e in c["evidence"]) or "none moved"] for c in claims]
        lines.append(_table(["claim", "verdict A", "verdict B", "evidence rows that moved"], body, "  "))
    status = [r for r in rows if r["change"] == "status"]
    lines.append(f"rows whose status changed: {len(status)} of {doc['n_rows']}")
    if status:
        body = [[r["key"], r["status_a"] or "absent", r["status_b"] or "absent", val(r["reproduced_a"]),
                 val(r["reproduced_b"]), r["unit"] or ""] for r in status]
        lines.append(_table(["row", "status A", "status B", "value A", "value B", "unit"], body, "  "))
    beyond = [r for r in rows if r["change"] == "beyond_tolerance"]
    lines.append(f"rows that moved beyond their tolerance: {len(beyond)}")
    if beyond:
        body = [[r["key"], r["status_b"], val(r["reproduced_a"]), val(r["reproduced_b"]), fmt(r["max_abs"]),
                 cmp_word(r) + val(r["published"]), fmt_tol(r["tolerance"]) if isinstance(r["tolerance"], dict)
                 else "-", r["unit"] or ""] for r in beyond]
        lines.append(_table(["row", "status", "before (A)", "after (B)", "max |B - A|", "published", "tolerance",
                             "unit"], body, "  "))
    within = sum(r["change"] == "within_tolerance" for r in rows)
    if within:
        lines.append(f"rows that moved within their tolerance: {within} (--json lists them: rows with change "
                     "'within_tolerance')")
    if doc["mode"] == "tree":
        lines += [f"rows and verdicts of {s}: {doc['sides'][s]['report']}" for s in "AB"]
    return lines


def _format_figures(doc: dict) -> list[str]:
    """The figures whose bytes differ (size and pixels that differ) or on one side only."""
    if doc["figures_note"]:
        return [f"figures: {doc['figures_note']}"]
    figs = doc["figures"]
    lines = [f"figures whose bytes differ: {len(figs)} of {doc['n_figures']} ({doc['sides']['A']['figures']} vs "
             f"{doc['sides']['B']['figures']}; --html shows them side by side)"]
    if figs:
        def size(s):
            return "-" if s is None else f"{s[0]}x{s[1]}"

        body = []
        for f in figs:
            if f["change"] != "differs":
                what = f["change"]
            elif f["pixels_differ"] is None:
                what = "sizes differ"
            elif f["pixels_differ"]:
                what = (f"{f['pixels_differ']} pixels ({100 * f['pixels_differ'] / f['pixels']:.2g} %), "
                        f"max {f['max_abs']}/255")
            else:
                what = "same pixels, other bytes"
            body.append([f["file"], size(f["size_a"]), size(f["size_b"]), what])
        lines.append(_table(["figure", "size A", "size B", "pixels that differ"], body, "  "))
    return lines


def _result_of(r: dict, mode: str) -> str:
    """The result a field belongs to: ``<paper>/<result>`` of its file in a tree, else the file."""
    return str(Path(r["file"]).parent) if mode == "tree" and "/" in r["file"] else r["file"]


def _format_fields(doc: dict, all_fields: bool) -> list[str]:
    """The fields: with ``all_fields`` every one; otherwise how many differ per result (at most
    :data:`MAX_FIELD_GROUPS` results) and the :data:`MAX_FIELD_ROWS` largest changes."""
    rows = doc["fields"]
    bad = [r for r in rows if not r["equal"]]
    head = f"fields that differ: {len(bad)} of {len(rows)}"
    if all_fields:
        return [head + " (all listed)", _field_table(rows, "  ")] if rows else [head]
    if not bad:
        return [head + (" (--fields lists them)" if rows else "")]
    lines = [head + f" (--fields lists all {len(rows)})"]
    groups: dict[str, list[int]] = {}
    for r in rows:
        g = groups.setdefault(_result_of(r, doc["mode"]), [0, 0])
        g[0] += not r["equal"]
        g[1] += 1
    differ = sorted(((k, n, m) for k, (n, m) in groups.items() if n), key=lambda g: (-g[1], g[0]))
    if len(groups) > 1:
        body = [[k, str(n), str(m)] for k, n, m in differ[:MAX_FIELD_GROUPS]]
        lines.append(_table(["result", "differ", "of"], body, "  "))
        if len(differ) > MAX_FIELD_GROUPS:
            lines.append(f"  (and {len(differ) - MAX_FIELD_GROUPS} more results with fields that differ)")
    top = sorted(bad, key=lambda r: (-field_score(r), r["file"], r["channel"], r["field"]))[:MAX_FIELD_ROWS]
    lines.append(f"  the largest changes ({len(top)} of {len(bad)}):" if len(bad) > len(top) else
                 "  the fields that differ:")
    lines.append(_field_table(top, "  "))
    return lines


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


def _field_table(rows: list[dict], indent: str = "") -> str:
    """The table of field rows: file, channel, field, lengths, differences, first divergence."""
    header = ["file", "channel", "field", "n A", "n B", "max abs", "max rel", "first diverges", "", "note"]
    body = []
    for r in rows:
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
    return _table(header, body, indent)


def main(args, root=None) -> int:
    """``python -m replicate diff A B [--rtol R] [--atol A] [--tolerances FILE] [--fields] [--json]``;
    exit 0/1/2. ``root``'s ``data/`` checks a tree without a current ``report.json``
    (:func:`tree_report`). With ``--html`` the command line runs :func:`replicate.diff_html.main`
    instead (the same output, plus the page)."""
    try:
        tol = load_tolerances(args.tolerances) if getattr(args, "tolerances", None) else None
        doc = diff_paths(args.a, args.b, rtol=args.rtol, atol=args.atol, tolerances=tol, root=root)
    except DiffError as exc:
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    return print_doc(doc, args.json, getattr(args, "fields", False))


def print_doc(doc: dict, as_json: bool, all_fields: bool = False) -> int:
    """Print :func:`diff_paths` output (the terminal's, every field with ``all_fields``, or
    ``--json``: the whole document); returns the exit code (0 or 1)."""
    if as_json:
        from replicate.io.tables import jsonable

        print(json.dumps(jsonable(_json_safe(doc)), indent=2, sort_keys=True, allow_nan=False))
    else:
        print(format_table(doc, all_fields))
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
