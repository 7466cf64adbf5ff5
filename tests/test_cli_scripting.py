"""Scripting and the terminal (issue 32, item 4): every listing has ``--json`` and honours its
filters; on a terminal the tables fit COLUMNS, piped nothing is cut; ``report --paper`` shows
that paper's headline; ``report --why``; ``--version``; ``validate``'s success on stdout.

The report tests read the built results of the checkout (skipped where they are not built)."""
from __future__ import annotations

import copy
import json
import os
import pty
import re
import subprocess
import sys
import tomllib
from pathlib import Path
from types import SimpleNamespace

import pytest

from replicate import report
from replicate.report.kit import columns, fit_columns
from replicate.report.query import UnknownRow, find_row, row_detail, row_reason, select

ROOT = Path(__file__).resolve().parents[1]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "src"))


def run(*args, env=None, **kw):
    return subprocess.run([sys.executable, "-m", "replicate", *args], capture_output=True, text=True, cwd=ROOT,
                          env=dict(ENV, **(env or {})), timeout=300, **kw)


def run_pty(*args, columns: int) -> str:
    """``python -m replicate ARGS`` with its stdout on a pseudo-terminal COLUMNS wide."""
    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "replicate", *args], stdout=slave, stderr=subprocess.PIPE,
                         cwd=ROOT, env=dict(ENV, COLUMNS=str(columns)))
    os.close(slave)
    out = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        out += chunk
    os.close(master)
    _, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    return out.decode().replace("\r\n", "\n")


@pytest.fixture(scope="module")
def doc():
    """The report of the checkout's built results."""
    papers = ("damaren2000", "forbes2011", "forbes2012")
    for p in papers:
        if not (ROOT / "results" / p / "model" / "summary.json").is_file():
            pytest.skip(f"results/{p} not built (run snakemake first)")
    return report.collect(ROOT)


def _args(**kw):
    return SimpleNamespace(**{"json": False, "check": False, "build": False, "why": None, "paper": None,
                              "kind": None, "status": None, "claims": False, **kw})


def _json(capsys, **kw):
    assert report.main(_args(json=True, **kw), ROOT) == 0
    return json.loads(capsys.readouterr().out)


# ------------------------------------------------------------------ --json honours the filters
def test_report_json_honours_paper_and_status(doc, capsys):
    out = _json(capsys, paper=["forbes2012"], status=["deviation"])
    want = [r["id"] for r in doc["rows"] if r["paper"] == "forbes2012" and r["status"] == "deviation"]
    assert want and [r["id"] for r in out["rows"]] == want
    assert {(r["paper"], r["status"]) for r in out["rows"]} == {("forbes2012", "deviation")}
    assert out["counts"]["deviation"] == len(want) == out["shown"] and out["total"] == len(doc["rows"])
    assert list(out["papers"]) == ["forbes2012"] and list(out["headline"]) == ["forbes2012"]
    assert {f["paper"] for f in out["findings"]} == {"forbes2012"}
    assert {c["paper"] for c in out["claims"]} == {"forbes2012"}
    assert out["selection"] == {"paper": ["forbes2012"], "kind": [], "status": ["deviation"], "claims": False}
    # the terminal table says the same count
    assert report.main(_args(paper=["forbes2012"], status=["deviation"]), ROOT) == 0
    assert f"{len(want)} of {len(doc['rows'])} published numbers shown" in capsys.readouterr().out


def test_report_json_honours_kind(doc, capsys):
    out = _json(capsys, kind=["calibrated", "design input"])
    assert {r["kind"] for r in out["rows"]} == {"calibrated", "design input"}
    assert len(out["rows"]) == sum(r["kind"] in ("calibrated", "design input") for r in doc["rows"])
    assert "all" in out["headline"]  # no paper chosen: every paper and all of them


def test_report_json_claims_honours_paper_and_verdict(doc, capsys):
    out = _json(capsys, claims=True, paper=["damaren2000", "forbes2012"], status=["not reproduced"])
    want = [c["id"] for c in doc["claims"] if c["paper"] in ("damaren2000", "forbes2012")
            and c["verdict"] == "not reproduced"]
    assert want and [c["id"] for c in out["claims"]] == want and "rows" not in out
    assert set(out["headline"]) == {"damaren2000", "forbes2012"}


def test_report_json_without_filters_is_the_document(doc, capsys):
    out = _json(capsys)
    assert set(out) == set(doc) and "selection" not in out and len(out["rows"]) == len(doc["rows"])
    report.validate(out)  # the document of report.json


def test_list_json():
    p = run("list", "--json", "--paper", "damaren2000", "--paper", "synthesis")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    from replicate import registry

    assert list(out["papers"]) == ["damaren2000", "synthesis"]
    d = out["papers"]["damaren2000"]
    assert [r["result"] for r in d["results"]] == [e.result for e in registry.entries(("damaren2000",))]
    assert [f["figure"] for f in d["figures"]] == [f.name for _, f in registry.figures(("damaren2000",))]
    for item in d["results"] + d["figures"]:
        assert item["state"] in ("built", "missing", "stale") and item["path"]
    # the text listing says the same states
    text = run("list", "--paper", "damaren2000").stdout.splitlines()
    states = {(s.split()[0], s.split()[1]): s.split()[2] for s in text if s.startswith("  ")}
    assert all(states[("result", r["result"])] == r["state"] for r in d["results"])
    assert all(states[("figure", f["figure"])] == f["state"] for f in d["figures"])


# ------------------------------------------------------------------ terminal width
def test_fit_columns_keeps_ids_and_numbers_and_drops_text_in_order():
    header = ["id", "text", "note", "value", "status"]
    body = [["a_long_row_id", "word " * 30, "why " * 20, "[1.5, 2.5, 3.5]", "deviation"]]
    lines, dropped = fit_columns(header, body, None, keep={"id", "value", "status"})
    assert lines == columns(header, body) and dropped == []  # not a terminal: every column in full
    for width in (30, 50, 70, 120):
        lines, dropped = fit_columns(header, body, width, keep={"id", "value", "status"}, firm={"id", "status"},
                                     drop=("note", "text"))
        assert max(len(s) for s in lines) <= width, width
        assert {"id", "value", "status"} <= set(lines[0].split())  # never left out
        assert dropped == ["note", "text"][:len(dropped)]  # in the order given
        assert "…" not in "\n".join(lines)  # nothing cut
        if width >= 50:  # an id narrows only when the numbers and statuses alone overflow
            assert "a_long_row_id" in lines[2]
        else:
            assert "".join(s[:s.index(" ")] for s in lines[2:]) == "a_long_row_id"
    assert fit_columns(header, body, 120, keep={"id"}, drop=("note",))[1] == []  # room: nothing left out


@pytest.mark.parametrize("columns_", [80, 132])
def test_report_on_a_terminal_fits_columns(doc, columns_):
    for args in (("report",), ("report", "--claims"), ("report", "--paper", "forbes2012", "--status", "deviation"),
                 ("report", "--why", "forbes2012/g1star_pr"), ("list",)):
        out = run_pty(*args, columns=columns_)
        lines = out.splitlines()
        assert len(lines) > 3 and max(len(s) for s in lines) <= columns_, (args, max(lines, key=len))
        assert "…" not in out
    # ids, statuses and numbers are never left out; the reason shows when there is room
    out = run_pty("report", "--paper", "forbes2012", "--status", "deviation", columns=80)
    assert re.search(r"^id\s+.*published\s+reproduced\s+\|diff\|\s+status", out, re.M)
    assert "left out at 80 columns" in out and "g1star_pr " in out


def test_report_table_shows_the_reason_when_there_is_room(doc):
    rows = [r for r in doc["rows"] if r["paper"] == "forbes2012" and r["status"] == "deviation"]
    reason = row_reason(rows[0])
    assert reason and reason == " ".join(rows[0]["deviation"].split())
    wide = report.format_status_table(doc, papers=["forbes2012"], statuses=["deviation"], width=400)
    assert "why" in wide.splitlines()[wide.splitlines().index("paper: forbes2012") + 1].split()
    assert all(tok in wide for tok in reason.split()) and "left out" not in wide
    narrow = report.format_status_table(doc, papers=["forbes2012"], statuses=["deviation"], width=80)
    assert "why" in narrow.split("left out at 80 columns:")[1].split(";")[0]
    assert max(len(s) for s in narrow.splitlines()) <= 80


def test_piped_output_is_never_cut_and_shows_every_reason(doc):
    p = run("report")
    assert p.returncode == 0, p.stderr
    assert "…" not in p.stdout
    for r in doc["rows"]:
        if r["status"] != "reproduced" and row_reason(r):
            line = next(s for s in p.stdout.splitlines() if f"  {r['id']}  " in s and s.startswith(r["paper"]))
            assert line.rstrip().endswith(row_reason(r)), r["id"]  # in full, on the row's own line
            assert " ".join(r["quantity"].split()) in line
    claims = run("report", "--claims").stdout
    assert "…" not in claims and all(" ".join(c["claim"].split()) in claims for c in doc["claims"])


# ------------------------------------------------------------------ --paper: its headline, any failure
def test_report_paper_shows_its_headline_and_any_failure(doc):
    text = report.format_status_table(doc, papers=["forbes2012"])
    heads = [s for s in text.splitlines() if re.match(r"^[A-Z][a-z]+( \d{4})?: ", s) or s.startswith("All papers")]
    assert heads == [s for s in heads if s.startswith("Forbes 2012: ")] and len(heads) == 1
    failed = copy.deepcopy(doc)
    row = next(r for r in failed["rows"] if r["paper"] == "damaren2000")
    row["status"] = "failed"
    lines = report.format_status_table(failed, papers=["forbes2012"]).splitlines()
    assert lines[0].startswith("FAILED: 1 row") and f"damaren2000/{row['id']}" in lines[0]
    assert lines[1].startswith("Forbes 2012: ") and not any(s.startswith("Damaren 2000: ") for s in lines)


# ------------------------------------------------------------------ --why
def test_why_prints_status_values_tolerance_reason_finding_and_claims(doc, capsys):
    rid = "forbes2012/g1star_pr"
    r = find_row(doc, rid)
    assert r["finding"]
    finding = next(f for f in doc["findings"] if f["paper"] == "forbes2012" and f["id"] == r["finding"])
    claims = [c for c in doc["claims"] if c["paper"] == "forbes2012" and r["id"] in c["evidence"]]
    assert report.main(_args(why=rid), ROOT) == 0
    out = " ".join(capsys.readouterr().out.split())
    for text in (f"status: {r['status']}", "published:", "reproduced:", "tolerance:", r["reason"],
                 " ".join(r["deviation"].split()), f"finding: {finding['id']} ({finding['kind']})",
                 finding["finding"]):
        assert text in out, text
    assert claims and all(f"claim: {c['id']} [{c['verdict']}]" in out for c in claims)
    # a bare id used by one paper alone; --json gives the same pieces
    assert report.main(_args(why="g1star_pr", json=True), ROOT) == 0
    detail = json.loads(capsys.readouterr().out)
    assert detail["row"]["id"] == "g1star_pr" and detail["finding"]["id"] == finding["id"]
    assert [c["id"] for c in detail["claims"]] == [c["id"] for c in claims]


def test_why_of_a_row_without_finding_says_none(doc, capsys):
    r = next(x for x in doc["rows"] if x["status"] == "reproduced" and not x.get("finding"))
    assert report.main(_args(why=f"{r['paper']}/{r['id']}"), ROOT) == 0
    assert "finding: none" in " ".join(capsys.readouterr().out.split())


@pytest.mark.parametrize("ref,words", [("no_such_row", "no row"), ("forbes2012/g1star_p", "did you mean"),
                                       ("nobody1999/g1star_pr", "no paper 'nobody1999'")])
def test_why_unknown_row_is_one_line_exit_2(doc, ref, words):
    p = run("report", "--why", ref)
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.count("\n") == 1 and words in p.stderr and ref in p.stderr and "Traceback" not in p.stderr


def test_why_bare_id_of_two_papers_asks_for_one(doc):
    twin = copy.deepcopy(doc)
    r = copy.deepcopy(twin["rows"][0])
    r["paper"] = "forbes2012"
    twin["rows"].append(r)
    with pytest.raises(UnknownRow, match=f"damaren2000/{r['id']}, forbes2012/{r['id']}"):
        find_row(twin, r["id"])
    assert row_detail(twin, find_row(twin, f"forbes2012/{r['id']}"))["row"] is r


def test_select_without_filters_is_the_document(doc):
    assert select(doc) is doc


# ------------------------------------------------------------------ --version, help, validate
def test_version_prints_the_package_version_and_commit():
    import replicate

    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert replicate.__version__ == version
    p = run("--version")
    assert p.returncode == 0 and p.stdout.startswith(f"replicate {version}")
    if (ROOT / ".git").exists():
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
        commit = re.search(r"\(git ([0-9a-f]+)\)", p.stdout).group(1)
        assert head.startswith(commit)


def test_top_level_help_is_for_users():
    from replicate.cli import build_parser

    p = run("-h")
    assert p.returncode == 0
    assert "Reproduce the published numbers" in p.stdout and "common commands:" in p.stdout
    assert "exit codes:" in p.stdout and "--version" in p.stdout
    commands = set(build_parser()._subparsers._group_actions[0].choices)
    examples = re.findall(r"^  python -m replicate (\S+)", p.stdout, re.M)
    assert examples and set(examples) <= commands  # every example names a real command
    for line in re.findall(r"^  (python -m replicate .+?)(?:\s{2,}|$)", p.stdout, re.M):
        args = line.split()[3:]
        build_parser().parse_args(args)  # and parses


def test_validate_success_on_stdout():
    p = run("validate")
    assert p.returncode == 0, p.stderr
    assert p.stdout == "config and parameters are valid\n" and "valid" not in p.stderr
