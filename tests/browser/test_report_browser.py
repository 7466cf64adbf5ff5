"""report.html in a real headless browser: figures decode, nothing overflows, offline; and
(issue 32) it can be scanned: the verdict chart on top, each paper's first claim near its
heading, the rows folded, an evidence link that opens its fold and shows its row.

Needs Debian's Chromium (``bash tests/browser/install-chromium.sh``); skipped with that
message where it is absent. The screenshot lands in pytest's tmp dir, or in
``$REPORT_SCREENSHOT_DIR`` when set, to look at.
"""
from __future__ import annotations

import importlib.util
import json
import os
import shutil
from pathlib import Path

import pytest
import yaml

from replicate import report
from replicate.io.tables import write_json

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
_spec = importlib.util.spec_from_file_location("report_screenshot", HERE / "screenshot.py")
shot = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(shot)

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(shot.find_chromium() is None,
                       reason="Chromium is not installed: run bash tests/browser/install-chromium.sh"),
]


def _tree(root: Path) -> Path:
    """A small tree with every status, a long unbreakable value, errata, a choice and a figure."""
    paper = "damaren2000"
    data = root / "data" / paper
    data.mkdir(parents=True)
    base = {"result": "model", "unit": "rad/s", "source": "Table 9, a rather long source description",
            "kind": "prediction", "tolerance": {"abs": 0.01, "rel": 0.001}, "reason": "printed to two decimals"}
    entries = [dict(base, id="a", key="a", quantity="a reproduced number", value=1.0, printed="1.00"),
               dict(base, id="b", key="b", quantity="a deviation", value=1.0, printed="1.00",
                    deviation="explained at length " * 10),
               dict(base, id="c", key="c", quantity="a failed number", value=1.0, printed="1.00"),
               dict(base, id="d", key="d", quantity="a list of eigenvalues", value=[1.0] * 12, printed="1, " * 12),
               dict(base, id="e", key="e", result="later", quantity="not built", value=2.0, printed="2.0")]
    (data / "published.yaml").write_text(yaml.safe_dump({"paper": paper, "entries": entries}))
    (data / "errata.yaml").write_text(yaml.safe_dump([{"id": "E1", "source": "eq. (1)", "printed": "x" * 80,
                                                       "right": "y", "evidence": "because " * 30}]))
    (data / "parameters.yaml").write_text(yaml.safe_dump({"choices": {"k": {"value": 1, "reason": "r",
                                                                            "sensitivity": "model: a"}}}))
    res = root / "results" / paper / "model"
    res.mkdir(parents=True)
    write_json(res / "summary.json", {"paper": paper, "result": "model", "status": "ok", "message": "",
                                      "values": {"a": 1.001, "b": 2.0, "c": 3.0, "d": [1.0 + 1e-7 * i for i in range(12)]},
                                      "units": {"a": "m", "b": "", "c": "", "d": "rad"}, "provenance": {}})
    (root / "figures" / paper).mkdir(parents=True)
    shutil.copy(ROOT / "figures" / paper / "modes.png", root / "figures" / paper / "modes.png")
    return root


def test_report_reads_well_in_chromium(tmp_path):
    root = _tree(tmp_path)
    report.build(root, root / "results", ("damaren2000",))
    html = root / "results" / "report.html"
    # opened from elsewhere: a self-contained page needs nothing beside it
    alone = tmp_path / "elsewhere" / "report.html"
    alone.parent.mkdir()
    shutil.copy(html, alone)
    shutil.rmtree(root / "figures")
    measured = shot.probe(alone)
    assert shot.check(measured, alone.read_text()) == []
    # the failed row is named first on the page, in red, above the title (issue 23)
    first = measured["first"]
    assert first["tag"] == "p" and first["visible"] and first["top"] < 60
    assert first["text"] == "FAILED: 1 row (prediction): damaren2000/c"
    assert first["color"] == "rgb(207, 34, 46)"  # --bad, the colour of a failed badge
    assert len(measured["images"]) == 1 and measured["images"][0]["naturalWidth"] > 500
    assert measured["tables"]
    out_dir = Path(os.environ.get("REPORT_SCREENSHOT_DIR", tmp_path))
    png = shot.screenshot(alone, out_dir / "report-screenshot.png",
                          height=max(900, min(int(measured["scrollHeight"]), 8000)))
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000  # a real, non-blank picture


def test_check_flags_overflow_and_broken_figures():
    measured = {"scrollWidth": 1600, "clientWidth": 1280, "scrollHeight": 900, "minFontPx": 8,
                "images": [{"alt": "f", "complete": True, "naturalWidth": 0, "naturalHeight": 0, "width": 0,
                            "height": 0, "right": 0}],
                "tables": [{"width": 1500, "boxRight": 1500, "scrolls": False}]}
    problems = shot.check(measured, '<img src="../figures/x.png">')
    assert len(problems) == 5


LONG = ("This note is long on purpose: it stands for the paragraphs of the real findings, which say what the "
        "cause is, which printed numbers show it, what was computed to check it and what would change it. ") * 4


def _scan_tree(root: Path) -> Path:
    """:func:`_tree` with claims naming rows, six findings with long notes (a table taller than
    :data:`shot.CLAIM_OFFSET`, which the claims must not sit below), 40 more rows and the
    pseudo-paper synthesis."""
    _tree(root)
    paper, data = "damaren2000", root / "data" / "damaren2000"
    pub = yaml.safe_load((data / "published.yaml").read_text())
    base = dict(pub["entries"][0])
    extra = [dict(base, id=f"r{i}", key=f"r{i}", quantity=f"row number {i}") for i in range(40)]
    for e in pub["entries"]:
        if e["id"] == "b":
            e["finding"] = "f0"
        if e["id"] == "c":  # no failed row: a result with one is open (tests/test_report.py)
            e["deviation"] = "explained"
            e["finding"] = "f1"
    pub["entries"] += extra
    (data / "published.yaml").write_text(yaml.safe_dump(pub))
    summary = root / "results" / paper / "model" / "summary.json"
    s = json.loads(summary.read_text())
    s["values"].update({f"r{i}": 1.0 for i in range(40)})
    s["units"].update({f"r{i}": "m" for i in range(40)})
    write_json(summary, s)
    claims = [{"id": "first", "claim": "the number is reproduced", "source": "Table 9", "evidence": ["a", "r39"],
               "verdict": "reproduced"},
              {"id": "second", "claim": "the deviation is explained", "source": "Table 9", "evidence": ["b"],
               "because": ["f0"], "verdict": "not reproduced"}]
    (data / "claims.yaml").write_text(yaml.safe_dump({"paper": paper, "claims": claims}, sort_keys=False))
    findings = [{"id": f"f{i}", "finding": f"Cause number {i} of the deviations.", "kind": "unstated choice",
                 "evidence": ["b", f"r{i}"], "note": LONG} for i in range(6)]
    (data / "findings.yaml").write_text(yaml.safe_dump({"paper": paper, "findings": findings}, sort_keys=False))
    syn = root / "data" / "synthesis"
    syn.mkdir(parents=True)
    (syn / "published.yaml").write_text(yaml.safe_dump({"paper": "synthesis", "entries": [
        dict(base, id="certified", key="certified", result="forbes2011_spr_h2", value=True, printed="yes",
             compare="bool", kind="by construction", tolerance={"abs": 0, "rel": 0})]}))
    res = root / "results" / "synthesis" / "forbes2011_spr_h2"
    res.mkdir(parents=True)
    write_json(res / "summary.json", {"paper": "synthesis", "result": "forbes2011_spr_h2", "status": "ok",
                                      "message": "", "values": {"certified": True}, "units": {"certified": ""},
                                      "provenance": {}})
    return root


def test_report_can_be_scanned_in_chromium(tmp_path):
    root = _scan_tree(tmp_path)
    doc = report.build(root, root / "results", ("damaren2000", "synthesis"))
    assert len(doc["findings"]) == 6 and [c["verdict"] for c in doc["claims"]] == ["reproduced", "not reproduced"]
    html = root / "results" / "report.html"
    measured = shot.probe(html)
    assert shot.check(measured, html.read_text()) == []
    folded = measured["folded"]
    # the verdict chart: two inline SVG charts with a bar segment (and its tooltip) per count
    assert folded["charts"] == 2 and folded["chartBars"] >= 3
    # every row is in a fold, and every fold is closed (no row failed)
    assert folded["rows"] == len(doc["rows"]) and folded["rowsUnfolded"] == 0
    shown = sum(any(r["paper"] == p and r["result"] == res for r in doc["rows"])
                or any(f["section"] == res for f in d["figures"])
                for p, d in doc["papers"].items() for res in d["results"])
    assert folded["details"] == shown + 2 * len(doc["papers"]) and folded["detailsOpen"] == 0  # + errata, choices
    # the first claim starts near its paper's heading, above the findings, whose table alone is
    # taller than the allowance: claims below the findings (the layout before issue 32) fail
    pos = folded["papers"]["damaren2000"]
    assert pos["firstClaim"] - pos["heading"] <= shot.CLAIM_OFFSET
    assert pos["firstClaim"] < pos["findings"] < pos["results"]
    assert pos["results"] - pos["findings"] > shot.CLAIM_OFFSET
    # an evidence link into a closed fold opens it and brings its row into view
    jump = measured["jump"]
    assert jump["href"].startswith("#row-damaren2000-") and jump["found"] and jump["opened"]
    assert -1 < jump["top"] < jump["viewport"] and jump["scrollY"] > 0  # within the pixel screenshot.check allows
    # the pseudo-paper is outside "All papers", in its own section below the papers
    assert set(folded["papers"]) == {"damaren2000"}  # synthesis has no claims
    assert measured["openHeight"] > measured["scrollHeight"]  # the folds hold something


def test_check_flags_what_a_scanning_reader_would_notice():
    measured = {"scrollWidth": 1280, "clientWidth": 1280, "scrollHeight": 900, "minFontPx": 12, "images": [],
                "tables": [],
                "folded": {"duplicateIds": ["row-p-a"], "brokenLinks": ["row-p-gone"], "rows": 3, "rowsUnfolded": 1,
                           "papers": {"p": {"heading": 100, "firstClaim": 100 + shot.CLAIM_OFFSET + 1},
                                      "q": {"heading": 100, "firstClaim": 100 + shot.CLAIM_OFFSET}}},
                "jump": {"href": "#row-p-a", "found": True, "opened": False, "top": 0, "viewport": 900}}
    problems = shot.check(measured, "")
    assert len(problems) == 5, problems
    assert any(p.startswith("p's first claim starts") for p in problems)
    assert not any(p.startswith("q's") for p in problems)
