"""Bad input to the Monte Carlo stops ``snakemake -n`` with one line before any job runs
(slow: a DAG build per case in a copy of the tree, sweeping the stand-in designs of
conftest.py with ``papers: [robustness]``)."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytestmark = pytest.mark.slow
ROOT = Path(__file__).resolve().parents[2]


def _ignore(directory, names):
    top = {".venv", "results", ".snakemake", ".git", "figures"} if Path(directory) == ROOT else set()
    return [n for n in names if n in top or n == "__pycache__"]


@pytest.fixture(scope="module")
def base(tmp_path_factory, tree):
    t = tmp_path_factory.mktemp("dag") / "tree"
    shutil.copytree(ROOT, t, ignore=_ignore)
    shutil.copytree(tree / "results", t / "results")
    cfg_path = t / "workflow" / "config.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["papers"] = ["robustness"]
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return t


def _dry_run(t: Path):
    import os

    env = dict(os.environ, PYTHONPATH=str(t / "src"))
    return subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", "--nolock",
                           "results/robustness/montecarlo/summary.json"], cwd=t, env=env, capture_output=True,
                          text=True, timeout=300)


def _edit_yaml(path: Path, fn):
    doc = yaml.safe_load(path.read_text())
    fn(doc)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))


def test_clean_tree_plans_the_sweep(base):
    r = _dry_run(base)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "robustness_shard" in r.stdout and "compute_forbes2011" not in r.stdout


@pytest.mark.parametrize("case, edit, match", [
    ("negative spread", lambda t: _edit_yaml(t / "data" / "robustness" / "montecarlo.yaml",
                                              lambda d: d["plants"]["forbes2011"]["parameters"]["E"].update(sigma=-0.1)),
     "sigma' must be non-negative"),
    ("unknown parameter", lambda t: _edit_yaml(t / "data" / "robustness" / "montecarlo.yaml",
                                                lambda d: d["plants"]["damaren2000"]["parameters"].update(
                                                    J4={"dist": "lognormal", "sigma": 0.1, "reason": "x"})),
     "adapter damaren2000 has no such parameter"),
    ("N not the power calculation's", lambda t: _edit_yaml(t / "data" / "robustness" / "power.yaml",
                                                         lambda d: d["criterion"].update(n_samples=100)),
     r"power\.yaml: key 'criterion\.n_samples' is 100, but the power calculation gives N = 248"),
    ("N back in montecarlo.yaml", lambda t: _edit_yaml(t / "data" / "robustness" / "montecarlo.yaml",
                                                     lambda d: d["sweep"].update(n_samples={"value": 100, "reason": "x"})),
     r"montecarlo\.yaml: key 'sweep\.n_samples': the default N is the criterion's"),
    ("malformed systems.json", lambda t: (t / "results" / "forbes2012" / "margins" / "systems.json").write_text(
        (t / "results" / "forbes2012" / "margins" / "systems.json").read_text().replace("hybrid_controller", "hyb")),
     r"margins/systems\.json: key 'hybrid_controller' missing"),
    ("missing systems.json", lambda t: (t / "results" / "damaren2000" / "fig4" / "systems.json").unlink(),
     "'damaren2000' is not in papers and the file does not exist"),
])
def test_bad_input_is_one_line_before_any_job(base, tmp_path, case, edit, match):
    import re

    t = tmp_path / "t"
    shutil.copytree(base, t, symlinks=True)
    edit(t)
    r = _dry_run(t)
    assert r.returncode != 0, f"{case}: the DAG built"
    errors = [ln for ln in r.stderr.splitlines() if ln.startswith("replicate: error:")]
    assert len(errors) == 1 and re.search(match, errors[0]), f"{case}: {r.stderr[-2000:]}"
    assert "rule robustness_shard" not in r.stdout  # no job was planned
