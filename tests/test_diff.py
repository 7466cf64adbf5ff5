"""Tests of replicate.diff: MCAP vs MCAP, tree vs tree, summary vs summary, report vs report."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from replicate import cli, diff
from replicate.runtime.result import Series
from replicate.io.mcaplog import write_series
from replicate.io.tables import write_json

ROOT = Path(__file__).resolve().parents[1]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "src"))


def _series(name="run", n=101, *, bump=None, nan_at=None, length=None, extra_channel=False, vector=True):
    t = np.linspace(0.0, 1.0, n if length is None else length)
    x = np.sin(2 * np.pi * t)
    if bump is not None:
        i, dx = bump
        x = x.copy()
        x[i] += dx
    if nan_at is not None:
        x = x.copy()
        x[nan_at] = np.nan
    ch = {"/state": {"x": x, "v": np.cos(2 * np.pi * t)}}
    if vector:
        ch["/state"]["q"] = np.column_stack([t, 2 * t])
    if extra_channel:
        ch["/control"] = {"u": -x}
    return Series(name, t, ch, units={"x": "rad", "v": "rad/s", "q": "rad", "u": "N m"}, solver={"method": "exact"})


def _write(path, series, meta=None):
    write_series(path, series, meta or {"provenance": {"git_commit": "x"}})
    return path


def _run(argv, capsys):
    rc = cli.main(["diff", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


def _rows(doc, field):
    return [r for r in doc["fields"] if r["field"] == field]


# ------------------------------------------------------------------ MCAP vs MCAP
def test_identical_logs_exit_0(tmp_path, capsys):
    a = _write(tmp_path / "a.mcap", _series())
    b = _write(tmp_path / "b.mcap", _series(), meta={"provenance": {"git_commit": "other"}})  # metadata ignored
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0
    assert "equal: 0 of" in out
    doc = diff.diff_paths(a, b)
    assert doc["mode"] == "mcap" and doc["equal"]
    assert {r["field"] for r in doc["fields"]} == {"log_time", "x", "v", "q"}


def test_change_is_located_in_time(tmp_path, capsys):
    a = _write(tmp_path / "a.mcap", _series())
    b = _write(tmp_path / "b.mcap", _series(bump=(37, 1e-6)))
    rc, out, _ = _run([a, b], capsys)
    assert rc == 1
    assert "DIFFERENT" in out and "t=0.37 s (#37)" in out
    doc = diff.diff_paths(a, b)
    (x,) = _rows(doc, "x")
    assert not x["equal"] and x["first_index"] == 37 and x["n_diverged"] == 1
    np.testing.assert_allclose(x["first_time_s"], 0.37, rtol=0, atol=1e-12)
    np.testing.assert_allclose(x["max_abs"], 1e-6, rtol=1e-6, atol=0)
    ref = abs(np.sin(2 * np.pi * 0.37)) + 1e-6
    np.testing.assert_allclose(x["max_rel"], 1e-6 / ref, rtol=1e-5, atol=0)
    assert all(r["equal"] for r in doc["fields"] if r["field"] != "x")


def test_tolerances_and_symmetry(tmp_path, capsys):
    a = _write(tmp_path / "a.mcap", _series())
    b = _write(tmp_path / "b.mcap", _series(bump=(37, 1e-6)))
    assert _run([a, b, "--atol", "2e-6"], capsys)[0] == 0
    assert _run([a, b, "--rtol", "1e-5"], capsys)[0] == 0
    assert _run([a, b, "--atol", "5e-7"], capsys)[0] == 1
    ab, ba = diff.diff_paths(a, b), diff.diff_paths(b, a)
    assert [(r["field"], r["max_abs"], r["first_index"]) for r in ab["fields"]] == \
        [(r["field"], r["max_abs"], r["first_index"]) for r in ba["fields"]]


def test_default_tolerance_flags_tiny_real_change(tmp_path):
    a = _write(tmp_path / "a.mcap", _series())
    b = _write(tmp_path / "b.mcap", _series(bump=(10, 1e-8)))
    assert not diff.diff_paths(a, b)["equal"]  # rtol 1e-9 / atol 1e-12 defaults flag it


def test_nan_handling(tmp_path):
    a = _write(tmp_path / "a.mcap", _series(nan_at=5))
    b = _write(tmp_path / "b.mcap", _series(nan_at=5))
    c = _write(tmp_path / "c.mcap", _series())
    assert diff.diff_paths(a, b)["equal"]  # null on both sides agrees
    (x,) = _rows(diff.diff_paths(a, c), "x")
    assert not x["equal"] and x["first_index"] == 5 and x["max_abs"] == float("inf")


def test_vector_field_length_and_channel_mismatch(tmp_path):
    a = _write(tmp_path / "a.mcap", _series())
    s = _series()
    q = np.array(s.channels["/state"]["q"])
    q[60, 1] += 0.5
    b = _write(tmp_path / "b.mcap", Series("run", s.t, {"/state": dict(s.channels["/state"], q=q)}, units=s.units))
    (rq,) = _rows(diff.diff_paths(a, b), "q")
    assert rq["first_index"] == 60 and rq["n_diverged"] == 1
    np.testing.assert_allclose(rq["max_abs"], 0.5, rtol=1e-12, atol=0)

    short = _write(tmp_path / "short.mcap", _series(length=80))
    doc = diff.diff_paths(a, short)
    assert not doc["equal"]
    (lt,) = _rows(doc, "log_time")
    assert lt["n_a"] == 101 and lt["n_b"] == 80 and "samples" in lt["note"]

    more = _write(tmp_path / "more.mcap", _series(extra_channel=True))
    doc = diff.diff_paths(a, more)
    (u,) = [r for r in doc["fields"] if r["channel"] == "/control"]
    assert u["note"] == "only in B" and not doc["equal"]


def test_foreign_mcap_with_json_messages(tmp_path):
    """Any MCAP with JSON messages, here written with the mcap library directly (no schema)."""
    from mcap.writer import Writer

    def write(path, scale):
        with open(path, "wb") as fh:
            w = Writer(fh)
            w.start(profile="", library="someone-else")
            cid = w.register_channel(topic="/imu", message_encoding="json", schema_id=0)
            for i in range(20):
                w.add_message(cid, log_time=i * 10_000_000, publish_time=0,
                              data=json.dumps({"ax": scale * i, "label": "ok"}).encode())
            w.finish()
        return path

    a, b = write(tmp_path / "a.mcap", 1.0), write(tmp_path / "b.mcap", 1.0)
    c = write(tmp_path / "c.mcap", 1.001)
    assert diff.diff_paths(a, b)["equal"]
    doc = diff.diff_paths(a, c)
    (ax,) = _rows(doc, "ax")
    assert ax["first_index"] == 1
    np.testing.assert_allclose(ax["first_time_s"], 0.01, rtol=0, atol=1e-12)
    (label,) = _rows(doc, "label")
    assert label["equal"]


def test_json_output(tmp_path, capsys):
    a = _write(tmp_path / "a.mcap", _series(nan_at=3))
    b = _write(tmp_path / "b.mcap", _series())
    rc, out, _ = _run([a, b, "--json"], capsys)
    assert rc == 1
    doc = json.loads(out)
    assert doc["mode"] == "mcap" and doc["equal"] is False and doc["rtol"] == 1e-9 and doc["atol"] == 1e-12
    (x,) = _rows(doc, "x")
    assert x["max_abs"] == "inf" and x["first_index"] == 3


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("case", ["missing", "truncated", "garbage", "notjson_mcap", "mixed", "empty_dirs"])
def test_bad_input_exit_2_one_line(tmp_path, capsys, case):
    good = _write(tmp_path / "good.mcap", _series())
    if case == "missing":
        args = [good, tmp_path / "nope.mcap"]
    elif case == "truncated":
        data = good.read_bytes()
        (tmp_path / "trunc.mcap").write_bytes(data[: len(data) // 2])
        args = [good, tmp_path / "trunc.mcap"]
    elif case == "garbage":
        (tmp_path / "g.mcap").write_bytes(b"not an mcap at all")
        args = [good, tmp_path / "g.mcap"]
    elif case == "notjson_mcap":
        from mcap.writer import Writer

        with open(tmp_path / "cdr.mcap", "wb") as fh:
            w = Writer(fh)
            w.start()
            cid = w.register_channel(topic="/x", message_encoding="cdr", schema_id=0)
            w.add_message(cid, log_time=0, publish_time=0, data=b"\x00\x01")
            w.finish()
        args = [good, tmp_path / "cdr.mcap"]
    elif case == "mixed":
        args = [good, tmp_path]
    else:
        (tmp_path / "e1").mkdir()
        (tmp_path / "e2").mkdir()
        args = [tmp_path / "e1", tmp_path / "e2"]
    rc, out, err = _run(args, capsys)
    assert rc == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("replicate: error: ")


def test_truncated_file_no_traceback_subprocess(tmp_path):
    good = _write(tmp_path / "good.mcap", _series())
    (tmp_path / "t.mcap").write_bytes(good.read_bytes()[:-40])
    p = subprocess.run([sys.executable, "-m", "replicate", "diff", str(good), str(tmp_path / "t.mcap")],
                       capture_output=True, text=True, env=ENV, timeout=60)
    assert p.returncode == 2
    assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1


# ------------------------------------------------------------------ summaries, trees
def _summary(path, values, status="ok", prov=None):
    write_json(path, {"paper": "p", "result": "r", "status": status, "message": "", "values": values,
                      "units": {k: "" for k in values}, "provenance": prov or {"compute_seconds": 1.0}})
    return path


def test_summary_values_compared_not_provenance(tmp_path):
    v = {"a": 1.0, "m": [[1.0, 2.0], [3.0, None]], "flag": True, "name": "x"}
    a = _summary(tmp_path / "a.json", v, prov={"compute_seconds": 1.0, "git_commit": "1"})
    b = _summary(tmp_path / "b.json", v, prov={"compute_seconds": 9.0, "git_commit": "2"})
    assert diff.diff_paths(a, b)["equal"]
    c = _summary(tmp_path / "c.json", dict(v, m=[[1.0, 2.5], [3.0, None]], flag=False))
    doc = diff.diff_paths(a, c)
    bad = {r["field"] for r in doc["fields"] if not r["equal"]}
    assert bad == {"m", "flag"}
    (m,) = _rows(doc, "m")
    np.testing.assert_allclose(m["max_abs"], 0.5, rtol=1e-12, atol=0)
    assert "m[0][1]" in m["note"]
    d = _summary(tmp_path / "d.json", v, status="failed")
    (st,) = _rows(diff.diff_paths(a, d), "status")
    assert not st["equal"]


def test_tree_mode_ignores_figures_reports_logs(tmp_path, capsys):
    for side, bump in (("A", None), ("B", None)):
        r = tmp_path / side / "paper" / "res"
        r.mkdir(parents=True)
        _write(r / "run.mcap", _series() if bump is None else _series(bump=bump))
        _summary(r / "summary.json", {"k": 1.0})
        (tmp_path / side / "report.json").write_text(json.dumps({"rows": [], "side": side}))
        (tmp_path / side / "logs").mkdir()
        (tmp_path / side / "logs" / "x.mcap").write_bytes(side.encode())  # ignored (not even read)
        write_json(r / "check.json", {"side": side}, schema=None)  # not a check file: the diff must skip it
    rc, out, _ = _run([tmp_path / "A", tmp_path / "B", "--fields"], capsys)
    assert rc == 0, out
    assert "paper/res/run.mcap" in out and "paper/res/summary.json" in out
    assert not any(ln.lstrip().startswith(("report.json", "logs", "paper/res/check.json")) for ln in out.splitlines())
    assert {r["file"] for r in diff.diff_paths(tmp_path / "A", tmp_path / "B")["fields"]} == {
        "paper/res/run.mcap", "paper/res/summary.json"}  # the report's rows are compared as rows, not fields

    _write(tmp_path / "B" / "paper" / "res" / "run.mcap", _series(bump=(90, 0.1)))
    _write(tmp_path / "B" / "paper" / "res" / "extra.mcap", _series())
    doc = diff.diff_paths(tmp_path / "A", tmp_path / "B")
    assert not doc["equal"]
    (x,) = [r for r in doc["fields"] if r["file"] == "paper/res/run.mcap" and r["field"] == "x"]
    assert x["first_index"] == 90
    (extra,) = [r for r in doc["fields"] if r["file"] == "paper/res/extra.mcap"]
    assert extra["note"] == "only in B"


# ------------------------------------------------------------------ reports
def _report(path, rows):
    write_json(path, {"rows": rows, "provenance": {"date": str(path)}})
    return path


def _rrow(i, status="reproduced", value=1.0):
    return {"paper": "p", "id": f"e{i}", "result": "r", "quantity": f"q{i}", "status": status,
            "reproduced": value}


def test_report_mode(tmp_path, capsys):
    a = _report(tmp_path / "a.json", [_rrow(1), _rrow(2, value=[1.0, 2.0]), _rrow(3)])
    b = _report(tmp_path / "b.json", [_rrow(1), _rrow(2, value=[1.0, 2.0]), _rrow(3)])
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0 and "report mode" in out
    c = _report(tmp_path / "c.json", [_rrow(1, status="failed", value=1.5), _rrow(2, value=[1.0, 2.0 + 1e-6]),
                                      _rrow(4, status="missing", value=None)])
    rc, out, _ = _run([a, c, "--json"], capsys)
    assert rc == 1
    rows = {r["key"]: r for r in json.loads(out)["rows"]}
    assert rows["p/e1"]["changed"] and "status reproduced -> failed" in rows["p/e1"]["note"]
    np.testing.assert_allclose(rows["p/e1"]["max_abs"], 0.5, rtol=1e-12, atol=0)
    assert rows["p/e2"]["changed"] and rows["p/e2"]["status_a"] == rows["p/e2"]["status_b"]
    assert rows["p/e3"]["note"] == "only in A" and rows["p/e4"]["note"] == "only in B"
    assert rows["p/e2"]["beyond_row_tolerance"] is None  # the rows carry no tolerance
    assert _run([a, c, "--atol", "1"], capsys)[0] == 1  # status changes are never within tolerance
    d = _report(tmp_path / "d.json", [_rrow(1), _rrow(2, value=[1.0, 2.0 + 1e-6]), _rrow(3)])
    assert _run([a, d, "--atol", "1e-5"], capsys)[0] == 0


def test_report_mode_bad_report(tmp_path, capsys):
    a = _report(tmp_path / "a.json", [_rrow(1)])
    (tmp_path / "bad.json").write_text('{"rows": [1, 2]}')
    (tmp_path / "broken.json").write_text('{"rows": [')
    assert _run([a, tmp_path / "bad.json"], capsys)[0] == 2
    assert _run([a, tmp_path / "broken.json"], capsys)[0] == 2


# ------------------------------------------------------------------ real outputs
@pytest.fixture(scope="module")
def damaren_model_runs(tmp_path_factory):
    """Two independent runs of ``python -m replicate compute damaren2000 model``."""
    base = tmp_path_factory.mktemp("damaren_model")
    for side in ("A", "B"):
        out = base / side / "damaren2000" / "model"
        subprocess.run([sys.executable, "-m", "replicate", "compute", "damaren2000", "model", "--out", str(out)],
                       check=True, capture_output=True, env=ENV, timeout=120)
    return base


def test_real_runs_identical(damaren_model_runs, capsys):
    a, b = damaren_model_runs / "A", damaren_model_runs / "B"
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0, out
    doc = diff.diff_paths(a, b)
    assert doc["mode"] == "tree" and doc["n_compared"] > 3
    files = {r["file"] for r in doc["fields"]}
    assert "damaren2000/model/summary.json" in files
    assert any(f.endswith(".mcap") for f in files)
    mcaps = sorted((a / "damaren2000" / "model").glob("*.mcap"))
    assert _run([mcaps[0], b / "damaren2000" / "model" / mcaps[0].name], capsys)[0] == 0


def test_real_run_perturbed(damaren_model_runs, tmp_path, capsys):
    from replicate.io.mcaplog import read_log

    a = damaren_model_runs / "A"
    b = tmp_path / "B"
    shutil.copytree(a, b)
    model = b / "damaren2000" / "model"
    summary = json.loads((model / "summary.json").read_text())
    summary["values"]["mu_star"] *= 1 + 1e-6
    (model / "summary.json").write_text(json.dumps(summary))
    mcap = sorted(model.glob("*.mcap"))[0]
    log = read_log(mcap)
    topic = sorted(log.channels)[0]
    fields = {k: np.array(v) for k, v in log.channels[topic].items() if k != "log_time"}
    name = sorted(fields)[0]
    k = len(log.channels[topic]["log_time"]) // 2
    fields[name][k] += 1e-3
    t = log.channels[topic]["log_time"] * 1e-9
    others = {tp: {f: v for f, v in ch.items() if f != "log_time"} for tp, ch in log.channels.items() if tp != topic}
    units = dict.fromkeys((f for ch in log.channels.values() for f in ch), "1")  # the diff reads no units
    write_series(mcap, Series(mcap.stem, t, dict(others, **{topic: fields}), units=units), {})
    rc, out, _ = _run([a, b], capsys)
    assert rc == 1
    doc = diff.diff_paths(a, b)
    bad = {(r["file"].split("/")[-1], r["field"]) for r in doc["fields"] if not r["equal"]}
    assert bad == {("summary.json", "mu_star"), (mcap.name, name)}
    (r,) = [r for r in doc["fields"] if r["field"] == name and r["file"].endswith(".mcap") and r["channel"] == topic]
    assert r["first_index"] == k
    np.testing.assert_allclose(r["first_time_s"], t[k], rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["max_abs"], 1e-3, rtol=1e-6, atol=1e-12)


def test_fields_summarized_and_all_listed_with_fields(tmp_path, capsys):
    v = {f"k{i:02d}": float(i) for i in range(60)}
    a = _summary(tmp_path / "a.json", v)
    b = _summary(tmp_path / "b.json", dict(v, k07=7.5))
    rc, out, _ = _run([a, b], capsys)
    assert rc == 1
    lines = out.splitlines()
    assert [ln.split()[2] for ln in lines if ln.rstrip().endswith("DIFF")] == ["k07"]
    assert lines[0] == "fields that differ: 1 of 61 (--fields lists all 61)"  # 60 values + status
    assert not any(f"k{i:02d}" in out for i in range(60) if i != 7)
    rc, all_out, _ = _run([a, b, "--fields"], capsys)
    assert rc == 1
    listed = [ln.split()[2] for ln in all_out.splitlines() if ln.rstrip().endswith(("ok", "DIFF"))]
    assert listed == ["status", *sorted(v)]  # every field, the equal ones too
    assert all_out.splitlines()[-1] == lines[-1]
    rc, out, _ = _run([a, a], capsys)
    assert rc == 0 and "k07" not in out and "equal: 0 of 61" in out


def test_fields_summary_fits_a_screen(tmp_path, capsys):
    """Many results with many changed fields: a count per result (at most MAX_FIELD_GROUPS)
    and the MAX_FIELD_ROWS largest changes, the largest first."""
    for side, scale in (("A", 1.0), ("B", 1.5)):
        for i in range(20):
            _summary(tmp_path / side / "p" / f"r{i:02d}" / "summary.json",
                     {f"k{j:02d}": (float(j) + 1) * (scale ** (i + 1) if j % 2 else 1.0) for j in range(30)})
    rc, out, _ = _run([tmp_path / "A", tmp_path / "B"], capsys)
    assert rc == 1
    lines = out.splitlines()
    assert len(lines) <= 45
    assert "fields that differ: 300 of 620 (--fields lists all 620)" in lines
    groups = [ln.split() for ln in lines if ln.startswith("  p/r") and len(ln.split()) == 3]
    assert len(groups) == diff.MAX_FIELD_GROUPS and all(g[1:] == ["15", "31"] for g in groups)
    assert "  (and 8 more results with fields that differ)" in lines
    assert "  the largest changes (10 of 300):" in lines
    top = [ln.split() for ln in lines if ln.rstrip().endswith("DIFF")]
    assert len(top) == diff.MAX_FIELD_ROWS and {t[0] for t in top} == {"p/r19/summary.json"}  # scaled most
    rc, out, _ = _run([tmp_path / "A", tmp_path / "B", "--fields"], capsys)
    assert sum(ln.rstrip().endswith(("ok", "DIFF")) for ln in out.splitlines()) == 620


def test_report_mode_row_tolerance(tmp_path):
    def row(v):
        return dict(_rrow(1, value=v), published=1.0, tolerance={"abs": 0.01, "rel": 0.0})

    a = _report(tmp_path / "a.json", [row(1.0)])
    small = diff.diff_paths(a, _report(tmp_path / "b.json", [row(1.005)]))
    big = diff.diff_paths(a, _report(tmp_path / "c.json", [row(1.02)]))
    assert not small["equal"] and small["rows"][0]["beyond_row_tolerance"] is False
    assert not big["equal"] and big["rows"][0]["beyond_row_tolerance"] is True
    assert "less than the row's published tolerance" in small["rows"][0]["note"]


# ------------------------------------------------------------------ numerics note
def _numerics(arch="Haswell", *, env=None, found=("X86_V3", "X86_V4")):
    return {"libraries": [{"user_api": "blas", "internal_api": "openblas", "prefix": "libscipy_openblas",
                           "version": "0.3.31", "architecture": arch, "threading_layer": "pthreads", "num_threads": 1}],
            "numpy_simd": {"baseline": ["X86_V2"], "found": list(found), "not_found": []},
            "env": {"OPENBLAS_NUM_THREADS": "1"} if env is None else env, "threadpoolctl": "3.8.0"}


NOTE = ("note: numerics differ: A OpenBLAS 0.3.31 Haswell (1 thread), B OpenBLAS 0.3.31 SkylakeX (1 thread); "
        "values may differ at round-off")


def test_numerics_note_in_summary_mode_exit_code_unchanged(tmp_path, capsys):
    v = {"a": 1.0}
    a = _summary(tmp_path / "a.json", v, prov={"numerics": _numerics("Haswell")})
    b = _summary(tmp_path / "b.json", v, prov={"numerics": _numerics("SkylakeX")})
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0
    assert out.splitlines()[-2] == NOTE and out.splitlines()[-1].startswith("equal: ")  # just above the verdict
    c = _summary(tmp_path / "c.json", {"a": 2.0}, prov={"numerics": _numerics("SkylakeX")})
    rc, out, _ = _run([a, c], capsys)
    assert rc == 1 and NOTE in out.splitlines()
    rc, out, _ = _run([a, b, "--json"], capsys)
    assert rc == 0 and json.loads(out)["numerics_note"] == NOTE
    # equal numerics, or none recorded on either side: no note
    other_tpc = dict(_numerics("Haswell"), threadpoolctl="3.7.0")  # threadpoolctl's version is no numerics
    same = _summary(tmp_path / "same.json", v, prov={"numerics": other_tpc})
    old_a, old_b = _summary(tmp_path / "old_a.json", v), _summary(tmp_path / "old_b.json", v)
    for x, y in ((a, same), (old_a, old_b)):
        rc, out, _ = _run([x, y], capsys)
        assert rc == 0 and "note:" not in out
        assert diff.diff_paths(x, y)["numerics_note"] is None


def test_numerics_note_names_what_differs(tmp_path):
    def note(na, nb):
        a = _summary(tmp_path / "a.json", {"a": 1.0}, prov={"numerics": na} if na else None)
        b = _summary(tmp_path / "b.json", {"a": 1.0}, prov={"numerics": nb} if nb else None)
        return diff.diff_paths(a, b)["numerics_note"]

    assert note(_numerics(env={"OPENBLAS_CORETYPE": "Haswell"}), _numerics(env={})) == (
        "note: numerics differ: A OpenBLAS 0.3.31 Haswell (1 thread) / OPENBLAS_CORETYPE=Haswell, "
        "B OpenBLAS 0.3.31 Haswell (1 thread) / OPENBLAS_CORETYPE unset; values may differ at round-off")
    assert note(_numerics(), _numerics(found=("X86_V3",))) == (
        "note: numerics differ: A OpenBLAS 0.3.31 Haswell (1 thread) / SIMD X86_V3+X86_V4, "
        "B OpenBLAS 0.3.31 Haswell (1 thread) / SIMD X86_V3; values may differ at round-off")
    assert note(None, _numerics()) == ("note: numerics differ: A not recorded, B OpenBLAS 0.3.31 Haswell (1 thread); "
                                       "values may differ at round-off")


def test_numerics_note_in_tree_mode(tmp_path, capsys):
    for side, arch in (("A", "Haswell"), ("B", "SkylakeX")):
        _summary(tmp_path / side / "p" / "r" / "summary.json", {"a": 1.0}, prov={"numerics": _numerics(arch)})
        _summary(tmp_path / side / "p" / "s" / "summary.json", {"a": 1.0}, prov={"numerics": _numerics()})
        _write(tmp_path / side / "p" / "r" / "run.mcap", _series())
    rc, out, _ = _run([tmp_path / "A", tmp_path / "B"], capsys)
    assert rc == 0
    assert NOTE.replace("differ:", "differ in 1 of 2 files:") in out.splitlines()
    _summary(tmp_path / "B" / "p" / "r" / "summary.json", {"a": 1.0}, prov={"numerics": _numerics()})
    rc, out, _ = _run([tmp_path / "A", tmp_path / "B"], capsys)
    assert rc == 0 and "note:" not in out


def test_numerics_note_in_mcap_mode_from_the_provenance_metadata(tmp_path, capsys):
    a = _write(tmp_path / "a.mcap", _series(), meta={"provenance": {"git_commit": "x", "numerics": _numerics()}})
    b = _write(tmp_path / "b.mcap", _series(), meta={"provenance": {"git_commit": "x",
                                                                    "numerics": _numerics("SkylakeX")}})
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0 and NOTE in out.splitlines()
    c = _write(tmp_path / "c.mcap", _series(bump=(3, 0.1)), meta={"provenance": {"numerics": _numerics()}})
    rc, out, _ = _run([a, c], capsys)
    assert rc == 1 and "note:" not in out


def test_numerics_note_in_the_html_provenance_section(tmp_path, capsys):
    a = _summary(tmp_path / "a.json", {"a": 1.0}, prov={"numerics": _numerics()})
    b = _summary(tmp_path / "b.json", {"a": 2.0}, prov={"numerics": _numerics("SkylakeX")})
    page = tmp_path / "d.html"
    rc, out, _ = _run([a, b, "--html", page], capsys)
    assert rc == 1 and NOTE in out.splitlines()
    prov = page.read_text().split('<h2 id="provenance"', 1)[1]
    assert NOTE in prov
    assert "A: OpenBLAS 0.3.31 Haswell (1 thread)<br>B: OpenBLAS 0.3.31 SkylakeX (1 thread)" in prov


def test_real_runs_same_numerics_no_note(damaren_model_runs, capsys):
    """Two runs on this machine record the same numerics: no note, in tree and MCAP mode."""
    a, b = damaren_model_runs / "A", damaren_model_runs / "B"
    s = json.loads((a / "damaren2000" / "model" / "summary.json").read_text())
    assert s["provenance"]["numerics"]["libraries"]
    rc, out, _ = _run([a, b], capsys)
    assert rc == 0 and "note:" not in out
    (mcap,) = (a / "damaren2000" / "model").glob("*.mcap")
    rc, out, _ = _run([mcap, b / "damaren2000" / "model" / mcap.name], capsys)
    assert rc == 0 and "note:" not in out


@pytest.mark.parametrize("before, after", [("reproduced", "unresolved"), ("unresolved", "deviation")])
def test_report_mode_shows_a_change_to_and_from_unresolved(tmp_path, capsys, before, after):
    """The same reproduced value, a different status (a resolution that no longer decides, or
    one that now does): a change, never within a tolerance."""
    a = _report(tmp_path / "a.json", [_rrow(1, status=before, value=True)])
    b = _report(tmp_path / "b.json", [_rrow(1, status=after, value=True)])
    rc, out, _ = _run([a, b, "--json", "--atol", "1"], capsys)
    assert rc == 1
    (row,) = json.loads(out)["rows"]
    assert row["changed"] and (row["status_a"], row["status_b"]) == (before, after)
    assert f"status {before} -> {after}" in row["note"]
