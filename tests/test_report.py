"""Tests of replicate.report: rows and statuses, errata, choices, figures, schema, CLI gate."""
from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from replicate import report
from replicate.io.tables import write_json
from replicate.report import kit, shared

ROOT = Path(__file__).resolve().parents[1]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
PAPER = "damaren2000"  # a registered paper; the tree below is synthetic
FIG = ROOT / "figures" / PAPER / "modes.png"


def _entry(id, key, value, result="model", **kw):
    e = {"id": id, "result": result, "key": key, "quantity": kw.pop("quantity", f"quantity {id}"), "value": value,
         "printed": str(value), "unit": "", "source": "Table 9", "kind": "prediction",
         "tolerance": {"abs": 0.01, "rel": 0}, "reason": f"reason of {id}"}
    e.update(kw)
    return e


ENTRIES = [
    _entry("ok", "a", 1.0),
    _entry("dev", "b", 1.0, deviation="the model has no friction; written up in the notes"),
    _entry("fail", "c", 1.0),
    _entry("err", "d", 1.0, erratum="E1"),
    _entry("inf", "inf", None, quantity="<b>infinite</b> margin"),
    _entry("lst", "eig", [-15.7, 10.4], tolerance={"abs": 0.05, "rel": 0}),
    _entry("idx", "eig", -15.7, index=0, tolerance={"abs": 0.05, "rel": 0}),
    _entry("bool", "flag", True, compare="bool"),
    _entry("le", "peak", 0.2, compare="le"),
    _entry("ghost", "g", 3.0, result="not_built_yet"),
]
VALUES = {"a": 1.004, "b": 2.0, "c": 5.0, "d": 3.0, "inf": None, "eig": [-15.72, 10.39], "flag": True,
          "peak": 0.1, "sens_key": 0.42}
ERRATA = [{"id": "E1", "source": "eq. (99)", "printed": "x = 1", "right": "x = 3",
           "evidence": "follows from Table 1; tests/damaren2000/test_model.py shows the printed one fails"}]
PARAMETERS = {
    "apparatus": {"J1": {"value": 1.0, "unit": "kg m^2", "source": "Table 1"}},
    "choices": {
        "delay": {"value": 0, "unit": "samples", "reason": "not stated", "sensitivity": "model: sens_key (one sample)"},
        "other": {"value": 2, "unit": "", "reason": "free choice", "sensitivity": {"result": "model", "key": "nope"}},
        "plain": {"value": "x", "reason": "no sensitivity"},
    },
}


def _tree(root: Path, entries=ENTRIES, values=VALUES, errata=ERRATA, status="ok", figure=True) -> Path:
    data = root / "data" / PAPER
    data.mkdir(parents=True, exist_ok=True)
    (data / "published.yaml").write_text(yaml.safe_dump({"paper": PAPER, "entries": entries}, sort_keys=False))
    if errata is not None:
        (data / "errata.yaml").write_text(yaml.safe_dump(errata, sort_keys=False))
    (data / "parameters.yaml").write_text(yaml.safe_dump(PARAMETERS, sort_keys=False))
    res = root / "results" / PAPER / "model"
    res.mkdir(parents=True, exist_ok=True)
    write_json(res / "summary.json", {"paper": PAPER, "result": "model", "status": status,
                                      "message": "solver diverged" if status == "failed" else "",
                                      "values": values if status == "ok" else {},
                                      "units": {k: "rad" if k == "sens_key" else "" for k in values},
                                      "provenance": {"git_commit": "abc", "git_dirty": False}})
    if figure:
        (root / "figures" / PAPER).mkdir(parents=True, exist_ok=True)
        shutil.copy(FIG, root / "figures" / PAPER / "modes.png")
    return root


def _args(**kw):
    return SimpleNamespace(**{"json": False, "check": False, "build": False, **kw})


@pytest.fixture
def tree(tmp_path):
    return _tree(tmp_path)


def _by_id(doc):
    return {r["id"]: r for r in doc["rows"]}


# ------------------------------------------------------------------ rows
def test_one_row_per_published_entry_with_statuses(tree):
    doc = report.collect(tree, (PAPER,))
    rows = _by_id(doc)
    assert list(rows) == [e["id"] for e in ENTRIES]
    assert {k: r["status"] for k, r in rows.items()} == {
        "ok": "reproduced", "dev": "deviation", "fail": "failed", "err": "deviation", "inf": "reproduced",
        "lst": "reproduced", "idx": "reproduced", "bool": "reproduced", "le": "reproduced", "ghost": "missing"}
    assert doc["counts"] == {"reproduced": 6, "deviation": 2, "failed": 1, "missing": 1, "unresolved": 0}
    assert doc["papers"][PAPER]["counts"] == doc["counts"]
    ok = rows["ok"]
    for k in ("paper", "result", "quantity", "source", "published", "reproduced", "unit", "tolerance", "reason",
              "status"):
        assert k in ok
    np.testing.assert_allclose(ok["abs_diff"], 0.004, rtol=1e-9, atol=0)
    np.testing.assert_allclose(ok["rel_diff"], 0.004, rtol=1e-9, atol=0)
    assert ok["tolerance"] == {"abs": 0.01, "rel": 0.0}
    assert rows["err"]["erratum"] == "E1" and "E1" in rows["err"]["deviation"]
    assert rows["fail"]["erratum"] is None and rows["fail"]["deviation"] == ""
    assert rows["ghost"]["reproduced"] is None and not rows["ghost"]["registered"]
    assert "modes" in rows["ok"]["figures"]
    notes = " ".join(doc["papers"][PAPER]["notes"])
    assert "results not in the registry yet (their rows are missing): not_built_yet." in notes


def test_failed_computation_rows_are_failed(tmp_path):
    root = _tree(tmp_path, status="failed")
    rows = _by_id(report.collect(root, (PAPER,)))
    model_rows = [r for r in rows.values() if r["result"] == "model"]
    assert model_rows and all(r["status"] == "failed" for r in model_rows)
    assert "solver diverged" in rows["ok"]["deviation"]
    assert rows["err"]["status"] == "failed"  # an erratum never excuses a failed computation


def test_erratum_by_id_and_entries_list(tmp_path):
    errata = ERRATA + [{"id": "fail", "source": "Table 9", "printed": "1", "right": "5", "evidence": "eq. (3)"}]
    rows = _by_id(report.collect(_tree(tmp_path, errata=errata), (PAPER,)))
    assert rows["fail"]["status"] == "deviation" and rows["fail"]["erratum"] == "fail"
    errata = ERRATA + [{"id": "E2", "source": "Table 9", "printed": "1", "right": "5", "evidence": "eq. (3)",
                        "entries": ["fail"]}]
    rows = _by_id(report.collect(_tree(tmp_path, errata=errata), (PAPER,)))
    assert rows["fail"]["status"] == "deviation" and rows["fail"]["erratum"] == "E2"


def test_published_cache_is_scoped(tree):
    from replicate import check

    orig = check.load_published
    report.collect(tree, (PAPER,))
    assert check.load_published is orig


def test_errata_and_choices(tree):
    p = report.collect(tree, (PAPER,))["papers"][PAPER]
    assert [e["id"] for e in p["errata"]] == ["E1"]
    ch = {c["path"]: c for c in p["choices"]}
    assert set(ch) == {"choices.delay", "choices.other", "choices.plain"}  # J1 has no reason: not a choice
    assert ch["choices.delay"]["measured"] == {"result": "model", "key": "sens_key", "value": 0.42, "unit": "rad"}
    assert ch["choices.other"]["measured"] is None  # named key not in the summary: not measured
    assert ch["choices.plain"]["sensitivity"] is None


# ------------------------------------------------------------------ outputs
def test_build_writes_valid_selfcontained_outputs(tree):
    out = tree / "results"
    doc = report.build(tree, out, (PAPER,))
    on_disk = json.loads((out / "report.json").read_text())
    report.validate(on_disk)
    assert on_disk["rows"] == json.loads(json.dumps(doc["rows"]))
    prov = on_disk["provenance"]
    for k in ("git_commit", "git_dirty", "lock_sha256", "packages", "date", "machine"):
        assert k in prov
    html = (out / "report.html").read_text()
    b64 = base64.b64encode(FIG.read_bytes()).decode()
    assert f"data:image/png;base64,{b64}" in html
    assert not re.search(r'(src|href)="(?!data:|#)', html), "report.html must not reference external files"
    assert "<link" not in html and "<script" not in html
    assert "&lt;b&gt;infinite&lt;/b&gt;" in html and "<b>infinite</b>" not in html
    for s in ("reproduced", "deviation", "failed", "missing"):
        assert f'class="st {s}"' in html
    md = (out / "report.md").read_text()
    assert "](../figures/damaren2000/modes.png)" in md
    assert "E1" in md and "choices.delay" in md and r"sens\_key = 0.42 rad" in md
    assert "**failed**" in md and "**missing**" in md
    assert r"\<b\>infinite\</b\> margin" in md and "<b>" not in md  # text is escaped, badges are not


def test_missing_figure_is_said_not_hidden(tmp_path):
    root = _tree(tmp_path, figure=False)
    report.build(root, root / "results", (PAPER,))
    assert "not built yet" in (root / "results" / "report.html").read_text()
    assert "modes.png` is missing" in (root / "results" / "report.md").read_text()


def test_schema_is_a_valid_json_schema():
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(json.loads(report.SCHEMA.read_text()))


def test_schema_rejects_bad_documents(tree):
    doc = json.loads(json.dumps(report.collect(tree, (PAPER,))))
    report.validate(doc)
    bad = json.loads(json.dumps(doc))
    bad["rows"][0]["status"] = "ok"
    with pytest.raises(report.ReportError, match="rows/0/status"):
        report.validate(bad)
    bad = json.loads(json.dumps(doc))
    del bad["rows"][1]["tolerance"]
    with pytest.raises(report.ReportError, match="rows/1"):
        report.validate(bad)
    bad = json.loads(json.dumps(doc))
    bad["rows"][1]["deviation"] = ""  # a deviation needs its written explanation
    with pytest.raises(report.ReportError):
        report.validate(bad)


# ------------------------------------------------------------------ CLI
def test_cli_table_json_and_check(tree, capsys):
    assert report.main(_args(), tree) == 0
    out = capsys.readouterr().out
    assert "FAILED" in out and "MISSING" in out and "10 published numbers" in out
    assert report.main(_args(check=True), tree) == 1
    err = capsys.readouterr().err
    assert err == "replicate: report --check: FAILED: 1 row (prediction): damaren2000/fail\n"
    assert report.main(_args(json=True), tree) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["counts"]["failed"] == 1
    # deviation and missing rows do not gate
    _tree(tree, entries=[e for e in ENTRIES if e["id"] != "fail"])
    assert report.main(_args(check=True, build=True), tree) == 0
    assert (tree / "results" / "report.html").is_file()


def test_cli_subprocess_check_gate(tree):
    env = dict(ENV, REPLICATE_ROOT=str(tree))
    p = subprocess.run([sys.executable, "-m", "replicate", "report", "--check"], capture_output=True, text=True,
                       env=env, timeout=60)
    assert p.returncode == 1, p.stderr
    assert "Traceback" not in p.stderr


# ------------------------------------------------------------------ bad input
def _bad_published(root):
    e = dict(ENTRIES[0])
    del e["value"]
    _tree(root, entries=[e] + ENTRIES[1:])
    return "published.yaml", "value"


def _bad_no_tolerance(root):
    e = dict(ENTRIES[0])
    del e["tolerance"]
    _tree(root, entries=[e] + ENTRIES[1:])
    return "published.yaml", "tolerance"


def _bad_key(root):
    _tree(root, values={k: v for k, v in VALUES.items() if k != "c"})
    return "summary.json", "'c'"


def _bad_summary(root):
    _tree(root)
    (root / "results" / PAPER / "model" / "summary.json").write_text("{not json")
    return "summary.json", "JSON"


def _bad_errata(root):
    _tree(root, errata=[{k: v for k, v in ERRATA[0].items() if k != "evidence"}])
    return "errata.yaml", "evidence"


def _bad_erratum_ref(root):
    _tree(root, errata=[])
    return "published.yaml", "E1"


@pytest.mark.parametrize("make", [_bad_published, _bad_no_tolerance, _bad_key, _bad_summary, _bad_errata,
                                  _bad_erratum_ref])
def test_bad_input_one_line_naming_file_and_key(tmp_path, capsys, make):
    fname, key = make(tmp_path)
    rc = report.main(_args(build=True), tmp_path)
    err = capsys.readouterr().err
    assert rc == 2
    assert len(err.strip().splitlines()) == 1
    assert fname in err and key in err, err
    assert not (tmp_path / "results" / "report.json").exists()


# ------------------------------------------------------------------ real outputs
def test_real_damaren_model_row(tmp_path):
    """``python -m replicate compute damaren2000 model`` feeds the report: its rows are computed."""
    shutil.copytree(ROOT / "data" / PAPER, tmp_path / "data" / PAPER)
    out = tmp_path / "results" / PAPER / "model"
    subprocess.run([sys.executable, "-m", "replicate", "compute", PAPER, "model", "--out", str(out)], check=True,
                   capture_output=True, env=ENV, timeout=120)
    doc = report.build(tmp_path, tmp_path / "results", (PAPER,))
    model_rows = [r for r in doc["rows"] if r["result"] == "model"]
    assert model_rows and all(r["status"] != "missing" for r in model_rows)
    mu = _by_id(doc)["mu_star_nominal"]
    assert mu["status"] == "reproduced"
    np.testing.assert_allclose(mu["reproduced"], 0.973, rtol=0, atol=5e-4)
    others = [r for r in doc["rows"] if r["result"] != "model"]
    assert all(r["status"] == "missing" for r in others)  # not computed in this tree: never hidden
    assert doc["papers"][PAPER]["results"]["model"]["status"] == "ok"


def test_report_targets_last_and_rule_inputs():
    """The report is the last target of rule all and depends on every check and figure."""
    common = (ROOT / "workflow" / "rules" / "common.smk").read_text()
    body = common[common.index("def all_targets"):common.index("def report_targets")]
    assert body.rstrip().splitlines()[-2].strip() == "targets += report_targets()"
    rule = (ROOT / "workflow" / "rules" / "report.smk").read_text()
    assert "report_inputs()" in rule and "--build" in rule
    helper = (common + rule)[(common + rule).index("def report_inputs"):]
    assert "check.json" in helper and "figures/{p}/{f.name}.png" in helper and ".data_files" in helper  # each paper's declared files


@pytest.mark.slow
def test_dag_report_depends_on_checks_and_figures(tmp_path):
    """Dry run in a copy of the workflow: the report job needs every check and figure job."""
    for name in ("Snakefile", "environment.lock"):
        if (ROOT / name).is_file():
            shutil.copy(ROOT / name, tmp_path / name)
    for d in ("workflow", "src", "data"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__", ".snakemake"))
    snakemake = Path(sys.executable).with_name("snakemake")
    p = subprocess.run([str(snakemake), "--forceall", "--rulegraph", "--config", "papers=[damaren2000]"],
                       cwd=tmp_path, capture_output=True, text=True, env=ENV, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    labels = dict(re.findall(r'(\d+)\[label = "([^"]+)"', p.stdout))
    edges = re.findall(r"(\d+) -> (\d+)", p.stdout)
    (rep,) = [k for k, v in labels.items() if v == "replication_report"]
    into = {labels[a] for a, b in edges if b == rep}
    need = {v for v in labels.values() if v.startswith(("check_", "figure_"))}
    assert need and need <= into
    assert not [b for a, b in edges if a == rep and labels[b] != "all"]


# ------------------------------------------------------------------ headline, kinds, claims (issue 11)
KIND_ENTRIES = [
    _entry("p_ok", "a", 1.0),
    _entry("p_dev", "b", 1.0, deviation="explained"),
    _entry("x_ok", "a", 1.0, kind="experimental"),
    _entry("cal", "a", 1.0, kind="calibrated", fit="damaren2000/table2"),
    _entry("echo", "a", 1.0, kind="design input"),
    _entry("echo2", "a", 1.0, kind="design input"),
    _entry("bc", "flag", True, compare="bool", kind="by construction"),
    _entry("p_miss", "g", 3.0, result="not_built_yet"),
]
CLAIMS = [
    {"id": "central", "claim": "the bound is conservative", "source": "Sec. 5", "evidence": ["p_ok", "x_ok"],
     "verdict": "reproduced"},
    {"id": "choice", "claim": "it depends", "source": "Sec. 6", "evidence": ["p_ok", "p_dev"],
     "choices": {"as chosen": ["p_ok"], "other reading": ["p_dev"]}, "verdict": "depends"},
    {"id": "broken", "claim": "the fit tells", "source": "Table 2", "evidence": ["p_dev"], "verdict": "not reproduced"},
    {"id": "nodata", "claim": "in the lab it worked", "source": "Sec. 7", "untestable": "no number printed",
     "verdict": "untestable"},
]


def _kind_tree(root, claims=CLAIMS):
    _tree(root, entries=KIND_ENTRIES)
    (root / "data" / PAPER / "claims.yaml").write_text(yaml.safe_dump({"paper": PAPER, "claims": claims},
                                                                       sort_keys=False))
    return root


def test_headline_counts_only_predictions(tmp_path):
    doc = report.collect(_kind_tree(tmp_path), (PAPER,))
    h = doc["headline"][PAPER]
    assert h == {"predictions": 4, "reproduced": 2, "deviation": 1, "failed": 0, "missing": 1, "unresolved": 0,
                 "calibrated": 1, "design input": 2, "by construction": 1, "consistency": 0, "illustration": 0,
                 "failed_by_kind": {"prediction": 0, "experimental": 0, "calibrated": 0, "design input": 0,
                                    "by construction": 0, "consistency": 0, "illustration": 0},
                 "checks": 4, "checks_reproduced": 2, "checks_deviation": 1, "findings": 0,
                 "findings_by_kind": {"paper inconsistency": 0, "unstated choice": 0, "model limitation": 0,
                                      "method limitation": 0}}
    assert h["reproduced"] + h["deviation"] + h["failed"] + h["missing"] == h["predictions"]  # no row failed
    assert doc["headline"]["all"] == h
    # the gate still sees every row, whatever its kind
    assert doc["counts"] == {"reproduced": 6, "deviation": 1, "failed": 0, "missing": 1, "unresolved": 0}
    rows = _by_id(doc)
    assert rows["cal"]["fit"] == "damaren2000/table2" and rows["p_ok"]["fit"] is None
    report.validate(doc)


def test_headline_has_every_registry_paper(tree):
    doc = report.collect(tree)
    from replicate import registry

    assert set(doc["headline"]) == {"all", "pseudo", *registry.papers()}
    assert "predictions" in doc["headline"]["robustness"]


def test_claims_verdicts_in_report(tmp_path):
    doc = report.collect(_kind_tree(tmp_path), (PAPER,))
    got = {c["id"]: c["verdict"] for c in doc["claims"]}
    assert got == {"central": "reproduced", "choice": "depends", "broken": "not reproduced", "nodata": "untestable"}
    assert all(c["verdict"] == c["recorded"] for c in doc["claims"])
    dep = next(c for c in doc["claims"] if c["id"] == "choice")
    assert dep["evidence"] == ["p_ok", "p_dev"] and dep["choices"] == {"as chosen": ["p_ok"],
                                                                       "other reading": ["p_dev"]}
    assert "holds under as chosen; not under other reading" in dep["why"]
    assert doc["papers"][PAPER]["verdicts"] == {"reproduced": 1, "not reproduced": 1, "depends": 1, "untestable": 1}


def test_md_and_html_open_with_headline_then_claims_above_rows(tmp_path):
    root = _kind_tree(tmp_path)
    doc = report.build(root, root / "results", (PAPER,))
    line = ("Damaren 2000: 2 of 4 independent checks reproduced; 1 deviation; 1 missing; 1 number "
            "calibrated, 2 inputs echoed, 1 by construction. Claims: 1 of 4 reproduced, 1 not reproduced, "
            "1 depends, 1 untestable.")
    assert report.headline_lines(doc)[0] == line
    md = (root / "results" / "report.md").read_text()
    first = md.split("\n## ")[0]
    assert report.kit.md_escape(line) in first
    paper_part = md.split(f"\n## {PAPER}")[1]
    assert paper_part.index("the bound is conservative") < paper_part.index("quantity p\\_ok")
    html_text = (root / "results" / "report.html").read_text()
    assert html_text.index(line.replace("'", "&#x27;")) < html_text.index(f'<h2 id="{PAPER}">')
    assert html_text.index("the bound is conservative") < html_text.index("quantity p_ok")
    assert "published numbers</span>" not in html_text  # the old all-kinds badge is gone


def test_terminal_filters_and_width(tmp_path, capsys):
    root = _kind_tree(tmp_path)
    long = "[" + ", ".join(f"{x:.4f}" for x in range(12)) + "]"
    entries = KIND_ENTRIES + [_entry("wide", "eig", [-15.7, 10.4], printed=long, tolerance={"abs": 0.05, "rel": 0})]
    _tree(root, entries=entries)
    assert report.main(_args(kind=["design input"]), root) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("Damaren 2000: ")
    assert "2 of 9 published numbers shown" in out and "p_ok" not in out
    assert report.main(_args(status=["deviation"]), root) == 0
    out = capsys.readouterr().out
    assert "1 of 9 published numbers shown" in out
    assert report.main(_args(), root) == 0  # not a terminal (capsys): every cell in full, nothing cut
    out = capsys.readouterr().out
    assert long in out and "…" not in out
    doc = report.collect(root)
    for width in (60, 100, 200):  # on a terminal: every line fits, the long value wraps, whole
        text = report.format_status_table(doc, width=width)
        assert max(len(s) for s in text.splitlines()) <= width and long not in text and "…" not in text
        assert all(tok in text for tok in long.split())
    assert report.main(_args(claims=True, status=["depends"]), root) == 0
    out = capsys.readouterr().out
    assert "1 of 4 claims shown" in out and "it depends" in out and "the bound" not in out
    assert report.main(_args(claims=True, paper=["forbes2011"]), root) == 0
    assert "0 of 4 claims shown" in capsys.readouterr().out


def _bad_claim_row(root):
    _kind_tree(root, claims=[dict(CLAIMS[0], evidence=["p_ok", "nope"])])
    return "claims.yaml", "'nope'"


def _bad_claim_verdict(root):
    _kind_tree(root, claims=[dict(CLAIMS[0], verdict="maybe")])
    return "claims.yaml", "'maybe'"


def _bad_kind(root):
    _tree(root, entries=[_entry("k", "a", 1.0, kind="reproduced")])
    return "published.yaml", "kind 'reproduced'"


def _bad_fit(root):
    _tree(root, entries=[_entry("k", "a", 1.0, kind="calibrated")])
    return "published.yaml", "needs 'fit'"


def _bad_erratum_test(root):
    _tree(root, errata=[dict(ERRATA[0], test="test_report.py::test_erratum")])
    return "errata.yaml", "is not 'tests/<file>.py::test_<name>'"


@pytest.mark.parametrize("make", [_bad_claim_row, _bad_claim_verdict, _bad_kind, _bad_fit, _bad_erratum_test])
def test_bad_verdict_input_one_line(tmp_path, capsys, make):
    fname, key = make(tmp_path)
    rc = report.main(_args(build=True), tmp_path)
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert fname in err and key in err, err
    assert not (tmp_path / "results" / "report.json").exists()


def test_erratum_test_reference_is_checked(tmp_path):
    ok = dict(ERRATA[0], test="tests/test_report.py::test_erratum_test_reference_is_checked")
    _tree(tmp_path, errata=[ok])
    assert report.load_errata(tmp_path / "data" / PAPER / "errata.yaml")[0]["test"] == ok["test"]
    _tree(tmp_path, errata=[dict(ok, test="test_report.py")])
    from replicate.paperdata import DataError  # the verdict files' loader (replicate.paperdata)

    with pytest.raises(DataError, match="is not 'tests/<file>.py::test_<name>'"):
        report.load_errata(tmp_path / "data" / PAPER / "errata.yaml")
    assert report.erratum_test_problem(ok["test"], ROOT) is None
    assert report.erratum_test_problem("tests/test_report.py::test_no_such_test", ROOT) == \
        "tests/test_report.py has no test function test_no_such_test"
    assert report.erratum_test_problem("tests/nope.py::test_x", ROOT) == "test file tests/nope.py does not exist"


# ------------------------------------------------------------------ every failure counts and shows (issue 23)
FAIL_ENTRIES = [
    _entry("p_ok", "a", 1.0),
    _entry("bc_a", "flag", False, compare="bool", kind="by construction"),
    _entry("cal", "c", 1.0, kind="calibrated", fit="damaren2000/table2"),
    _entry("p_fail", "c", 1.0),
    _entry("bc_b", "c", 1.0, kind="by construction"),
    _entry("echo", "c", 1.0, kind="design input"),
    _entry("p_miss", "g", 3.0, result="not_built_yet"),
]
SYNTHESIS_ENTRY = _entry("certified", "certified", True, result="forbes2011_spr_h2", compare="bool",
                         kind="by construction", tolerance={"abs": 0, "rel": 0})
FAIL_LINE = ("FAILED: 6 rows (3 by construction, 1 prediction, 1 calibrated, 1 design input): damaren2000/bc_a, "
             "damaren2000/cal, damaren2000/p_fail, damaren2000/bc_b, damaren2000/echo, synthesis/certified")


def _fail_tree(root, synthesis_certified=False):
    """FAIL_ENTRIES in damaren2000 (five failed rows of four kinds) and a failed
    by-construction row of the pseudo-paper synthesis (``certified`` false)."""
    _tree(root, entries=FAIL_ENTRIES)
    data = root / "data" / "synthesis"
    data.mkdir(parents=True, exist_ok=True)
    (data / "published.yaml").write_text(yaml.safe_dump({"paper": "synthesis", "entries": [SYNTHESIS_ENTRY]},
                                                        sort_keys=False))
    res = root / "results" / "synthesis" / "forbes2011_spr_h2"
    res.mkdir(parents=True, exist_ok=True)
    write_json(res / "summary.json", {"paper": "synthesis", "result": "forbes2011_spr_h2", "status": "ok",
                                      "message": "", "values": {"certified": synthesis_certified},
                                      "units": {"certified": ""}, "provenance": {}})
    return root


def test_failed_counts_every_kind(tmp_path):
    doc = report.collect(_fail_tree(tmp_path), (PAPER, "synthesis"))
    h = doc["headline"][PAPER]
    assert h["failed"] == 5
    assert h["failed_by_kind"] == {"prediction": 1, "experimental": 0, "calibrated": 1, "design input": 1,
                                   "by construction": 2, "consistency": 0, "illustration": 0}
    # the other keys keep their meaning: prediction and experimental rows by status, other kinds counted
    assert {k: h[k] for k in ("predictions", "reproduced", "deviation", "missing", "calibrated", "design input",
                              "by construction")} == {"predictions": 3, "reproduced": 1, "deviation": 0,
                                                      "missing": 1, "calibrated": 1, "design input": 1,
                                                      "by construction": 2}
    assert h["predictions"] == (h["reproduced"] + h["deviation"] + h["missing"] + h["failed_by_kind"]["prediction"]
                                + h["failed_by_kind"]["experimental"])
    syn = doc["headline"]["synthesis"]
    assert syn["failed"] == 1 and syn["failed_by_kind"]["by construction"] == 1 and syn["predictions"] == 0
    # "all" is the papers (issue 32): the pseudo-paper's failure is counted under "pseudo", and
    # the gate's counts and the failure line still see both
    a, ps = doc["headline"]["all"], doc["headline"]["pseudo"]
    assert a == h and ps == syn
    assert a["failed"] == 5 == sum(a["failed_by_kind"].values()) and ps["failed"] == 1
    assert a["failed"] + ps["failed"] == doc["counts"]["failed"]
    assert report.failure_line(doc).startswith("FAILED: 6 rows") and "synthesis/certified" in report.failure_line(doc)
    report.validate(json.loads(json.dumps(doc)))
    bad = json.loads(json.dumps(doc))
    bad["headline"]["all"]["failed_by_kind"]["reproduced"] = 1  # not a kind
    with pytest.raises(report.ReportError, match="headline/all/failed_by_kind"):
        report.validate(bad)
    del bad["headline"]["all"]["failed_by_kind"]
    with pytest.raises(report.ReportError, match="failed_by_kind"):
        report.validate(bad)
    # the per-paper sentence says so too, kinds tallied as on the failure line
    assert "; 5 rows failed (2 by construction, 1 prediction, 1 calibrated, 1 design input); 1 number calibrated" \
        in report.headline_line(doc["papers"][PAPER]["name"], h)
    assert "; 1 row failed (by construction); " in report.headline_line("Synthesis", syn)


def test_failure_line_wording():
    def doc(*rows):
        return {"rows": [{"paper": p, "id": i, "kind": k, "status": s} for p, i, k, s in rows]}

    ok = ("damaren2000", "a", "prediction", "reproduced")
    assert report.failure_line(doc()) is None
    assert report.failure_line(doc(ok, ("damaren2000", "b", "prediction", "deviation"),
                                   ("damaren2000", "c", "prediction", "missing"))) is None
    assert report.failure_line(doc(ok, ("synthesis", "certified", "by construction", "failed"))) == \
        "FAILED: 1 row (by construction): synthesis/certified"
    assert report.failure_line(doc(("forbes2011", "t4", "by construction", "failed"),
                                   ("forbes2011", "p", "prediction", "failed"),
                                   ("forbes2011", "rz", "by construction", "failed"),
                                   ("synthesis", "certified", "by construction", "failed"))) == \
        "FAILED: 4 rows (3 by construction, 1 prediction): forbes2011/t4, forbes2011/p, forbes2011/rz, synthesis/certified"
    # equal counts: in the order of the kinds (vocabulary.KINDS)
    assert report.failure_line(doc(("x", "a", "design input", "failed"), ("x", "b", "experimental", "failed"))) == \
        "FAILED: 2 rows (1 experimental, 1 design input): x/a, x/b"


def test_first_line_of_every_view_names_the_failures(tmp_path, capsys):
    root = _fail_tree(tmp_path)
    doc = report.build(root, root / "results", (PAPER, "synthesis"))
    assert report.failure_line(doc) == FAIL_LINE
    md = (root / "results" / "report.md").read_text()
    assert md.splitlines()[0] == FAIL_LINE  # as itself in the raw file (no escaped underscores here)
    assert md.splitlines()[1:3] == ["", "# Replication report"]
    html_text = (root / "results" / "report.html").read_text()
    body = html_text.split("<body>", 1)[1]
    assert body.lstrip().startswith(f'<p class="failure" role="alert">{FAIL_LINE}</p>')  # before the title
    assert re.search(r"p\.failure\{color:var\(--bad\)", html_text) and "--bad:#cf222e" in html_text  # red
    assert report.main(_args(), root) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == FAIL_LINE
    assert out.splitlines()[1].startswith("Damaren 2000: ")
    # filters narrow the table, never the failure line
    assert report.main(_args(paper=["forbes2011"], status=["reproduced"]), root) == 0
    assert capsys.readouterr().out.splitlines()[0] == FAIL_LINE
    assert report.main(_args(claims=True), root) == 0
    assert capsys.readouterr().out.splitlines()[0] == FAIL_LINE
    # the gate says the same line
    assert report.main(_args(check=True), root) == 1
    assert capsys.readouterr().err.strip() == f"replicate: report --check: {FAIL_LINE}"


def test_markdown_failure_line_escapes_what_markdown_would_read(tmp_path):
    doc = {"rows": [{"paper": "p", "id": "a_b", "kind": "prediction", "status": "failed"},
                    {"paper": "p", "id": "_lead*", "kind": "prediction", "status": "failed"}],
           "papers": {}, "claims": [], "headline": {"all": {}}, "provenance": {}}
    first = report.render_markdown(doc, tmp_path, tmp_path).splitlines()[0]
    assert first == r"FAILED: 2 rows (prediction): p/a_b, p/\_lead\*"


def test_no_failure_line_when_nothing_failed(tmp_path, capsys):
    root = _fail_tree(tmp_path, synthesis_certified=True)
    _tree(root, entries=[e for e in FAIL_ENTRIES if e["id"] in ("p_ok", "p_miss")])
    doc = report.build(root, root / "results", (PAPER, "synthesis"))
    assert report.failure_line(doc) is None and doc["headline"]["all"]["failed"] == 0
    assert set(doc["headline"]["all"]["failed_by_kind"].values()) == {0}
    assert (root / "results" / "report.md").read_text().startswith("# Replication report\n")
    html_text = (root / "results" / "report.html").read_text()
    assert html_text.split("<body>", 1)[1].startswith("\n<h1>Replication report</h1>")
    assert "FAILED" not in html_text
    assert report.main(_args(check=True), root) == 0
    out, err = capsys.readouterr()
    assert out.splitlines()[0].startswith("Damaren 2000: ") and "FAILED" not in out + err


def test_announce_failures_prints_the_line_and_tolerates_a_bad_report(tmp_path, capsys):
    root = _fail_tree(tmp_path)
    report.build(root, root / "results", (PAPER, "synthesis"))
    path = root / "results" / "report.json"
    assert report.announce_failures(path) == FAIL_LINE
    assert capsys.readouterr() == ("", FAIL_LINE + "\n")  # stderr, beside Snakemake's log
    for text in (None, "", "{not json", "[]", '{"rows": 5}', '{"rows": [{"status": "failed"}]}', '"rows"'):
        if text is None:
            path.unlink()
        else:
            path.write_text(text)
        assert report.announce_failures(path) is None, text
        assert capsys.readouterr() == ("", ""), text
    assert report.announce_failures(tmp_path / "no" / "such" / "dir") is None
    path.write_bytes(b"\xff\xfe")  # not UTF-8
    assert report.announce_failures(path) is None
    assert report.announce_failures(root / "results") is None  # a directory
    assert capsys.readouterr() == ("", "")


def test_snakemake_onsuccess_hook_announces_the_report():
    """The Snakefile's hook (common.smk's on_success) calls announce_failures on the report the
    rule writes (the run's: OUT, README "Runs")."""
    snakefile = (ROOT / "Snakefile").read_text()
    assert "on_success()" in snakefile[snakefile.index("onsuccess:"):]
    common = (ROOT / "workflow" / "rules" / "common.smk").read_text()
    hook = common[common.index("def on_success"):]
    assert 'announce_failures(f"{OUT}results/report.json")' in hook
    rule = (ROOT / "workflow" / "rules" / "report.smk").read_text()
    assert 'json=f"{OUT}results/report.json"' in rule


@pytest.mark.slow
def test_snakemake_run_ends_with_the_failure_line(tmp_path):
    """In a copy of the workflow: a run that ends names the failed rows of results/report.json
    and exits 0; a dry run, and a run whose report is absent or garbled, print nothing."""
    for name in ("Snakefile", "environment.lock"):
        if (ROOT / name).is_file():
            shutil.copy(ROOT / name, tmp_path / name)
    for d in ("workflow", "src", "data"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__", ".snakemake"))
    rep = tmp_path / "results" / "report.json"
    rep.parent.mkdir()
    rows = [{"paper": "synthesis", "id": "certified", "kind": "by construction", "status": "failed"}]
    snakemake = Path(sys.executable).with_name("snakemake")
    line = "FAILED: 1 row (by construction): synthesis/certified"

    def run(*extra):
        cmd = [str(snakemake), "results/damaren2000/model/summary.json", "--cores", "1", "--config",
               "papers=[damaren2000]", "--forcerun", "compute_damaren2000_model", *extra]  # one job, no report
        p = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, env=ENV, timeout=300)
        assert p.returncode == 0, p.stderr[-2000:]
        return p.stdout + p.stderr

    rep.write_text(json.dumps({"rows": rows}))
    assert line not in run("-n")
    out = run()
    assert line in out.splitlines() and "Traceback" not in out
    assert json.loads(rep.read_text()) == {"rows": rows}  # the report the hook read is the one written here
    for text in (None, "{garbled"):
        rep.unlink(missing_ok=True)
        if text is not None:
            rep.write_text(text)
        out = run()
        assert "FAILED" not in out and "Traceback" not in out


# ------------------------------------------------------------------ unresolved rows and the new kinds (issue 27)
UNRES_ENTRIES = KIND_ENTRIES + [
    _entry("unres", "flag", True, compare="bool", certificate={"key": "solver"},
           deviation="the KYP solve gives no certificate"),
    _entry("cons", "a", 1.0, kind="consistency"),
    _entry("illu", "b", 1.0, kind="illustration", deviation="our test bed, not the paper's"),
]
SOLVER_ERROR = "solver error: Clarabel stopped with NumericalError"


def _unres_tree(root):
    _tree(root, entries=UNRES_ENTRIES, values=dict(VALUES, solver=SOLVER_ERROR))
    claims = CLAIMS + [{"id": "undecided", "claim": "the map is passive", "source": "Sec. 3",
                        "evidence": ["unres", "cons", "illu"], "verdict": "untestable"}]
    (root / "data" / PAPER / "claims.yaml").write_text(yaml.safe_dump({"paper": PAPER, "claims": claims},
                                                                       sort_keys=False))
    return root


def test_unresolved_row_is_counted_apart_shown_in_every_view_and_passes_the_gate(tmp_path, capsys):
    root = _unres_tree(tmp_path)
    doc = report.build(root, root / "results", (PAPER,))  # validated against the schema
    rows = _by_id(doc)
    assert rows["unres"]["status"] == "unresolved" and rows["unres"]["why"].startswith(f"inconclusive: {SOLVER_ERROR}")
    h = doc["headline"][PAPER]
    assert (h["predictions"], h["unresolved"], h["consistency"], h["illustration"]) == (5, 1, 1, 1)
    assert h["predictions"] == (h["reproduced"] + h["deviation"] + h["missing"] + h["unresolved"]
                                + h["failed_by_kind"]["prediction"] + h["failed_by_kind"]["experimental"])
    assert doc["counts"]["unresolved"] == 1
    line = report.headline_lines(doc)[0]
    assert line == ("Damaren 2000: 2 of 4 independent checks reproduced; 1 deviation; 1 missing; "
                    "1 unresolved (the run cannot decide; not counted); 1 number calibrated, 2 inputs echoed, "
                    "1 by construction, 1 consistency row, 1 illustration row. Claims: 1 of 5 reproduced, "
                    "1 not reproduced, 1 depends, 2 untestable.")
    claim = next(c for c in doc["claims"] if c["id"] == "undecided")
    assert claim["verdict"] == "untestable" and claim["why"].startswith("inconclusive: ")
    md = (root / "results" / "report.md").read_text()
    assert "❔ unresolved" in md and "**unresolved**: inconclusive: solver error" in md
    html_text = (root / "results" / "report.html").read_text()
    assert f'<tr class="unresolved" id="row-{PAPER}-unres">' in html_text and '<span class="st unresolved">unresolved</span>' in html_text
    assert ".st.unresolved{" in html_text
    assert report.main(_args(status=["unresolved"]), root) == 0
    out = capsys.readouterr().out
    shown = next(ln for ln in out.splitlines() if "published numbers shown" in ln)
    assert shown.startswith("1 of ") and shown.endswith(", 1 unresolved")
    # an unresolved row passes the gate (it is not a failure)
    assert report.main(_args(check=True), root) == 0


def test_schema_holds_an_unresolved_row_to_its_reason(tmp_path):
    doc = json.loads(json.dumps(report.collect(_unres_tree(tmp_path), (PAPER,))))
    i = next(i for i, r in enumerate(doc["rows"]) if r["id"] == "unres")
    report.validate(doc)
    for bad_why in ("", "the solver stopped", "resolved: x"):
        bad = json.loads(json.dumps(doc))
        bad["rows"][i]["why"] = bad_why
        with pytest.raises(report.ReportError, match=f"rows/{i}/why"):
            report.validate(bad)
    bad = json.loads(json.dumps(doc))
    bad["rows"][i]["kind"] = "guess"
    with pytest.raises(report.ReportError, match=f"rows/{i}/kind"):
        report.validate(bad)
    bad = json.loads(json.dumps(doc))
    del bad["headline"][PAPER]["unresolved"]
    with pytest.raises(report.ReportError, match="unresolved"):
        report.validate(bad)


def test_check_json_schema_takes_the_new_statuses_and_kinds(tmp_path):
    from replicate.check import check_entry
    from replicate.io.schemas import SchemaError

    e = _entry("unres", "flag", True, compare="bool", certificate={"key": "solver"}, kind="prediction")
    row = dict(check_entry(e, False, {"model": {"flag": False, "solver": SOLVER_ERROR}}), paper=PAPER)
    write_json(tmp_path / "check.json", {"paper": PAPER, "result": "model", "rows": [row]})
    row["why"] = "no reason"
    with pytest.raises(SchemaError, match="rows.0.why"):
        write_json(tmp_path / "b" / "check.json", {"paper": PAPER, "result": "model", "rows": [row]})
    row = dict(check_entry(_entry("c", "a", 1.0, kind="illustration"), 1.0), paper=PAPER)
    write_json(tmp_path / "c" / "check.json", {"paper": PAPER, "result": "model", "rows": [row]})


# ------------------------------------------------------------------ a report a reader can scan (issue 32)
def _ids_and_links(html_text):
    ids = re.findall(r'\sid="([^"]+)"', html_text)
    return ids, re.findall(r'href="#([^"]+)"', html_text)


def test_pseudo_papers_have_their_own_section_outside_all_papers(tmp_path):
    root = _fail_tree(tmp_path)
    doc = report.build(root, root / "results", (PAPER, "forbes2012", "synthesis"))  # validated: schema 3
    assert [p for p, d in doc["papers"].items() if d["pseudo"]] == ["synthesis"]
    a, ps = doc["headline"]["all"], doc["headline"]["pseudo"]
    assert a["failed"] == 5 and ps["failed"] == 1 and a["predictions"] + ps["predictions"] == sum(
        doc["headline"][p]["predictions"] for p in doc["papers"])
    lines = report.headline_lines(doc)
    assert [line.split(":")[0] for line in lines] == ["Damaren 2000", "Forbes 2012", "All papers", "Synthesis"]
    assert report.headline_lines(doc, pseudo=False) == lines[:3] and report.headline_lines(doc, pseudo=True) == lines[3:]
    assert "; 5 rows failed (2 by construction, 1 prediction, 1 calibrated, 1 design input)" in lines[2]
    # ... and the failure of the pseudo-paper still shows first, in every view
    assert report.failure_line(doc) == FAIL_LINE
    md = (root / "results" / "report.md").read_text()
    html_text = (root / "results" / "report.html").read_text()
    assert md.splitlines()[0] == FAIL_LINE
    assert html_text.split("<body>", 1)[1].startswith(f'\n<p class="failure" role="alert">{FAIL_LINE}</p>')
    # the section of the pseudo-papers comes after every paper, and "All papers" is above it
    body = html_text.split("<body>", 1)[1]
    at = body.index('<h2 id="pseudo-papers">')
    assert body.index('<h2 id="forbes2012">') < at < body.index('<h3 id="synthesis">') < body.index('id="provenance"')
    assert body.index("<li>All papers: ") < at and "<li>Synthesis: " in body[at:]
    assert "<li>Synthesis: " not in body[:at]
    assert md.index("## Beyond the papers") < md.index("### synthesis") and md.index("- All papers: ") < md.index(
        "## Beyond the papers") < md.index("- Synthesis: ")


def test_verdict_chart_at_the_top(tmp_path):
    root = _kind_tree(tmp_path)
    report.build(root, root / "results", (PAPER, "synthesis"))
    html_text = (root / "results" / "report.html").read_text()
    charts = html_text[html_text.index('<div class="charts" id="chart">'):]
    assert html_text.index('id="chart"') < html_text.index(f'<h2 id="{PAPER}">')
    assert charts.count("<svg") == 2 and "Claims by verdict" in charts and "Findings by kind" in charts
    # one segment per verdict this paper has (central, choice, broken, nodata), its count as a tooltip
    for v in ("reproduced", "not reproduced", "depends", "untestable"):
        assert f"<title>Damaren 2000: 1 {v}</title>" in charts
    assert f'href="#{PAPER}-claims"' in charts and "no claims" in charts  # synthesis has none: no link
    assert 'href="#synthesis-claims"' not in charts
    md = (root / "results" / "report.md").read_text()
    assert f"| [Damaren 2000](#{PAPER}) | 1 | 1 | 1 | 1 | 0 | 0 | 0 | 0 |" in md
    assert "| _[Synthesis](#synthesis)_ | 0 | 0 | 0 | 0 |" in md


def test_svg_bars_scale_legend_and_empty_rows():
    svg = kit.svg_bars("T", [("a", "#a", {"x": 3, "y": 1}), ("b", None, {})], [("x", "#111"), ("y", "#222")],
                       gap_before=1, empty="nothing")
    assert svg.startswith("<svg") and svg.endswith("</svg>")
    assert re.search(r'<rect x="120\.0" y="\d+" width="300\.0"[^>]*fill="#111"><title>a: 3 x</title>', svg)
    assert re.search(r'width="100\.0"[^>]*fill="#222"><title>a: 1 y</title>', svg)  # one scale: 4 fills 400 px
    assert ">x 3</text>" in svg and ">y 1</text>" in svg and ">nothing</text>" in svg
    assert '<a href="#a">' in svg and svg.count("<a ") == 1 and 'font-style="italic"' in svg


def test_evidence_ids_link_to_their_rows_in_html_and_markdown(tmp_path):
    root = _kind_tree(tmp_path)
    doc = report.build(root, root / "results", (PAPER,))
    html_text = (root / "results" / "report.html").read_text()
    ids, links = _ids_and_links(html_text)
    assert len(ids) == len(set(ids)), "element ids are unique"
    assert set(links) <= set(ids), f"links without a target: {set(links) - set(ids)}"
    assert {f"row-{PAPER}-{r['id']}" for r in doc["rows"]} <= set(ids)
    assert {f"claim-{PAPER}-{c['id']}" for c in doc["claims"]} <= set(ids)
    # the claim "choice" names its rows per choice: each is a link to the row
    claim = html_text[html_text.index(f'id="claim-{PAPER}-choice"'):]
    claim = claim[:claim.index("</tr>")]
    assert f'<a class="ev" href="#row-{PAPER}-p_ok">p_ok</a>' in claim
    assert f'<a class="ev" href="#row-{PAPER}-p_dev">p_dev</a>' in claim
    md = (root / "results" / "report.md").read_text()
    anchors = set(re.findall(r'<a id="([^"]+)" name="\1"></a>', md))
    md_links = set(re.findall(r"\]\(#((?:row|claim|finding)-[^)]+)\)", md))
    assert md_links and md_links <= anchors
    assert f"[p\\_dev](#row-{PAPER}-p_dev)" in md


def test_link_ids_are_whole_words_only():
    links = {"p_ok": "row-p-p_ok"}
    assert shared.split_links("rows: p_ok, p_ok2 and xp_ok; p_ok.", links) == [
        ("rows: ", None), ("p_ok", "row-p-p_ok"), (", p_ok2 and xp_ok; ", None), ("p_ok", "row-p-p_ok"), (".", None)]


def test_rows_fold_below_claims_and_findings_which_stay_open(tmp_path):
    root = _kind_tree(tmp_path)
    data = root / "data" / PAPER
    (data / "findings.yaml").write_text(yaml.safe_dump({"paper": PAPER, "findings": [
        {"id": "why_dev", "finding": "the printed value is a misprint", "kind": "paper inconsistency",
         "evidence": ["p_dev"]}]}, sort_keys=False))
    pub = yaml.safe_load((data / "published.yaml").read_text())
    for e in pub["entries"]:
        if e["id"] == "p_dev":
            e["finding"] = "why_dev"
    (data / "published.yaml").write_text(yaml.safe_dump(pub, sort_keys=False))
    doc = report.build(root, root / "results", (PAPER,))
    assert [f["id"] for f in doc["findings"]] == ["why_dev"]
    html_text = (root / "results" / "report.html").read_text()
    body = html_text.split(f'<h2 id="{PAPER}">', 1)[1]
    claims, found = body.index(f'id="{PAPER}-claims"'), body.index(f'id="{PAPER}-findings"')
    fold = body.index('<details class="fold" id="damaren2000-model">')
    assert claims < found < fold  # claims first, then findings, then the folded rows
    assert "<details" not in body[:fold]  # claims and findings are not folded
    rows = body[fold:body.index("</details>", fold)]
    assert rows.count('<tr class="') == len([r for r in doc["rows"] if r["result"] == "model"])
    assert "<figure><img" in rows  # the result's figure folds with its rows
    assert f'href="#row-{PAPER}-p_dev"' in body[found:fold]  # the finding's rows link too
    assert 'id="damaren2000-errata"' in body and 'id="damaren2000-choices"' in body


def test_a_failed_result_stays_open(tree):
    report.build(tree, tree / "results", (PAPER,))
    html_text = (tree / "results" / "report.html").read_text()
    assert '<details class="fold" id="damaren2000-model" open>' in html_text  # the row "fail" failed
    assert '<details class="fold" id="damaren2000-not_built_yet">' in html_text
