"""Every row of data/robustness/published.yaml and every claim of claims.yaml.

Rows about controllers whose fixture design is the paper's own (``local_controllers``:
Damaren 2000's laws, Forbes 2012's H2 and hybrid controllers) are checked against a fresh
in-process sweep at the default N (montecarlo.yaml), like Damaren's test_published.py.
Rows about the Forbes 2011 designs need the designs the Forbes 2011 results optimize
(minutes): they are checked against this checkout's results/robustness/montecarlo when it
was built with every controller, and skipped otherwise; so is the claims' verdict test.
A row outside its tolerance with a written deviation is a strict xfail; without one it fails.
"""
import json
from pathlib import Path

import pytest

from replicate.check import check_entry, load_published, pick
from replicate.claims import load_claims, verdict
from replicate.io.tables import jsonable
from replicate.robustness.results import montecarlo as mc

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "robustness"
ENTRIES = load_published(DATA / "published.yaml")
CLAIMS = load_claims(DATA / "claims.yaml", {e["id"] for e in ENTRIES})
BUILT = ROOT / "results" / "robustness" / "montecarlo" / "summary.json"


def _local(e, local) -> bool:
    return any(e["key"].startswith(c + "_") for c in local)


@pytest.fixture(scope="module")
def values(tree, local_controllers):
    return jsonable(dict(mc.compute({"controllers": local_controllers}, tree / "data" / "robustness").values))


@pytest.fixture(scope="module")
def built():
    """This checkout's sweep of every controller, if it has one (the DAG has run)."""
    from replicate.robustness import params

    want = [c.name for c in params.load(DATA).swept]
    if not BUILT.is_file():
        pytest.skip("results/robustness/montecarlo not built")
    doc = json.loads(BUILT.read_text())
    if doc.get("status") != "ok" or doc["values"].get("controllers") != want:
        pytest.skip("results/robustness/montecarlo was built with other controllers")
    return doc["values"]


def _param(e):
    marks = [pytest.mark.xfail(strict=True, reason=f"known deviation: {' '.join(e['deviation'].split())[:200]}")] \
        if str(e.get("deviation", "")).strip() else []
    return pytest.param(e, marks=marks, id=e["id"])


def test_rows_name_swept_controllers():
    from replicate.robustness import params

    names = [c.name for c in params.load(DATA).swept]
    assert ENTRIES, "data/robustness/published.yaml has no rows"
    for e in ENTRIES:
        assert e["result"] == "montecarlo", e["id"]
        assert any(e["key"].startswith(c + "_") for c in names), e["id"]


@pytest.mark.parametrize("e", [_param(e) for e in ENTRIES])
def test_published_row(request, values, local_controllers, e):
    if _local(e, local_controllers):
        src = values
    else:
        src = request.getfixturevalue("built")
    row = check_entry(e, pick(src, e))
    assert row["status"] == "reproduced", f"{e['id']}: {row}"


def test_claims_verdicts_are_the_recorded_ones(built):
    status = {e["id"]: check_entry(e, pick(built, e))["status"] for e in ENTRIES}
    kinds = {e["id"]: e["kind"] for e in ENTRIES}
    assert CLAIMS, "data/robustness/claims.yaml has no claims"
    for c in CLAIMS:
        v, why = verdict(c, status, kinds)
        assert v == c["verdict"], f"{c['id']}: computed {v} ({why}), recorded {c['verdict']}"
