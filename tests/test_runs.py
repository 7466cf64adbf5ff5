"""Named runs (issue 32, item 1): ``snakemake --config run=NAME`` builds into ``runs/NAME/``,
the workspace's ``results/`` and ``figures/`` stay as they are, ``python -m replicate runs``
lists the runs, and ``compute`` / ``figure`` / ``check`` write into ``runs/scratch/`` by hand.

The fast tests hold the path mechanism (one prefix for every rule's outputs), the name rules,
run.json and the listing; the slow one runs the README's steps on a git copy of the tree.
"""
from __future__ import annotations

import datetime as dt
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from replicate import dag, registry, runs
from replicate.errors import InputError
from replicate.params import ParameterError
from replicate.project import run_name_problem, run_prefix, run_root

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "reliability"))
from reliability_support import copy_tree, env, run_snakemake, tree_hashes  # noqa: E402


# ------------------------------------------------------------------ names and the prefix
@pytest.mark.parametrize("name", ["t1", "seed-7", "A_b-9", "7x"])
def test_good_run_names(name):
    assert run_name_problem(name) is None
    assert run_prefix(name) == f"runs/{name}/"
    assert run_root(name, "/p") == Path("/p/runs") / name


@pytest.mark.parametrize("name, words", [
    ("scratch", "reserved"), ("results", "reserved"), ("a/b", "bad run name"), ("../x", "bad run name"),
    ("-x", "bad run name"), ("", "bad run name"), ("a.b", "bad run name"), (7, "must be text"), (True, "must be text"),
])
def test_bad_run_names(name, words):
    assert words in run_name_problem(name)


def test_into_names_the_workspace_scratch_or_a_run():
    assert run_root(None, "/p") == run_root("results", "/p") == Path("/p")
    assert run_root("scratch", "/p") == Path("/p/runs/scratch")  # --into's default
    with pytest.raises(InputError, match="--into: bad run name"):
        run_root("../x", "/p")
    assert run_prefix(None) == ""


def test_every_output_of_a_named_run_is_under_its_prefix():
    """One prefix for every result and figure path the rules name; data/ and src/ are shared."""
    out = run_prefix("t1")
    entries = registry.entries(registry.papers())
    for e in entries:
        assert dag.result_dir(e, out) == "runs/t1/" + dag.result_dir(e)
        assert dag.result_outputs(e, out) == ["runs/t1/" + f for f in dag.result_outputs(e)]
        for f in dag.result_data(e, out):
            assert f.startswith(("data/", "runs/t1/results/")), f
        assert dag.check_inputs(e, entries, ROOT, out) == ["runs/t1/" + f for f in dag.check_inputs(e, entries, ROOT)]
    for paper, fig in registry.figures(registry.papers()):
        assert dag.figure_outputs(paper, fig, out) == ["runs/t1/" + f for f in dag.figure_outputs(paper, fig)]
        named = dag.figure_inputs(paper, fig, entries, ROOT, out)
        assert [f for f in named if not f.startswith(("src/", "workflow/"))] == [
            "runs/t1/" + f for f in dag.figure_inputs(paper, fig, entries, ROOT) if not f.startswith(("src/", "workflow/"))]


def test_synthesis_reads_the_runs_forbes2011_results():
    e = registry.entry("synthesis", "forbes2011_spr_h2")
    files = dag.result_data(e, "runs/t1/")
    assert "runs/t1/results/forbes2011/full_order/systems.json" in files
    assert "data/forbes2011/parameters.yaml" in files


def test_robustness_shards_and_designs_under_the_prefix(tmp_path):
    from replicate.robustness import workflow as rw

    cfg = {"papers": ["damaren2000", "forbes2012", "robustness"],
           "options": {"robustness/montecarlo": {"n_shards": 2,
                                                 "controllers": ["damaren2000_pd", "forbes2012_h2"]}}}
    assert rw.shard_files(cfg, out="runs/t1/") == [f"runs/t1/results/robustness/montecarlo/shards/{k}_of_2.json"
                                                   for k in range(2)]
    files = rw.result_files(cfg, results_dir=tmp_path, out="runs/t1/")
    assert files and all(f.startswith("runs/t1/results/") for f in files)


def test_config_accepts_a_run_and_refuses_a_bad_one():
    from replicate.config import validate_config

    validate_config({"papers": ["damaren2000"], "run": "t1"}, "cfg")
    validate_config({"papers": ["damaren2000"], "run": None}, "cfg")
    for bad, words in (("scratch", "reserved"), ("x/y", "bad run name"), (12, "must be text")):
        with pytest.raises(ParameterError, match=f"^--config: key 'run': .*{words}"):
            validate_config({"run": bad}, "--config", partial=True)


def test_the_schema_pattern_is_the_name_rule():
    from replicate.params import load_yaml
    from replicate.project import RUN_NAME

    schema = load_yaml(ROOT / "workflow" / "schemas" / "config.schema.yaml")
    assert schema["properties"]["run"]["pattern"] == f"^{RUN_NAME}$"
    run_schema = json.loads((ROOT / "workflow" / "schemas" / "run.schema.json").read_text())
    assert run_schema["properties"]["name"]["pattern"] == f"^{RUN_NAME}$"


# ------------------------------------------------------------------ run.json and the listing
def test_config_differs_keeps_only_the_differing_leaves():
    default = {"papers": ["a", "b"], "exclude": [], "options": {"a/x": {"periods": 5, "k": 1}, "b/y": {"s": 2}}}
    cfg = {"papers": ["a"], "exclude": [], "run": "t1",
           "options": {"a/x": {"periods": 3, "k": 1}, "b/y": {"s": 2}, "c/z": {"n": 4}}}
    assert runs.config_differs(cfg, default) == {"papers": ["a"], "options": {"a/x": {"periods": 3}, "c/z": {"n": 4}}}
    assert runs.config_differs(dict(default, run="t1"), default) == {}


def _fake_run(root: Path, name: str, date, report=True, options=None) -> dict:
    (root / "workflow").mkdir(parents=True, exist_ok=True)
    default = root / "workflow" / "config.yaml"
    default.write_text("papers: [damaren2000]\noptions:\n  damaren2000/fig4: {periods: 5}\n")
    if report:
        rep = root / "runs" / name / "results" / "report.json"
        rep.parent.mkdir(parents=True, exist_ok=True)
        h = {"checks": 40, "checks_reproduced": 28, "checks_deviation": 12, "failed": 0, "missing": 0,
             "unresolved": 0}
        rep.write_text(json.dumps({"headline": {"all": h, "damaren2000": h},
                                   "claims": [{"verdict": "reproduced"}, {"verdict": "not reproduced"}]}))
    cfg = {"papers": ["damaren2000"], "run": name, "options": {"damaren2000/fig4": {"periods": options or 5}}}
    return runs.record(name, cfg, default, root, configfiles=[str(default)], now=date)


def test_record_writes_run_json(tmp_path):
    doc = _fake_run(tmp_path, "t1", dt.datetime(2026, 1, 2, 3, 4, 5, 678, tzinfo=dt.timezone.utc), options=3)
    on_disk = json.loads((tmp_path / "runs" / "t1" / "run.json").read_text())
    assert on_disk == doc
    assert doc["name"] == "t1" and doc["date"] == "2026-01-02T03:04:05+00:00"
    assert doc["differs"] == {"options": {"damaren2000/fig4": {"periods": 3}}}
    assert doc["headline"]["all"]["checks_reproduced"] == 28
    assert doc["verdicts"] == {"reproduced": 1, "not reproduced": 1}
    assert isinstance(doc["commit"], str) and isinstance(doc["dirty"], bool)


def test_runs_listing_text_and_json(tmp_path):
    _fake_run(tmp_path, "late", dt.datetime(2026, 2, 1, tzinfo=dt.timezone.utc), options=3)
    _fake_run(tmp_path, "early", dt.datetime(2026, 1, 1, tzinfo=dt.timezone.utc), report=False)
    (tmp_path / "runs" / "scratch" / "results").mkdir(parents=True)
    listed = runs.list_runs(tmp_path)
    assert [r["name"] for r in listed] == ["early", "late", "scratch"]  # by date; no record last
    late = listed[1]
    assert late["path"] == "runs/late" and late["differs"] == {"options": {"damaren2000/fig4": {"periods": 3}}}
    assert listed[0]["headline"] is None and listed[2]["commit"] is None and "by hand" in listed[2]["note"]
    text = runs.format_runs(listed)
    assert "late  2026-02-01T00:00:00+00:00  commit " in text
    assert "differs:  options.damaren2000/fig4.periods=3" in text
    assert "headline: 28 of 40 independent checks reproduced, 12 deviating, 0 rows failed; claims: 1 of 2 reproduced" in text
    assert "differs:  nothing (the default config)" in text and "headline: no report" in text

    from replicate import cli

    p = subprocess.run([sys.executable, "-m", "replicate", "runs", "--json"], capture_output=True, text=True,
                       env=dict(env(), PYTHONPATH=str(ROOT / "src"), REPLICATE_ROOT=str(tmp_path)))
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout) == json.loads(json.dumps(listed))
    assert cli.main(["runs"]) == 0  # the project's own runs/ (or none): no error


def test_malformed_run_json_is_one_line(tmp_path):
    d = tmp_path / "runs" / "t1"
    d.mkdir(parents=True)
    (d / "run.json").write_text('{"name": "t1"}')
    with pytest.raises(runs.RunError, match="run.json"):
        runs.list_runs(tmp_path)
    (d / "run.json").write_text("{")
    with pytest.raises(runs.RunError, match="unreadable"):
        runs.list_runs(tmp_path)


def test_no_runs(tmp_path):
    assert runs.list_runs(tmp_path) == []
    assert "no runs under runs/" in runs.format_runs([])


# ------------------------------------------------------------------ compute, check, figure by hand
def _cli(root: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "replicate", *args], capture_output=True, text=True, cwd=root,
                          env=dict(env(), PYTHONPATH=str(ROOT / "src"), REPLICATE_ROOT=str(root)), timeout=600)


def test_compute_and_check_write_into_scratch_or_the_named_run(tmp_path):
    tree = tmp_path / "t"
    (tree / "data").mkdir(parents=True)
    os.symlink(ROOT / "data" / "damaren2000", tree / "data" / "damaren2000")
    (tree / "workflow").mkdir()
    os.symlink(ROOT / "workflow" / "config.yaml", tree / "workflow" / "config.yaml")
    p = _cli(tree, "compute", "damaren2000", "model")
    assert p.returncode == 0, p.stderr
    assert (tree / "runs/scratch/results/damaren2000/model/summary.json").is_file()
    assert not (tree / "results").exists()
    p = _cli(tree, "check", "damaren2000", "model")
    assert p.returncode == 0, p.stderr
    assert (tree / "runs/scratch/results/damaren2000/model/check.json").is_file()
    p = _cli(tree, "figure", "damaren2000", "modes")  # reads the same run's model
    assert p.returncode == 0, p.stderr
    assert (tree / "runs/scratch/figures/damaren2000/modes.png").is_file() and not (tree / "figures").exists()
    p = _cli(tree, "compute", "damaren2000", "fig4")  # reads table2 of the same run: not there
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert "reads damaren2000/table2, not built in" in p.stderr and "runs/scratch/results/damaren2000/table2" in p.stderr
    p = _cli(tree, "compute", "damaren2000", "model", "--into", "results")
    assert p.returncode == 0 and (tree / "results/damaren2000/model/summary.json").is_file()
    p = _cli(tree, "compute", "damaren2000", "model", "--into", "a/b")
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "--into: bad run name 'a/b'" in p.stderr


# ------------------------------------------------------------------ the README's steps on a copy
def _git(tree: Path, *args: str) -> str:
    return subprocess.run(["git", *args], cwd=tree, capture_output=True, text=True, check=True).stdout


@pytest.mark.slow
def test_named_run_leaves_the_workspace_untouched(tmp_path):
    """Baseline (damaren2000 only), then the periods = 3 variant as run t1: git status stays
    clean, results/ and figures/ byte for byte, the default DAG has nothing to do, runs/t1
    holds the variant's results, figures, report and run.json; compute by hand goes to
    runs/scratch and leaves list and snakemake -n of the workspace as they were."""
    # a git checkout of the working copy, shallow as CI's clone (criteria.yaml's commits are not in it)
    src = copy_tree(tmp_path / "src")
    _git(src, "init", "-q")
    _git(src, "add", "-A")
    _git(src, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "tree")
    tree = tmp_path / "t"
    _git(tmp_path, "clone", "-q", "--depth", "1", src.resolve().as_uri(), str(tree))
    only = "papers=[damaren2000]"
    r = run_snakemake(tree, "--config", only)
    assert r.returncode == 0, r.stderr[-3000:]
    assert _git(tree, "status", "--porcelain") == ""
    before = {d: tree_hashes(tree / d) for d in ("results", "figures")}
    mtimes = {p: p.stat().st_mtime_ns for d in ("results", "figures") for p in (tree / d).rglob("*")}

    r = run_snakemake(tree, "--config", "run=t1", only, 'options={"damaren2000/fig4": {"periods": 3}}')
    assert r.returncode == 0, r.stderr[-3000:]
    assert _git(tree, "status", "--porcelain") == ""
    assert {d: tree_hashes(tree / d) for d in ("results", "figures")} == before
    assert {p: p.stat().st_mtime_ns for p in mtimes} == mtimes
    t1 = tree / "runs" / "t1"
    fig4 = json.loads((t1 / "results/damaren2000/fig4/summary.json").read_text())
    assert fig4["provenance"]["options"]["periods"] == 3
    assert json.loads((tree / "results/damaren2000/fig4/summary.json").read_text())["provenance"]["options"]["periods"] == 5
    for f in ("results/damaren2000/fig4/check.json", "figures/damaren2000/fig4.png", "figures/damaren2000/fig4.pdf",
              "figures/damaren2000/fig4.marks.json.gz", "results/report.json", "results/report.md",
              "results/report.html", "run.json"):
        assert (t1 / f).is_file(), f
    report = json.loads((t1 / "results/report.json").read_text())
    figs = {f["name"]: f for f in report["papers"]["damaren2000"]["figures"]}
    assert figs["fig4"]["png"] == "runs/t1/figures/damaren2000/fig4.png" and figs["fig4"]["exists"]
    assert "](../figures/damaren2000/fig4.png)" in (t1 / "results/report.md").read_text()  # the run's own figure
    assert (t1 / "figures/damaren2000/fig4.png").read_bytes() != (tree / "figures/damaren2000/fig4.png").read_bytes()
    doc = json.loads((t1 / "run.json").read_text())
    assert doc["differs"] == {"papers": ["damaren2000"], "options": {"damaren2000/fig4": {"periods": 3}}}
    assert doc["headline"] == report["headline"] and doc["dirty"] is False
    assert doc["commit"] == _git(tree, "rev-parse", "HEAD").strip()

    p = _cli(tree, "runs", "--json")
    assert p.returncode == 0, p.stderr
    (listed,) = json.loads(p.stdout)
    assert listed["name"] == "t1" and listed["differs"]["options"] == {"damaren2000/fig4": {"periods": 3}}

    # the default run does not rerun after the named one; nor after compute by hand
    listing = _cli(tree, "list", "--paper", "damaren2000").stdout
    r = run_snakemake(tree, "-n", "--config", only)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout[-2000:]
    p = _cli(tree, "compute", "damaren2000", "table2")
    assert p.returncode == 0, p.stderr
    assert (tree / "runs/scratch/results/damaren2000/table2/summary.json").is_file()
    assert _cli(tree, "list", "--paper", "damaren2000").stdout == listing
    assert "stale" not in listing
    r = run_snakemake(tree, "-n", "--config", only)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout[-2000:]
    assert {d: tree_hashes(tree / d) for d in ("results", "figures")} == before
    assert _git(tree, "status", "--porcelain") == ""
