"""Issue 6, parts 2, 4 and 6: whole-DAG runs of the small config in fresh copies of the
tree (never in the working tree).

- interruption: SIGKILL of ``snakemake --cores 2`` (its whole process group) during a
  simulation, while an MCAP file is being written, and during a figure rule; after each
  kill no final output path holds a partial file, and the rerun gives outputs identical
  (decoded messages and summary values) to an uninterrupted run;
- determinism: two clean runs in two fresh copies agree exactly, and
  ``python -m replicate diff`` on them reports no difference;
- concurrency: a second ``snakemake`` on the same directory is refused by the lock while
  the first finishes untouched.
"""
import json
import shutil
import subprocess

import pytest

import reliability_support as rs

pytestmark = pytest.mark.slow

SLOW_WRITE = {"REPLICATE_FAULT_SLOW_WRITE": "0.6"}


def _hooked(tree):
    """Environment that slows every output write of the jobs (fault_hook/sitecustomize.py,
    copied into the copy's src/, which every job has on PYTHONPATH; inert without the
    variable)."""
    shutil.copy(rs.FAULT_HOOK / "sitecustomize.py", tree / "src" / "sitecustomize.py")
    return dict(SLOW_WRITE)


def _paper_result(ref):
    """The result of the small DAG with the most MCAP logs (the simulation)."""
    counts = {}
    for rel in ref:
        if rel.endswith(".mcap"):
            key = rel.rsplit("/", 1)[0]
            counts[key] = counts.get(key, 0) + 1
    return max(sorted(counts), key=counts.get)


def _unlock(tree):
    r = rs.run_snakemake(tree, "--unlock")
    assert r.returncode == 0, r.stderr[-2000:]


def test_interrupted_runs_rerun_to_identical_outputs(clean_small_run, tmp_path):
    _, ref = clean_small_run
    sim = _paper_result(ref)  # e.g. damaren2000/fig4
    tree = rs.small_tree(tmp_path / "tree")
    res = tree / "results"
    sim_dir = res / sim
    sim_log = res / "logs" / f"{sim}.log"
    kills = []

    def run_and_kill(point, predicate, hooked, *args):
        out = open(tmp_path / f"{point}.out", "wb")
        proc = rs.run_snakemake(tree, *args, popen=True, stdout=out, extra_env=_hooked(tree) if hooked else None)
        hit = rs.wait_until(proc, predicate)
        rs.kill_group(proc)
        out.close()
        assert hit, f"the run ended before the kill point '{point}': {(tmp_path / f'{point}.out').read_text()[-2000:]}"
        partial = rs.partial_outputs(tree)
        assert not partial, f"partial files at final paths after the kill '{point}': {partial}"
        kills.append(point)
        # a plain rerun is refused, never silently continued: the stale lock of the killed run
        # (or, checked first, outputs of a killed job already in place: IncompleteFilesException)
        r = rs.run_snakemake(tree)
        msg = r.stdout + r.stderr
        assert r.returncode != 0 and ("LockException" in msg or "IncompleteFilesException" in msg), msg[-1500:]
        assert "localrule" not in msg and "Traceback" not in msg, msg[-1500:]
        _unlock(tree)

    # After a kill, Snakemake's recovery is `--unlock`, then `--rerun-incomplete` (a job killed
    # after writing some of its outputs must not be taken as done).
    # 1. during the simulation: its job has started and written nothing yet
    run_and_kill("simulation",
                 lambda: sim_log.is_file() and "computing" in sim_log.read_text()
                 and not (sim_dir / "summary.json").exists(), False)
    # 2. while an MCAP log is being written, another log of the same job already in place
    run_and_kill("mcap-write",
                 lambda: any(p.name.startswith(".") and ".mcap." in p.name for p in rs.temp_files(tree))
                 and any(p.suffix == ".mcap" for p in sim_dir.glob("*.mcap")), True, "--rerun-incomplete")
    # Snakemake's incomplete-output handling: a job killed with part of its outputs in
    # place is recognized as incomplete, not taken as done
    r = rs.run_snakemake(tree, "--dry-run")
    assert r.returncode != 0 and "incomplete" in (r.stdout + r.stderr).lower(), (r.stdout + r.stderr)[-1500:]
    # 3. during a figure rule (its PNG/PDF being written)
    run_and_kill("figure", lambda: bool(rs.temp_files(tree, "figures")), True, "--rerun-incomplete")

    r = rs.run_snakemake(tree, "--rerun-incomplete")
    assert r.returncode == 0, r.stderr[-3000:]
    assert kills == ["simulation", "mcap-write", "figure"]
    assert not rs.partial_outputs(tree)
    assert not rs.temp_files(tree) and not rs.temp_files(tree, "figures"), "stale temporary files left"
    got = rs.decoded_tree(res)
    assert sorted(got) == sorted(ref)
    for rel in ref:
        assert got[rel] == ref[rel], f"{rel} differs from the uninterrupted run"
    r = rs.run_snakemake(tree, "--dry-run")
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr


def test_two_clean_runs_are_identical(clean_small_run, tmp_path):
    tree_a, ref = clean_small_run
    tree_b = rs.small_tree(tmp_path / "tree")
    r = rs.run_snakemake(tree_b)
    assert r.returncode == 0, r.stderr[-3000:]
    got = rs.decoded_tree(tree_b / "results")
    assert sorted(got) == sorted(ref) and len(ref) >= 4
    for rel in ref:
        assert got[rel] == ref[rel], f"{rel} differs between two clean runs"
    if (rs.ROOT / "src" / "replicate" / "diff.py").is_file():
        d = rs.cli_diff(tree_a / "results", tree_b / "results")
        assert d.returncode == 0, d.stdout[-2000:] + d.stderr[-1000:]
        e = rs.env()
        e["PYTHONPATH"] = str(rs.ROOT / "src")
        j = subprocess.run([str(rs.PY), "-m", "replicate", "diff", str(tree_a / "results"), str(tree_b / "results"),
                            "--json"], capture_output=True, text=True, env=e, timeout=120)
        doc = json.loads(j.stdout)
        assert doc["equal"] and doc["n_different"] == 0 and doc["n_compared"] > 0


def test_blas_threads_pinned_in_every_job():
    """Jobs inherit no BLAS setting from the tests (rs.env drops them): the package pins them."""
    e = rs.env()
    e["PYTHONPATH"] = str(rs.ROOT / "src")
    r = subprocess.run([str(rs.PY), "-c", "import os, replicate; print([os.environ.get(v) for v in "
                        f"{list(rs.BLAS_VARS)!r}])"], capture_output=True, text=True, env=e, timeout=60)
    assert r.stdout.strip() == "['1', '1', '1']", r.stdout + r.stderr


def test_second_snakemake_is_refused_by_the_lock(clean_small_run, tmp_path):
    _, ref = clean_small_run
    tree = rs.small_tree(tmp_path / "tree")
    out = open(tmp_path / "first.out", "wb")
    first = rs.run_snakemake(tree, popen=True, stdout=out, extra_env=_hooked(tree))
    try:
        locked = rs.wait_until(first, lambda: any((tree / ".snakemake" / "locks").glob("*")))
        assert locked, "the first run never took its lock"
        # --rerun-incomplete: the first run's jobs in flight have outputs marked incomplete, and
        # without it Snakemake may refuse with IncompleteFilesException before it reaches the
        # lock (timing-dependent); with it the second run must get as far as the lock
        second = rs.run_snakemake(tree, "--rerun-incomplete", timeout=120)
        msg = second.stdout + second.stderr
        assert second.returncode != 0
        assert "LockException" in msg and "cannot be locked" in msg, msg[-1500:]
        assert "Traceback" not in msg
        assert first.wait(timeout=300) == 0, (tmp_path / "first.out").read_text()[-3000:]
    finally:
        if first.poll() is None:
            rs.kill_group(first)
        out.close()
    got = rs.decoded_tree(tree / "results")
    assert got == ref, "the first run's outputs differ from a clean run's"
    assert not rs.partial_outputs(tree)
