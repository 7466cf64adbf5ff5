"""Issue 14, item 1: the code inputs Snakemake sees are what the jobs really load.

Each compute job records the project files it loaded (``provenance.modules_loaded``, from
``sys.modules`` at the end of the job: the truth). The DAG's code inputs of that rule
(``dag.result_code``, a static walk of the import graph at DAG-build time) must contain every
one of them, or an edit to that file would leave the result stale. The static walk may also
name files a job does not load under the default options; each such file is listed below
with the reason, so a new over-approximation (an edit that would rerun a result that does
not use the file) fails a test too.

The records come from the DAG's own run (results/ built by ``snakemake``; CI builds it
before the tests), so this costs no computation.
"""
import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

from replicate import dag, registry

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"

#: files the static walk names but the job does not load under the default options, per
#: result: each an import inside a branch the defaults do not take (documented, not hidden)
OPTION_DEPENDENT = {
    # option twolink: true (the MIMO case), option solver_survey: true, the cross-check tier's
    # own imports when the certificate is re-verified with other tools
    "synthesis/forbes2011_spr_h2": {
        "src/replicate/synthesis/twolink.py", "src/replicate/synthesis/survey.py",
        "src/replicate/forbes2011/twolink/evaluation.py", "src/replicate/forbes2011/twolink/simulate.py",
        "src/replicate/forbes2011/twolink/plant.py", "src/replicate/forbes2011/twolink/model.py",
        "src/replicate/forbes2011/twolink/fast_dynamics.py", "src/replicate/forbes2011/twolink/params.py",
        "src/replicate/runtime/parallel.py", "src/replicate/forbes2011/time_response.py",
    },
    # it reuses table2's sweep and mu_cr_local; table2.compute and table2._status, never called
    # here, import check (and through it tolerance) to read published.yaml
    "damaren2000/near_optimal": {"src/replicate/check.py", "src/replicate/tolerance.py"},
    # the feedback-only slews read twolink.yaml's arm and integrator only: TwoLinkParams.W() (the
    # weights, a function-local import of twolink.plant and through it core.h2) is never called
    "forbes2011/twolink_tracking": {"src/replicate/forbes2011/twolink/plant.py", "src/replicate/core/h2.py"},
    # the counterfactual evaluations call twolink_model's table3_consistency and residue_asymmetry
    # and twolink_decoupled's optimize (the latter only with option expensive: true): the results'
    # function-local imports (KYP certificate, residue sweep, slews) are never called there
    "forbes2011/counterfactual": {"src/replicate/core/hybrid.py", "src/replicate/core/passivity.py",
                                  "src/replicate/forbes2011/twolink/fast_dynamics.py",
                                  "src/replicate/forbes2011/twolink/residues.py",
                                  "src/replicate/forbes2011/twolink/simulate.py"},
}


#: the Monte Carlo's aggregate job (its summary's record) merges the shards and reads only the
#: adapters' constants; the adapters' functions, which load the papers' models, run in the
#: shards. Aggregate and shards share one code-input list, so an edit to a model reruns the
#: shards (which load it: test_robustness_shards_record_what_they_load) and, through them, the
#: aggregate, which would rerun anyway. Files the static walk adds for the aggregate are
#: accepted when a shard loads them.
SHARD_LOADED = "robustness/montecarlo"


def _shard_loaded() -> set:
    out = set()
    for s in (RESULTS / "robustness" / "montecarlo" / "shards").glob("*.json"):
        out |= set(json.loads(s.read_text())["provenance"].get("modules_loaded", []))
    return out


def _built():
    out = []
    for e in registry.entries():
        p = RESULTS / e.paper / e.result / "summary.json"
        if p.is_file():
            prov = json.loads(p.read_text()).get("provenance", {})
            if "modules_loaded" in prov:
                out.append((e, set(prov["modules_loaded"])))
    return out


BUILT = _built()


@pytest.mark.skipif(not BUILT, reason="no results with provenance.modules_loaded (run snakemake first)")
@pytest.mark.parametrize("e,loaded", BUILT, ids=[f"{e.paper}/{e.result}" for e, _ in BUILT])
def test_every_loaded_file_is_a_code_input(e, loaded):
    code = set(dag.result_code(e, ROOT))
    missing = sorted(loaded - code)
    assert not missing, f"{e.paper}/{e.result} loads {missing}, which are not inputs of its rule"


def test_robustness_shards_record_what_they_load():
    shards = sorted((RESULTS / "robustness" / "montecarlo" / "shards").glob("*.json"))
    if not shards:
        pytest.skip("no robustness shards built")
    from replicate.dag import import_closure

    e = registry.entry("robustness", "montecarlo")
    code = set(dag.result_code(e, ROOT)) | import_closure("replicate.robustness.__main__", ROOT)
    records = [(s, json.loads(s.read_text())["provenance"].get("modules_loaded")) for s in shards]
    if not all(r is not None for _, r in records):
        pytest.skip("shards built before provenance.modules_loaded existed")
    for s, rec in records:
        loaded = set(rec)
        assert loaded <= code, (s.name, sorted(loaded - code))


def test_compute_path_is_what_cmd_compute_imports():
    """dag.COMPUTE_PATH / CHECK_PATH / FIGURE_PATH are the project modules the cli functions
    import (read from cli.py's source), so a new import there cannot be forgotten."""
    tree = ast.parse((ROOT / "src/replicate/cli.py").read_text())
    funcs = {f.name: f for f in tree.body if isinstance(f, ast.FunctionDef)}

    def imports(*names):
        out = set()
        for n in names:
            for node in ast.walk(funcs[n]):
                if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("replicate"):
                    for a in node.names:  # "from replicate import registry" names a module
                        sub = f"{node.module}.{a.name}"
                        out.add(sub if dag._module_file(sub, ROOT) else node.module)
        return out

    assert imports("cmd_compute") == set(dag.COMPUTE_PATH)
    entry = {f"src/{m.replace('.', '/')}.py" for m in imports("build_parser")}
    assert entry <= set(dag._ENTRY_FILES)  # the parser runs in every job
    assert imports("cmd_check") == set(dag.CHECK_PATH)
    assert imports("cmd_figure") == set(dag.FIGURE_PATH)


@pytest.mark.skipif(not BUILT, reason="no results with provenance.modules_loaded (run snakemake first)")
def test_static_walk_names_only_what_jobs_load():
    """The over-approximation, result by result: every code input a job does not load is
    an option-dependent import listed in OPTION_DEPENDENT."""
    extra = {}
    for e, loaded in BUILT:
        key = f"{e.paper}/{e.result}"
        x = set(dag.result_code(e, ROOT)) - loaded - OPTION_DEPENDENT.get(key, set())
        if key == SHARD_LOADED:
            x -= _shard_loaded()
        if x:
            extra[key] = sorted(x)
    assert not extra, extra


def _loaders():
    """{file: rules whose job loaded it}, from the records (compute jobs and robustness shards)."""
    out = {}
    for e, loaded in BUILT:
        rule = "robustness_aggregate" if (e.paper, e.result) == ("robustness", "montecarlo") \
            else f"compute_{e.paper}_{e.result}"
        for f in loaded:
            out.setdefault(f, set()).add(rule)
    for s in (RESULTS / "robustness" / "montecarlo" / "shards").glob("*.json"):
        for f in json.loads(s.read_text())["provenance"].get("modules_loaded", []):
            out.setdefault(f, set()).add("robustness_shard")
    return out


def _job_stats(stdout: str) -> set:
    """Rule names of the 'Job stats' table of ``snakemake -n``."""
    lines, out, inside = stdout.splitlines(), set(), False
    for ln in lines:
        if ln.startswith("Job stats"):
            inside = True
            continue
        if inside:
            parts = ln.split()
            if not parts or parts[0] == "total":
                if out:
                    break
                continue
            if len(parts) == 2 and parts[1].isdigit():
                out.add(parts[0])
    return out


def _downstream(jobs: set) -> set:
    """``jobs`` and every compute job that reads their outputs, transitively (``needs``,
    ``inputs``; the Monte Carlo's shards read the swept designs, its aggregate the shards)."""
    from replicate.config import load_config
    from replicate.robustness import workflow as rw

    rule = {f"{e.paper}/{e.result}": f"compute_{e.paper}_{e.result}" for e in registry.entries()}
    rule["robustness/montecarlo"] = "robustness_aggregate"
    reads = {}
    for e in registry.entries():
        me = rule[f"{e.paper}/{e.result}"]
        deps = {f"{e.paper}/{n}" for n in e.needs} | {"/".join(i.split("/")[1:3]) for i in e.inputs
                                                      if i.startswith("results/")}
        for d in deps:
            reads.setdefault(rule[d], set()).add(me)
    for f in rw.result_files(load_config(ROOT / "workflow" / "config.yaml")):
        reads.setdefault(rule["/".join(f.split("/")[1:3])], set()).add("robustness_shard")
    reads.setdefault("robustness_shard", set()).add("robustness_aggregate")
    out, todo = set(), list(jobs)
    while todo:
        j = todo.pop()
        if j not in out:
            out.add(j)
            todo += reads.get(j, ())
    return out


@pytest.mark.slow
@pytest.mark.skipif(not BUILT, reason="no results with provenance.modules_loaded (run snakemake first)")
@pytest.mark.parametrize("module", ["src/replicate/forbes2011/embedding.py", "src/replicate/core/gkyp.py",
                                    "src/replicate/damaren2000/tracking.py", "src/replicate/forbes2012/hybrid_design.py"])
def test_an_edit_reruns_exactly_the_results_that_load_it(tmp_path, module):
    """On a copy of the built tree (mtimes kept), touching one module makes ``snakemake -n``
    plan exactly the jobs whose records loaded it and the jobs that read their outputs
    (plus checks, figures and the report, which follow from the DAG)."""
    import shutil

    sys.path.insert(0, str(ROOT / "tests" / "reliability"))
    from reliability_support import copy_tree, env

    tree = copy_tree(tmp_path / "t")
    shutil.copytree(RESULTS, tree / "results", copy_function=shutil.copy2)
    (tree / module).touch()
    e = env()
    e["PYTHONPATH"] = str(tree / "src")
    r = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2"], cwd=tree, capture_output=True,
                       text=True, env=e, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = {j for j in _job_stats(r.stdout) if j.startswith(("compute_", "robustness_"))}
    expect = _downstream(_loaders().get(module, set()))
    assert jobs == expect, (module, "planned but not loaded:", sorted(jobs - expect),
                            "loaded but not planned:", sorted(expect - jobs))


@pytest.mark.slow
@pytest.mark.skipif(not BUILT, reason="no results with provenance.modules_loaded (run snakemake first)")
def test_adding_a_paper_reruns_none_of_the_existing_results(tmp_path):
    """Issue 26: on a copy of the built tree, ``python -m replicate new`` then ``snakemake -n``
    plans only the new paper's jobs and the report: the registry discovers the package, and
    ``new`` edits no existing source file (only workflow/config.yaml, not a code input)."""
    import shutil

    sys.path.insert(0, str(ROOT / "tests" / "reliability"))
    from reliability_support import copy_tree, env

    tree = copy_tree(tmp_path / "t")
    shutil.copytree(RESULTS, tree / "results", copy_function=shutil.copy2)
    e = env()
    e["PYTHONPATH"] = str(tree / "src")

    def dry_run():
        r = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2"], cwd=tree, capture_output=True,
                           text=True, env=e, timeout=300)
        assert r.returncode == 0, r.stderr[-2000:]
        return _job_stats(r.stdout)

    stale = {j for j in dry_run() if j.startswith("compute_")}
    assert not stale, f"the built tree is stale (rebuild with snakemake first): {sorted(stale)}"
    r = subprocess.run([sys.executable, "-m", "replicate", "new", "demo2026"], cwd=tree, capture_output=True,
                       text=True, env=e, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = dry_run()
    new = {j for j in jobs if "demo2026" in j}
    assert new >= {"compute_demo2026_example", "compute_demo2026_example_settling", "check_demo2026_example",
                   "check_demo2026_example_settling", "figure_demo2026_example"}, sorted(jobs)
    assert jobs - new <= {"replication_report", "all"}, sorted(jobs - new)
