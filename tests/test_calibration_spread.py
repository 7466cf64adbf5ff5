"""Issue 27, item 4: calibration spread. A prediction row that depends on a calibration shows
its spread over the registered near-optimal set and which members reproduce it; a claim is
'depends' on the calibration only if one named member reproduces ALL its counted rows; an
ordering is unresolved when the members do not all give it the same sign."""
import pytest
import yaml

from replicate.check import PublishedError, check_entry, load_published
from replicate.claims import ClaimsError, evaluate, load_claims

ROW = {"id": "pm", "result": "margins", "key": "pm_deg", "quantity": "phase margin", "value": 86.9, "printed": "86.9",
       "unit": "deg", "source": "Sec. V-C", "kind": "prediction", "tolerance": {"abs": 0.05}, "reason": "half unit",
       "deviation": "lands below", "spread": {"result": "near_optimal", "key": "members", "index": "pm"}}


def test_a_row_shows_its_spread_and_the_members_that_reproduce_it():
    values = {"margins": {"pm_deg": 81.9}, "near_optimal": {"members": {"pm": [81.9, 79.4, 86.92, 87.5, None]}}}
    row = check_entry(ROW, 81.9, values)
    assert row["status"] == "deviation"  # the spread never changes the row's own status
    # None is a value ("infinite"); text is none (a member's computation that could not decide)
    assert row["spread"] == [79.4, 87.5] and row["members_reproducing"] == [2] and row["spread_members"] == 5
    inf = check_entry(dict(ROW, value=None), None, {"margins": {"pm_deg": None},
                                                    "near_optimal": {"members": {"pm": [None, "undecided: x", 3.0]}}})
    assert inf["members_reproducing"] == [0] and inf["spread_members"] == 2
    assert "member 2 reproduces it" in row["spread_note"]
    row = check_entry(ROW, 81.9, {"margins": {"pm_deg": 81.9}, "near_optimal": {"members": {"pm": [81.9, 80.0]}}})
    assert row["members_reproducing"] == [] and "no member reproduces it" in row["spread_note"]


def test_a_calibrated_row_has_no_spread(tmp_path):
    e = dict(ROW, kind="calibrated", fit="forbes2012/margins")
    p = tmp_path / "published.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "entries": [e]}))
    with pytest.raises(PublishedError, match="spread is for kinds prediction, experimental only.*fit target"):
        load_published(p)


ORDER = {"id": "full_beats_third", "result": "ordering", "key": "full_below_third", "quantity": "ordering",
         "value": True, "printed": "full order better", "source": "Sec. 5.3", "kind": "prediction",
         "compare": "bool", "tolerance": {}, "reason": "an ordering",
         "resolution": {"band": {"rel": 1.0e-4, "reason": "the searches' resolution"},
                        "less": [{"a": {"key": "J2_full", "members": {"result": "near_optimal", "key": "members",
                                                                     "index": "J2_full"}},
                                  "b": {"key": "J2_third", "members": {"result": "near_optimal", "key": "members",
                                                                      "index": "J2_third"}}}]}}


@pytest.mark.parametrize("full, third, status", [
    ([2.70, 2.60, 2.90], [2.80, 2.70, 3.00], "reproduced"),   # every member: full below third (paired, not hulls)
    ([2.70, 2.75, 2.90], [2.80, 2.70, 3.00], "unresolved"),   # member 1 reverses the ordering
])
def test_an_ordering_is_decided_member_by_member(full, third, status):
    values = {"ordering": {"J2_full": 2.70, "J2_third": 2.80, "full_below_third": True},
              "near_optimal": {"members": {"J2_full": full, "J2_third": third}}}
    row = check_entry(ORDER, True, values)
    assert row["status"] == status
    assert "over 3 near-optimal calibrations" in row["why"]


KINDS = {"a": "prediction", "b": "prediction", "c": "calibrated"}


def _load(tmp_path, **claim):
    c = {"id": "c1", "claim": "the paper says so", "source": "Sec. 5", "evidence": ["a", "b", "c"]}
    c.update(claim)
    p = tmp_path / "claims.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "claims": [c]}, sort_keys=False))
    return load_claims(p, {"a", "b", "c"})


def _eval(claims, statuses, members):
    rows = [{"paper": "p", "id": k, "status": s, "kind": KINDS[k], "members_reproducing": members.get(k)}
            for k, s in statuses.items()]
    return evaluate("p", claims, rows)[0]


def test_a_named_member_that_reproduces_every_counted_row_makes_the_claim_depend(tmp_path):
    (c,) = _load(tmp_path, choices={"weights of member 3": {"member": 3, "why": "objective 4 % above the optimum"}})
    got = _eval([c], {"a": "deviation", "b": "reproduced", "c": "deviation"}, {"a": [3, 5], "b": [0, 3]})
    assert got["verdict"] == "depends" and "member 3" in got["why"]
    assert got["calibration_members"] == [3] and got["member_choices"] == {"weights of member 3": 3}


def test_a_member_that_misses_one_row_is_shown_and_the_verdict_stands(tmp_path):
    (c,) = _load(tmp_path, choices={"weights of member 5": {"member": 5}})
    # member 5 reproduces a but not b; b has a spread of its own
    got = _eval([c], {"a": "deviation", "b": "reproduced", "c": "reproduced"}, {"a": [3, 5], "b": [0, 3]})
    assert got["verdict"] == "not reproduced" and "member 5 does not reproduce b" in got["why"]
    assert got["calibration_members"] == [3]  # the member that would: tests/test_findings names it or fails


def test_a_row_without_spread_holds_for_every_member_only_if_reproduced(tmp_path):
    (c,) = _load(tmp_path, choices={"member 3": {"member": 3}})
    got = _eval([c], {"a": "deviation", "b": "deviation", "c": "reproduced"}, {"a": [3]})
    assert got["verdict"] == "not reproduced" and got["calibration_members"] == []


@pytest.mark.parametrize("choice, match", [
    ({"member": 0}, "member 0 is the fitted optimum"),
    ({"member": 2, "rows": ["a"]}, "judged on every counted row"),
    ({"member": "two"}, "must be the number"),
])
def test_bad_member_choices_are_one_line(tmp_path, choice, match):
    with pytest.raises(ClaimsError, match=match):
        _load(tmp_path, choices={"m": choice})


def test_a_claim_a_calibration_member_would_reproduce_names_it():
    """On the built report: a claim that fails at the fitted optimum, while some member of the
    registered near-optimal set reproduces all of its counted rows together, names one such
    member in its choices (and is then 'depends'); a named member that no longer does is
    shown as such in the reason."""
    import json
    from pathlib import Path

    report = Path(__file__).resolve().parents[1] / "results" / "report.json"
    if not report.is_file():
        pytest.skip("no results/report.json (run snakemake first)")
    doc = json.loads(report.read_text())
    for c in doc["claims"]:
        cal = c["calibration_members"]
        if cal and c["verdict"] != "reproduced":
            assert set(c["member_choices"].values()) & set(cal), (
                f"{c['paper']}/{c['id']}: members {cal} of the near-optimal set reproduce all its counted rows; "
                f"name one in its choices ({{member: k, why}})")
    rows = [r for r in doc["rows"] if r.get("spread_note")]
    assert rows, "no row carries a calibration spread"
    assert all(r["kind"] in ("prediction", "experimental") for r in rows)


def test_a_row_is_decided_without_its_spread_when_the_set_is_not_built(tmp_path):
    """The spread is shown beside the row's own comparison: a DAG that does not build the
    near-optimal set (e.g. a subset of the results) still decides the row, and says what it
    does not show; a failed set says so too."""
    import json

    from replicate.check import check_result

    p = tmp_path / "published.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "entries": [dict(ROW, result="r", key="pm_deg")]}))
    res = tmp_path / "results" / "p"
    (res / "r").mkdir(parents=True)
    s = res / "r" / "summary.json"
    s.write_text(json.dumps({"paper": "p", "result": "r", "status": "ok", "units": {}, "values": {"pm_deg": 86.92}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "reproduced" and row["spread_note"] == "calibration spread not shown: near_optimal is not built"
    (res / "near_optimal").mkdir()
    (res / "near_optimal" / "summary.json").write_text(json.dumps(
        {"paper": "p", "result": "near_optimal", "status": "failed", "message": "stale", "values": {}, "units": {}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "reproduced" and row["spread_note"].endswith("near_optimal failed")
