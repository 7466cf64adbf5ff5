"""The one tolerance rule (issue 27, item 9; replicate.tolerance, docs/formats.md "Tolerances"):
applied to every row of every committed published.yaml, and to probe rows that break it."""
import re
from pathlib import Path

import pytest
import yaml

from replicate.check import PublishedError, load_published
from replicate.tolerance import REASONS, RULES, RuleError, check_rule, expected_tolerance, half_unit

ROOT = Path(__file__).resolve().parents[1]
FILES = sorted((ROOT / "data").glob("*/published.yaml"))

ROW = dict(id="x", result="r", key="k", quantity="q", value=0.973, printed="0.973", source="Table 1",
           kind="prediction", tolerance={"abs": 0.0005, "rel": 0.0}, tolerance_rule="half-unit",
           reason="printed to three decimals")


def _rows():
    for f in FILES:
        for e in yaml.safe_load(f.read_text())["entries"]:
            yield f.parent.name, e


def test_there_are_rows():
    assert len(FILES) >= 5 and sum(1 for _ in _rows()) > 300


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.parent.name)
def test_every_row_names_its_rule_and_has_its_tolerance(path):
    """Every row has a tolerance_rule, and its tolerance is the one the rule gives."""
    for e in load_published(path):  # the loader checks the tolerance against the rule
        assert "tolerance_rule" in e, f"{path}: entry '{e['id']}' names no tolerance_rule"
        check_rule(e)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.parent.name)
def test_header_states_the_rule(path):
    head = path.read_text().split("\nentries:")[0]
    assert "Tolerance rule" in head and all(r in head for r in RULES), path
    assert all(r in head for r in REASONS), path


def test_approximately_in_the_words_means_the_approximately_rule():
    """A row whose printed words say 'approximately' with the number uses 5 %, not the half unit
    (the Forbes 2012 inconsistency of issue 27: +-0.05 rad/s and 5 % for the same words)."""
    for paper, e in _rows():
        if re.search(r"\bapproximately\s+[-\d.]", str(e["printed"])) and e.get("compare", "value") == "value":
            assert e["tolerance_rule"] == "approximately", (paper, e["id"])


def test_same_printed_words_same_tolerance():
    """Rows of one paper and kind that print the same number in the same words tolerate the same
    (a fit target and a prediction may print the same digits: Damaren's mu* and mu_cr of row 1)."""
    seen = {}
    for paper, e in _rows():
        if e.get("compare", "value") != "value" or not isinstance(e["value"], (int, float)):
            continue
        if e["kind"] == "design input":
            continue
        seen.setdefault((paper, e["kind"], str(e["printed"]).strip(), e["value"]), set()).add(str(e["tolerance_rule"]))
    mixed = {k: v for k, v in seen.items() if len(v) > 1}
    assert not mixed, mixed


def test_calibrated_fit_residual_names_a_criterion_that_exists():
    for paper, e in _rows():
        rule = e["tolerance_rule"]
        if isinstance(rule, dict) and rule["reason"] == "calibrated fit residual":
            path, _, key = rule["criterion"].partition(" ")
            f = ROOT / path
            assert f.is_file(), (paper, e["id"], path)
            if key and f.suffix == ".yaml":
                node = yaml.safe_load(f.read_text())
                for part in key.split("."):
                    assert isinstance(node, dict) and part in node, (paper, e["id"], rule["criterion"])
                    node = node[part]
            elif key:
                assert key in f.read_text(), (paper, e["id"], rule["criterion"])


# --- the rule itself, on probes -----------------------------------------------------------

@pytest.mark.parametrize("digits,half", [("0.973", 5e-4), ("113", 0.5), ("2.664e-3", 5e-7), ("70e9", 5e8),
                                         ("-0.4830", 5e-5), ("12", 0.5), ("1e4", 5e3)])
def test_half_unit(digits, half):
    assert half_unit(digits) == pytest.approx(half, rel=1e-12)


def test_half_unit_converts_to_the_rows_unit():
    e = dict(ROW, value=0.000508, printed="0.508 g m^2", digits="0.508")
    assert expected_tolerance(e) == {"abs": pytest.approx(5e-7, rel=1e-9), "rel": 0.0}


@pytest.mark.parametrize("change,match", [
    (dict(tolerance={"abs": 0.001, "rel": 0.0}), "is not the"),                   # the Damaren f1 kind: not the half unit
    (dict(value=19.6, printed="approximately 19.6 rad/s", tolerance={"abs": 0.05, "rel": 0.0},
          tolerance_rule="approximately"), "is not the"),                          # the Forbes 2012 kind: +-0.05 for 'approximately'
    (dict(tolerance_rule="rounded"), "not one of"),
    (dict(tolerance_rule={"reason": "the landscape is flat"}), "free text alone is not a reason"),
    (dict(tolerance_rule={"reason": "read from a figure", "figure": "Fig. 4"}), "needs 'resolution'"),
    (dict(tolerance_rule={"reason": "read from a figure", "figure": "Fig. 4", "resolution": {"abs": 5},
                          "note": "x"}), "unknown field"),
    (dict(tolerance_rule="truncated", tolerance={"abs": 0, "rel": 0}), "one-sided"),
    (dict(tolerance_rule="echo"), "design input"),
    (dict(tolerance_rule="exact", tolerance={"abs": 0, "rel": 0}), "half a unit"),
    (dict(printed="about 1", tolerance_rule="half-unit"), "needs 'digits'"),
    (dict(digits="0.97x"), "not a printed number"),
    (dict(value=0.5, digits="0.973"), "power-of-ten unit"),
    (dict(compare="bool", value=True), "not compare: bool"),
])
def test_rule_violations_fail(change, match):
    with pytest.raises(RuleError, match=match):
        check_rule(dict(ROW, **change))


@pytest.mark.parametrize("change", [
    dict(),
    dict(value=19.6, printed="approximately 19.6", tolerance={"abs": 0, "rel": 0.05}, tolerance_rule="approximately"),
    dict(compare="ge", tolerance={"abs": 0, "rel": 0}, tolerance_rule="truncated"),
    dict(value=-2.5, compare="le", tolerance={"abs": 0, "rel": 0}, tolerance_rule="truncated"),
    dict(compare="bool", value=True, tolerance={"abs": 0, "rel": 0}, tolerance_rule="exact"),
    dict(kind="design input", tolerance={"abs": 0, "rel": 1e-9}, tolerance_rule="echo"),
    dict(tolerance={"abs": 5.0, "rel": 0}, tolerance_rule={"reason": "read from a figure", "figure": "Fig. 4",
                                                          "resolution": {"abs": 5.0}}),
    dict(tolerance={"abs": 0, "rel": 0.5}, tolerance_rule={"reason": "order of magnitude", "why": "'on the order of'"}),
    dict(value=[0.8365, -0.483], printed="[0.8365, -0.4830]^T m", digits=["0.8365", "-0.4830"],
         tolerance={"abs": 5e-5, "rel": 0}),
])
def test_rule_holds(change):
    check_rule(dict(ROW, **change))


def test_loader_error_is_one_line_naming_file_and_entry(tmp_path):
    p = tmp_path / "published.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "entries": [dict(ROW, tolerance={"abs": 0.01, "rel": 0})]}))
    with pytest.raises(PublishedError) as exc:
        load_published(p)
    msg = str(exc.value)
    assert "\n" not in msg and str(p) in msg and "entry 'x'" in msg and "half-unit" in msg


def test_loader_rejects_non_string_digits(tmp_path):
    p = tmp_path / "published.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "entries": [dict(ROW, digits=0.973)]}))
    with pytest.raises(PublishedError, match="digits must be the printed number as a string"):
        load_published(p)
