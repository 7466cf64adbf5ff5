"""Every row of data/robustness/published.yaml against a fresh in-process sweep (like
Damaren's test_published.py): the nominal-stability claims of Damaren 2000 and Forbes 2012
that the Monte Carlo re-tests on the unperturbed plant.

The rows name controllers whose fixture design is the paper's own (``local_controllers`` of
tests/robustness/conftest.py: Damaren 2000's laws, Forbes 2012's H2 and hybrid controllers),
so the sweep runs here with a few samples; the nominal keys do not depend on N.
A row outside its tolerance with a written deviation is a strict xfail; without one it fails.
"""
from pathlib import Path

import pytest

from replicate.check import check_entry, load_published, pick
from replicate.io.tables import jsonable
from replicate.robustness.results import montecarlo as mc

DATA = Path(__file__).resolve().parents[2] / "data" / "robustness"
ENTRIES = load_published(DATA / "published.yaml")


@pytest.fixture(scope="module")
def values(tree, local_controllers):
    return jsonable(dict(mc.compute({"n_samples": 4, "controllers": local_controllers},
                                    tree / "data" / "robustness").values))


def _param(e):
    marks = [pytest.mark.xfail(strict=True, reason=f"known deviation: {' '.join(e['deviation'].split())[:200]}")] \
        if str(e.get("deviation", "")).strip() else []
    return pytest.param(e, marks=marks, id=e["id"])


def test_every_row_names_a_local_controller(local_controllers):
    # a row about another controller would test the fixture's stand-in design, not the paper's
    assert ENTRIES, "data/robustness/published.yaml has no rows"
    for e in ENTRIES:
        assert e["result"] == "montecarlo", e["id"]
        assert any(e["key"].startswith(c + "_nominal") for c in local_controllers), e["id"]


@pytest.mark.parametrize("e", [_param(e) for e in ENTRIES])
def test_published_row(values, e):
    row = check_entry(e, pick(values, e))
    assert row["status"] == "reproduced", f"{e['id']}: {row}"
