"""The figure rule (figures_common.save): a committed figure is rewritten only when what it
draws has changed beyond the declared precision, and always when it has."""
import os

import numpy as np
import pytest


def _draw(tmp_path, dy=0.0, label="a curve", gid=None, n=200, path=None, name="f"):
    from replicate.figures_common import pyplot, save

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.linspace(0, 1, n)
    ax.plot(x, np.sin(3 * x) + dy, label=label, gid=gid)
    ax.set_xlim(0, 1)
    ax.set_ylim(-1.5, 1.5)
    ax.legend()
    png, pdf = tmp_path / f"{name}.png", tmp_path / f"{name}.pdf"
    status = save(fig, png, pdf) if path is None else _save_with(path, fig, png, pdf)
    return status, png, pdf


def _save_with(path, fig, png, pdf):
    from replicate import figures_common as fc

    old = fc.PRECISION_FILE
    fc.PRECISION_FILE = path
    try:
        return fc.save(fig, png, pdf)
    finally:
        fc.PRECISION_FILE = old


def _bytes(*paths):
    return [p.read_bytes() for p in paths]


def _px_per_unit():  # 3 units of y over ~ 0.77 x 3 in x 150 dpi
    return 0.77 * 3 * 150 / 3.0


def test_first_drawing_writes_the_files_and_the_record(tmp_path):
    from replicate.figures_common import marks_path, read_marks

    status, png, pdf = _draw(tmp_path)
    assert status.startswith("written: no marks record")
    rec = read_marks(marks_path(png))
    assert rec["dpi"] == 150 and any(m["k"] == "line" and len(m["xy"]) == 200 for m in rec["marks"])
    assert any(m["k"] == "text" and m["p"][0] == "a curve" for m in rec["marks"])


def test_a_change_below_the_precision_keeps_the_bytes_and_renews_the_times(tmp_path):
    from replicate.figures_common import marks_path

    _, png, pdf = _draw(tmp_path)
    before = _bytes(png, pdf, marks_path(png))
    for p in (png, pdf, marks_path(png)):
        os.utime(p, (1e9, 1e9))
    status, _, _ = _draw(tmp_path, dy=1e-7)  # ~2e-5 px
    assert status.startswith("kept: largest move")
    assert _bytes(png, pdf, marks_path(png)) == before
    assert all(p.stat().st_mtime > 1.5e9 for p in (png, pdf, marks_path(png)))


def test_a_change_above_the_precision_rewrites_all_three(tmp_path):
    from replicate.figures_common import marks_path

    _, png, pdf = _draw(tmp_path)
    before = _bytes(png, pdf, marks_path(png))
    status, _, _ = _draw(tmp_path, dy=1.0 / _px_per_unit())  # ~1 px
    assert status.startswith("written: largest move"), status
    after = _bytes(png, pdf, marks_path(png))
    assert all(a != b for a, b in zip(before, after))
    # and the record is the new drawing's: the same change again is kept
    assert _draw(tmp_path, dy=1.0 / _px_per_unit())[0].startswith("kept")


def test_the_comparison_is_always_with_the_committed_record_so_small_changes_do_not_add_up(tmp_path):
    _draw(tmp_path)
    step = 0.3 / _px_per_unit()  # 0.3 px each
    assert _draw(tmp_path, dy=step)[0].startswith("kept")
    assert _draw(tmp_path, dy=2 * step)[0].startswith("written")  # 0.6 px from the record


def test_a_text_a_count_or_a_missing_file_rewrites(tmp_path):
    _, png, pdf = _draw(tmp_path)
    assert "changed" in _draw(tmp_path, label="another curve")[0]
    assert "points" in _draw(tmp_path, label="another curve", n=201)[0]
    pdf.unlink()
    assert _draw(tmp_path, label="another curve", n=201)[0] == "written: a file is missing"
    assert pdf.is_file()


def test_a_truncated_record_is_redrawn_not_an_error(tmp_path):
    from replicate.figures_common import marks_path

    _, png, _ = _draw(tmp_path)
    marks_path(png).write_bytes(marks_path(png).read_bytes()[:20])
    assert _draw(tmp_path)[0] == "written: no marks record"


def test_declared_precision_applies_to_its_gid_only(tmp_path):
    prec = tmp_path / "precision.yaml"
    prec.write_text("figures:\n  %s/f:\n    valley:\n      px: 5\n      reason: test\n" % tmp_path.name)
    _draw(tmp_path, gid="valley", path=prec)
    three = 3.0 / _px_per_unit()
    assert "'valley' marks" in _draw(tmp_path, dy=three, gid="valley", path=prec)[0]
    assert _draw(tmp_path, dy=three, gid="valley", path=prec)[0].startswith("kept")
    assert _draw(tmp_path, dy=9 * three, gid="valley", path=prec)[0].startswith("written")
    # the same move of a mark without the gid is held to 0.5 px
    _draw(tmp_path, name="g", path=prec)
    assert _draw(tmp_path, dy=three, name="g", path=prec)[0].startswith("written")


def test_a_declared_text_may_differ_in_its_numbers_only(tmp_path):
    from replicate.figures_common import compare_marks

    def rec(s):
        return {"version": 1, "matplotlib": "x", "dpi": 150, "size_px": [1, 1], "box_px": [],
                "marks": [{"k": "text", "p": [s, 8.0], "xy": [[0, 0]], "c": [[0, 0, 0, 1]], "g": "valley"}]}

    tol = {"valley": {"px": 0.5, "colour": 0.002, "text_rtol": 0.004, "path": False}}
    assert compare_marks(rec("ours: 76.6"), rec("ours: 76.5"), tol)[0]
    assert not compare_marks(rec("ours: 76.6"), rec("ours: 77.6"), tol)[0]
    assert not compare_marks(rec("ours: 76.6"), rec("theirs: 76.6"), tol)[0]
    assert not compare_marks(rec("ours: 76.6"), rec("ours: 76.5"), {})[0]


def test_a_declared_path_compares_its_start_and_the_height_of_its_end(tmp_path):
    from replicate.figures_common import compare_marks

    def rec(xy):
        return {"version": 1, "matplotlib": "x", "dpi": 150, "size_px": [1, 1], "box_px": [],
                "marks": [{"k": "line", "p": ["-"], "xy": xy, "c": [[0, 0, 0, 1]], "g": "valley"}]}

    tol = {"valley": {"px": 1.0, "colour": 0.002, "text_rtol": 0.0, "path": True}}
    a = [[0, 100], [10, 50], [20, 40]]
    assert compare_marks(rec(a), rec([[0, 100], [5, 70], [12, 60], [30, 40.5]]), tol)[0]
    assert not compare_marks(rec(a), rec([[0, 100], [30, 45]]), tol)[0]
    assert not compare_marks(rec(a), rec([[0, 100], [30, 45]]), {})[0]


@pytest.mark.parametrize("text, msg", [
    ("figures:\n  p/f:\n    valley:\n      px: -1\n      reason: r\n", "px: must be a number >= 0"),
    ("figures:\n  p/f:\n    valley:\n      px: 1\n", "reason: a declared precision needs its reason"),
    ("figures:\n  p/f:\n    valley:\n      px: 1\n      reason: r\n      wobble: 2\n", "expected px, colour"),
    ("figures:\n  p/f:\n    valley:\n      px: 1\n      reason: r\n      path: yes please\n", "path: must be true"),
    ("rules: []\n", "expected a mapping with 'figures'"),
])
def test_a_malformed_precision_file_is_one_line_naming_the_entry(tmp_path, text, msg):
    from replicate.figures_common import load_precision
    from replicate.params import ParameterError

    p = tmp_path / "precision.yaml"
    p.write_text(text)
    with pytest.raises(ParameterError) as e:
        load_precision("p/f", p)
    assert msg in str(e.value) and "\n" not in str(e.value)


def test_the_repositorys_precision_file_names_real_figures_that_set_the_gid():
    """Every declared figure exists, its module sets the gid it declares, every entry's
    declared precision covers what it measured, and a figure that sets the gid is declared."""
    from pathlib import Path

    from replicate import registry
    from replicate.figures_common import PRECISION_FILE, load_precision
    from replicate.params import load_yaml

    doc = load_yaml(PRECISION_FILE)
    figs = {f"{p}/{f.name}": f for p, f in registry.figures(("damaren2000", "forbes2011", "forbes2012",
                                                             "robustness", "synthesis"))}
    src = Path(__file__).resolve().parents[1] / "src" / "replicate"
    for key, ent in doc["figures"].items():
        assert key in figs, key
        paper = key.split("/")[0]
        code = (src / paper / "figures" / f"{figs[key].module}.py").read_text()
        for gid, tol in load_precision(key).items():
            assert gid.upper() in code, (key, gid)  # the module sets the gid it declares
            for env, m in ent[gid]["measured"].items():
                m = m if isinstance(m, dict) else {"px": m}
                assert all(v <= tol[k] for k, v in m.items()), (key, env)
    for key, f in figs.items():
        paper = key.split("/")[0]
        code = (src / paper / "figures" / f"{f.module}.py").read_text()
        if "VALLEY" in code:
            assert key in doc["figures"], f"{key} sets gid valley but declares no precision"
