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
    assert doc["counts"] == {"reproduced": 6, "deviation": 2, "failed": 1, "missing": 1}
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
    assert "1 failed" in err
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
    assert "check.json" in helper and "figures/{p}/{f.name}.png" in helper and "published.yaml" in helper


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
    assert h == {"predictions": 4, "reproduced": 2, "deviation": 1, "failed": 0, "missing": 1, "calibrated": 1,
                 "design input": 2, "by construction": 1}
    assert h["reproduced"] + h["deviation"] + h["failed"] + h["missing"] == h["predictions"]
    assert doc["headline"]["all"] == h
    # the gate still sees every row, whatever its kind
    assert doc["counts"] == {"reproduced": 6, "deviation": 1, "failed": 0, "missing": 1}
    rows = _by_id(doc)
    assert rows["cal"]["fit"] == "damaren2000/table2" and rows["p_ok"]["fit"] is None
    report.validate(doc)


def test_headline_has_every_registry_paper(tree):
    doc = report.collect(tree)
    from replicate import registry

    assert set(doc["headline"]) == {"all", *registry.PAPERS}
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
    line = ("Damaren 2000: 2 of 4 predictions reproduced, 1 deviation (each explained), 1 missing; 1 number "
            "calibrated, 2 inputs echoed, 1 by construction. Claims: 1 of 4 reproduced, 1 not reproduced, "
            "1 depends, 1 untestable.")
    assert report.headline_lines(doc)[0] == line
    md = (root / "results" / "report.md").read_text()
    first = md.split("\n## ")[0]
    assert report._md_escape(line) in first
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
    assert report.main(_args(), root) == 0
    out = capsys.readouterr().out
    assert long not in out and max(len(s) for s in out.splitlines() if "wide" in s or "quantity wide" in s) < 200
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
    with pytest.raises(report.ReportError, match="is not 'tests/<file>.py::test_<name>'"):
        report.load_errata(tmp_path / "data" / PAPER / "errata.yaml")
    assert report.erratum_test_problem(ok["test"], ROOT) is None
    assert report.erratum_test_problem("tests/test_report.py::test_no_such_test", ROOT) == \
        "tests/test_report.py has no test function test_no_such_test"
    assert report.erratum_test_problem("tests/nope.py::test_x", ROOT) == "test file tests/nope.py does not exist"
