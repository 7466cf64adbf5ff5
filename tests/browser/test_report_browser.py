"""report.html in a real headless browser: figures decode, nothing overflows, offline.

Needs Debian's Chromium (``bash tests/browser/install-chromium.sh``); skipped with that
message where it is absent. The screenshot lands in pytest's tmp dir, or in
``$REPORT_SCREENSHOT_DIR`` when set, to look at.
"""
from __future__ import annotations

import importlib.util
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
