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
        kind: prediction              # one of vocabulary.KINDS (docs/formats.md, "Row kinds")
        fit: damaren2000/table2       # calibrated only: the result (or module) that fitted this number
        compare: value                # value (default) | bool | le | ge
        tolerance: {abs: 0.0005, rel: 0}
        tolerance_rule: half-unit     # where the tolerance comes from (replicate.tolerance; docs/formats.md):
                                      # half-unit | approximately | truncated | exact | echo | {reason: ...}
        digits: "0.973"               # optional: the printed number(s) as a string, when printed is not bare
        reason: "printed to three decimals"
        deviation: "..."              # optional: the written explanation of a known deviation
        proxy: true                   # optional, prediction/experimental only: a model quantity standing
        why: "..."                    #   in for an experimental statement, and why (required with proxy)
        certificate: {key: passivity, index: ["0.8", "kyp_status"]}   # optional: the solver status behind
                                      #   the value (result: the row's own unless named)
        resolution:                   # optional, compare: bool only: the row's boolean is "every a < b"
          band: {rel: 1.0e-4, reason: "core.decide.J2_BAND, the searches' stated resolution"}
          less:
            - a: {result: ordering, key: J2_full_order,
                  spreads: [{result: design_spread, key: full_order, index: J2_spread}]}
              b: {result: ordering, key: J2_third_order, spreads: [...]}
                                      #   a side may add members: {result: near_optimal, key: members,
                                      #   index: J2_full_order}: its value per near-optimal calibration
        spread: {result: near_optimal, key: members, index: hybrid_g1star_pm_deg}
                                      # optional, prediction/experimental only: the row's quantity per
                                      #   member of its calibration's near-optimal set (member 0 first)

A row's status is ``reproduced`` (|r - p| <= abs + rel |p|), ``deviation`` (outside the
tolerance with a written explanation), ``failed`` (outside, unexplained, or the
computation failed), ``missing`` (the result, or one its ``resolution`` reads, has no
summary yet) or ``unresolved`` (the run cannot decide; ``why`` says which of
:data:`~replicate.vocabulary.UNRESOLVED_REASONS` and the numbers):

- ``inconclusive``: the row's ``certificate`` names a solver status that certifies neither
  way (:func:`inconclusive`: a solver error such as Clarabel's NumericalError, an
  ``*_inaccurate`` status or an iteration limit), whatever the value it left behind;
- ``below resolution``: a comparison of ``resolution`` whose sign the run does not determine
  (:func:`order`): each side is the interval spanned by its value and every ``[lo, hi]`` its
  ``spreads`` name (today the near-optimal design set of ``design_spread``; the calibration's
  near-optimal set of issue 27 item 4 is added to the same list), and a < b holds when
  hi(a) < lo(b) - band |lo(b)|, fails when lo(a) > hi(b) + band |hi(b)|, and is not decided
  otherwise (a tie at either edge is not decided: the deterministic tie-break is "unresolved").
  "Every a < b" fails on one comparison that fails, holds when all hold, and is not decided
  otherwise. A decided sign that contradicts the summary's own boolean is ``failed``. A
  comparison whose sides both name ``members`` (the quantities per member of a calibration's
  near-optimal set, issue 27 item 4) is decided only when every member with both values
  decides it the same way as the interval test (paired: member j's a against member j's b).

A row with ``spread`` (issue 27 item 4; docs/formats.md "Calibration spread") keeps its status
(the spread never changes a verdict by itself) and gains ``spread`` (``[lo, hi]`` over its own
value and every member's), ``spread_members`` (how many members have a value) and
``members_reproducing`` (the members whose value passes the row's tolerance), which a claim's
calibration choice reads (:mod:`replicate.claims`). A member's value that is text (e.g.
"undecided: ...", a solver that stopped without a certificate) is no value: never a number,
a boolean or "infinite" (null).

Checking never raises for a number outside its tolerance: that is a status (DESIGN.md, Contracts).
"""
from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

__all__ = ["PublishedError", "load_published", "pick", "check_entry", "check_result", "apply_errata", "ref_results",
           "inconclusive", "order", "plain", "STATUSES", "KINDS", "PREDICTIVE", "INCONCLUSIVE"]

from replicate.errors import InputError
from replicate.vocabulary import KINDS, PREDICTIVE, STATUSES  # noqa: E402  (defined once, re-exported)

COMPARES = ("value", "bool", "le", "ge")
REQUIRED = ("id", "result", "key", "quantity", "value", "printed", "source", "kind", "tolerance", "reason")
#: the leading words of a solver status that certifies neither way (cvxpy's names, and
#: ``core.passivity``'s "solver error: ..." for a solver that stopped, e.g. Clarabel's NumericalError)
INCONCLUSIVE = ("solver error", "solver_error", "optimal_inaccurate", "infeasible_inaccurate",
                "unbounded_inaccurate", "user_limit")
_REF_KEYS = {"result", "key", "index"}


class PublishedError(InputError):
    """A malformed published.yaml (one-line message naming file and key)."""


def load_published(path) -> list[dict]:
    """Load and validate ``published.yaml``; returns its entries."""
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
        _check_proxy(e, where)
        if "certificate" in e:
            _check_ref(e["certificate"], f"{where}: certificate")
        if "resolution" in e:
            _check_resolution(e, where)
        if "spread" in e:
            _check_spread(e, where)
        if "counterfactual" in e:
            _check_counterfactual(e, where)
    return doc["entries"]


#: the fields of a row's ``counterfactual`` declaration (issue 31) and of each of its residuals
COUNTERFACTUAL_KEYS = ("parameters", "residual", "evaluator", "expensive", "pairs", "outputs", "why")
RESIDUAL_KEYS = ("result", "key", "index", "compare", "value", "tolerance", "reading", "why")


def _check_counterfactual(e: dict, where: str) -> None:
    """``counterfactual: {parameters: [dotted paths], residual?, evaluator?, expensive?, why?}``:
    the shape (the paths are resolved against parameters.yaml by ``replicate.validate``). A
    boolean row, or one without a numeric value, must name its continuous ``residual``."""
    d = e["counterfactual"]
    w = f"{where}: counterfactual"
    if not isinstance(d, dict):
        raise PublishedError(f"{w} must be a mapping {{parameters: [dotted paths], ...}}")
    extra = sorted(set(d) - set(COUNTERFACTUAL_KEYS))
    if extra:
        raise PublishedError(f"{w}: unknown key '{extra[0]}' (allowed: {', '.join(COUNTERFACTUAL_KEYS)})")
    ps = d.get("parameters")
    if not (isinstance(ps, list) and ps and all(isinstance(p, str) and re.fullmatch(r"[A-Za-z_]\w*(\.\w+)+", p)
                                               for p in ps)):
        raise PublishedError(f"{w}: parameters must be a non-empty list of dotted paths (e.g. apparatus.J2), "
                             f"got {ps!r}")
    if len(set(ps)) != len(ps):
        raise PublishedError(f"{w}: parameters name {sorted(p for p in ps if ps.count(p) > 1)[0]!r} twice")
    pairs = d.get("pairs", [])
    if not (isinstance(pairs, list) and all(isinstance(x, list) and len(x) == 2 and x[0] != x[1]
                                            and all(y in ps for y in x) for x in pairs)):
        raise PublishedError(f"{w}: pairs must be a list of two different paths of its parameters, got {pairs!r}")
    if "expensive" in d and not isinstance(d["expensive"], bool):
        raise PublishedError(f"{w}: expensive must be true or false")
    if "outputs" in d and d["outputs"] not in ("all", "scaling"):
        raise PublishedError(f"{w}: outputs must be 'all' or 'scaling' (the patterns tried on the printed output), "
                             f"got {d['outputs']!r}")
    res = d.get("residual")
    numeric = isinstance(e["value"], (int, float)) and not isinstance(e["value"], bool)
    if res is None:
        if e.get("compare", "value") == "bool" or not numeric:
            raise PublishedError(f"{w}: a {e.get('compare', 'value')} row needs 'residual' (the continuous quantity "
                                 f"that decides it: {{key, index, compare, value}})")
        return
    for r in (res if isinstance(res, list) else [res]):
        if not isinstance(r, dict) or not isinstance(r.get("key"), str):
            raise PublishedError(f"{w}: residual must be a mapping with a summary 'key' (or a list of them)")
        extra = sorted(set(r) - set(RESIDUAL_KEYS))
        if extra:
            raise PublishedError(f"{w}: residual has unknown key '{extra[0]}' (allowed: {', '.join(RESIDUAL_KEYS)})")
        if r.get("compare", "value") not in ("value", "le", "ge"):
            raise PublishedError(f"{w}: residual compare must be value, le or ge, got {r.get('compare')!r}")
        v = r.get("value", e["value"])
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise PublishedError(f"{w}: residual {r['key']!r} needs a numeric 'value' (its target or threshold)")
        if isinstance(res, list) and not isinstance(r.get("reading"), str):
            raise PublishedError(f"{w}: each of several residuals names its 'reading'")


def _check_spread(e: dict, where: str) -> None:
    """``spread`` names the row's quantity per near-optimal calibration; a calibrated row is a
    fit target (issue 27 item 4: the rule applies to prediction and experimental rows only)."""
    if e["kind"] not in PREDICTIVE:
        raise PublishedError(f"{where}: spread is for kinds {', '.join(PREDICTIVE)} only (kind is {e['kind']!r}: "
                             f"a calibrated row is a fit target)")
    _check_ref(e["spread"], f"{where}: spread")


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


def _check_proxy(e: dict, where: str) -> None:
    """``proxy: true`` with a ``why``, on a prediction or experimental row; ``why`` only with it."""
    if "proxy" not in e:
        if "why" in e:
            raise PublishedError(f"{where}: 'why' is the reason of 'proxy: true' (no proxy here)")
        return
    if e["proxy"] is not True:
        raise PublishedError(f"{where}: proxy must be true (or absent), got {e['proxy']!r}")
    if e["kind"] not in PREDICTIVE:
        raise PublishedError(f"{where}: proxy is for kinds {' and '.join(PREDICTIVE)} (kind is {e['kind']!r})")
    if not str(e.get("why", "")).strip():
        raise PublishedError(f"{where}: proxy: true needs 'why' (which experimental statement the model quantity "
                             "stands in for)")


def _check_ref(ref, where: str, spreads: bool = False) -> None:
    """A reference to a summary value: ``{result (optional: the row's), key, index (optional)}``
    (``spreads``: a side of a resolution, which may add ``spreads: [reference, ...]``)."""
    allowed = _REF_KEYS | ({"spreads", "members"} if spreads else set())
    if not isinstance(ref, dict) or not isinstance(ref.get("key"), str) or set(ref) - allowed:
        raise PublishedError(f"{where}: must be a mapping {{{', '.join(sorted(allowed))}}} with a text 'key'")
    if "result" in ref and not (isinstance(ref["result"], str) and ref["result"]):
        raise PublishedError(f"{where}: result must be a result name")
    if spreads and "spreads" in ref:
        if not isinstance(ref["spreads"], list):
            raise PublishedError(f"{where}: spreads must be a list of references to [lo, hi] values")
        for j, sp in enumerate(ref["spreads"]):
            _check_ref(sp, f"{where}.spreads[{j}]")
    if spreads and "members" in ref:
        _check_ref(ref["members"], f"{where}.members")


def _check_resolution(e: dict, where: str) -> None:
    res = e["resolution"]
    where = f"{where}: resolution"
    if e.get("compare", "value") != "bool" or not isinstance(e["value"], bool):
        raise PublishedError(f"{where}: is for a boolean row (compare: bool) that states an ordering")
    if not isinstance(res, dict) or set(res) - {"band", "less"}:
        raise PublishedError(f"{where}: must be a mapping {{band, less}}")
    band = res.get("band")
    if not (isinstance(band, dict) and set(band) == {"rel", "reason"} and _num(band["rel"]) and band["rel"] >= 0
            and str(band["reason"]).strip()):
        raise PublishedError(f"{where}: band must be {{rel: >=0, reason: why this band}}")
    less = res.get("less")
    if not isinstance(less, list) or not less:
        raise PublishedError(f"{where}: less must be a non-empty list of {{a, b}} (the row states every a < b)")
    for j, cmp in enumerate(less):
        if not isinstance(cmp, dict) or set(cmp) != {"a", "b"}:
            raise PublishedError(f"{where}.less[{j}]: must be a mapping {{a, b}}")
        for side in ("a", "b"):
            _check_ref(cmp[side], f"{where}.less[{j}].{side}", spreads=True)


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


def _pick(values: dict, e: dict, summary_path, who: str | None = None) -> Any:
    key = e["key"]
    who = who or f"published entry '{e['id']}'"
    if key not in values:
        raise PublishedError(f"{summary_path}: values has no key '{key}' (named by {who})")
    v = values[key]
    idx = e.get("index")
    if idx is None:
        return v
    for j in ([idx] if isinstance(idx, (int, str)) else idx):
        if isinstance(j, str) and isinstance(v, dict) and j in v:
            v = v[j]
            continue
        if isinstance(j, bool) or not isinstance(j, int) or not isinstance(v, list) or not -len(v) <= j < len(v):
            raise PublishedError(f"{summary_path}: values['{key}'] has no index {idx} ({who})")
        v = v[j]
    return v


def _num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def ref_results(e: dict) -> list[str]:
    """The results whose summaries row ``e`` reads besides its own: those its ``certificate``
    and ``resolution`` name (sorted; the check rule's inputs, :func:`replicate.dag.check_inputs`)."""
    refs = [e["certificate"]] if "certificate" in e else []
    refs += [e["spread"]] if "spread" in e else []
    for cmp in e.get("resolution", {}).get("less", []):
        for side in (cmp["a"], cmp["b"]):
            refs += [side] + list(side.get("spreads", [])) + ([side["members"]] if "members" in side else [])
    return sorted({r["result"] for r in refs if r.get("result", e["result"]) != e["result"]})


def inconclusive(status) -> bool:
    """A solver status that certifies neither way: its leading words (before ':' or '(') are
    one of :data:`INCONCLUSIVE`. ``"optimal"``, ``"infeasible"`` and ``"not run: Re g(j w) < 0"``
    (decided before the solver, by a frequency test) certify; ``"solver error: Clarabel
    stopped with NumericalError"`` and ``"optimal_inaccurate"`` do not."""
    return re.split(r"[:(]", str(status), maxsplit=1)[0].strip() in INCONCLUSIVE


def order(a: tuple[float, float], b: tuple[float, float], band: float) -> bool | None:
    """The sign of ``a < b`` for two quantities known only to intervals ``[lo, hi]``: True
    when ``hi(a) < lo(b) - band |lo(b)|``, False when ``lo(a) > hi(b) + band |hi(b)|``, None
    (not decided) otherwise, a tie at either edge included (module docstring)."""
    (alo, ahi), (blo, bhi) = a, b
    if ahi < blo - band * abs(blo):
        return True
    if alo > bhi + band * abs(bhi):
        return False
    return None


def _interval(side: dict, row: dict, values: dict) -> tuple[float, float] | str:
    """``(lo, hi)`` of one side of a resolution: the hull of its value and of every ``[lo, hi]``
    its ``spreads`` name; the reason as text when a value is not a finite number."""
    x = _ref_value(side, row, values)
    if not (_num(x) and math.isfinite(x)):
        return f"{_ref_name(side, row)} is {x!r}, not a number"
    lo = hi = float(x)
    for sp in side.get("spreads", []):
        v = _ref_value(sp, row, values)
        if not (isinstance(v, list) and len(v) == 2 and all(_num(t) and math.isfinite(t) for t in v) and v[0] <= v[1]):
            return f"{_ref_name(sp, row)} is {v!r}, not a spread [lo, hi]"
        lo, hi = min(lo, v[0]), max(hi, v[1])
    return lo, hi


def _ref_name(ref: dict, row: dict) -> str:
    idx = ref.get("index")
    steps = [] if idx is None else idx if isinstance(idx, list) else [idx]
    return f"{ref.get('result', row['result'])}:{ref['key']}" + "".join(f"[{j!r}]" for j in steps)


def _ref_value(ref: dict, row: dict, values: dict) -> Any:
    result = ref.get("result", row["result"])
    if result not in values:
        raise PublishedError(f"published entry '{row['id']}': names result {result!r}, whose values were not given "
                             f"to the check (it has {', '.join(sorted(values)) or 'none'})")
    return _pick(values[result], ref, f"summary of {result}", who=f"published entry '{row['id']}'")


def _paired(cmp: dict, row: dict, values: dict, band: float) -> tuple[list, str] | str:
    """The sign of ``a < b`` per member of a calibration's near-optimal set (``members`` of both
    sides, member j against member j; members without both values are skipped), and a note;
    the reason as text when the lists are not per-member lists of one length."""
    va, vb = _ref_value(cmp["a"]["members"], row, values), _ref_value(cmp["b"]["members"], row, values)
    if not (isinstance(va, list) and isinstance(vb, list) and len(va) == len(vb)):
        return f"members of {_ref_name(cmp['a']['members'], row)} and {_ref_name(cmp['b']['members'], row)} " \
               f"are not two lists of one length"
    both = [(x, y) for x, y in zip(va, vb) if _num(x) and _num(y) and math.isfinite(x) and math.isfinite(y)]
    signs = [order((x, x), (y, y), band) for x, y in both]
    n = {k: sum(t is k for t in signs) for k in (True, False, None)}
    return signs, (f"over {len(both)} near-optimal calibrations: holds for {n[True]}, fails for {n[False]}, "
                   f"not decided for {n[None]}")


def _spread(e: dict, row: dict, values: dict) -> None:
    """The row's calibration spread (module docstring): ``spread``, ``spread_members``,
    ``members_reproducing`` and a one-line ``spread_note``; the status is left as it is."""
    vals = _ref_value(e["spread"], row, values)
    name = _ref_name(e["spread"], row)
    if not isinstance(vals, list):
        raise PublishedError(f"published entry '{row['id']}': spread {name} is {vals!r}, not a list per member")
    plain = {k: v for k, v in e.items() if k not in ("certificate", "resolution", "spread")}
    ok = [j for j, v in enumerate(vals) if check_entry(plain, v)["status"] == "reproduced"]
    nums = [float(v) for v in vals if _num(v) and math.isfinite(v)]
    own = row["reproduced"]
    if _num(own) and math.isfinite(own):
        nums.append(float(own))
    has = [v for v in vals if not isinstance(v, str)]  # text: a member's computation could not decide it
    row["spread"] = [min(nums), max(nums)] if nums else None
    row["spread_members"] = len(has)
    row["members_reproducing"] = ok
    span = "no numeric value" if row["spread"] is None else f"[{row['spread'][0]:.6g}, {row['spread'][1]:.6g}]"
    who = (f"member{'s' if len(ok) > 1 else ''} {', '.join(map(str, ok))} reproduce{'' if len(ok) > 1 else 's'} it"
           if ok else "no member reproduces it")
    row["spread_note"] = f"calibration spread over {len(vals)} near-optimal members ({name}): {span}; {who}"


def _resolve(e: dict, row: dict, values: dict) -> None:
    """The row's ``certificate`` and ``resolution`` (module docstring): sets ``why``, and the
    status ``unresolved`` (or ``failed`` on a decided sign the summary contradicts)."""
    if "certificate" in e:
        st = _ref_value(e["certificate"], row, values)
        if inconclusive(st):
            row.update(status="unresolved", why=f"inconclusive: {st} ({_ref_name(e['certificate'], row)})")
            return
        row["why"] = f"certified: {st}"
    if "resolution" not in e:
        return
    band = float(e["resolution"]["band"]["rel"])
    verdicts, parts = [], []
    for cmp in e["resolution"]["less"]:
        a, b = _interval(cmp["a"], row, values), _interval(cmp["b"], row, values)
        names = f"{_ref_name(cmp['a'], row)} < {_ref_name(cmp['b'], row)}"
        if isinstance(a, str) or isinstance(b, str):
            row["why"] = f"resolution not applied: {a if isinstance(a, str) else b}"
            return
        sign = order(a, b, band)
        gap = (b[0] - a[1]) if sign is not False else (a[0] - b[1])
        text = (f"{names}: [{a[0]:.7g}, {a[1]:.7g}] vs [{b[0]:.7g}, {b[1]:.7g}], "
                + ({True: "holds", False: "fails", None: "not decided"}[sign])
                + f" (gap {gap / abs(b[0]):.2g} relative, band {band:g})")
        if "members" in cmp["a"] and "members" in cmp["b"]:
            paired = _paired(cmp, row, values, band)
            if isinstance(paired, str):
                row["why"] = f"resolution not applied: {paired}"
                return
            signs, note = paired
            if sign is not None and any(t != sign for t in signs):
                sign = None
            text += f"; {note}"
        verdicts.append(sign)
        parts.append(text)
    decided = False if False in verdicts else (True if all(v is True for v in verdicts) else None)
    text = "; ".join(parts)
    if decided is None:
        row.update(status="unresolved", why=f"below resolution: {text}")
        return
    row["why"] = (row["why"] + "; " if row["why"] else "") + f"resolved: {text}"
    rep = row["reproduced"]
    if isinstance(rep, bool) and rep != decided:
        row.update(status="failed", deviation=f"resolution decides {decided}, the summary says {rep}: {text}")


def check_entry(e: dict, reproduced: Any, values: dict | None = None) -> dict:
    """Compare one published entry with its reproduced value; returns a report row.

    ``values`` (``{result: summary values}``, the row's own result and every one its
    ``certificate`` and ``resolution`` name, :func:`ref_results`) is needed by a row with
    either field, and only by one.
    """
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
    row = {
        "id": e["id"], "result": e["result"], "quantity": e["quantity"], "source": e["source"],
        "kind": e["kind"], "fit": e.get("fit"), "published": p, "printed": str(e["printed"]), "reproduced": reproduced,
        "unit": e.get("unit", ""), "compare": mode, "tolerance": tol, "reason": e["reason"],
        "deviation": e.get("deviation", ""), "abs_diff": abs_diff, "rel_diff": rel_diff, "status": status,
        "why": "", "proxy": " ".join(str(e["why"]).split()) if e.get("proxy") else None,
    }
    if "certificate" in e or "resolution" in e or "spread" in e:
        if values is None:
            raise PublishedError(f"published entry '{e['id']}': its certificate/resolution/spread needs the summaries' "
                                 f"values")
        _resolve(e, row, values)
        if "spread" in e:
            _spread(e, row, values)
    return row


def check_result(paper: str, result: str, published_path, summary_path, entries=None) -> list[dict]:
    """Rows for every published entry of ``paper/result`` against its summary.

    A missing summary gives ``missing`` rows; a summary with ``status: failed`` gives
    ``failed`` rows carrying its message. The other results a row reads
    (:func:`ref_results`) are the summaries beside this one
    (``<summary_path>/../../<result>/summary.json``): one missing makes the row ``missing``,
    one failed makes it ``failed``. ``entries`` (already loaded from ``published_path``)
    spares a caller that checks many results re-parsing the file.
    """
    from replicate.io.tables import read_summary

    rows = []
    if entries is None:
        entries = load_published(published_path)
    ents = [e for e in entries if e["result"] == result]
    summary_path = Path(summary_path)
    summary = read_summary(summary_path) if summary_path.is_file() else None
    others: dict[str, dict | None] = {}
    for e in ents:
        if summary is None:
            row = check_entry(plain(e), None)
            row.update(status="missing", reproduced=None, abs_diff=None, rel_diff=None)
        elif summary["status"] == "failed":
            row = check_entry(plain(e), None)
            row.update(status="failed", reproduced=None, deviation=f"computation failed: {summary.get('message', '')}")
        else:
            values = {result: summary["values"]}
            absent, failed = [], []
            for r in ref_results(e):
                if r not in others:
                    path = summary_path.parent.parent / r / "summary.json"
                    others[r] = read_summary(path) if path.is_file() else None
                if others[r] is None:
                    absent.append(r)
                elif others[r]["status"] == "failed":
                    failed.append(f"{r}: {others[r].get('message', '')}")
                else:
                    values[r] = others[r]["values"]
            reproduced = _pick(summary["values"], e, summary_path)
            # a spread is shown beside the row's own comparison: without its result the row is
            # still decided, and says what it does not show
            unbuilt = absent + [f.split(":", 1)[0] for f in failed]
            bare = {k: v for k, v in e.items() if k != "spread"}
            if "spread" in e and unbuilt == [e["spread"].get("result", result)] and unbuilt[0] not in ref_results(bare):
                row = check_entry(bare, reproduced, values)
                row["spread_note"] = f"calibration spread not shown: {unbuilt[0]} {'failed' if failed else 'is not built'}"
            elif absent or failed:
                row = check_entry(plain(e), reproduced)
                if failed:
                    row.update(status="failed", deviation=f"computation failed: {'; '.join(failed)}")
                else:
                    row.update(status="missing", reproduced=None, abs_diff=None, rel_diff=None,
                               deviation=f"needs {', '.join(absent)} (not built yet)")
            else:
                row = check_entry(e, reproduced, values)
        row["paper"] = paper
        rows.append(row)
    return rows


def plain(e: dict) -> dict:
    """The entry without the fields that read other summaries (``certificate``, ``resolution``,
    ``spread``): its value against its tolerance alone, for a caller that has no other summary
    (a row that cannot apply them, or a result comparing one of its own numbers)."""
    return {k: v for k, v in e.items() if k not in ("certificate", "resolution", "spread")}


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
