"""Every row of data/robustness/published.yaml and every claim of claims.yaml.

Rows about controllers whose fixture design is the paper's own (``local_controllers``:
Damaren 2000's laws, Forbes 2012's H2 and hybrid controllers) are checked against a fresh
in-process sweep at the default N (montecarlo.yaml), like Damaren's test_published.py.
Rows about the Forbes 2011 designs need the designs the Forbes 2011 results optimize
(minutes): they are checked against this checkout's results/robustness/montecarlo when it
was built with every controller, and skipped otherwise; so are the claims' verdict tests.
The per-row and per-claim tests are the shared harness's (replicate.testing): a row outside
its tolerance with a written deviation is a strict xfail; without one it fails.
"""
import pytest

from replicate.io.tables import jsonable
from replicate.robustness import params
from replicate.robustness.results import montecarlo as mc
from replicate.testing import Published

PUBLISHED = Published("robustness")
ENTRIES = PUBLISHED.entries
SWEPT = [c.name for c in params.load(PUBLISHED.data).swept]
#: the controllers of conftest.py's local_controllers (their rows are checked in-process)
LOCAL = [c for c in SWEPT if not c.startswith("forbes2011")]


@pytest.fixture(scope="module")
def values(tree, local_controllers):
    assert local_controllers == LOCAL  # the rows test_published_row checks in-process are those of the fixture's
    return {"montecarlo": jsonable(dict(mc.compute({"controllers": local_controllers},
                                                   tree / "data" / "robustness").values))}


@pytest.fixture(scope="module")
def built():
    """This checkout's sweep of every controller, if it has one (the DAG has run)."""
    out = PUBLISHED.built("montecarlo")
    if out["montecarlo"].get("controllers") != SWEPT:
        pytest.skip("results/robustness/montecarlo was built with other controllers")
    return out


def _values(e) -> str:
    return "values" if any(e["key"].startswith(c + "_") for c in LOCAL) else "built"


def test_rows_name_swept_controllers():
    assert ENTRIES, "data/robustness/published.yaml has no rows"
    assert PUBLISHED.claims, "data/robustness/claims.yaml has no claims"
    for e in ENTRIES:
        assert e["result"] == "montecarlo", e["id"]
        assert any(e["key"].startswith(c + "_") for c in SWEPT), e["id"]


test_published_row = PUBLISHED.number_test(_values)
test_claim_verdict = PUBLISHED.claim_test("built")
