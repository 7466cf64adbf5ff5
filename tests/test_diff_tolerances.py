"""Tests of ``replicate diff --tolerances FILE`` and of ``workflow/diff-tolerances.yaml`` (issue 24, item 4).

Two small results trees that differ in declared fields only pass; a change beyond a declared
tolerance, a changed status or verdict, a count, a string or a boolean fails whatever the rules
say; a malformed tolerances file is one line on stderr (exit 2). The committed file validates
against its schema, no rule covers a whole result, and where the two OpenBLAS-kernel builds it
was measured on exist (``REPLICATE_KERNEL_TREES="A:B"``, default
``/tmp/k4new/env/results:/tmp/k4new/unset/results``, the builds of commit 94f07e1) every rule's
``measured`` spread and tolerance is recomputed from them (workflow/scripts/remeasure_tolerances.py
rewrites them with this module's own functions).
"""
from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import cli, diff
from replicate.runtime.result import Series
from replicate.io.mcaplog import write_series
from replicate.io.tables import write_json

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "workflow" / "diff-tolerances.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "diff-tolerances.schema.json"
KERNEL_TREES = os.environ.get("REPLICATE_KERNEL_TREES", "/tmp/k4new/env/results:/tmp/k4new/unset/results")

#: the default --rtol / --atol of ``replicate diff``
RTOL, ATOL = 1e-9, 1e-12


def _run(argv, capsys):
    rc = cli.main(["diff", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


# ------------------------------------------------------------------ two small trees
VALUES = {"J2": 2.8, "h": [1.5, -0.25, 3.0], "Kp": 4.0, "gains": {"k1": 10.0, "k2": 20.0},
          "iterations": 30, "spr_active": True, "message": "converged"}


def _summary(path: Path, values: dict, status: str = "ok") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, {"paper": "paperx", "result": "resy", "status": status,
                      "message": "" if status == "ok" else "the solver failed", "values": values,
                      "units": {k: "" for k in values}, "provenance": {"compute_seconds": 1.0}})


def _log(path: Path, *, dx: float = 0.0, dt: float = 0.0) -> None:
    t = np.linspace(0.0, 1.0, 101) + dt
    x = np.sin(2 * np.pi * t) + dx * np.cos(3 * t)
    write_series(path, Series("run", t, {"/nominal": {"x": x, "v": np.cos(2 * np.pi * t)}},
                              units={"x": "m", "v": "m/s"}, solver={"method": "exact"}),
                 {"provenance": {"git_commit": "x"}})


def _report(path: Path, status: str = "reproduced", verdict: str = "reproduced") -> None:
    path.write_text(json.dumps({"rows": [{"paper": "paperx", "id": "j2", "result": "resy", "quantity": "J2",
                                          "status": status, "reproduced": 2.8},
                                         {"paper": "paperx", "id": "kp", "result": "resy", "quantity": "Kp",
                                          "status": "reproduced", "reproduced": 4.0}],
                                "claims": [{"paper": "paperx", "id": "c1", "claim": "J2 is small",
                                            "evidence": ["j2"], "verdict": verdict}]}))


def _tree(root: Path, values: dict | None = None, *, status: str = "ok", dx: float = 0.0, dt: float = 0.0,
          row_status: str = "reproduced", verdict: str = "reproduced", report: bool = True) -> Path:
    _summary(root / "paperx" / "resy" / "summary.json", VALUES if values is None else values, status)
    _log(root / "paperx" / "resy" / "run.mcap", dx=dx, dt=dt)
    if report:
        _report(root / "report.json", row_status, verdict)
    return root


def _moved(rel_h: float = 1e-3, rel_kp: float = 1e-6, **other) -> dict:
    """VALUES with h and Kp moved by a relative amount (the declared fields), and ``other`` replaced."""
    v = json.loads(json.dumps(VALUES))
    v["h"] = [x * (1 + rel_h) for x in v["h"]]
    v["Kp"] *= 1 + rel_kp
    v.update(other)
    return v


RULES = [
    {"key": "paperx/resy/summary.json:values.h*", "rtol": 1.0e-2, "atol": 0.0,
     "reason": "flat valley: the Ritz coefficients h of the test design move 1e-3 relative"},
    {"key": "paperx/resy/summary.json:values.Kp", "rtol": 1.0e-5, "atol": 0.0,
     "reason": "flat valley: Kp of the test design moves 1e-6 relative"},
    {"key": "paperx/resy/run.mcap:/nominal.x", "rtol": 0.0, "atol": 1.0e-4,
     "reason": "flat valley: the simulated x of the test design moves 1e-5"},
]


def _tolerances(path: Path, rules=None) -> Path:
    path.write_text(yaml.safe_dump({"rules": RULES if rules is None else rules}, sort_keys=False))
    return path


def test_an_undetermined_field_is_not_compared_but_a_status_still_is(tmp_path, capsys):
    a = _tree(tmp_path / "A", dict(VALUES, iterations=30, history=[1.0, 0.5, 0.25]))
    b = _tree(tmp_path / "B", dict(VALUES, iterations=20, history=[1.0, 0.4]))
    rules = [{"key": "paperx/resy/summary.json:values.iterations", "rtol": 0.0, "atol": 0.0, "undetermined": True,
              "reason": "the optimizer's iteration count: its path"},
             {"key": "paperx/resy/summary.json:values.history*", "rtol": 0.0, "atol": 0.0, "undetermined": True,
              "reason": "J2 per iteration: the path and its length"}]
    tol = _tolerances(tmp_path / "tol.yaml", rules)
    assert _run([a, b], capsys)[0] == 1
    assert _run([a, b, "--tolerances", tol], capsys)[0] == 0
    c = _tree(tmp_path / "C", dict(VALUES, iterations=20, history=[1.0, 0.4]), verdict="not reproduced")
    assert _run([a, c, "--tolerances", tol], capsys)[0] == 1
    bad = _tolerances(tmp_path / "bad.yaml", [dict(rules[0], atol=1.0)])
    rc, _, err = _run([a, b, "--tolerances", bad], capsys)
    assert rc == 2 and "an undetermined rule compares nothing" in err


@pytest.fixture()
def trees(tmp_path):
    a = _tree(tmp_path / "A")
    b = _tree(tmp_path / "B", _moved(), dx=1e-5)
    return a, b, _tolerances(tmp_path / "tol.yaml")


def test_declared_fields_only_pass(trees, capsys):
    a, b, tol = trees
    assert _run([a, b], capsys)[0] == 1  # without the file: h, Kp and x differ
    rc, out, err = _run([a, b, "--tolerances", tol], capsys)
    assert rc == 0, out + err
    lines = out.splitlines()
    assert lines[-1].startswith("equal: 0 of ") and "or their declared tolerance (tree mode)" in lines[-1]
    assert f"within a declared tolerance ({tol}, 3 rules): 3 of " in out
    for i, rule in enumerate(RULES):
        (line,) = [ln for ln in lines if ln.startswith(f"  rule {i} ")]
        assert rule["key"] in line and "1 field" in line
    assert "report.json: compared exactly: 2 row statuses and 1 claim verdicts" in out
    rc, out, _ = _run([a, b, "--tolerances", tol, "--json"], capsys)
    doc = json.loads(out)
    assert rc == 0 and doc["equal"]
    rows = {(r["file"], r["field"]): r for r in doc["fields"]}
    h = rows[("paperx/resy/summary.json", "h")]
    assert h["absorbed"] and h["tolerance_rules"] == [{"rule": 0, "key": RULES[0]["key"], "absorbed": 3}]
    x = rows[("paperx/resy/run.mcap", "x")]
    assert x["absorbed"] and [u["rule"] for u in x["tolerance_rules"]] == [2]
    assert not rows[("paperx/resy/summary.json", "J2")]["absorbed"]  # equal as it is: no rule needed
    assert rows[("report.json", "status")]["equal"] and rows[("report.json", "verdict")]["equal"]
    t = doc["tolerances"]
    assert t["file"] == str(tol) and t["n_rules"] == 3 and t["n_absorbed"] == 3
    assert [(r["rule"], r["fields"], r["elements"]) for r in t["by_rule"]] == [(0, 1, 3), (1, 1, 1), (2, 1, 101)]


def test_change_beyond_a_declared_tolerance_fails(tmp_path, trees, capsys):
    a, _, tol = trees
    for name, b in (("h", _tree(tmp_path / "Bh", _moved(rel_h=5e-2), dx=1e-5)),
                    ("Kp", _tree(tmp_path / "Bk", _moved(rel_kp=1e-4), dx=1e-5)),
                    ("x", _tree(tmp_path / "Bx", _moved(), dx=1e-3))):
        rc, out, _ = _run([b, a, "--tolerances", tol, "--json"], capsys)
        doc = json.loads(out)
        assert rc == 1
        assert [r["field"] for r in doc["fields"] if not r["equal"]] == [name]


def test_undeclared_field_fails(tmp_path, trees, capsys):
    a, _, tol = trees
    b = _tree(tmp_path / "B2", _moved(gains={"k1": 10.0, "k2": 20.0 * (1 + 1e-6)}), dx=1e-5)
    rc, out, _ = _run([a, b, "--tolerances", tol], capsys)
    assert rc == 1 and re.search(r"values\s+gains .* DIFF", out)


@pytest.mark.parametrize("change", ["summary status", "row status", "claim verdict", "report on one side",
                                    "count", "boolean", "string", "log_time"])
def test_status_verdict_count_text_fail_whatever_the_rules_say(tmp_path, trees, capsys, change):
    """A rule that would let any number pass (rtol 1e9 over every key) changes none of these."""
    a, _, _ = trees
    blanket = _tolerances(tmp_path / "blanket.yaml", [
        {"key": "*:*", "rtol": 1e9, "atol": 1e9, "reason": "lets any number pass, to show what no rule can"}])
    kw = {"summary status": {"status": "failed"}, "row status": {"row_status": "failed"},
          "claim verdict": {"verdict": "not reproduced"}, "report on one side": {"report": False},
          "log_time": {"dt": 1e-6}}.get(change, {})
    values = {"count": _moved(iterations=31), "boolean": _moved(spr_active=False),
              "string": _moved(message="converged (2 rounds)")}.get(change, _moved())
    b = _tree(tmp_path / "B3", values, dx=1e-5, **kw)
    rc, out, _ = _run([a, b, "--tolerances", blanket, "--json"], capsys)
    doc = json.loads(out)
    assert rc == 1, change
    bad = {(r["file"], r["channel"], r["field"]) for r in doc["fields"] if not r["equal"]}
    expected = {"summary status": ("paperx/resy/summary.json", "summary", "status"),
                "row status": ("report.json", "rows", "status"),
                "claim verdict": ("report.json", "claims", "verdict"),
                "report on one side": ("report.json", "*", "*"),
                "count": ("paperx/resy/summary.json", "values", "iterations"),
                "boolean": ("paperx/resy/summary.json", "values", "spr_active"),
                "string": ("paperx/resy/summary.json", "values", "message"),
                "log_time": ("paperx/resy/run.mcap", "/nominal", "log_time")}[change]
    assert expected in bad
    if change == "row status":
        (row,) = [r for r in doc["fields"] if r["file"] == "report.json" and r["channel"] == "rows"]
        assert row["note"] == "paperx/j2: reproduced -> failed"


def test_summary_and_mcap_modes_key_by_the_last_three_path_components(trees, capsys):
    a, b, tol = trees
    for name in ("summary.json", "run.mcap"):
        pa, pb = a / "paperx" / "resy" / name, b / "paperx" / "resy" / name
        assert _run([pa, pb], capsys)[0] == 1
        rc, out, _ = _run([pa, pb, "--tolerances", tol], capsys)
        assert rc == 0, out
        assert "within a declared tolerance" in out and "report.json: not compared" in out


def test_report_mode_takes_no_tolerances(trees, capsys):
    a, b, tol = trees
    rc, out, err = _run([a / "report.json", b / "report.json", "--tolerances", tol], capsys)
    assert rc == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "two report.json files are compared by status" in err


def test_html_page_names_the_tolerances_file(tmp_path, trees, capsys):
    a, b, tol = trees
    page = tmp_path / "d.html"
    rc, out, _ = _run([a, b, "--tolerances", tol, "--html", page], capsys)
    assert rc == 0, out
    assert out == _run([a, b, "--tolerances", tol], capsys)[1]  # the terminal output is the diff's own
    html = page.read_text()
    assert f"Declared tolerances: <code>{tol}</code> (3 rules): 3 of " in html


def test_without_tolerances_nothing_changes(trees, capsys):
    a, b, _ = trees
    doc = diff.diff_paths(a, b)
    assert "tolerances" not in doc and all("tolerance_rules" not in r for r in doc["fields"])
    assert not any(r["file"] == "report.json" for r in doc["fields"])  # the report is compared only with the file
    rc, out, _ = _run([a, b], capsys)
    assert rc == 1 and "declared" not in out


# ------------------------------------------------------------------ malformed files
GOOD = {"key": "p/r/summary.json:values.h*", "rtol": 1.0e-3, "atol": 0.0, "reason": "flat valley: a test coordinate"}


@pytest.mark.parametrize("case, text, message", [
    ("missing reason", {"rules": [GOOD, {k: v for k, v in GOOD.items() if k != "reason"}]},
     "rule 1 (p/r/summary.json:values.h*): missing key 'reason'"),
    ("unknown key", {"rules": [dict(GOOD, rtl=1.0)]}, "rule 0 (p/r/summary.json:values.h*): unknown key 'rtl'"),
    ("negative", {"rules": [dict(GOOD, rtol=-1.0)]}, "rtol: -1.0 is less than the minimum of 0"),
    ("number as text", "rules:\n  - {key: 'p/r/summary.json:values.h*', rtol: 1e-5, atol: 0.0, reason: 'a test "
                       "coordinate of a flat valley'}\n", "rtol is the text '1e-5', not a number"),
    ("not finite", "rules:\n  - {key: 'p/r/summary.json:values.h*', rtol: .nan, atol: 0.0, reason: 'a test "
                   "coordinate of a flat valley'}\n", "rtol must be finite"),
    ("no field path", {"rules": [dict(GOOD, key="p/r/summary.json")]}, "is not '<paper>/<result>/<file>:<field path>'"),
    ("other file", {"rules": [dict(GOOD, key="p/r/check.json:x")]}, "is not '<paper>/<result>/<file>:<field path>'"),
    ("summary status", {"rules": [dict(GOOD, key="p/r/summary.json:status")]}, "status is never toleranced"),
    ("repeated key", {"rules": [GOOD, dict(GOOD, rtol=1.0)]}, "rule 1 (p/r/summary.json:values.h*): repeats the key "
                                                              "of rule 0"),
    ("short reason", {"rules": [dict(GOOD, reason="because")]}, "reason too short"),
    ("rules not a list", {"rules": {"key": "x"}}, "top level: rules: {'key': 'x'} is not of type 'array'"),
    ("no rules", {"tolerances": []}, "top level: missing key 'rules'"),
    ("a bare list", [GOOD], "top level: needs a mapping {rules: [{key, rtol, atol, reason}, ...]}, not a list"),
    ("not YAML", "rules: [\n", "YAML syntax error"),
    ("empty", "", "file is empty"),
])
def test_malformed_file_is_one_line_exit_2(tmp_path, trees, capsys, case, text, message):
    a, b, _ = trees
    path = tmp_path / "bad.yaml"
    path.write_text(text if isinstance(text, str) else yaml.safe_dump(text, sort_keys=False))
    rc, out, err = _run([a, b, "--tolerances", path], capsys)
    assert rc == 2 and out == "", case
    assert len(err.strip().splitlines()) == 1 and err.startswith(f"replicate: error: {path}: "), err
    assert message in err, err
    with pytest.raises(diff.DiffError, match=re.escape(message)):
        diff.load_tolerances(path)


def test_missing_file_is_one_line(tmp_path, trees, capsys):
    a, b, _ = trees
    rc, out, err = _run([a, b, "--tolerances", tmp_path / "nope.yaml"], capsys)
    assert rc == 2 and out == "" and err.strip() == f"replicate: error: {tmp_path / 'nope.yaml'}: no such file"


def test_glob_syntax():
    rx = diff.glob_regex("forbes2011/table2/summary.json:values.h_optimized[2]*")
    assert rx.match("forbes2011/table2/summary.json:values.h_optimized[2][0]")
    assert not rx.match("forbes2011/table2/summary.json:values.h_optimized[3][0]")  # brackets are literal
    assert diff.glob_regex("a/?/s.json:values.k?").match("a/b/s.json:values.k1")
    assert not diff.glob_regex("a/?/s.json:values.k?").match("a/bc/s.json:values.k1")
    assert diff.glob_regex("*:/n5_*.*").match("forbes2011/table2/responses_optimized.mcap:/n5_tip_mass_x1p5.u")


# ------------------------------------------------------------------ the committed file
def test_committed_file_validates_against_its_schema():
    import jsonschema

    doc = yaml.safe_load(COMMITTED.read_text())
    jsonschema.Draft202012Validator(json.loads(SCHEMA.read_text())).validate(doc)
    tol = diff.load_tolerances(COMMITTED)
    assert len(tol.rules) == len(doc["rules"]) > 0
    assert doc["safety_factor"] >= 1 and doc["measured_on"]
    # every number a reason cites is checked below; an undetermined rule compares nothing
    assert all("measured" in r or (r.get("undetermined") and r["rtol"] == r["atol"] == 0) for r in doc["rules"])


def test_committed_rules_are_tight_and_none_covers_a_whole_result():
    doc = yaml.safe_load(COMMITTED.read_text())
    sf = doc["safety_factor"]
    for i, r in enumerate(doc["rules"]):
        _, _, field = r["key"].partition(":")
        assert not re.fullmatch(r"(values)?[*.]*", field), (i, r["key"])  # a whole file's numbers
        if r.get("undetermined"):  # a path or a valley member's property, named by its key
            assert re.search(r"iterations|nfev|messages?|spr_active|J2_history|design_spread/.*(slots|report_note)",
                             r["key"]), (i, r["key"])
            continue
        assert r["rtol"] == 0 or r["atol"] == 0, (i, "one of rtol, atol: the other is the command line's")
        m = r["measured"]
        for name, spread in (("rtol", m["rel"]), ("atol", m["abs"])):
            assert r[name] <= 1.1 * sf * spread * (1 + 0.051), (i, r["key"], name, r[name], spread)
        # why it may move: round-off (in a value, in a J2 at a search's end, at a discontinuity, in a difference
        # of J2 values) or a named flat-valley coordinate and what it sets
        assert r["reason"].startswith(("Round-off level: ", "Round-off at a discontinuity: ", "J2 at the end of a "
                                       "search: ", "A difference of J2 values", "Flat valley: ")), (i, r["reason"])


# ------------------------------------------------------------------ the two kernel builds it was measured on
#: the fields that still differ between the kernel builds under the committed file: none is a number a
#: rule may widen (counts, solver messages, a boolean, a history's length), so they must be equal and are not
UNDETERMINED = {
    ("forbes2011/calibration/summary.json", "families"):
        "iteration and evaluation counts, exchange-round messages and spr_active_by_design.table2_n5 (a boolean) "
        "of the 'torque + rate noise + position noise' family's searches",
    ("forbes2011/table2/summary.json", "optimized"):
        "iterations and messages (exchange rounds) of the n = 3, 5 searches",
    ("forbes2011/twolink_full_order/summary.json", "starts"): "iterations of the three full-order searches",
    ("synthesis/forbes2011_spr_h2/summary.json", "iterations_warm"): "the warm-started search's iteration count",
    ("synthesis/forbes2011_spr_h2/summary.json", "J2_history_warm"): "its J2 history, one entry per iteration",
    # since commit 94f07e1 (issue 29's primary family) the cold-start run's path differs between kernels too
    ("synthesis/forbes2011_spr_h2/summary.json", "iterations"): "the cold-start search's iteration count",
    ("synthesis/forbes2011_spr_h2/summary.json", "J2_history"): "its J2 history, one entry per iteration",
    # issue 29, item 6: the feedback-only slews' adaptive-integrator right-hand-side calls
    ("forbes2011/twolink_tracking/summary.json", "decoupled_feedback_only_nfev"): "integrator calls (its steps)",
    ("forbes2011/twolink_tracking/summary.json", "full_order_feedback_only_nfev"): "integrator calls (its steps)",
    ("forbes2011/twolink_tracking/summary.json", "ritz_n5_feedback_only_nfev"): "integrator calls (its steps)",
    ("forbes2011/design_spread/summary.json", "table2_n5"): "the ends of the Ritz n = 5 set's searches (slots)",
    ("forbes2011/design_spread/summary.json", "third_order"): "the ends of the third-order set's searches (slots)",
    ("forbes2011/design_spread/summary.json", "full_order"): "the ends of the full-order set's searches (slots)",
    ("forbes2011/design_spread/summary.json", "report_note"): "the sentence that prints the set's largest spread",
}


def _kernel_trees():
    a, _, b = KERNEL_TREES.partition(":")
    a, b = Path(a), Path(b)
    if not ((a / "report.json").is_file() and (b / "report.json").is_file()):
        pytest.skip(f"no kernel builds at {a} and {b} (REPLICATE_KERNEL_TREES='A:B'; CI has none)")
    return a, b


def test_kernel_builds_differ_only_in_what_the_file_declares_undetermined(capsys):
    a, b = _kernel_trees()
    rc, out, err = _run([a, b, "--tolerances", COMMITTED, "--json"], capsys)
    doc = json.loads(out)
    assert rc == 0, {(r["file"], r["field"]): r["note"] for r in doc["fields"] if not r["equal"]}
    report = {r["channel"]: r for r in doc["fields"] if r["file"] == "report.json"}
    assert report["rows"]["equal"] and report["claims"]["equal"] and report["rows"]["n_a"] > 0
    # the fields only the undetermined rules let pass are the ones issue 24 measured
    undetermined = {r.key for r in diff.load_tolerances(COMMITTED).rules if r.undetermined}
    absorbed = {(r["file"], r["field"]) for r in doc["fields"]
                if any(t.get("key") in undetermined for t in r.get("tolerance_rules", []) if isinstance(t, dict))}
    assert absorbed <= set(UNDETERMINED), absorbed


def _pairs(a: Path, b: Path):
    """Every element both trees have that a rule can decide, as ``(key, x, y)``: a numeric,
    non-integer summary element (``x``, ``y`` scalars) or an MCAP column other than ``log_time``
    with one shape on both sides (arrays). ``_measure`` and workflow/scripts/remeasure_tolerances.py
    walk the trees through it."""
    for rel, kind in sorted(diff._tree_files(a).items()):
        if not (b / rel).is_file():
            continue
        if kind == "summary":
            sa, sb = diff._summary(a / rel), diff._summary(b / rel)
            for k in sorted(set(sa["values"]) & set(sb["values"])):
                fa, fb = {}, {}
                diff._flatten(sa["values"][k], "", fa)
                diff._flatten(sb["values"][k], "", fb)
                for el in fa.keys() & fb.keys():
                    x, y = fa[el], fb[el]
                    if not (diff._num(x) and diff._num(y)) or (isinstance(x, int) and isinstance(y, int)):
                        continue
                    yield f"{rel}:{diff._element_path(k, el)}", x, y
        else:
            la, lb = diff._read_log(a / rel), diff._read_log(b / rel)
            for topic in la.channels.keys() & lb.channels.keys():
                ca, cb = la.channels[topic], lb.channels[topic]
                for f in (ca.keys() & cb.keys()) - {"log_time"}:
                    x, y = ca[f], cb[f]
                    if x.dtype == object or y.dtype == object or x.shape != y.shape:
                        continue
                    yield f"{rel}:{topic}.{f}", x, y


def _measure(a: Path, b: Path, tol: diff.Tolerances) -> dict:
    """``{rule index: [max rel, max abs]}`` over the elements (samples) beyond --rtol/--atol that each rule decides."""
    got: dict = {r.index: [0.0, 0.0] for r in tol.rules}
    for key, x, y in _pairs(a, b):
        rule = tol.match(key)
        if rule is None:
            continue
        g = got[rule.index]
        if not isinstance(x, np.ndarray):  # a summary element
            d, s = abs(x - y), max(abs(x), abs(y))
            if d > ATOL + RTOL * s:
                g[0], g[1] = max(g[0], d / s if s else math.inf), max(g[1], d)
            continue
        both = np.isnan(x) & np.isnan(y)
        x, y = np.where(both, 0.0, x), np.where(both, 0.0, y)
        d, s = np.abs(x - y), np.maximum(np.abs(x), np.abs(y))
        beyond = d > ATOL + RTOL * s
        if beyond.any():
            i = np.argmax(np.where(beyond, d, -1.0))
            g[0] = max(g[0], float((d[beyond] / s[beyond]).max()))
            g[1] = max(g[1], float(d.flat[i]))
    return got


def _up2(x: float) -> float:
    """``x`` rounded up to two significant digits."""
    if x == 0:
        return 0.0
    e = math.floor(math.log10(x)) - 1
    return math.ceil(round(x / 10.0 ** e, 9)) * 10.0 ** e


def test_kernel_builds_reproduce_every_measured_spread_and_tolerance():
    a, b = _kernel_trees()
    doc = yaml.safe_load(COMMITTED.read_text())
    sf = doc["safety_factor"]
    got = _measure(a, b, diff.load_tolerances(COMMITTED))
    wrong = []
    for i, r in enumerate(doc["rules"]):
        if r.get("undetermined"):  # compares nothing, measures nothing
            continue
        rel, ab = got[i]
        m = r["measured"]
        tol = r["rtol"] if r["rtol"] else r["atol"]
        want = _up2(sf * (rel if r["rtol"] else ab))
        ok = (math.isclose(m["rel"], rel, rel_tol=0.051, abs_tol=0)
              and math.isclose(m["abs"], ab, rel_tol=0.051, abs_tol=0)
              and math.isclose(tol, want, rel_tol=1e-9, abs_tol=0))
        if not ok:
            wrong.append(f"rule {i} {r['key']}: measured {{rel: {rel:.2g}, abs: {ab:.2g}}}, tolerance {want:.2g} "
                         f"(file: {m}, {tol:g})")
    assert not wrong, "\n".join(wrong)
