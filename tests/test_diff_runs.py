"""``replicate diff A B`` on two runs (issue 32, items 2 and 3): metrics first, then figures.

A run directory holds ``results/`` and ``figures/`` (the repository root, ``runs/NAME``); here
two are built by hand: a summary and a log per side, a ``report.json`` whose claim verdict and
row statuses change between the sides, and PNG figures of which one changes a few pixels, one
changes size, one is on side B only and one is the same. The terminal and ``--json`` open with
the claims whose verdict changed, the rows whose status changed and the rows that moved beyond
their own tolerance; the figures whose bytes differ come next, the raw fields last. The page
shows a changed PNG A beside B with a view of the pixel difference.
"""
from __future__ import annotations

import base64
import io
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from replicate import cli, diff
from replicate.io.mcaplog import write_series
from replicate.io.tables import write_json
from replicate.runtime.result import Series

#: the block of pixels figure ``damaren2000/fig4.png`` changes on side B: x 20-22, y 10-11
BLOCK = (slice(10, 12), slice(20, 23))


def _png(path: Path, size=(60, 40), block: bool = False) -> Path:
    img = np.full((size[1], size[0], 3), 255, dtype=np.uint8)
    img[5:8, 5:50] = (40, 80, 160)  # a line both sides draw
    if block:
        img[BLOCK] = (250, 250, 10)  # 5, 5 and 245 levels off white
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(img).save(path, format="PNG")
    return path


def _row(rid: str, status: str, value: float, **extra) -> dict:
    return dict({"paper": "damaren2000", "id": rid, "result": "model", "quantity": f"quantity {rid}",
                 "status": status, "reproduced": value, "published": 1.0, "unit": "m",
                 "tolerance": {"abs": 0.01, "rel": 0.0}}, **extra)


def _run_dir(root: Path, side: str) -> Path:
    """A run directory: side "A" as published, side "B" with r1 failing (claim c1 with it), r2
    (a deviation) moved beyond its tolerance, r3 within it, and its figures changed."""
    b = side == "B"
    res = root / "results" / "damaren2000" / "model"
    res.mkdir(parents=True)
    values = {"mu_star": 1.5 if b else 1.0, "J3": 0.0195 if b else 0.018725, "same": 2.0}
    write_json(res / "summary.json", {"paper": "damaren2000", "result": "model", "status": "ok", "message": "",
                                      "values": values, "units": {k: "" for k in values}, "provenance": {}})
    t = np.linspace(0.0, 1.0, 11)
    write_series(res / "run.mcap", Series("run", t, {"/state": {"x": np.sin(t) * (1.1 if b else 1.0)}},
                                          units={"x": "rad"}, solver={"method": "exact"}), {})
    rows = [_row("r1", "failed" if b else "reproduced", 1.5 if b else 1.0),
            _row("r2", "deviation", 1.3 if b else 1.2, deviation="explained"),
            _row("r3", "reproduced", 1.005 if b else 1.0),
            _row("r4", "reproduced", 1.0)]
    claims = [{"paper": "damaren2000", "id": "c1", "claim": "r1 is one", "source": "Sec. 1", "evidence": ["r1"],
               "verdict": "not reproduced" if b else "reproduced", "why": "r1 failed" if b else "r1 reproduced"},
              {"paper": "damaren2000", "id": "c2", "claim": "r4 is one", "source": "Sec. 2", "evidence": ["r4"],
               "verdict": "reproduced", "why": "r4 reproduced"}]
    (root / "results" / "report.json").write_text(json.dumps({"rows": rows, "claims": claims, "provenance": {}}))
    figs = root / "figures"
    _png(figs / "damaren2000" / "fig4.png", block=b)
    _png(figs / "damaren2000" / "fig5.png", size=(80, 40) if b else (60, 40))
    _png(figs / "damaren2000" / "same.png")
    if b:
        _png(figs / "damaren2000" / "only_b.png")
    return root


@pytest.fixture()
def runs(tmp_path):
    return _run_dir(tmp_path / "A", "A"), _run_dir(tmp_path / "B", "B")


def _run(argv, capsys):
    rc = cli.main(["diff", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


def _figure_images(html: str, name: str) -> dict[str, bytes]:
    """``{alt text after the figure's name: PNG bytes}`` of the page's images of figure ``name``."""
    found = re.findall(rf'<img alt="{re.escape(name)}, ([^"]+)" src="data:image/png;base64,([^"]+)"', html)
    return {alt: base64.b64decode(data) for alt, data in found}


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


# ------------------------------------------------------------------ metrics first
def test_terminal_opens_with_verdicts_statuses_and_rows_beyond_tolerance(runs, capsys):
    a, b = runs
    rc, out, err = _run([a, b], capsys)
    assert rc == 1 and err == ""
    lines = out.splitlines()
    assert lines[0] == "claims whose verdict changed: 1 of 2"
    claim = next(ln for ln in lines if ln.lstrip().startswith("damaren2000/c1"))
    assert claim.split()[1:] == ["reproduced", "not", "reproduced", "r1", "reproduced", "->", "failed"]
    assert "damaren2000/c2" not in out  # its verdict did not change
    status = lines.index("rows whose status changed: 1 of 4")
    assert lines[status + 3].split() == ["damaren2000/r1", "reproduced", "failed", "1", "1.5", "m"]
    beyond = lines.index("rows that moved beyond their tolerance: 1")
    assert lines[beyond + 1].split() == ["row", "status", "before", "(A)", "after", "(B)", "max", "|B", "-", "A|",
                                         "published", "tolerance", "unit"]
    assert lines[beyond + 3].split() == ["damaren2000/r2", "deviation", "1.2", "1.3", "0.1", "1", "±0.01", "m"]
    assert "rows that moved within their tolerance: 1 (--json lists them: rows with change 'within_tolerance')" \
        in lines
    assert "rows and verdicts of A: its report.json" in lines
    order = [next(i for i, ln in enumerate(lines) if ln.startswith(head)) for head in (
        "claims whose verdict changed", "rows whose status changed", "rows that moved beyond", "figures whose bytes",
        "fields that differ")]
    assert order == sorted(order)
    assert lines[-1].startswith("DIFFERENT: 3 of ") and lines[-1].endswith(
        "(tree mode); changed: 1 claim verdict, 1 row status, 1 row beyond tolerance, 3 figures")


def test_json_has_claims_rows_figures_and_fields(runs, capsys):
    a, b = runs
    rc, out, _ = _run([a, b, "--json"], capsys)
    assert rc == 1
    doc = json.loads(out)
    assert {"claims", "rows", "fields", "figures"} <= set(doc)
    (c,) = doc["claims"]
    assert (c["key"], c["verdict_a"], c["verdict_b"], c["claim"], c["why_b"]) == (
        "damaren2000/c1", "reproduced", "not reproduced", "r1 is one", "r1 failed")
    assert c["evidence"] == [{"key": "damaren2000/r1", "status_a": "reproduced", "status_b": "failed",
                              "reproduced_a": 1.0, "reproduced_b": 1.5}]
    assert [(r["key"], r["change"]) for r in doc["rows"]] == [
        ("damaren2000/r1", "status"), ("damaren2000/r2", "beyond_tolerance"), ("damaren2000/r3", "within_tolerance")]
    r2 = doc["rows"][1]
    assert (r2["reproduced_a"], r2["reproduced_b"], r2["tolerance"], r2["published"]) == (
        1.2, 1.3, {"abs": 0.01, "rel": 0.0}, 1.0)
    np.testing.assert_allclose(r2["max_abs"], 0.1, rtol=1e-12, atol=0)
    assert (doc["n_claims"], doc["n_rows"]) == (2, 4)
    assert {(f["file"], f["field"]) for f in doc["fields"] if not f["equal"]} == {
        ("damaren2000/model/summary.json", "mu_star"), ("damaren2000/model/summary.json", "J3"),
        ("damaren2000/model/run.mcap", "x")}
    assert doc["sides"]["A"] == {"results": str(a / "results"), "figures": str(a / "figures"),
                                 "report": "its report.json"}
    assert [(f["file"], f["change"]) for f in doc["figures"]] == [
        ("damaren2000/fig4.png", "differs"), ("damaren2000/fig5.png", "differs"),
        ("damaren2000/only_b.png", "only in B")]
    assert doc["n_figures"] == 4 and doc["figures_note"] is None


def test_identical_runs_exit_0(runs, tmp_path, capsys):
    a, _ = runs
    c = tmp_path / "C"
    shutil.copytree(a, c)
    rc, out, _ = _run([a, c], capsys)
    assert rc == 0
    assert out.splitlines()[:3] == ["claims whose verdict changed: 0 of 2", "rows whose status changed: 0 of 4",
                                    "rows that moved beyond their tolerance: 0"]
    assert any(ln.startswith("figures whose bytes differ: 0 of 3") for ln in out.splitlines())
    doc = json.loads(_run([a, c, "--json"], capsys)[1])
    assert doc["equal"] and doc["claims"] == doc["rows"] == doc["figures"] == []
    page = tmp_path / "same.html"
    assert _run([a, c, "--html", page], capsys)[0] == 0
    assert "A and B are identical" in page.read_text() and "<img" not in page.read_text()


def test_fields_lists_every_field(runs, capsys):
    a, b = runs
    _, out, _ = _run([a, b], capsys)
    assert "fields that differ: 3 of 6 (--fields lists all 6)" in out and "same" not in out.split("fields that")[1]
    rc, out, _ = _run([a, b, "--fields"], capsys)
    assert rc == 1
    listed = {tuple(ln.split()[:3]) for ln in out.split("fields that differ")[1].splitlines()
              if ln.rstrip().endswith(("ok", "DIFF"))}
    assert listed == {("damaren2000/model/run.mcap", "/state", "log_time"), ("damaren2000/model/run.mcap", "/state", "x"),
                      ("damaren2000/model/summary.json", "summary", "status"),
                      ("damaren2000/model/summary.json", "values", "J3"),
                      ("damaren2000/model/summary.json", "values", "mu_star"),
                      ("damaren2000/model/summary.json", "values", "same")}  # the equal ones too


def test_tolerances_judge_the_values_but_never_a_status(runs, tmp_path, capsys):
    """With --tolerances the fields decide what a moved value is; a changed status or verdict
    is still a difference."""
    a, b = runs
    c = tmp_path / "C"
    shutil.copytree(a, c)
    rep = json.loads((c / "results" / "report.json").read_text())
    rep["rows"][2]["reproduced"] = 1.005  # r3 moves within its tolerance, no field moves
    (c / "results" / "report.json").write_text(json.dumps(rep))
    tol = tmp_path / "tol.yaml"
    tol.write_text("rules:\n  - {key: 'damaren2000/model/summary.json:values.J3', rtol: 0.1, atol: 0.0, reason: "
                   "'a test coordinate of a flat valley'}\n")
    assert _run([a, c], capsys)[0] == 1  # without the file: a row moved
    rc, out, _ = _run([a, c, "--tolerances", tol], capsys)
    assert rc == 0, out
    assert "rows that moved within their tolerance: 1" in out
    assert _run([a, b, "--tolerances", tol], capsys)[0] == 1


# ------------------------------------------------------------------ figures
def test_results_trees_find_their_figures_beside_them(runs, capsys):
    a, b = runs
    run_form = json.loads(_run([a, b, "--json"], capsys)[1])
    tree_form = json.loads(_run([a / "results", b / "results", "--json"], capsys)[1])
    assert tree_form["figures"] == run_form["figures"] and tree_form["claims"] == run_form["claims"]
    assert tree_form["sides"]["B"]["figures"] == str(b / "figures")
    assert diff.run_dirs(a) == (a / "results", a / "figures") == diff.run_dirs(a / "results")


def test_terminal_lists_the_figures_whose_bytes_differ(runs, capsys):
    a, b = runs
    _, out, _ = _run([a, b], capsys)
    lines = out.splitlines()
    head = next(i for i, ln in enumerate(lines) if ln.startswith("figures whose bytes differ: 3 of 4"))
    assert [ln.split() for ln in lines[head + 3:head + 6]] == [
        ["damaren2000/fig4.png", "60x40", "60x40", "6", "pixels", "(0.25", "%),", "max", "245/255"],
        ["damaren2000/fig5.png", "60x40", "80x40", "sizes", "differ"],
        ["damaren2000/only_b.png", "-", "60x40", "only", "in", "B"]]
    assert "same.png" not in out


def test_a_changed_figure_alone_is_a_difference(runs, tmp_path, capsys):
    a, _ = runs
    c = tmp_path / "C"
    shutil.copytree(a, c)
    _png(c / "figures" / "damaren2000" / "same.png", block=True)
    rc, out, _ = _run([a, c], capsys)
    assert rc == 1
    assert out.splitlines()[-1].startswith("DIFFERENT: 0 of ") and out.splitlines()[-1].endswith("changed: 1 figure")


def test_pixel_difference_counts_and_boxes_the_changed_pixels(tmp_path):
    pa, pb = _png(tmp_path / "a.png"), _png(tmp_path / "b.png", block=True)
    ia, ib = diff.decode_png(pa.read_bytes()), diff.decode_png(pb.read_bytes())
    d, stats = diff.pixel_difference(ia, ib)
    assert stats == {"pixels": 2400, "pixels_differ": 6, "max_abs": 245, "box": [20, 10, 22, 11]}
    assert d.shape == (40, 60) and d[BLOCK].min() == 245 and d.sum() == 6 * 245
    assert diff.pixel_difference(ia, ia)[1] == {"pixels": 2400, "pixels_differ": 0, "max_abs": 0, "box": None}
    assert diff.png_size(pa.read_bytes()) == [60, 40] and diff.png_size(b"not a png") is None


def test_page_shows_a_changed_png_beside_the_other_with_its_difference(runs, tmp_path, capsys):
    a, b = runs
    page = tmp_path / "d.html"
    rc, out, _ = _run([a, b, "--html", page], capsys)
    assert rc == 1 and out == _run([a, b], capsys)[1]
    html = page.read_text()
    heads = [html.index(f'<h2 id="{s}"') for s in ("verdicts", "status", "figures", "summary", "series")]
    assert heads == sorted(heads)
    figs = html[html.index('<h2 id="figures"'):html.index('<h2 id="summary"')]
    fig4 = figs[figs.index('id="figure-damaren2000/fig4.png"'):figs.index('id="figure-damaren2000/fig5.png"')]
    images = _figure_images(figs, "damaren2000/fig4.png")
    assert list(images) == ["A", "B", "pixels that differ"]
    png_a, png_b, view = images.values()
    assert png_a == (a / "figures" / "damaren2000" / "fig4.png").read_bytes()
    assert png_b == (b / "figures" / "damaren2000" / "fig4.png").read_bytes()
    v = _pixels(view)
    assert v.shape == (40, 60, 3)
    red = (v[..., 0] > 150) & (v[..., 1] < 120) & (v[..., 2] < 120)
    assert red[BLOCK].all() and red.sum() == 6  # exactly the pixels that differ, however little
    assert tuple(v[0, 0]) == (255, 255, 255) and tuple(v[6, 10]) == tuple(v[6, 11])  # B faded elsewhere
    assert (v[6, 10] > 180).all()
    assert ("6 of 2400 pixels differ (0.25 %), by at most 245 of 255 in a channel, within x 20–22, y 10–11 px"
            in fig4)
    fig5 = figs[figs.index('id="figure-damaren2000/fig5.png"'):]
    assert list(_figure_images(figs, "damaren2000/fig5.png")) == ["A", "B"]  # side by side, no difference view
    assert "sizes differ: A 60×40, B 80×40 px" in fig5
    assert re.search(r"<td>damaren2000/only_b.png</td><td>B</td>", figs)
    assert "same.png" not in figs
    counts = html[html.index('<ul class="headline">'):html.index("</ul>")]
    assert "3 of 4 figures differ" in counts


def test_figures_not_compared_say_why(runs, tmp_path, capsys):
    a, b = runs
    lone = tmp_path / "lone" / "results"
    shutil.copytree(b / "results", lone)
    _, out, _ = _run([a, lone.parent], capsys)
    assert "figures: not compared: no figures/ beside B (a run directory holds results/ and figures/)" in out
    _, out, _ = _run([a / "results", tmp_path / "A" / "results"], capsys)
    assert f"figures: not compared: A and B share {a / 'figures'}" in out


def test_an_unreadable_png_is_one_line_exit_2_and_listed_on_the_page(runs, tmp_path, capsys):
    a, b = runs
    (b / "figures" / "damaren2000" / "fig4.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 40)
    rc, out, err = _run([a, b], capsys)
    assert rc == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "fig4.png: not a readable PNG" in err
    page = tmp_path / "d.html"
    rc, out, err = _run([a, b, "--html", page], capsys)
    assert rc == 2 and "not a readable PNG" in err
    html = page.read_text()
    assert "Unreadable on side B" in html and "figures/damaren2000/fig4.png" in html
    assert 'id="figure-damaren2000/fig5.png"' in html  # the rest of the diff is there
