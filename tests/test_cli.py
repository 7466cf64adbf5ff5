"""The command line: compute writes summary, logs and check; bad input exits 2 in one line."""
import json
import subprocess
import sys

import pytest

from replicate.io.mcaplog import read_log


def run(root, *args, **kw):
    env = dict(__import__("os").environ, PYTHONPATH=str(root / "src"))
    return subprocess.run([sys.executable, "-m", "replicate", *args], capture_output=True, text=True, cwd=root,
                          env=env, **kw)


def test_compute_model_writes_outputs(root, tmp_path):
    out = tmp_path / "model"
    p = run(root, "compute", "damaren2000", "model", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok" and s["paper"] == "damaren2000"
    assert "git_commit" in s["provenance"]
    log = read_log(out / "rigid_step.mcap")
    assert set(log.metadata) >= {"provenance", "parameters", "config", "solver"}
    assert "data/parameters.yaml" in log.attachments


def test_unknown_result_exit_2(root):
    p = run(root, "compute", "damaren2000", "nope")
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "unknown result" in p.stderr and "Traceback" not in p.stderr


def test_bad_config_exit_2(root, tmp_path):
    cfg = tmp_path / "config.yaml"
    cfg.write_text("papers: [damaren2000]\nbogus: 1\n")
    p = run(root, "validate", "--config", str(cfg))
    assert p.returncode == 2 and "bogus" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.parametrize("text,match", [
    ("papers: [damaren2000, nobody1999]\n", "papers"),
    ("papers: damaren2000\n", "papers"),
    ("papers: [damaren2000]\noptions:\n  damaren2000/fig4: {periods: -1}\n", "periods"),
    ("papers: [damaren2000]\nexclude: [damaren2000/table99]\n", "table99"),
])
def test_config_errors_name_the_key(root, tmp_path, text, match):
    cfg = tmp_path / "config.yaml"
    cfg.write_text(text)
    p = run(root, "validate", "--config", str(cfg))
    assert p.returncode == 2 and match in p.stderr and p.stderr.count("\n") == 1


def test_every_argument_of_every_subcommand_has_help():
    import argparse

    from replicate.cli import build_parser

    parser = build_parser()
    [sub] = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    helps = {a.dest: a.help for a in sub._choices_actions}
    assert set(helps) == set(sub.choices)
    for name, p in sub.choices.items():
        assert helps[name], f"subcommand {name} has no help line"
        for a in p._actions:
            if isinstance(a, argparse._HelpAction):
                continue
            assert a.help and a.help.strip(), f"{name} {a.option_strings or a.dest} has no help line"


def test_list_marks_built_missing_stale(tmp_path):
    """``list`` judges a result by its rule's outputs and inputs (replicate.dag, as the DAG does)."""
    import os
    import shutil

    from replicate import dag, registry

    root = tmp_path
    shutil.copytree(__import__("pathlib").Path(__file__).resolve().parents[1] / "src", root / "src",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(__import__("pathlib").Path(__file__).resolve().parents[1] / "data", root / "data")
    e = registry.entry("damaren2000", "model")
    env = dict(os.environ, PYTHONPATH=str(root / "src"), REPLICATE_ROOT=str(root))
    run_list = lambda: subprocess.run([sys.executable, "-m", "replicate", "list", "--paper", "damaren2000"],  # noqa: E731
                                      capture_output=True, text=True, env=env, timeout=60)
    p = run_list()
    assert p.returncode == 0, p.stderr
    line = next(s for s in p.stdout.splitlines() if s.split()[:2] == ["result", "model"])
    assert line.split()[2] == "missing"
    assert any(s.split()[:2] == ["figure", "fig7"] for s in p.stdout.splitlines())
    for out in dag.result_outputs(e):
        (root / out).parent.mkdir(parents=True, exist_ok=True)
        (root / out).write_text("{}")
    newest = max((root / i).stat().st_mtime for i in dag.result_code(e, root) + dag.result_data(e))
    for out in dag.result_outputs(e):
        os.utime(root / out, (newest + 10, newest + 10))
    line = next(s for s in run_list().stdout.splitlines() if s.split()[:2] == ["result", "model"])
    assert line.split()[2] == "built"
    os.utime(root / "data" / "damaren2000" / "parameters.yaml", (newest + 20, newest + 20))
    line = next(s for s in run_list().stdout.splitlines() if s.split()[:2] == ["result", "model"])
    assert line.split()[2] == "stale"
