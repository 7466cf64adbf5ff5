"""The Slurm profile against a real one-node Slurm (workflow/scripts/local-slurm.sh).

Runs the robustness Monte Carlo (every controller, the designs of
tests/robustness/conftest.py written into the copy's results/, ``papers: [robustness]``)
through ``snakemake --profile workflow/profiles/slurm`` with K = 3 shards in a copy of the
tree, checks that the shard jobs really ran under Slurm (their job ids are in the rule logs,
and slurmctld knows them as COMPLETED; the aggregate is a local rule), then runs the same
sweep locally with K = 1 and compares the outputs with ``python -m replicate diff``:
identical.

Needs root (apt-get installs slurmctld slurmd slurm-client munge when missing) and about a
minute, mostly the executor plugin's status polling. Runs when selected
(``pytest -m slurm tests/test_slurm.py``) or under CI (``CI=true``); otherwise skipped.
Daemons this test started are stopped at the end; daemons already running are left alone.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "workflow" / "scripts" / "local-slurm.sh"
N, K = 25, 3


def _write_designs(results: Path) -> None:
    """A systems.json per controller (tests/robustness/conftest.py's stand-ins)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("robustness_conftest", ROOT / "tests" / "robustness" / "conftest.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.write_designs(results, ROOT / "data")

pytestmark = pytest.mark.slurm


def _selected(config) -> bool:
    expr = config.getoption("markexpr") or ""
    if "slurm" in expr:
        return "not slurm" not in expr
    return os.environ.get("CI", "").lower() == "true"


@pytest.fixture(scope="module")
def local_slurm(request):
    if not _selected(request.config):
        pytest.skip("Slurm integration test: run with `pytest -m slurm tests/test_slurm.py` (or CI=true)")
    if os.geteuid() != 0 and shutil.which("slurmctld") is None:
        pytest.skip("needs root to install Slurm, or Slurm installed")
    state = subprocess.run(["bash", str(SCRIPT), "status"], capture_output=True, text=True).stdout.strip() \
        if shutil.which("sinfo") else "down"
    started = state not in ("idle", "mixed", "allocated")
    if started:
        p = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, f"local-slurm.sh start failed:\n{p.stderr[-3000:]}"
    yield
    if started:
        subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, text=True, timeout=120)


def _ignore(directory, names):
    """Generated and heavy top-level folders, and bytecode anywhere."""
    top = {".venv", "results", ".snakemake", ".git", "figures"} if Path(directory) == ROOT else set()
    return [n for n in names if n in top or n == "__pycache__"]


def _tree(dst: Path, n_shards: int) -> Path:
    import yaml

    shutil.copytree(ROOT, dst, ignore=_ignore)
    cfg_path = dst / "workflow" / "config.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["papers"] = ["robustness"]  # the designs are inputs (built elsewhere: _write_designs)
    cfg["exclude"] = []
    cfg["options"] = {"robustness/montecarlo": {"n_samples": N, "n_shards": n_shards, "seed": 20001217}}
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    _write_designs(dst / "results")
    return dst


def _snakemake(tree: Path, profile: str, timeout: float) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    cmd = [sys.executable, "-m", "snakemake", "results/robustness/montecarlo/summary.json",
           "--profile", f"workflow/profiles/{profile}"]
    p = subprocess.run(cmd, cwd=tree, env=env, capture_output=True, text=True, timeout=timeout)
    assert p.returncode == 0, f"snakemake ({profile}) failed:\n{p.stdout[-2000:]}\n{p.stderr[-4000:]}"
    return p


def test_sweep_through_slurm_equals_local_run(local_slurm, tmp_path):
    slurm_tree = _tree(tmp_path / "slurm", K)
    p = _snakemake(slurm_tree, "slurm", timeout=900)
    out = p.stdout + p.stderr
    submitted = set(re.findall(r"submitted with SLURM jobid (\d+)", out))
    assert len(submitted) == K, out[-3000:]  # K shards; the aggregate is a local rule

    # each shard ran inside a Slurm job: its rule log names the job, slurmctld knows it
    ids = []
    for k in range(K):
        log = (slurm_tree / "results" / "logs" / "robustness" / f"montecarlo_shard_{k}_of_{K}.log").read_text()
        m = re.search(r"SLURM_JOB_ID=(\d+)", log)
        assert m, f"shard {k} did not run under Slurm:\n{log}"
        ids.append(m.group(1))
    assert len(set(ids)) == K and set(ids) <= submitted
    for job in ids:
        show = subprocess.run(["scontrol", "show", "job", job], capture_output=True, text=True).stdout
        assert "JobState=COMPLETED" in show and f"WorkDir={slurm_tree}" in show, show

    import json

    summary = json.loads((slurm_tree / "results" / "robustness" / "montecarlo" / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["provenance"]["shards"] == K
    assert sorted(summary["provenance"]["slurm_job_ids"]) == sorted(ids)

    # the same sweep locally, in one shard
    local_tree = _tree(tmp_path / "local", 1)
    _snakemake(local_tree, "default", timeout=600)
    assert (local_tree / "results" / "robustness" / "montecarlo" / "shards" / "0_of_1.json").is_file()
    assert "SLURM_JOB_ID" not in (local_tree / "results" / "logs" / "robustness" / "montecarlo_shard_0_of_1.log"
                                  ).read_text()

    d = subprocess.run([sys.executable, "-m", "replicate", "diff", str(slurm_tree / "results" / "robustness"),
                        str(local_tree / "results" / "robustness")], cwd=ROOT, capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert d.returncode == 0, f"Slurm (K={K}) and local (K=1) sweeps differ:\n{d.stdout}\n{d.stderr}"
