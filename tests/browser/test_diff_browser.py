"""The page of ``replicate diff A B --html`` in a real headless browser (issue 17, item 5):
it renders offline, every figure decodes, nothing overflows, text is at least 11 px.

Needs Debian's Chromium (``bash tests/browser/install-chromium.sh``); skipped with that
message where it is absent. CI runs the same check as a script, ``tests/browser/diff_page.py``,
after the report's. The screenshot lands in pytest's tmp dir, or in ``$REPORT_SCREENSHOT_DIR``
when set, to look at.
"""
from __future__ import annotations

import importlib.util
import os
import shutil
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def _load(name: str, file: str):
    spec = importlib.util.spec_from_file_location(name, HERE / file)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


shot = _load("report_screenshot", "screenshot.py")
page = _load("diff_page", "diff_page.py")

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(shot.find_chromium() is None,
                       reason="Chromium is not installed: run bash tests/browser/install-chromium.sh"),
]


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    return page.make_pair(tmp_path_factory.mktemp("runs"))


def test_diff_page_reads_well_in_chromium(pair, tmp_path):
    html = tmp_path / "out" / "diff.html"
    html.parent.mkdir()
    r = page.write_page(*pair, html)
    assert r.returncode == 1, r.stderr
    # opened from elsewhere: a self-contained page needs nothing beside it
    alone = tmp_path / "elsewhere" / "diff.html"
    alone.parent.mkdir()
    shutil.copy(html, alone)
    measured = shot.probe(alone)
    assert shot.check(measured, alone.read_text()) == []
    assert len(measured["images"]) == 2 and all(im["naturalWidth"] == 1000 for im in measured["images"])
    assert len(measured["tables"]) >= 5  # claims, three row groups, summary values, one-sided files, provenance
    out_dir = Path(os.environ.get("REPORT_SCREENSHOT_DIR", tmp_path))
    png = shot.screenshot(alone, out_dir / "diff-screenshot.png",
                          height=max(900, min(int(measured["scrollHeight"]), 8000)))
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000  # a real, non-blank picture


def test_diff_page_script_passes(pair, tmp_path):
    """What CI runs (there on a pair it builds itself): check the page, write the screenshot."""
    out = tmp_path / "diff-screenshot.png"
    assert page.main([str(pair[0]), str(pair[1]), "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plots_diff_reads_well_in_chromium(tmp_path):
    """Two run directories whose Figure 4 differs in a few pixels (a box drawn into B's copy):
    the figure section, A beside B and the view of the difference, fits the page and decodes."""
    from PIL import Image, ImageDraw

    from replicate.io.tables import write_json

    src = HERE.parents[1] / "figures" / "damaren2000" / "fig4.png"
    for side in "AB":
        write_json(tmp_path / side / "results" / "p" / "r" / "summary.json",
                   {"paper": "p", "result": "r", "status": "ok", "message": "", "values": {"k": 1.0},
                    "units": {"k": ""}, "provenance": {}})
        fig = tmp_path / side / "figures" / "damaren2000" / "fig4.png"
        fig.parent.mkdir(parents=True)
        shutil.copy(src, fig)
    fig = tmp_path / "B" / "figures" / "damaren2000" / "fig4.png"
    with Image.open(fig) as im:
        im = im.convert("RGB")
        ImageDraw.Draw(im).rectangle([200, 150, 260, 190], outline=(200, 0, 0), width=3)
        im.save(fig)
    html = tmp_path / "diff.html"
    r = page.write_page(tmp_path / "A", tmp_path / "B", html)
    assert r.returncode == 1, r.stderr
    measured = shot.probe(html)
    assert shot.check(measured, html.read_text()) == []
    assert [im["alt"] for im in measured["images"]] == [
        "damaren2000/fig4.png, A", "damaren2000/fig4.png, B", "damaren2000/fig4.png, pixels that differ"]
