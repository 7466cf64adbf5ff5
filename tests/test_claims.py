"""Tests of replicate.claims: the claims.yaml format and the verdict computed from row statuses."""
from __future__ import annotations

import pytest
import yaml

from replicate.claims import VERDICTS, ClaimsError, evaluate, load_claims, verdict

IDS = {"a", "b", "c", "d"}


def _write(tmp_path, claims):
    p = tmp_path / "claims.yaml"
    p.write_text(yaml.safe_dump({"paper": "damaren2000", "claims": claims}, sort_keys=False))
    return p


def _claim(**kw):
    c = {"id": "c1", "claim": "the paper says so", "source": "Sec. 5", "evidence": ["a", "b"]}
    c.update(kw)
    return c


@pytest.mark.parametrize("statuses, expected", [
    ({"a": "reproduced", "b": "reproduced"}, "reproduced"),
    ({"a": "reproduced", "b": "deviation"}, "not reproduced"),
    ({"a": "failed", "b": "reproduced"}, "not reproduced"),
    ({"a": "reproduced", "b": "missing"}, "untestable"),
])
def test_verdict_without_choices(statuses, expected):
    v, why = verdict(_claim(), statuses)
    assert v == expected
    assert why


def test_verdict_with_choices_depends_and_names_them():
    c = _claim(evidence=["a", "b", "c"], choices={"zero delay (chosen)": ["b"], "one sample of delay": ["c"]})
    st = {"a": "reproduced", "b": "reproduced", "c": "deviation"}
    v, why = verdict(c, st)
    assert v == "depends"
    assert why == "holds under zero delay (chosen); not under one sample of delay"
    assert verdict(c, dict(st, c="reproduced"))[0] == "reproduced"
    assert verdict(c, dict(st, b="deviation"))[0] == "not reproduced"
    # a common row (under no choice) that fails sinks every choice
    assert verdict(c, dict(st, a="deviation", c="reproduced"))[0] == "not reproduced"


def test_untestable_claim_says_why():
    c = _claim(evidence=[], untestable="the paper prints no number for it")
    del c["evidence"]
    assert verdict(c, {}) == ("untestable", "the paper prints no number for it")


def test_evaluate_makes_report_entries():
    rows = [{"paper": "damaren2000", "id": i, "status": "reproduced", "kind": "prediction"} for i in ("a", "b")]
    [doc] = evaluate("damaren2000", [_claim(verdict="reproduced", note="  two\n lines ")], rows)
    assert doc == {"paper": "damaren2000", "id": "c1", "claim": "the paper says so", "source": "Sec. 5",
                   "verdict": "reproduced", "why": "every evidence row reproduced", "recorded": "reproduced",
                   "evidence": ["a", "b"], "choices": {}, "note": "two lines", "because": [], "readings": {},
                   "calibration_members": None, "member_choices": {}, "summarizes": []}


def test_load_valid_file(tmp_path):
    claims = load_claims(_write(tmp_path, [_claim(verdict="depends", choices={"x": ["a"], "y": ["b"]})]), IDS)
    assert [c["id"] for c in claims] == ["c1"]
    assert load_claims(tmp_path / "nope.yaml") == []


@pytest.mark.parametrize("claims, match", [
    ([_claim(evidence=["a", "zz"])], "claim 'c1': evidence row 'zz' is not an id of published.yaml"),
    ([_claim(verdict="mostly")], "claim 'c1': verdict 'mostly' not one of reproduced, not reproduced"),
    ([_claim(), _claim()], "claim 'c1': duplicate id"),
    ([_claim(claim="")], "claim 'c1': missing 'claim'"),
    ([_claim(evidnce=["a"])], "claim 'c1': unknown key 'evidnce'"),
    ([_claim(evidence="a")], "'evidence' must be a flat list of published row ids"),
    ([_claim(evidence=[["a", "b"]])], "'evidence' must be a flat list of published row ids"),
    ([_claim(evidence=[])], "no 'evidence'; say why nothing tests it under 'untestable'"),
    ([_claim(untestable="no data")], "has both 'evidence' and 'untestable'"),
    ([_claim(choices={"only": ["a"]})], "'choices' needs at least two choices"),
    ([_claim(choices={"x": ["a"], "y": ["c"]})], "choice 'y' names row 'c', which is not in 'evidence'"),
    ([_claim(choices={"x": ["a"], "y": []})], "choice 'y': no rows; only a reading may have none"),
    (["just text"], "claims[0] must be a mapping"),
])
def test_bad_claims_one_line_naming_file_and_claim(tmp_path, claims, match):
    p = _write(tmp_path, claims)
    with pytest.raises(ClaimsError) as exc:
        load_claims(p, IDS)
    msg = str(exc.value)
    assert msg.startswith(f"{p}: ") and "\n" not in msg
    assert match in msg


def test_top_level_must_hold_claims(tmp_path):
    p = tmp_path / "claims.yaml"
    p.write_text("- id: x\n")
    with pytest.raises(ClaimsError, match="top level must be a mapping with a list 'claims'"):
        load_claims(p)


def test_every_paper_claims_file_is_valid_and_central_claims_first():
    """Each paper of the registry (pseudo-papers aside) has at least four claims naming real rows."""
    from pathlib import Path

    from replicate import registry
    from replicate.check import load_published

    root = Path(__file__).resolve().parents[1] / "data"
    for paper in registry.papers():
        if paper in registry.pseudo_papers():
            continue
        ids = {e["id"] for e in load_published(root / paper / "published.yaml")}
        claims = load_claims(root / paper / "claims.yaml", ids)
        assert len(claims) >= 4, f"{paper}: {len(claims)} claims"
        assert all(c.get("verdict") in VERDICTS for c in claims), f"{paper}: every claim records its verdict"


def test_claim_with_only_unpredicted_evidence_is_untestable():
    st = {"a": "reproduced", "b": "reproduced"}
    v, why = verdict(_claim(), st, {"a": "calibrated", "b": "by construction"})
    assert v == "untestable" and "nothing predicts it" in why and "calibrated" in why
    assert verdict(_claim(), st, {"a": "calibrated", "b": "prediction"})[0] == "reproduced"
    assert verdict(_claim(), st, {"a": "design input", "b": "experimental"})[0] == "reproduced"


# ------------------------------------------------------------------ kinds and unresolved rows (issue 27, items 3, 5)
@pytest.mark.parametrize("shown", ["calibrated", "design input", "by construction", "consistency", "illustration"])
def test_rows_that_are_shown_never_decide_a_verdict(shown):
    """The case of Forbes 2012 controller_shape: one reproduced prediction and a missed fit
    target. Before the rule the calibrated miss made the claim 'not reproduced'."""
    st = {"a": "reproduced", "b": "deviation"}
    v, why = verdict(_claim(), st, {"a": "prediction", "b": shown})
    assert v == "reproduced"
    assert why == f"every counted row reproduced; shown, not counted ({shown}): b"
    assert verdict(_claim(), dict(st, a="deviation"), {"a": "prediction", "b": shown})[0] == "not reproduced"
    # a failed shown row is counted by the headline (failure line), never by the verdict
    assert verdict(_claim(), dict(st, b="failed"), {"a": "prediction", "b": shown})[0] == "reproduced"


def test_claim_with_only_consistency_or_illustration_rows_is_untestable():
    v, why = verdict(_claim(), {"a": "deviation", "b": "reproduced"}, {"a": "consistency", "b": "illustration"})
    assert v == "untestable"
    assert why == "no prediction or experimental evidence (only consistency, illustration): nothing predicts it"


@pytest.mark.parametrize("reason", ["below resolution", "inconclusive"])
def test_unresolved_rows_are_dropped_and_alone_make_the_claim_untestable(reason):
    kinds = {"a": "prediction", "b": "prediction"}
    why = {"a": "", "b": f"{reason}: the numbers"}
    st = {"a": "reproduced", "b": "unresolved"}
    v, text = verdict(_claim(), st, kinds, why)
    assert v == "reproduced" and f"unresolved, dropped ({reason}): b" in text
    # an unresolved row is neither a reproduction nor a deviation: a deviation elsewhere still counts
    assert verdict(_claim(), dict(st, a="deviation"), kinds, why)[0] == "not reproduced"
    v, text = verdict(_claim(), {"a": "unresolved", "b": "unresolved"}, kinds, dict(why, a=why["b"]))
    assert v == "untestable" and text.startswith(f"{reason}: every counted evidence row is unresolved")


def test_both_unresolved_reasons_are_named():
    v, text = verdict(_claim(), {"a": "unresolved", "b": "unresolved"}, {"a": "prediction", "b": "prediction"},
                      {"a": "inconclusive: solver error", "b": "below resolution: 4e-5"})
    assert v == "untestable" and text.startswith("below resolution, inconclusive: ")


def test_a_choice_left_with_only_unresolved_rows_is_not_judged():
    c = _claim(evidence=["a", "b"], choices={"primary": ["a"], "other family": ["b"]})
    kinds = {"a": "prediction", "b": "prediction"}
    st = {"a": "reproduced", "b": "unresolved"}
    v, why = verdict(c, st, kinds, {"b": "below resolution: inside the band"})
    # without the rule the unresolved row would sink its choice and make the claim 'depends'
    assert v == "reproduced"
    assert "no counted, decided row under other family" in why
    assert verdict(c, dict(st, a="deviation"), kinds, {"b": "below resolution: x"})[0] == "not reproduced"


def test_the_reason_notes_every_proxy_row():
    v, why = verdict(_claim(), {"a": "reproduced", "b": "reproduced"}, {"a": "prediction", "b": "experimental"},
                     proxy={"a": "the closed-loop H2 cost stands in for the measured performance", "b": None})
    assert v == "reproduced"
    assert why == ("every evidence row reproduced; proxy (a model quantity standing in for an experimental "
                   "statement): a (the closed-loop H2 cost stands in for the measured performance)")


def test_evaluate_reads_why_and_proxy_from_the_rows():
    rows = [{"paper": "p", "id": "a", "status": "unresolved", "kind": "prediction", "why": "inconclusive: e",
             "proxy": None},
            {"paper": "p", "id": "b", "status": "reproduced", "kind": "prediction", "why": "", "proxy": "stand-in"}]
    [doc] = evaluate("p", [_claim()], rows)
    assert doc["verdict"] == "reproduced"
    assert "unresolved, dropped (inconclusive): a" in doc["why"] and "b (stand-in)" in doc["why"]



def test_a_summary_claim_is_reproduced_only_if_every_named_claim_is(tmp_path):
    """``summarizes`` (issue 28: "all theoretical predictions were validated"): the verdict is
    derived from the named claims, the evidence shown is theirs, and load_claims refuses a
    summary with evidence of its own or naming an unknown claim."""
    from replicate.claims import ClaimsError, load_claims, summary_verdict

    rows = [{"paper": "p", "id": i, "status": s, "kind": "prediction"}
            for i, s in (("a", "reproduced"), ("b", "deviation"))]
    c1, c2 = _claim(id="c1", evidence=["a"]), _claim(id="c2", evidence=["b"])
    summ = {"id": "all", "claim": "all validated", "source": "Conclusions", "summarizes": ["c1", "c2"]}
    docs = {d["id"]: d for d in evaluate("p", [summ, c1, c2], rows)}
    assert docs["all"]["verdict"] == "not reproduced" and docs["all"]["evidence"] == ["a", "b"]
    assert docs["all"]["summarizes"] == ["c1", "c2"] and "not reproduced: c2" in docs["all"]["why"]
    assert summary_verdict(summ, {"c1": "reproduced", "c2": "reproduced"})[0] == "reproduced"
    assert summary_verdict(summ, {"c1": "reproduced", "c2": "untestable"})[0] == "untestable"
    assert summary_verdict(summ, {"c1": "depends", "c2": "untestable"})[0] == "depends"
    for bad, match in (({"evidence": ["a"]}, "has no 'evidence' of its own"),
                       ({"summarizes": ["c9"]}, "summarizes 'c9', which is not a claim"),
                       ({"summarizes": []}, "non-empty list")):
        f = tmp_path / "claims.yaml"
        f.write_text(yaml.safe_dump({"paper": "p", "claims": [dict(summ, **bad), dict(c1, choices={}),]}))
        with pytest.raises(ClaimsError, match=match):
            load_claims(f)
