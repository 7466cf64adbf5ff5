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
