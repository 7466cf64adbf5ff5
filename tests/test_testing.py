"""replicate.testing, the shared harness of every tests/<paper>/test_published.py.

A paper ``x`` of three rows (one with a written deviation), two claims and one erratum in a
temporary tree: the harness's tests pass and xfail where they should, fail where the run
contradicts the files (a wrong number, a reproduced deviation: strict, a changed verdict,
an erratum without its test), skip while a result is not built, and keep the row and claim
ids. Only ``replicate.testing`` imports pytest.
"""
import ast
import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from replicate.testing import HarnessError, Published, deviation_reason

ROOT = Path(__file__).resolve().parents[1]


def _row(id_, value, **extra):
    return {"id": id_, "result": "res", "key": id_, "quantity": id_, "value": value, "printed": str(value),
            "source": "Table 1", "kind": "prediction", "tolerance": {"abs": 0.01, "rel": 0},
            "reason": "printed to two decimals", **extra}


ROWS = [_row("r1", 1.0), _row("r2", 2.0, deviation="the run gives 3.0:\n  a known deviation"), _row("r3", 5.0)]
CLAIMS = [{"id": "c1", "claim": "r1 and r3", "source": "Sec. 1", "evidence": ["r1", "r3"], "verdict": "reproduced"},
          {"id": "c2", "claim": "r2", "source": "Sec. 2", "evidence": ["r2"], "verdict": "not reproduced"}]
ERRATA = [{"id": "E1", "source": "eq. (1)", "printed": "a", "right": "b", "evidence": "arithmetic",
           "test": "tests/x/test_errata.py::test_e1"}]
#: what the run gives: r2 outside its tolerance (the deviation)
RUN = {"r1": 1.0, "r2": 3.0, "r3": 5.0}

TEST_PUBLISHED = '''
import json
from pathlib import Path

import pytest

from replicate.testing import Published

PUBLISHED = Published("x", root=Path(__file__).resolve().parents[2])


@pytest.fixture(scope="module")
def values():
    return {"res": json.loads((PUBLISHED.root / "run.json").read_text())}


test_published_number = PUBLISHED.number_test("values", lambda e: [pytest.mark.slow] if e["id"] == "r3" else [])
test_claim_verdict = PUBLISHED.claim_test("values")
test_on_built = PUBLISHED.number_test("built_values")
'''


def _tree(tmp_path, rows=ROWS, claims=CLAIMS, errata=ERRATA, run=RUN) -> Path:
    root = tmp_path / "tree"
    (root / "data" / "x").mkdir(parents=True)
    (root / "tests" / "x").mkdir(parents=True)
    for name, doc in (("published", {"paper": "x", "entries": rows}), ("claims", {"paper": "x", "claims": claims}),
                      ("errata", {"errata": errata})):
        (root / "data" / "x" / f"{name}.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    (root / "run.json").write_text(json.dumps(run))
    (root / "tests" / "conftest.py").write_text('pytest_plugins = ["replicate.testing"]\n')
    (root / "tests" / "x" / "test_published.py").write_text(TEST_PUBLISHED)
    (root / "tests" / "x" / "test_errata.py").write_text("def test_e1():\n    pass\n")
    return root


def _pytest(root: Path, *args) -> dict:
    """``{test id: outcome}`` of a pytest run in ``root``, and the output under ``"output"``."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    env.pop("REPLICATE_ROOT", None)
    r = subprocess.run([sys.executable, "-m", "pytest", "-v", "-rA", "-p", "no:cacheprovider",
                        "-o", "markers=slow: slow", *args, "tests/x/test_published.py"],
                       cwd=root, capture_output=True, text=True, env=env, timeout=120)
    out = {m.group(1): m.group(2) for m in re.finditer(r"^tests/x/\S+::(\S+) (PASSED|FAILED|XFAIL|XPASS|SKIPPED|ERROR)",
                                                       r.stdout, flags=re.M)}
    out["output"] = r.stdout + r.stderr
    return out


def test_rows_and_claims_pass_xfail_and_skip_by_id(tmp_path):
    root = _tree(tmp_path)
    got = _pytest(root)
    assert {k: v for k, v in got.items() if k != "output"} == {
        "test_published_number[r1]": "PASSED", "test_published_number[r2]": "XFAIL",
        "test_published_number[r3]": "PASSED", "test_claim_verdict[c1]": "PASSED",
        "test_claim_verdict[c2]": "PASSED", "test_on_built[r1]": "SKIPPED", "test_on_built[r2]": "SKIPPED",
        "test_on_built[r3]": "SKIPPED"}, got["output"]
    assert "known deviation: the run gives 3.0: a known deviation" in got["output"]
    assert "results/x/res not built (run snakemake first)" in got["output"]
    deselected = _pytest(root, "-m", "not slow")  # marks= reaches the row's test
    assert "test_published_number[r3]" not in deselected and "test_published_number[r1]" in deselected


def test_a_wrong_number_a_reproduced_deviation_and_a_changed_verdict_fail(tmp_path):
    got = _pytest(_tree(tmp_path, run={"r1": 1.5, "r2": 2.0, "r3": 5.0}))
    assert got["test_published_number[r1]"] == "FAILED"  # outside its tolerance, no deviation written
    assert got["test_published_number[r2]"] == "FAILED" and "[XPASS(strict)]" in got["output"]  # strict
    assert got["test_claim_verdict[c1]"] == "FAILED" and "computed 'not reproduced'" in got["output"]
    assert got["test_claim_verdict[c2]"] == "FAILED" and "recorded 'not reproduced'" in got["output"]


def test_built_values_read_the_summaries_and_a_failed_one_fails(tmp_path):
    root = _tree(tmp_path)
    summary = root / "results" / "x" / "res" / "summary.json"
    summary.parent.mkdir(parents=True)
    doc = {"paper": "x", "result": "res", "status": "ok", "message": "", "values": RUN, "units": {}}
    summary.write_text(json.dumps(doc))
    got = _pytest(root)
    assert (got["test_on_built[r1]"], got["test_on_built[r2]"], got["test_on_built[r3]"]) == (
        "PASSED", "XFAIL", "PASSED"), got["output"]
    summary.write_text(json.dumps(dict(doc, status="failed", message="solver diverged", values={})))
    got = _pytest(root)
    assert got["test_on_built[r1]"] == "FAILED"
    assert "results/x/res: built with status failed: solver diverged" in got["output"]


def test_param_and_the_tests_keep_ids_and_strict_xfail(tmp_path):
    pub = Published("x", root=_tree(tmp_path))
    assert [p.id for p in (pub.param(e) for e in pub.entries)] == ["r1", "r2", "r3"]
    (mark,) = pub.param(pub.by_id["r2"]).marks
    assert mark.name == "xfail" and mark.kwargs == {"strict": True, "reason": deviation_reason(pub.by_id["r2"])}
    assert not pub.param(pub.by_id["r1"]).marks and deviation_reason(pub.by_id["r1"]) is None
    assert deviation_reason({"deviation": "x" * 300}) == "known deviation: " + "x" * 200
    one, two = pub.number_test(), pub.number_test()
    assert one is not two and len(one.pytestmark) == len(two.pytestmark) == 1  # marks never accumulate
    assert [p.id for p in pub.claim_test().pytestmark[0].args[1]] == ["c1", "c2"]
    assert pub.verdict(pub.claims[0], {"res": RUN}) == ("reproduced", "every evidence row reproduced")
    with pytest.raises(HarnessError, match="row 'r1' names result 'res', which the values fixture does not hold"):
        pub.status(pub.by_id["r1"], {"other": {}})


def test_a_claim_with_readings_has_its_primary_readings_verdict(tmp_path):
    """As claims.evaluate (the report): the primary reading decides, whatever the other reading gives."""
    readings = {"id": "c3", "claim": "r1 or r2", "source": "Sec. 3", "evidence": ["r1", "r2"],
                "choices": {"as printed": {"rows": ["r2"], "reading": True},
                            "what-if": {"rows": ["r1"], "reading": True}},
                "primary": "as printed", "primary_why": "the paper's own value", "verdict": "not reproduced"}
    pub = Published("x", root=_tree(tmp_path, claims=CLAIMS + [readings]))
    got, why = pub.verdict(pub.claims[2], {"res": RUN})
    assert got == "not reproduced" and "r2" in why  # without the readings rule: 'depends'
    primary = dict(readings, primary="what-if")
    pub = Published("x", root=_tree(tmp_path / "b", claims=CLAIMS + [primary]))
    assert pub.verdict(pub.claims[2], {"res": RUN})[0] == "reproduced"


def test_errata_problems(tmp_path):
    root = _tree(tmp_path, errata=ERRATA + [{"id": "E2", "source": "s", "printed": "p", "right": "r",
                                              "evidence": "e"}])
    pub = Published("x", root=root)
    assert pub.errata_problems() == ["erratum 'E2' names no test (test: tests/x/test_errata.py::test_<name>)"]
    assert pub.errata_problems(every=False) == []
    (root / "tests" / "x" / "test_errata.py").write_text("def test_other():\n    pass\n")
    assert pub.errata_problems(every=False) == ["erratum 'E1': tests/x/test_errata.py has no test function test_e1"]
    assert pub.errata_problems("test_other.py", every=False) == [
        "erratum 'E1': test 'tests/x/test_errata.py::test_e1' is not in tests/x/test_other.py"]
    test = pub.errata_test()
    with pytest.raises(AssertionError, match="names no test"):
        test()


def test_bad_input_is_one_line(tmp_path):
    with pytest.raises(Exception, match="no such file") as exc:
        Published("nope", root=tmp_path)
    assert "\n" not in str(exc.value)
    root = _tree(tmp_path)
    (root / "tests" / "x" / "test_published.py").write_text(
        "test_bare = __import__('replicate.testing').testing.Published('x', root='.').number_test()\n"
        "def test_needs_published(paper_values):\n    pass\n")
    got = _pytest(root)
    assert got["test_needs_published"] == "ERROR"
    assert "the harness's fixtures need exactly one replicate.testing.Published in the module, found 0" in got["output"]


def test_only_replicate_testing_imports_pytest():
    """No other module of the package imports pytest, at import time or in a function."""
    found = []
    for path in sorted((ROOT / "src" / "replicate").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            if any(n.split(".")[0] in ("pytest", "_pytest") for n in names):
                found.append(path.relative_to(ROOT).as_posix())
    assert sorted(set(found)) == ["src/replicate/testing.py"]
    code = textwrap.dedent("""
        import sys
        import replicate.check, replicate.claims, replicate.registry, replicate.report, replicate.scaffold
        import replicate.cli, replicate.damaren2000, replicate.forbes2011, replicate.forbes2012
        assert not {"pytest", "_pytest"} & set(sys.modules), sorted(m for m in sys.modules if "pytest" in m)
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert r.returncode == 0, r.stderr[-2000:]
