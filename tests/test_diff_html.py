"""Tests of ``replicate diff A B --html`` (replicate.diff_html, issue 17)."""
from __future__ import annotations

import base64
import importlib.util
import json
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import cli, diff, diff_html, report
from replicate.runtime.result import Series
from replicate.io.mcaplog import write_series
from replicate.io.tables import read_summary, write_json

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("diff_page", ROOT / "tests" / "browser" / "diff_page.py")
diff_page = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(diff_page)

PNG = b"\x89PNG\r\n\x1a\n"
SECTIONS = ["verdicts", "status", "figures", "summary", "series", "provenance"]


def _series(n=101, *, scale=1.0, channels=("state",), length=None):
    t = np.linspace(0.0, 1.0, n if length is None else length)
    chans = {f"/{c}": {"x": scale ** (k + 1) * np.sin(2 * np.pi * t), "v": np.cos(2 * np.pi * t),
                       "q": np.column_stack([t, 2 * t])} for k, c in enumerate(channels)}
    return Series("run", t, chans, units={"x": "rad", "v": "rad/s", "q": "rad"}, solver={"method": "exact"})


def _log(path, series):
    write_series(path, series, {"provenance": {"git_commit": "x"}, "config": {"options": {"seed": 1}}})
    return path


def _run(argv, capsys):
    rc = cli.main(["diff", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


def _images(html: str) -> list[bytes]:
    return [base64.b64decode(m) for m in re.findall(r'src="data:image/png;base64,([^"]+)"', html)]


def _listing(*dirs) -> dict:
    return {str(p): p.stat().st_size for d in dirs for p in sorted(Path(d).rglob("*"))}


# ------------------------------------------------------------------ terminal unchanged, page added
@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_terminal_output_and_exit_code_unchanged(tmp_path, capsys, extra):
    a = _log(tmp_path / "a.mcap", _series())
    b = _log(tmp_path / "b.mcap", _series(scale=1.01))
    plain = _run([a, b, *extra], capsys)
    page = tmp_path / "out" / "d.html"
    page.parent.mkdir()
    with_html = _run([a, b, *extra, "--html", page], capsys)
    assert plain[0] == with_html[0] == 1
    assert plain[1] == with_html[1] and plain[2] == with_html[2] == ""
    assert page.is_file()
    same = _log(tmp_path / "c.mcap", _series())
    assert _run([a, same, "--html", page], capsys)[0] == _run([a, same], capsys)[0] == 0


def test_identical_trees_one_line(tmp_path, capsys):
    for side in "AB":
        _log(tmp_path / side / "p" / "r" / "run.mcap", _series())
    out = tmp_path / "same.html"
    rc, _, _ = _run([tmp_path / "A", tmp_path / "B", "--html", out], capsys)
    assert rc == 0
    body = out.read_text().split("<body>", 1)[1]
    assert re.findall(r"<p[^>]*>(.*?)</p>", body)[1].startswith("A and B are identical")
    assert "<h2" not in body and "<img" not in body


# ------------------------------------------------------------------ the page
def test_mcap_page_self_contained_sections_in_order(tmp_path, capsys):
    a = _log(tmp_path / "a.mcap", _series(channels=("c1", "c2", "c3")))
    b = _log(tmp_path / "b.mcap", _series(scale=1.5, channels=("c1", "c2", "c3")))
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out], capsys)[0] == 1
    html = out.read_text()
    assert "<style>" in html and not re.findall(r'(?:src|href)="(?!data:|#)', html)
    assert "<link" not in html and "<script" not in html
    pos = [html.index(f'<h2 id="{s}"') for s in SECTIONS]
    assert pos == sorted(pos)
    imgs = _images(html)
    assert len(imgs) == 3 and all(im.startswith(PNG) for im in imgs)
    # ranked by the largest difference: channel k has x scaled by 1.5^k, so c3 moved most
    order = [html.index(f"channel <code>/{c}</code>") for c in ("c3", "c2", "c1")]
    assert order == sorted(order)
    assert "A solid, B dashed" in html and "first divergence at t = " in html


def test_max_channels_caps_figures(tmp_path, capsys):
    a = _log(tmp_path / "a.mcap", _series(channels=("c1", "c2", "c3")))
    b = _log(tmp_path / "b.mcap", _series(scale=1.5, channels=("c1", "c2", "c3")))
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out, "--max-channels", "1"], capsys)[0] == 1
    html = out.read_text()
    assert len(_images(html)) == 1 and "channel <code>/c3</code>" in html
    assert "not drawn (<code>--max-channels</code>): /c2, /c1." in html
    assert _run([a, b, "--html", out, "--max-channels", "0"], capsys)[0] == 1
    assert _images(out.read_text()) == []


def test_different_lengths_drawn_and_flagged(tmp_path, capsys):
    a = _log(tmp_path / "a.mcap", _series(length=120))
    b = _log(tmp_path / "b.mcap", _series(length=100))
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out], capsys)[0] == 1
    html = out.read_text()
    assert "lengths differ: A 120, B 100 samples" in html
    assert len(_images(html)) == 1


def test_draw_channel_one_side_vector_and_text_fields():
    t = np.arange(5) * 1_000_000_000
    ca = {"log_time": t, "x": np.arange(5.0), "q": np.ones((5, 3)), "s": np.array(list("abcde"), dtype=object)}
    for pair in ((ca, None), (None, ca), (ca, dict(ca, x=np.arange(5.0) + 1))):
        png = diff_html.draw_channel("ch", *pair, ["x", "q", "s"])
        assert png.startswith(PNG) and len(png) > 5000


def test_summary_values_grouped_largest_first_one_sided_listed(tmp_path, capsys):
    def summary(root, rel, values):
        p = root / rel / "summary.json"
        p.parent.mkdir(parents=True)
        write_json(p, {"paper": "p", "result": "r", "status": "ok", "message": "", "values": values,
                       "units": {k: "m" for k in values},
                       "provenance": {"git_commit": f"c-{root.name}", "options": {"seed": len(root.name)}}})

    a, b = tmp_path / "A", tmp_path / "Bside"
    summary(a, "p/r", {"small": 1.0, "big": 1.0, "same": 2.0, "gone": 1})
    summary(b, "p/r", {"small": 1.001, "big": 2.0, "same": 2.0})
    summary(a, "p/only_a", {"k": 1.0})
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out], capsys)[0] == 1
    html = out.read_text()
    sec = html[html.index('id="summary"'):html.index('id="series"')]
    assert sec.index(">big<") < sec.index(">small<") and ">same<" not in sec
    assert "only in A" in sec and re.search(r"<td>p/only_a/summary.json</td><td>A</td>", sec)
    assert re.search(r"<td>gone</td><td[^>]*>1</td><td[^>]*>absent</td>", sec)
    prov = html[html.index('id="provenance"'):]
    assert "A: c-A" in prov and "B: c-Bside" in prov and "1 of 1 differ" in prov


# ------------------------------------------------------------------ report rows and claims
def _project(root: Path) -> Path:
    """A project root whose data/damaren2000 has three published rows and two claims."""
    data = root / "data" / "damaren2000"
    data.mkdir(parents=True)
    base = {"result": "model", "unit": "m", "source": "Table 9", "kind": "prediction",
            "tolerance": {"abs": 0.01, "rel": 0.0}, "reason": "two decimals"}
    entries = [dict(base, id="ra", key="a", quantity="status flips", value=1.0, printed="1.00"),
               dict(base, id="rb", key="b", quantity="moves within", value=1.0, printed="1.00"),
               dict(base, id="rc", key="c", quantity="deviation moves beyond", value=1.0, printed="1.00",
                    deviation="explained")]
    (data / "published.yaml").write_text(yaml.safe_dump({"paper": "damaren2000", "entries": entries}))
    (data / "claims.yaml").write_text(yaml.safe_dump({"claims": [
        {"id": "flips", "claim": "a is one", "source": "Sec. 1", "evidence": ["ra"]},
        {"id": "holds", "claim": "b is one", "source": "Sec. 2", "evidence": ["rb"]}]}))
    return root


def _model_summary(tree: Path, values: dict) -> Path:
    p = tree / "damaren2000" / "model" / "summary.json"
    p.parent.mkdir(parents=True, exist_ok=True)
    write_json(p, {"paper": "damaren2000", "result": "model", "status": "ok", "message": "", "values": values,
                   "units": {k: "m" for k in values}, "provenance": {}})
    return p


def test_rows_and_verdicts_computed_from_summaries(tmp_path):
    root = _project(tmp_path / "proj")
    a, b = tmp_path / "A", tmp_path / "B"
    _model_summary(a, {"a": 1.0, "b": 1.0, "c": 2.0})
    _model_summary(b, {"a": 1.5, "b": 1.005, "c": 3.0})
    page = diff_html.collect(a, b, root=root)
    ch = page["changes"]
    assert [c["key"] for c in ch["claims"]] == ["damaren2000/flips"]
    c = ch["claims"][0]
    assert (c["verdict_a"], c["verdict_b"]) == ("reproduced", "not reproduced")
    assert [e["key"] for e in c["evidence"]] == ["damaren2000/ra"]
    assert [e["key"] for e in ch["status"]] == ["damaren2000/ra"]
    assert [e["key"] for e in ch["beyond"]] == ["damaren2000/rc"]
    assert [e["key"] for e in ch["within"]] == ["damaren2000/rb"]
    assert page["report_source"]["A"].startswith("computed from its summaries")
    html = diff_html.render(page)
    pos = [html.index(x) for x in ("damaren2000/flips", "Rows whose status changed", "damaren2000/rc",
                                   "damaren2000/rb")]
    assert pos == sorted(pos)
    # the rows are the report's own: the same as report.collect on a tree laid out as a project
    proj = tmp_path / "proj"
    shutil.copytree(b, proj / "results")
    rows = {r["id"]: r["status"] for r in report.collect(proj, ("damaren2000",))["rows"]}
    assert {e["key"].split("/")[1]: e["status_b"] for e in ch["status"] + ch["beyond"] + ch["within"]} == rows


def test_terminal_opens_with_the_computed_rows_as_the_page(tmp_path):
    """Trees without report.json: the terminal's claims and rows are the page's, computed from
    the summaries, and come first."""
    root = _project(tmp_path / "proj")
    a, b = tmp_path / "A", tmp_path / "B"
    _model_summary(a, {"a": 1.0, "b": 1.0, "c": 2.0})
    _model_summary(b, {"a": 1.5, "b": 1.005, "c": 3.0})
    doc = diff.diff_paths(a, b, root=root)
    assert doc == diff_html.collect(a, b, root=root)["doc"]
    assert [(c["key"], c["verdict_a"], c["verdict_b"]) for c in doc["claims"]] == [
        ("damaren2000/flips", "reproduced", "not reproduced")]
    assert [(r["key"], r["change"]) for r in doc["rows"]] == [
        ("damaren2000/ra", "status"), ("damaren2000/rc", "beyond_tolerance"), ("damaren2000/rb", "within_tolerance")]
    lines = diff.format_table(doc).splitlines()
    assert lines[0] == "claims whose verdict changed: 1 of 2"
    assert lines.index("rows whose status changed: 1 of 3") < lines.index("rows that moved beyond their tolerance: 1")
    assert doc["sides"]["A"]["report"].startswith("computed from its summaries and ")
    assert f"rows and verdicts of A: {doc['sides']['A']['report']}" in lines
    assert diff.diff_paths(a, b)["rows"] == []  # without a project's data/ no rows are computed


def test_current_report_json_is_used_stale_one_is_not(tmp_path):
    root = _project(tmp_path / "proj")
    a, b = tmp_path / "A", tmp_path / "B"
    _model_summary(a, {"a": 1.0, "b": 1.0, "c": 2.0})
    _model_summary(b, {"a": 1.0, "b": 1.0, "c": 2.0})
    doc = {"rows": [{"paper": "damaren2000", "id": "ra", "status": "failed", "reproduced": 9.0, "quantity": "q",
                     "published": 1.0, "tolerance": {"abs": 0.01, "rel": 0}, "unit": ""}],
           "claims": [], "provenance": {}}
    (a / "report.json").write_text(json.dumps(doc))
    (b / "report.json").write_text(json.dumps(doc))
    old = (a / "damaren2000" / "model" / "summary.json").stat().st_mtime
    os.utime(b / "report.json", (old - 100, old - 100))  # older than B's summaries: stale
    page = diff_html.collect(a, b, root=root)
    assert page["report_source"]["A"] == "its report.json"
    assert "older than its newest summary.json" in page["report_source"]["B"]
    st = {e["key"]: (e["status_a"], e["status_b"]) for e in page["changes"]["status"]}
    assert st["damaren2000/ra"] == ("failed", "reproduced")  # A's report.json against B's own summaries
    assert st["damaren2000/rb"] == (None, "reproduced")  # a row on one side only


def test_report_mode_page(tmp_path, capsys):
    def rep(path, status, verdict):
        row = {"paper": "damaren2000", "id": "r1", "result": "model", "quantity": "q", "status": status,
               "reproduced": 1.0 if status == "reproduced" else 2.0, "published": 1.0, "unit": "m",
               "tolerance": {"abs": 0.1, "rel": 0.0}}
        claim = {"paper": "damaren2000", "id": "c1", "claim": "q is one", "source": "Sec. 1", "verdict": verdict,
                 "why": "because", "evidence": ["r1"]}
        path.write_text(json.dumps({"rows": [row], "claims": [claim], "provenance": {"git_commit": status}}))
        return path

    a = rep(tmp_path / "a.json", "reproduced", "reproduced")
    b = rep(tmp_path / "b.json", "failed", "not reproduced")
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out], capsys)[0] == 1
    html = out.read_text()
    verdicts = html[html.index('id="verdicts"'):html.index('id="status"')]
    assert "damaren2000/c1" in verdicts and "not reproduced" in verdicts and "damaren2000/r1: reproduced → failed" in verdicts
    assert "A: reproduced" in html[html.index('id="provenance"'):]


def test_report_mode_page_shows_a_row_turning_unresolved(tmp_path, capsys):
    def rep(path, status, verdict, why):
        row = {"paper": "forbes2011", "id": "ordering_ritz45_third", "result": "ordering", "quantity": "n = 4, 5 below",
               "status": status, "reproduced": True, "published": True, "unit": "", "why": why,
               "tolerance": {"abs": 0.0, "rel": 0.0}}
        claim = {"paper": "forbes2011", "id": "ritz45", "claim": "richer is better", "source": "Sec. 5.2",
                 "verdict": verdict, "why": why, "evidence": ["ordering_ritz45_third"]}
        path.write_text(json.dumps({"rows": [row], "claims": [claim], "provenance": {"git_commit": status}}))
        return path

    a = rep(tmp_path / "a.json", "reproduced", "reproduced", "resolved: gap 3e-4")
    b = rep(tmp_path / "b.json", "unresolved", "untestable", "below resolution: gap 4e-5")
    out = tmp_path / "d.html"
    assert _run([a, b, "--html", out], capsys)[0] == 1
    html = out.read_text()
    verdicts = html[html.index('id="verdicts"'):html.index('id="status"')]
    assert "forbes2011/ritz45" in verdicts and "untestable" in verdicts
    assert "forbes2011/ordering_ritz45_third: reproduced → unresolved" in verdicts
    status = html[html.index('id="status"'):html.index('id="summary"')]
    assert '<span class="st unresolved">unresolved</span>' in status and ".st.unresolved{" in html


# ------------------------------------------------------------------ bad input
def test_unreadable_log_listed_rest_written_exit_2(tmp_path, capsys):
    for side, scale in (("A", 1.0), ("B", 2.0)):
        _log(tmp_path / side / "p" / "r" / "good.mcap", _series(scale=scale))
        _log(tmp_path / side / "p" / "r" / "bad.mcap", _series())
    bad = tmp_path / "B" / "p" / "r" / "bad.mcap"
    bad.write_bytes(bad.read_bytes()[: bad.stat().st_size // 2])
    out = tmp_path / "d.html"
    rc, stdout, err = _run([tmp_path / "A", tmp_path / "B", "--html", out], capsys)
    assert rc == 2 and stdout == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("replicate: error: ")
    html = out.read_text()
    assert "Unreadable on side B" in html and "truncated MCAP file" in html
    assert "p/r/good.mcap" in html and len(_images(html)) == 1  # the rest of the diff is there
    plain = _run([tmp_path / "A", tmp_path / "B"], capsys)
    assert plain[0] == 2 and plain[2].strip() in err


@pytest.mark.parametrize("case", ["neither", "missing_dir", "is_dir", "is_input", "negative"])
def test_bad_input_exit_2_one_line_nothing_written(tmp_path, capsys, case):
    a = _log(tmp_path / "in" / "a.mcap", _series())
    b = _log(tmp_path / "in" / "b.mcap", _series(scale=2.0))
    out, extra = tmp_path / "d.html", []
    if case == "neither":
        (tmp_path / "in" / "notes.txt").write_text("hello")
        b = tmp_path / "in" / "notes.txt"
    elif case == "missing_dir":
        out = tmp_path / "nowhere" / "d.html"
    elif case == "is_dir":
        out = tmp_path / "in"
    elif case == "is_input":
        out = b
    else:
        extra = ["--max-channels", "-1"]
    before = _listing(tmp_path)
    rc, stdout, err = _run([a, b, "--html", out, *extra], capsys)
    assert rc == 2 and stdout == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("replicate: error: ")
    assert _listing(tmp_path) == before


def test_nothing_written_next_to_the_inputs(tmp_path, capsys):
    for side, scale in (("A", 1.0), ("B", 2.0)):
        _log(tmp_path / side / "p" / "r" / "run.mcap", _series(scale=scale))
    before = _listing(tmp_path / "A", tmp_path / "B")
    (tmp_path / "out").mkdir()
    assert _run([tmp_path / "A", tmp_path / "B", "--html", tmp_path / "out" / "d.html"], capsys)[0] == 1
    assert _listing(tmp_path / "A", tmp_path / "B") == before
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["d.html"]


# ------------------------------------------------------------------ one pass
def test_each_log_is_read_once(tmp_path, monkeypatch):
    from replicate.io import mcaplog

    for side, scale in (("A", 1.0), ("B", 2.0)):
        _log(tmp_path / side / "p" / "r" / "one.mcap", _series(scale=scale))
        _log(tmp_path / side / "p" / "r" / "two.mcap", _series(scale=scale, channels=("c1", "c2")))
    reads = []
    real = mcaplog.read_log
    monkeypatch.setattr(mcaplog, "read_log", lambda p, **k: reads.append(Path(p)) or real(p, **k))
    page = diff_html.collect(tmp_path / "A", tmp_path / "B")
    assert sorted(reads) == sorted(tmp_path / s / "p" / "r" / f for s in "AB" for f in ("one.mcap", "two.mcap"))
    assert page["doc"] == diff.diff_paths(tmp_path / "A", tmp_path / "B")  # the table's rows, from the same decode
    assert sum(len(s["figures"]) for s in page["series"]) == 3


# ------------------------------------------------------------------ a real change (Damaren's J3)
@pytest.fixture(scope="module")
def j3_pair(tmp_path_factory):
    return diff_page.make_pair(tmp_path_factory.mktemp("j3"))


def test_j3_change_lists_changed_values_and_verdicts(j3_pair, tmp_path):
    a, b = j3_pair
    out = tmp_path / "d.html"
    r = diff_page.write_page(a, b, out)
    assert r.returncode == 1, r.stderr
    html = out.read_text()
    sa = read_summary(a / "damaren2000" / "model" / "summary.json")
    sb = read_summary(b / "damaren2000" / "model" / "summary.json")
    verdicts = html[html.index('id="verdicts"'):html.index('id="status"')]
    assert "damaren2000/passive_below_mu_star" in verdicts and "not reproduced" in verdicts
    status = html[html.index('id="status"'):html.index('id="summary"')]
    assert "damaren2000/mu_star_nominal" in status
    assert report.fmt_value(sa["values"]["mu_star"]) in status and report.fmt_value(sb["values"]["mu_star"]) in status
    summary = html[html.index('id="summary"'):html.index('id="series"')]
    assert ">J3<" in summary and report.fmt_value(sb["values"]["J3"]) in summary
    assert "extra/only_b.mcap" in summary
    series = html[html.index('id="series"'):html.index('id="provenance"')]
    assert "damaren2000/model/rigid_step.mcap" in series and "lengths differ: A 200, B 180 samples" in series
    assert len(_images(html)) == 2
