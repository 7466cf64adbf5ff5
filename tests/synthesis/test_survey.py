"""Solver survey (replicate.synthesis.survey, issue 15 item 3) and its table in the report."""
import json

import pytest

from replicate.synthesis import design
from replicate.synthesis.results import forbes2011_spr_h2 as mod
from replicate.synthesis import survey


@pytest.fixture(scope="module")
def model(root):
    P, M = design.load_model(root / "data" / "forbes2011")
    Jb, Kp, K = design.lower_bound(M)
    return M, Kp, K


def test_survey_rows_cheap(model):
    """One cheap setting (1 MM + 2 QN steps): a solver with SDP cones certifies, one
    without fails at the first SDP with cvxpy's message; times stay out of the rows."""
    M, Kp, K = model
    sv = survey.solver_survey(M, Kp, K, solvers=["CLARABEL", "OSQP"], mm_iter=1, qn_iter=2)
    assert [r["solver"] for r in sv["rows"]] == ["CLARABEL", "OSQP"]
    for r in sv["rows"]:
        assert set(r) == set(survey.ROW_KEYS)
        assert set(r["scaling_statuses"]) == {s[0] for s in survey.SCALINGS}
    ok, bad = sv["rows"]
    assert ok["status"] == "ok" and ok["certified"] is True
    assert sv["J2_cold_start"] >= ok["J2"] > 0
    assert 0 < ok["iterations"] <= 3
    assert ok["max_lmi_residual"] is not None and ok["max_lmi_residual"] <= 1e-6
    assert ok["scaling_statuses"]["modal+congruence+equilibration"] == "optimal"
    assert ok["scaling_needed"] is not None and ok["rescaling_needed"] == (ok["scaling_needed"] != "none")
    assert bad["status"] == "failed" and bad["certified"] is False and bad["J2"] is None
    assert "OSQP" in bad["message"]
    assert bad["scaling_needed"] is None and bad["rescaling_needed"] is None
    assert set(sv["seconds"]) == {"CLARABEL", "OSQP"} and all(t >= 0 for t in sv["seconds"].values())
    assert sv["histories"]["OSQP"] is None and sv["histories"]["CLARABEL"][-1] == ok["J2"]


def test_uncertified_run_is_failed(model, monkeypatch):
    """A final design that fails re-verification makes the row failed, never certified."""
    M, Kp, K = model
    real = design.certify

    def broken(loop, v, solver="CLARABEL"):
        c = real(loop, v, solver)
        return dict(c, certified=False, kyp_status="infeasible")

    monkeypatch.setattr(design, "certify", broken)
    r = survey.solver_survey(M, Kp, K, solvers=["CLARABEL"], mm_iter=1, qn_iter=1)["rows"][0]
    assert r["status"] == "failed" and r["certified"] is False
    assert "re-verification" in r["message"] and "infeasible" in r["message"]


def _row(solver, status, message="", J2=None, certified=False, **kw):
    r = dict.fromkeys(survey.ROW_KEYS)
    r.update(solver=solver, status=status, message=message, J2=J2, certified=certified, seconds=1.25, **kw)
    return r


def _survey_doc(rows):
    return {"what": "test", "git_commit": "0123456789abcdef", "git_dirty": False, "date": "2026-01-02T03:04:05+00:00",
            "machine": {"cpus": 2, "platform": "Linux-test"}, "versions": {"cvxpy": "1.9.3"},
            "options": {"mm_iterations": 2, "qn_iterations": 250}, "verifier": "CLARABEL",
            "J2_cold_start": 2.85, "J2_lower_bound": 2.7, "J2_best_nlp": 2.8, "rows": rows}


def _write(root, doc):
    p = root / survey.SURVEY_FILE
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(doc))
    return p


def test_report_renders_survey(tmp_path):
    from replicate.report import build

    rows = [_row("CLARABEL", "ok", J2=2.8026314, certified=True, max_lmi_residual=0.0, iterations=252,
                 sdp_status_counts={"optimal": 478}, rescaling_needed=True, scaling_needed="modal+congruence"),
            _row("OSQP", "failed", message="every SDP of the first iteration failed (OSQP): cannot solve")]
    _write(tmp_path, _survey_doc(rows))
    out = tmp_path / "out"
    build(tmp_path, out, papers=("synthesis",))
    md = (out / "report.md").read_text()
    html = (out / "report.html").read_text()
    for text in (md, html):
        assert "Solver survey (synthesis)" in text
        assert "not a DAG result" in text and "0123456789" in text
        assert "2.80263" in text and "yes (modal+congruence)" in text
        assert "every SDP of the first iteration failed (OSQP)" in text
    osqp = next(line for line in md.splitlines() if line.startswith("| OSQP"))
    assert "failed" in osqp and "yes" not in osqp and "certified" not in osqp
    clar = next(line for line in md.splitlines() if line.startswith("| CLARABEL"))
    assert clar.split("|")[4].strip() == "yes"
    osqp_html = html[html.index("<td>OSQP</td>"):]
    osqp_html = osqp_html[:osqp_html.index("</tr>")]
    assert "failed" in osqp_html and "yes" not in osqp_html
    assert '<tr class="failed"><td>OSQP</td>' in html


def test_report_without_survey(tmp_path):
    from replicate.synthesis.report_section import solver_survey

    sec = solver_survey(tmp_path)
    assert "no solver survey recorded" in sec["line"].lower() and sec["body"] == []


def test_failed_row_never_certified_in_table(tmp_path):
    """Even a file that says otherwise is refused: a failed row cannot be certified."""
    from replicate.synthesis.report_section import solver_survey
    from replicate.synthesis.survey import SurveyError

    p = _write(tmp_path, _survey_doc([_row("SCS", "failed", message="x", certified=True)]))
    with pytest.raises(SurveyError, match=r"solver_survey.json: key 'rows\[0\]\.certified': a failed row"):
        solver_survey(tmp_path)
    doc = _survey_doc([_row("SCS", "ok")])
    del doc["rows"][0]["iterations"]
    _write(tmp_path, doc)
    with pytest.raises(SurveyError, match=r"key 'rows\[0\]\.iterations': missing"):
        solver_survey(tmp_path)
    p.write_text("{")
    with pytest.raises(SurveyError, match="not valid JSON"):
        solver_survey(tmp_path)


@pytest.mark.slow
def test_option_solver_survey(root, require_built):
    """Option solver_survey: rows in values (no times), times in provenance."""
    require_built("forbes2011", "full_order", "third_order", "table2")  # the NLP designs it compares with
    res = mod.compute({"solver_survey": True, "mm_iterations": 1, "qn_iterations": 2}, root / "data" / "synthesis")
    rows = res.values["solver_survey"]
    assert {r["solver"] for r in rows} >= {"CLARABEL", "SCS"}
    assert all(set(r) == set(survey.ROW_KEYS) for r in rows)
    assert next(r for r in rows if r["solver"] == "CLARABEL")["certified"]
    assert set(res.provenance["seconds"]["solver_survey"]) == {r["solver"] for r in rows}
    assert res.provenance["options"]["solver_survey"] is True
