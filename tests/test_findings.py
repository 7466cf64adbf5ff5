"""Issue 27, items 1-2: findings (one root cause, stated once) and each check counted once.

Unit tests on probe files (each rule refuses what it must), and the rules on the built
report: every deviating prediction or experimental row names exactly one finding, every
not-reproduced or depends claim names the findings it rests on and they agree with its
rows, and no two rows are the same check unless one says so (``same_as``)."""
import json
import math
from pathlib import Path

import pytest
import yaml

from replicate import paperdata
from replicate.findings import FindingsError, derive, load_findings
from replicate.report.model import finding_tally, headline_counts, headline_line, independent_checks
from replicate.vocabulary import PREDICTIVE

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "results" / "report.json"


def _write(path: Path, doc) -> Path:
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _finding(**kw):
    f = {"id": "f1", "finding": "The printed inertias make g1* not positive real at mu = 0.6.",
         "kind": "paper inconsistency", "evidence": ["r1"]}
    f.update(kw)
    return f


def test_a_good_findings_file_loads(tmp_path):
    p = _write(tmp_path / "findings.yaml", {"paper": "x", "findings": [_finding(note="Sec. V says otherwise.")]})
    (f,) = load_findings(p, {"r1"})
    assert f["kind"] == "paper inconsistency" and f["evidence"] == ["r1"]
    assert load_findings(tmp_path / "none.yaml") == []


@pytest.mark.parametrize("change,match", [
    ({"kind": "typo"}, "kind 'typo' not one of paper inconsistency, unstated choice"),
    ({"finding": "One cause. And a second sentence."}, "must be one sentence"),
    ({"finding": ""}, "missing 'finding'"),
    ({"evidence": []}, "non-empty list of published row ids"),
    ({"evidence": ["nope"]}, "evidence row 'nope' is not an id of published.yaml"),
    ({"rows": ["r1"]}, "unknown key 'rows'"),
])
def test_a_bad_finding_is_one_line(tmp_path, change, match):
    p = _write(tmp_path / "findings.yaml", {"paper": "x", "findings": [_finding(**change)]})
    with pytest.raises(FindingsError, match=match) as exc:
        load_findings(p, {"r1"})
    assert "\n" not in str(exc.value)


def test_abbreviations_do_not_end_the_sentence(tmp_path):
    p = _write(tmp_path / "findings.yaml", {"paper": "x", "findings": [
        _finding(finding="Sec. V and Fig. 5 print 19.6 rad/s, e.g. Table I too, vs. 19.06 on the model.")]})
    assert load_findings(p, {"r1"})


def test_duplicate_ids_are_refused(tmp_path):
    p = _write(tmp_path / "findings.yaml", {"paper": "x", "findings": [_finding(), _finding()]})
    with pytest.raises(FindingsError, match="duplicate"):
        load_findings(p)


def _paper(tmp_path, rows_extra=None, because=None):
    """A paper with two published rows r1, r2, a claim and a findings file."""
    d = tmp_path / "data" / "p"
    d.mkdir(parents=True)
    rows = []
    for rid in ("r1", "r2"):
        r = {"id": rid, "result": "model", "key": "k", "quantity": "q", "value": 1.0, "printed": "1.0", "unit": "",
             "source": "Table 1", "kind": "prediction", "tolerance": {"abs": 0.05, "rel": 0},
             "tolerance_rule": "half-unit", "reason": "printed to one decimal"}
        r.update((rows_extra or {}).get(rid, {}))
        rows.append(r)
    _write(d / "published.yaml", {"paper": "p", "entries": rows})
    claim = {"id": "c", "claim": "it holds", "source": "Sec. 1", "evidence": ["r1", "r2"]}
    if because is not None:
        claim["because"] = because
    _write(d / "claims.yaml", {"paper": "p", "claims": [claim]})
    _write(d / "findings.yaml", {"paper": "p", "findings": [_finding()]})
    return d


@pytest.mark.parametrize("extra,because,match", [
    ({"r2": {"finding": "f9"}}, None, "entry 'r2': finding 'f9' is not an id of findings.yaml"),
    ({"r2": {"same_as": "r2"}}, None, "same_as 'r2' is not the id of another row"),
    ({"r2": {"same_as": "zz"}}, None, "same_as 'zz' is not the id of another row"),
    ({"r1": {"same_as": "r2"}, "r2": {"same_as": "r1"}}, None, "is itself a same_as row"),
    ({"r2": {"group": ""}}, None, "group must be a name"),
    ({}, ["f9"], "claim 'c': because 'f9' is not an id of findings.yaml"),
])
def test_references_to_findings_and_rows_are_checked(tmp_path, extra, because, match):
    d = _paper(tmp_path, extra, because)
    with pytest.raises(paperdata.DataError, match=match) as exc:
        paperdata.load(d, "p")
    assert "\n" not in str(exc.value)


def test_distinct_says_why(tmp_path):
    d = _paper(tmp_path, {"r2": {"distinct": " "}})
    with pytest.raises(paperdata.DataError, match="distinct must say why"):
        paperdata.load(d, "p")


def test_references_that_hold_load(tmp_path):
    d = _paper(tmp_path, {"r1": {"finding": "f1", "group": "table1"}, "r2": {"same_as": "r1"}}, ["f1"])
    pd = paperdata.load(d, "p")
    assert [f["id"] for f in pd.findings] == ["f1"] and pd.claims[0]["because"] == ["f1"]


def _row(rid, status, kind="prediction", **kw):
    r = {"paper": "p", "id": rid, "status": status, "kind": kind, "finding": None, "same_as": None, "group": None}
    r.update(kw)
    return r


def test_each_check_is_counted_once():
    rows = [_row("a", "reproduced"), _row("a2", "reproduced", same_as="a"),  # the same check twice: once
            _row("t1", "reproduced", group="T"), _row("t2", "deviation", group="T", finding="f"),  # a group: once
            _row("u", "unresolved"), _row("c", "deviation", kind="calibrated"),  # apart / never counted
            _row("d", "deviation", finding="f")]
    checks = independent_checks(rows)
    assert [[r["id"] for r in c] for c in checks] == [["a"], ["t1", "t2"], ["d"]]
    assert finding_tally({"paper inconsistency": 2, "unstated choice": 1}) == "2 paper inconsistencies, 1 unstated choice"
    findings = [{"kind": "model limitation"}]
    h = headline_counts(rows, findings)
    assert (h["checks"], h["checks_reproduced"], h["checks_deviation"]) == (3, 1, 2)
    assert h["predictions"] == 6  # the row count stays
    assert h["findings"] == 1 and h["findings_by_kind"]["model limitation"] == 1
    assert headline_line("P", h).startswith("P: 1 of 3 independent checks reproduced; 2 deviations from 1 finding "
                                            "(1 model limitation); 1 unresolved")


def test_derive_reads_rows_and_claims_from_their_fields():
    f = [{"id": "f", "finding": "x.", "kind": "unstated choice", "evidence": ["a"]}]
    rows = [_row("a", "deviation", finding="f"), _row("b", "reproduced")]
    claims = [{"id": "c1", "because": ["f"]}, {"id": "c2", "because": []}]
    (d,) = derive("p", f, rows, claims)
    assert d["rows"] == ["a"] and d["claims"] == ["c1"] and d["paper"] == "p"


# ------------------------------------------------------------ the rules on the built report
def _doc():
    if not REPORT.is_file():
        pytest.skip("no results/report.json (run snakemake first)")
    return json.loads(REPORT.read_text())


def test_every_deviating_prediction_names_exactly_one_finding():
    doc = _doc()
    bad = [f"{r['paper']}/{r['id']}" for r in doc["rows"]
           if r["kind"] in PREDICTIVE and r["status"] == "deviation" and not r.get("finding")]
    assert not bad, f"deviation rows of a counted kind without a finding: {bad}"


def test_every_not_reproduced_or_depends_claim_names_its_findings_and_they_agree():
    doc = _doc()
    rows = {(r["paper"], r["id"]): r for r in doc["rows"]}
    for c in doc["claims"]:
        if c["verdict"] not in ("not reproduced", "depends"):
            continue
        assert c["because"], f"{c['paper']}/{c['id']} is {c['verdict']} and names no finding (because)"
        named = {rows[(c["paper"], x)].get("finding") for x in c["evidence"]
                 if rows[(c["paper"], x)]["kind"] in PREDICTIVE
                 and rows[(c["paper"], x)]["status"] in ("deviation", "failed")}
        named.discard(None)
        assert set(c["because"]) == named, (f"{c['paper']}/{c['id']}: because {sorted(c['because'])} but its "
                                            f"deviating rows name {sorted(named)}")


def test_each_finding_in_the_report_brings_down_what_names_it():
    doc = _doc()
    for f in doc["findings"]:
        assert f["rows"] or f["claims"], f"{f['paper']}/{f['id']}: no row or claim names this finding"


#: the pairs that are one check and whose values (booleans) coincide by chance in other rows
#: too, so that only reading finds them (issue 27): (paper, the row that counts, its same_as)
NAMED_PAIRS = [("damaren2000", "mu_star_nominal", "table2_mu_star_1"),
               ("forbes2011", "h2_not_spr", "ws_h2_not_spr_tip_force"),
               ("forbes2011", "table4_nonincreasing", "twolink_ritz_nonincreasing"),
               ("forbes2011", "ordering_full_third", "family_full_below_third_tip_force"),
               ("forbes2011", "ordering_ritz_strictly_decreasing", "family_ritz_strictly_decreasing_tip_force"),
               ("forbes2011", "ordering_ritz45_third", "family_ritz45_below_third_tip_force"),
               ("forbes2011", "ordering_near_2_8", "family_near_2_8_tip_force"),
               ("forbes2011", "ordering_eq7_third", "family_eq7_below_third_tip_force")]


def _real(v) -> bool:
    return isinstance(v, float) and not float(v).is_integer()


def test_no_unmarked_pair_of_rows_is_the_same_check():
    """Two rows with the same printed number and the same reproduced real value (to 1e-12:
    two different computations do not share one by chance) are one check, whatever their
    source strings say: one of them is ``same_as`` the other. Booleans, integers and text
    coincide by chance, so those pairs are marked by reading (:data:`NAMED_PAIRS`)."""
    doc = _doc()
    pub = {(p, e["id"]): e for p in {r["paper"] for r in doc["rows"]}
           for e in paperdata.load(ROOT / "data" / p, p).published}
    rows = [r for r in doc["rows"] if r["kind"] in PREDICTIVE and _real(r["reproduced"])]
    pairs = []
    for i, a in enumerate(rows):
        for b in rows[i + 1:]:
            if (a["paper"] == b["paper"] and a["printed"] == b["printed"]
                    and math.isclose(a["reproduced"], b["reproduced"], rel_tol=1e-12, abs_tol=1e-12)
                    and a.get("same_as") != b["id"] and b.get("same_as") != a["id"]
                    and not (pub[(a["paper"], a["id"])].get("distinct") or pub[(b["paper"], b["id"])].get("distinct"))):
                pairs.append(f"{a['paper']}: {a['id']} / {b['id']}")
    assert not pairs, (f"the same check counted twice (mark one same_as the other, or say why they differ: "
                       f"distinct): {pairs}")


@pytest.mark.parametrize("paper,keep,dup", NAMED_PAIRS)
def test_the_named_pairs_are_one_check(paper, keep, dup):
    rows = {(r["paper"], r["id"]): r for r in _doc()["rows"]}
    assert rows[(paper, dup)].get("same_as") == keep and not rows[(paper, keep)].get("same_as")
