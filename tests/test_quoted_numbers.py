"""Issue 29, item 7: every number a text quotes as a result is the run's.

The texts: published.yaml ``deviation`` and ``reason``, errata.yaml ``right`` and ``evidence``
(errata and notes), claims.yaml ``note``, ``untestable`` and ``primary_why``, findings.yaml
``finding`` and ``note`` (the texts a claim's ``because`` names), of every paper under data/.
Each number quoted there must match, at its printed digits (within half a unit of its last
digit), one of:

* a value of the paper's built summaries (results/<paper>/*/summary.json, every numeric leaf),
  a published row's value, printed digits, reproduced value or tolerance, a number of the
  paper's own data files (parameters, printed words), or a constant listed in ``CONSTANTS``;
* a number derived by a declared simple rule (:data:`RULES`): a unit or percent scaling
  (x 10^k), or the ratio, product, difference or sum of two numbers the same text quotes
  (each taken at the precise value it matched);

and a number the text ties to its source, inside a parenthetical that names summary keys,
results or row ids or right before one ("1.18x (twolink_ordering decoupled_over_full_order)",
"(2.73 s against 4.05 s, table2 settling_published)"), must match a value of those (or a rule
on them): a wrong quote next to its reference cannot pass by a chance match elsewhere in the run.

Not measurements, and excluded by syntax (:func:`quoted_numbers`): equation, section, figure,
table, row, reference and issue numbers ("eq. (7)", "Sec. 5.2.1", "Fig. 6", "Table 2", "row 3",
"ref. [20]", "[14]", "issue 12"), dates and years, commit hashes and identifiers (digits inside
a word: "J2", "h_2", "x0.5"), units ("1/s"), orders and indices ("n = 5", "n = 1..5", "mode 1", "link 2",
"member 0", "order six"), and the row's own tolerance. Anything left that is not a run's number
is in :data:`ALLOWED` with a reason each.

Replaces the hand-kept quote list of tests/forbes2012/test_published.py (QUOTES).
"""
from __future__ import annotations

import json
import math
import re
from decimal import Decimal
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data"
RESULTS = ROOT / "results"

#: the declared rules a quoted number may be derived by, besides equality
RULES = ("x 10^k for k in -6, -3, -2, 2, 3, 6 (unit prefixes, percent)",
         "a / b, a * b, a - b, a + b of two numbers the same text quotes (at their matched values)",
         "1 - a and a - 1 (relative change), in percent too")
#: numbers every text may use: physical and mathematical constants the texts quote
CONSTANTS = {"pi/4": math.pi / 4, "pi": math.pi}


def _code_constants():
    """Declared constants of the code that texts quote (the decision band of core.decide)."""
    from replicate.core.decide import J2_BAND

    return {"core.decide.J2_BAND": J2_BAND}


CONSTANTS.update(_code_constants())

#: (paper, text id "<file>:<entry id>:<field>", quoted number) -> why it is not a run's number
#: (none left: every quote the scan finds is a run's number or excluded by a rule above)
ALLOWED: dict[tuple[str, str, str], str] = {}

_NUM = re.compile(r"(?<![\w.+^])(?<![A-Za-z_]-)(?:(?<!\d)[-+\u2212])?(?:\d+(?:\.\d+)?|\.\d+)(?:[eE][-+]?\d+)?"
                  r"(?:(?=x(?!\w))|(?![\w]))")
#: a number preceded by one of these words (case-insensitive, optional '.'/'s') is a reference
_REF_BEFORE = re.compile(
    r"(?i)(?:\b(?:eqs?|equations?|secs?|sections?|figs?|figures?|tables?|refs?|references?|issues?|items?|"
    r"steps?|commits?|definitions?|defs?|contributions?|assumptions?|appendix|chapters?|columns?|nos?)"
    r"\.?\s*[(]?\s*$)")
#: an integer preceded by one of these words is an index or an order, not a measurement
_INDEX_BEFORE = re.compile(
    r"(?i)\b(?:n|k|j|i|modes?|links?|joints?|members?|orders?|coordinates?|channels?|rows?|rounds?|shards?|"
    r"rank|row|E)\s*=?\s*(?:\d+\s*(?:,|and|or|to|-|\.\.)\s*)*[(]?$")
#: a number followed by one of these is an ordinal, not a measurement
_REF_AFTER = re.compile(r"^(?:th|st|nd|rd)\b")


def _text_fields(paper: str):
    """``[(text id, text, own numbers)]`` of one paper's verdict files; own numbers: the
    row's value, digits and tolerance (a row's text may quote them)."""
    out = []
    d = DATA / paper
    if (d / "published.yaml").is_file():
        for e in yaml.safe_load((d / "published.yaml").read_text())["entries"]:
            own = _leaves([e.get("value"), e.get("tolerance"), e.get("tolerance_rule")])
            own += _numbers_in(str(e.get("digits", ""))) + _numbers_in(str(e.get("printed", "")))
            own += [2 * _half_unit(str(d)) for d in ([e["digits"]] if isinstance(e.get("digits"), str) else [])]
            for field in ("deviation", "reason"):
                if e.get(field):
                    out.append((f"published:{e['id']}:{field}", str(e[field]), own))
    if (d / "errata.yaml").is_file():
        doc = yaml.safe_load((d / "errata.yaml").read_text())
        doc = {"errata": doc} if isinstance(doc, list) else doc
        for sec in ("errata", "notes"):
            for e in doc.get(sec) or []:
                own = _numbers_in(str(e.get("printed", ""))) + _numbers_in(str(e.get("source", "")))
                for field in ("right", "evidence"):
                    if e.get(field):
                        out.append((f"errata:{e['id']}:{field}", str(e[field]), own))
    if (d / "claims.yaml").is_file():
        for c in yaml.safe_load((d / "claims.yaml").read_text())["claims"]:
            own = _numbers_in(str(c.get("claim", "")))
            for field in ("note", "untestable", "primary_why"):
                if c.get(field):
                    out.append((f"claims:{c['id']}:{field}", str(c[field]), own))
    if (d / "findings.yaml").is_file():
        for f in yaml.safe_load((d / "findings.yaml").read_text())["findings"]:
            for field in ("finding", "note"):
                if f.get(field):
                    out.append((f"findings:{f['id']}:{field}", str(f[field]), []))
    return out


def _leaves(x) -> list[float]:
    """Every finite number in a nested structure (bools are not numbers)."""
    out = []
    stack = [x]
    while stack:
        v = stack.pop()
        if isinstance(v, bool) or v is None:
            continue
        if isinstance(v, (int, float)):
            if math.isfinite(v):
                out.append(float(v))
        elif isinstance(v, dict):
            stack.extend(v.values())
        elif isinstance(v, (list, tuple)):
            stack.extend(v)
        elif isinstance(v, str):
            out.extend(_numbers_in(v))
    return out


def _numbers_in(s: str) -> list[float]:
    return [float(m.group().replace("\u2212", "-")) for m in _NUM.finditer(s)]


def quoted_numbers(text: str):
    """``[(quoted string, value, start)]``: the numbers of ``text`` that are quoted as
    measurements (module docstring: references, dates, identifiers and indices excluded)."""
    text = " ".join(text.split())
    out = []
    for m in _NUM.finditer(text):
        q, start, end = m.group(), m.start(), m.end()
        before, after = text[max(0, start - 40):start], text[end:end + 12]
        integer = re.fullmatch(r"[-+]?\d{1,2}", q) is not None
        if _REF_BEFORE.search(before):                        # eq. (7), Sec. 5, Fig. 6, ref. [20], issue 12
            continue
        if integer and _INDEX_BEFORE.search(before):          # n = 5, mode 1, rows 2-5, n = 3 and 4, links 1, 2
            continue
        if re.search(r"\[[\d,\s\-\u2013]*$", before) and re.match(r"^[\d,\s\-\u2013]*\]", after):
            continue                                          # [20], [5-9], [14, 15]
        if re.search(r"(?:Secs?\.|Sections?|Figs?\.|Tables?|Eqs?\.|issues?)\s*(?:[\d.()a-z]+(?:,\s*|\s+and\s+|-))+$",
                     before):
            continue                                          # lists: Secs. 6.1.1, 6.3.1; Figs. 10, 12, 14
        if re.fullmatch(r"\d{4}", q) and 1900 <= int(q) <= 2100:
            continue                                          # a year
        if re.fullmatch(r"\d{2}", q) and (re.search(r"\d{4}-(?:\d{2}-)?$", before) or
                                          re.match(r"^-\d{2}\b", after) and re.search(r"\d{4}-$", before)):
            continue                                          # the month and day of a date 2026-12-24
        if re.match(r"^[a-z]\)", after):                     # (1a)
            continue
        if _REF_AFTER.match(after):                           # 4th
            continue
        if q == "1" and re.match(r"^/[A-Za-z(]", after):      # the unit 1/s
            continue
        out.append((q, float(q.replace("\u2212", "-")), start))
    return out


def _half_unit(q: str) -> float:
    d = Decimal(q.replace("\u2212", "-").lstrip("+"))
    return 0.5 * 10.0 ** d.as_tuple().exponent


def _matches(q: str, x: float, v: float) -> bool:
    return abs(abs(v) - abs(x)) <= _half_unit(q) * (1 + 1e-9) + 1e-12 * abs(x)


_SCALES = (1.0, 1e-6, 1e-3, 1e-2, 1e2, 1e3, 1e6)


def match(q: str, x: float, pool, quoted_values=()) -> float | None:
    """The precise value quoted ``q`` (= ``x``) matches in ``pool`` (a sorted list) by the
    :data:`RULES`, else None. ``quoted_values``: precise values of the text's other quotes."""
    import bisect

    h = _half_unit(q) * (1 + 1e-9)
    for s in _SCALES:
        for target in (abs(x) / s,):
            lo = bisect.bisect_left(pool, target - h / s - 1e-12 * target)
            hi = bisect.bisect_right(pool, target + h / s + 1e-12 * target)
            if hi > lo:
                return pool[lo] * s
    derived = []
    for i, a in enumerate(quoted_values):
        derived += [1 - a, a - 1, 100 * (1 - a), 100 * (a - 1)]
        for b in quoted_values[i + 1:]:
            derived += [a * b, a - b, b - a, a + b] + ([a / b] if b else []) + ([b / a] if a else [])
    for v in derived:
        for s in (1.0, 1e2):
            if _matches(q, x, v * s):
                return v * s
    return None


def _pool_of(values) -> list[float]:
    return sorted({abs(v) for v in values})


# --- the run's numbers, per paper ---------------------------------------------------------

def _run(paper: str):
    """(global pool, {reference name: pool}) of one paper: summaries, published rows, data."""
    refs: dict[str, list[float]] = {}
    kinds: dict[str, str] = {}
    everything: list[float] = []
    rdir = RESULTS / paper
    for s in sorted(rdir.glob("*/summary.json")):
        vals = json.loads(s.read_text())["values"]
        res = s.parent.name
        allv = []
        for k, v in vals.items():
            lv = _leaves(v)
            refs.setdefault(k, []).extend(lv)
            kinds[k] = "key"
            allv += lv
        refs.setdefault(res, []).extend(allv)
        kinds.setdefault(res, "result")
        everything += allv
    for c in sorted(rdir.glob("*/check.json")):
        for r in json.loads(c.read_text())["rows"]:
            lv = _leaves([r.get("published"), r.get("reproduced"), r.get("tolerance")])
            # a row names its computation: its own numbers and its result's
            refs.setdefault(r["id"], []).extend(lv + refs.get(r["result"], []))
            kinds.setdefault(r["id"], "row")
            everything += lv
    for f in sorted((DATA / paper).glob("*.yaml")):
        everything += _leaves(yaml.safe_load(f.read_text()))
    everything += list(CONSTANTS.values())
    return _pool_of(everything), {k: _pool_of(v) for k, v in refs.items()}, kinds


_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*")
#: what may stand between a number and the parenthetical that names its source: a unit or "x"
_UNIT_GAP = re.compile(r"^(?:\s*(?:x|times|%|[a-zA-Z/^0-9]{1,8}))?\s*$")


def _pins(text: str, refs, kinds) -> dict[int, set]:
    """``{start of a number: reference names}`` for the quotes a text ties to their source, where
    a parenthetical names summary keys, row ids or results (identifiers with an underscore whose
    values hold a number): the number right before a parenthetical of references only (a unit
    between: "1.18x (twolink_ordering decoupled_over_full_order)"), and the numbers of a short
    parenthetical whose last parts (split at commas and semicolons) are references only ("(2.73 s against 4.05 s,
    table2 settling_published)"). The most specific names count: keys, else rows, else results."""
    def names_of(part):
        found = {t for t in _IDENT.findall(part) if "_" in t and refs.get(t)}
        for kind in ("key", "row", "result"):
            pick = {t for t in found if kinds.get(t) == kind}
            if pick:
                return pick
        return set()

    pins: dict[int, set] = {}
    for m in re.finditer(r"\(([^()]*)\)", text):
        inner = m.group(1)
        tail = []  # the trailing parts (split at , and ;) that hold no number: the references
        for part in reversed(re.split(r"[,;]", inner)):
            if _NUM.search(part):
                break
            tail.append(part)
        if not (names := names_of(" ".join(tail))):
            continue
        nums = list(_NUM.finditer(inner))
        if nums and len(inner) <= 90:
            for n in nums:
                pins.setdefault(m.start(1) + n.start(), set()).update(names)
        elif not nums:
            before = [n for n in _NUM.finditer(text[:m.start()]) if _UNIT_GAP.match(text[n.end():m.start()])]
            if before and before[-1].end() > m.start() - 12:
                pins.setdefault(before[-1].start(), set()).update(names)
    return pins


def mismatches(text_id: str, text: str, own, pool, refs, kinds) -> list[str]:
    """One line per quoted number of ``text`` that matches nothing it may (module docstring)."""
    text = " ".join(text.split())
    bad = []
    quotes = quoted_numbers(text)
    pins = _pins(text, refs, kinds)
    own_pool = _pool_of(list(own) + list(CONSTANTS.values()))
    matched: dict[int, float] = {}
    for q, x, start in quotes:
        others = list(matched.values())
        hit = match(q, x, own_pool, others)
        names = pins.get(start)
        if hit is None:
            hit = match(q, x, _pool_of([v for n in names for v in refs[n]]) if names else pool, others)
        if hit is None:
            bad.append(f"{text_id}: {q!r}" + (f" is none of {sorted(names)}" if names else " matches no number of the run")
                       + f"  [...{text[max(0, start - 50):start + 20]}...]")
        else:
            matched[start] = hit
    return bad


@pytest.mark.parametrize("paper", [p.name for p in sorted(DATA.iterdir()) if p.is_dir()])
def test_every_quoted_number_is_the_runs(paper):
    if not (RESULTS / paper).is_dir() or not any((RESULTS / paper).glob("*/summary.json")):
        pytest.skip(f"results/{paper} not built (run the DAG first)")
    pool, refs, kinds = _run(paper)
    bad = []
    for tid, text, own in _text_fields(paper):
        for line in mismatches(tid, text, own, pool, refs, kinds):
            q = line.split("'")[1]
            if (paper, tid, q) not in ALLOWED:
                bad.append(line)
    assert not bad, f"{len(bad)} quoted numbers are not the run's:\n" + "\n".join(bad)


# --- the scanner itself: it excludes what is not a measurement, and it can fail -------------

def _nums(text):
    return [q for q, _, _ in quoted_numbers(text)]


def test_references_dates_identifiers_and_indices_are_not_quotes():
    text = ("eq. (7) and eqs. (1a)-(1b), Sec. 5.2.1, Secs. 6.1.1, 6.3.1, Figs. 10, 12, 14, Table 2, ref. [20], "
            "[5-9], issue 12, n = 5, n = 1..5, n = 3 and 4, mode 1, rows 2-5, on 2026-12-24 in 2011, J2, h_2, "
            "x0.5, commit 975be0d, the 4th")
    assert _nums(text) == []


def test_measurements_are_quotes():
    assert _nums("J2 = 2.8003, 1.18x the full order, 0.46-1.41 over the set, 74-88 deg, a pole at -0.138 1/s, "
                 "mode 658 rad/s, 5 % of it, 1e-4 relative") == ["2.8003", "1.18", "0.46", "1.41", "74", "88",
                                                                 "-0.138", "658", "5", "1e-4"]


def _probe():
    refs = {"twolink_ordering": _pool_of([1.1809887, 81.878, 69.330]),
            "decoupled_over_full_order": _pool_of([1.1809887])}
    kinds = {"twolink_ordering": "result", "decoupled_over_full_order": "key"}
    return _pool_of([1.1809887, 81.878, 69.330, 1.16, 2.8003]), refs, kinds


def test_a_planted_wrong_quote_next_to_its_source_fails():
    pool, refs, kinds = _probe()
    wrong = "our designs give 1.16x (twolink_ordering decoupled_over_full_order)"
    right = "our designs give 1.18x (twolink_ordering decoupled_over_full_order)"
    (line,) = mismatches("errata:probe:right", wrong, [], pool, refs, kinds)
    assert "'1.16' is none of ['decoupled_over_full_order']" in line
    assert mismatches("errata:probe:right", right, [], pool, refs, kinds) == []


def test_a_number_the_run_does_not_have_fails_and_a_derived_one_passes():
    pool, refs, kinds = _probe()
    assert mismatches("claims:probe:note", "J2 of 7.7777 against 2.8003", [], pool, refs, kinds) == [
        "claims:probe:note: '7.7777' matches no number of the run  [...J2 of 7.7777 against 2.800...]"]
    # a ratio of two quoted numbers (at their matched values) and a percent scaling are declared rules
    assert mismatches("claims:probe:note", "81.878 against 69.330, 1.181 times, 18.1 % above", [], pool, refs,
                      kinds) == []


def test_the_old_two_orders_of_magnitude_text_fails_on_the_run():
    """The erratum quoted 1.16x where the row gives 1.18x (issue 29): the scan finds it."""
    if not (RESULTS / "forbes2011" / "twolink_ordering" / "summary.json").is_file():
        pytest.skip("results/forbes2011 not built")
    pool, refs, kinds = _run("forbes2011")
    old = "1.7-1.8 orders; our designs give 1.16x (twolink_ordering decoupled_over_full_order)"
    assert len(mismatches("errata:two_orders_of_magnitude:right", old, [], pool, refs, kinds)) == 1
    assert mismatches("errata:two_orders_of_magnitude:right", old.replace("1.16x", "1.18x"), [], pool, refs,
                      kinds) == []
