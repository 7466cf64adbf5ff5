"""Tests of replicate.io.provenance: the numerics block (BLAS, kernel, threads, NumPy's CPU
features, OPENBLAS_*/NPY_* variables) in every summary and log, cheap and lazy; git_dirty
ignores the pipeline's own outputs."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from replicate import cli
from replicate.io import provenance as prov
from replicate.io.mcaplog import read_log
from replicate.io.schemas import SCHEMA_DIR, validate

ROOT = Path(__file__).resolve().parents[2]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "src"))


def _numerics_validator():
    schema = json.loads((SCHEMA_DIR / "summary.schema.json").read_text())
    return jsonschema.Draft202012Validator({"$ref": "#/$defs/numerics", "$defs": schema["$defs"]})


# ------------------------------------------------------------------ the numerics block
def test_numerics_reports_blas_kernel_threads_cpu_features_and_variables(monkeypatch):
    import threadpoolctl
    from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__, __cpu_features__

    n = prov.numerics()
    _numerics_validator().validate(n)
    blas = [lib for lib in n["libraries"] if lib["user_api"] == "blas"]
    assert blas, n["libraries"]  # numpy's own BLAS at least
    info = {(lib["internal_api"], lib.get("version"), lib.get("architecture"), lib["num_threads"])
            for lib in threadpoolctl.threadpool_info() if lib["user_api"] == "blas"}
    assert {(lib["internal_api"], lib.get("version"), lib.get("architecture"), lib["num_threads"])
            for lib in blas} <= info
    # the file's name, never the path of the checkout
    assert all("filepath" not in lib and "/" not in lib.get("filename", "") for lib in n["libraries"])
    # NumPy's CPU features, split as numpy.show_runtime() splits them
    assert n["numpy_simd"] == {"baseline": list(__cpu_baseline__),
                               "found": [f for f in __cpu_dispatch__ if __cpu_features__[f]],
                               "not_found": [f for f in __cpu_dispatch__ if not __cpu_features__[f]]}
    assert n["env"]["OPENBLAS_NUM_THREADS"] == "1"  # replicate/__init__ (and conftest) pin it
    assert n["threadpoolctl"] == threadpoolctl.__version__
    # computed once: later changes of the environment are not seen, and callers get copies
    monkeypatch.setenv("OPENBLAS_SOMETHING_NEW", "x")
    n["env"]["MUTATED"] = "y"
    assert prov.numerics() == dict(n, env={k: v for k, v in n["env"].items() if k != "MUTATED"})
    assert prov._numerics.cache_info().misses == 1


def test_numerics_is_lazy_and_cheap_and_records_the_variables():
    """Importing the module loads neither numpy nor threadpoolctl; the first call costs a few
    ms beyond numpy's import, the second nothing; ``env`` is every OPENBLAS_*/NPY_* variable
    (OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE inherited as they are: tests never change them)."""
    code = ("import json, os, sys, time; import replicate.io.provenance as p\n"
            "assert 'numpy' not in sys.modules and 'threadpoolctl' not in sys.modules\n"
            "import numpy\n"
            "t = time.perf_counter(); n = p.numerics(); t1 = time.perf_counter() - t\n"
            "t = time.perf_counter(); p.numerics(); t2 = time.perf_counter() - t\n"
            "print(json.dumps([t1, t2, n['env']]))\n")
    env = dict(ENV, NPY_REPLICATE_PROBE="1", OPENBLAS_VERBOSE="0", NOT_RECORDED="x")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    assert out.returncode == 0, out.stderr
    t1, t2, recorded = json.loads(out.stdout)
    assert t1 < 0.5 and t2 < 1e-3, (t1, t2)  # generous bounds: a loaded machine; measured 3-7 ms, ~1 us
    assert recorded == {k: v for k, v in dict(env, OPENBLAS_NUM_THREADS=env.get("OPENBLAS_NUM_THREADS", "1")).items()
                        if k.startswith(("OPENBLAS_", "NPY_"))}
    assert list(recorded) == sorted(recorded)


def test_numerics_label():
    n = {"libraries": [{"user_api": "blas", "internal_api": "openblas", "version": "0.3.31", "architecture": "Haswell",
                        "num_threads": 1},
                       {"user_api": "openmp", "internal_api": "openmp", "prefix": "libgomp", "version": None,
                        "num_threads": 2}],
         "numpy_simd": {"baseline": ["X86_V2"], "found": ["X86_V3"], "not_found": ["X86_V4"]},
         "env": {"OPENBLAS_CORETYPE": "Haswell"}, "threadpoolctl": "3.8.0"}
    assert prov.numerics_label(n) == "OpenBLAS 0.3.31 Haswell (1 thread) + OpenMP (2 threads)"
    assert prov.numerics_label(n, simd=True, env=True) == ("OpenBLAS 0.3.31 Haswell (1 thread) + OpenMP (2 threads)"
                                                           " / SIMD X86_V3 / OPENBLAS_CORETYPE=Haswell")
    assert prov.numerics_label(n, env=["OPENBLAS_L2_SIZE"]).endswith(" / OPENBLAS_L2_SIZE unset")
    assert prov.numerics_label(None) == "not recorded"
    scipys = dict(n, libraries=[dict(n["libraries"][0], version="0.3.30"), n["libraries"][0]])  # SciPy's and NumPy's
    assert prov.numerics_label(scipys) == "OpenBLAS 0.3.30/0.3.31 Haswell (1 thread)"


# ------------------------------------------------------------------ in every summary and log
@pytest.fixture(scope="module")
def computed(tmp_path_factory):
    """damaren2000/model (a fraction of a second), computed in this process as the DAG's job does."""
    out = tmp_path_factory.mktemp("model")
    assert cli.main(["compute", "damaren2000", "model", "--out", str(out)]) == 0
    return out


def test_computed_summary_records_numerics_outside_values(computed):
    path = computed / "summary.json"
    s = json.loads(path.read_text())
    validate("summary", s, path)
    n = s["provenance"]["numerics"]
    _numerics_validator().validate(n)
    assert n == prov.numerics()
    assert not any("numerics" in k or "blas" in k.lower() for k in s["values"])  # values compare equal between runs


def test_summary_schema_refuses_a_malformed_numerics_block(computed):
    s = json.loads((computed / "summary.json").read_text())
    n = s["provenance"]["numerics"]
    for bad in ({k: v for k, v in n.items() if k != "libraries"},
                dict(n, env={"HOME": "/root"}),
                dict(n, libraries=[{"user_api": "blas", "internal_api": "openblas", "num_threads": 0}]),
                dict(n, extra=1)):
        with pytest.raises(Exception, match="numerics"):
            validate("summary", dict(s, provenance=dict(s["provenance"], numerics=bad)), computed / "summary.json")


def test_mcap_log_records_numerics_in_its_provenance_metadata(computed):
    (log_path,) = computed.glob("*.mcap")
    meta = read_log(log_path).metadata["provenance"]
    n = json.loads(meta["numerics"])  # metadata values are strings: non-strings JSON-encoded
    _numerics_validator().validate(n)
    assert n == json.loads((computed / "summary.json").read_text())["provenance"]["numerics"]


# ------------------------------------------------------------------ git_dirty
def _git(cwd, *args):
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@example.org", "-c", "commit.gpgsign=false",
                    *args], cwd=cwd, check=True, capture_output=True, timeout=30)


def test_git_dirty_ignores_the_pipelines_outputs(tmp_path):
    files = ["src/pkg/a.py", "data/p/parameters.yaml", "figures/p/fig.png", "results/p/r/summary.json",
             "runs/v/results/p/r/summary.json", "environment.lock"]
    for f in files:
        (tmp_path / f).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / f).write_text("0\n")
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", "-f", ".")
    _git(tmp_path, "commit", "-q", "-m", "init")
    dirty = lambda: prov._git.__wrapped__(str(tmp_path))[1]  # noqa: E731  (uncached)
    assert not dirty()
    for f in ("figures/p/fig.png", "results/p/r/summary.json", "runs/v/results/p/r/summary.json"):
        (tmp_path / f).write_text("rebuilt\n")
    (tmp_path / ".snakemake").mkdir()
    (tmp_path / ".snakemake" / "log").write_text("x\n")
    (tmp_path / "figures" / "p" / "new.png").write_text("x\n")
    assert not dirty()  # the DAG rewrote its outputs: the tree is still what was committed
    for f in ("src/pkg/a.py", "data/p/parameters.yaml", "environment.lock"):
        (tmp_path / f).write_text("edited\n")
        assert dirty(), f
        _git(tmp_path, "checkout", "-q", "--", f)
        assert not dirty()
    _git(tmp_path, "rm", "-q", "--cached", "src/pkg/a.py")  # a staged deletion is an edit too
    assert dirty()
