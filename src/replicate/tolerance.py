"""The one tolerance rule of a published row (issue 27, item 9; docs/formats.md "Tolerances").

Every row of ``data/<paper>/published.yaml`` says where its tolerance comes from in
``tolerance_rule``, and its ``tolerance`` must be the one that rule gives:

``half-unit``
    A printed number tolerates half a unit of its last printed digit: ``abs`` = 0.5 x
    10^-(decimals of the printed mantissa) x 10^(printed exponent), converted to the row's
    unit by ``value / printed number``; ``rel`` = 0. The printed digits are ``digits`` (a
    string such as ``"0.973"``, ``"2.664e-3"`` or ``"70e9"``; a list of strings for a list
    value), or ``printed`` itself when that is a bare number. With ``compare: le`` or ``ge``
    it is a printed bound ("within 12 deg", "above 100 rad/s"), one-sided by its words.
``approximately``
    The paper says "approximately" (or "about"): ``rel`` = 0.05, ``abs`` = 0.
``truncated``
    The paper truncated the value (it printed fewer digits than it had, rounding toward
    zero): one-sided, ``compare: ge`` for a positive value (``le`` for a negative one), and a
    tolerance of zero.
``exact``
    A yes/no statement, a count, an index or an infinite (null) value: tolerance zero.
``echo``
    A design input or transcription echoed from the project's own files: ``rel`` = 1e-9,
    ``abs`` = 0 (floating-point round-off of a unit conversion, nothing else).

Any other tolerance is a mapping ``{reason: <one of REASONS>, ...}`` with the fields that
reason needs (:data:`REASONS`); free text alone is not a reason. The row's ``reason`` still
says it in words.
"""
from __future__ import annotations

import math
import re
from decimal import Decimal, InvalidOperation

__all__ = ["RULES", "REASONS", "RuleError", "expected_tolerance", "check_rule", "printed_digits", "half_unit"]

#: the rules that fix a tolerance by themselves
RULES = ("half-unit", "approximately", "truncated", "exact", "echo")

#: the named reasons for any other tolerance: reason -> (required fields, the field holding
#: the tolerance ({abs, rel}) or None for a fixed one, what it means)
REASONS = {
    "read from a figure": (("figure", "resolution"), "resolution",
                           "the number is read off a figure; the tolerance is the figure's reading "
                           "resolution ({abs} or {rel}) on that axis"),
    "calibrated fit residual": (("criterion", "residual"), "residual",
                                "a fit target (or a prediction through a calibrated model) tolerates the "
                                "fit's residual, by a rule written down first: 'criterion' names the file "
                                "(and key) where it is, a criterion record of docs/formats.md"),
    "order of magnitude": (("why",), None,
                           "the paper states an order of magnitude ('on the order of', 'orders of "
                           "magnitude'), or an experimental number is compared with a model in magnitude "
                           "only: rel 0.5"),
    "reading of words": (("words", "threshold"), "threshold",
                         "a qualitative word of the paper ('little change', 'nearly as good') read as a "
                         "numeric threshold, written before the result was computed"),
}

ORDER_OF_MAGNITUDE = {"abs": 0.0, "rel": 0.5}
APPROXIMATELY = {"abs": 0.0, "rel": 0.05}
ECHO = {"abs": 0.0, "rel": 1e-9}
ZERO = {"abs": 0.0, "rel": 0.0}

_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")


class RuleError(ValueError):
    """A row whose tolerance_rule is malformed or gives another tolerance (the message is
    the problem; the caller prefixes file and entry)."""


def half_unit(digits: str) -> float:
    """Half a unit of the last printed digit of ``digits`` (``"0.973"`` -> 5e-4,
    ``"2.664e-3"`` -> 5e-7, ``"113"`` -> 0.5, ``"70e9"`` -> 5e8), in the printed unit."""
    if not isinstance(digits, str) or not _NUMBER.match(digits.strip()):
        raise RuleError(f"digits {digits!r} is not a printed number (e.g. '0.973', '2.664e-3')")
    try:
        exp = Decimal(digits.strip()).as_tuple().exponent
    except InvalidOperation:  # pragma: no cover - the pattern admits only decimals
        raise RuleError(f"digits {digits!r} is not a printed number") from None
    return 0.5 * 10.0 ** exp


def printed_digits(e: dict):
    """The printed digits of a row: ``digits``, else ``printed`` when it is a bare number."""
    if "digits" in e:
        return e["digits"]
    p = str(e.get("printed", "")).strip()
    if _NUMBER.match(p):
        return p
    raise RuleError(f"tolerance_rule half-unit needs 'digits' (printed {e.get('printed')!r} is not a bare number)")


def _tol_of(x, field) -> dict:
    if not isinstance(x, dict) or not x or set(x) - {"abs", "rel"} or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and v >= 0 for v in x.values()):
        raise RuleError(f"{field} must be {{abs: >=0}} and/or {{rel: >=0}}, got {x!r}")
    return {"abs": float(x.get("abs", 0.0)), "rel": float(x.get("rel", 0.0))}


def _half_unit_tol(e: dict) -> dict:
    digits = printed_digits(e)
    value = e["value"]
    pairs = list(zip(digits, value)) if isinstance(digits, list) else [(digits, value)]
    if isinstance(digits, list) and (not isinstance(value, list) or len(value) != len(digits)):
        raise RuleError("digits is a list: value must be a list of the same length")
    tol = None
    for d, v in pairs:
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            raise RuleError(f"tolerance_rule half-unit needs a numeric value (value {v!r})")
        num = float(Decimal(str(d).strip())) if _NUMBER.match(str(d).strip()) else None
        h = half_unit(str(d))
        scale = v / num if num else 1.0
        if num and not math.isclose(scale, 10.0 ** round(math.log10(abs(scale))), rel_tol=1e-9):
            raise RuleError(f"value {v!r} is not the printed {d!r} in a power-of-ten unit")
        t = h * abs(scale)
        if tol is not None and not math.isclose(t, tol, rel_tol=1e-9):
            raise RuleError("digits of a list are printed to different decimals: give the row per element")
        tol = t
    return {"abs": float(f"{tol:.12g}"), "rel": 0.0}


def expected_tolerance(e: dict) -> dict:
    """The tolerance ``{abs, rel}`` that row ``e``'s ``tolerance_rule`` gives; :class:`RuleError`
    when the rule is unknown, lacks a field, or does not fit the row (compare mode, kind)."""
    rule = e.get("tolerance_rule")
    mode = e.get("compare", "value")
    if isinstance(rule, str):
        if rule not in RULES:
            raise RuleError(f"tolerance_rule {rule!r} is not one of {', '.join(RULES)} "
                            f"(or a mapping with a reason: {', '.join(REASONS)})")
        if rule == "half-unit":
            if mode == "bool":
                raise RuleError("tolerance_rule half-unit is for a printed number, not compare: bool")
            return _half_unit_tol(e)
        if rule == "approximately":
            if mode != "value":
                raise RuleError(f"tolerance_rule approximately is two-sided (compare is {mode!r})")
            return dict(APPROXIMATELY)
        if rule == "truncated":
            want = "le" if isinstance(e.get("value"), (int, float)) and e["value"] < 0 else "ge"
            if mode != want:
                raise RuleError(f"tolerance_rule truncated is one-sided: compare must be {want!r} (is {mode!r})")
            return dict(ZERO)
        if rule == "echo":
            if e.get("kind") != "design input":
                raise RuleError(f"tolerance_rule echo is for kind 'design input' (kind is {e.get('kind')!r})")
            return dict(ECHO)
        # exact
        v = e.get("value")
        if mode == "value" and isinstance(v, float) and not v.is_integer():
            raise RuleError(f"tolerance_rule exact on the printed decimal {v!r}: a printed number tolerates "
                            f"half a unit of its last digit (half-unit)")
        return dict(ZERO)
    if not isinstance(rule, dict) or "reason" not in rule:
        raise RuleError("tolerance_rule must be one of " + ", ".join(RULES)
                        + " or a mapping {reason: <named reason>, ...}")
    reason = rule["reason"]
    if reason not in REASONS:
        raise RuleError(f"tolerance_rule reason {reason!r} is not one of {', '.join(REASONS)} "
                        f"(docs/formats.md, Tolerances); free text alone is not a reason")
    fields, tol_field, _ = REASONS[reason]
    for f in fields:
        if f not in rule or (isinstance(rule[f], str) and not rule[f].strip()):
            raise RuleError(f"tolerance_rule reason {reason!r} needs '{f}'")
    extra = set(rule) - set(fields) - {"reason"}
    if extra:
        raise RuleError(f"tolerance_rule reason {reason!r} has unknown field(s) {', '.join(sorted(extra))}")
    if reason == "calibrated fit residual" and e.get("kind") not in ("calibrated", "prediction", "experimental",
                                                                     "by construction"):
        raise RuleError(f"calibrated fit residual is for a fitted row or one computed through the fit "
                        f"(kind is {e.get('kind')!r})")
    if tol_field is None:
        return dict(ORDER_OF_MAGNITUDE)
    return _tol_of(rule[tol_field], f"tolerance_rule {tol_field}")


def check_rule(e: dict) -> None:
    """:class:`RuleError` unless row ``e``'s ``tolerance`` is the one its rule gives."""
    want = expected_tolerance(e)
    tol = e.get("tolerance") or {}
    got = {"abs": float(tol.get("abs", 0.0)), "rel": float(tol.get("rel", 0.0))}
    if not all(math.isclose(got[k], want[k], rel_tol=1e-9, abs_tol=1e-300) for k in ("abs", "rel")):
        rule = e["tolerance_rule"]
        name = rule if isinstance(rule, str) else rule["reason"]
        raise RuleError(f"tolerance {{abs: {got['abs']:g}, rel: {got['rel']:g}}} is not the "
                        f"{{abs: {want['abs']:g}, rel: {want['rel']:g}}} that tolerance_rule {name!r} gives")
