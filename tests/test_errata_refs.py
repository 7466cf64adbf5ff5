"""Every erratum's ``test:`` names a test function that exists (the test that shows the
printed form failing), and Damaren 2000's errata all carry one (issue 11)."""
from pathlib import Path

import pytest

from replicate import registry
from replicate.paperdata import erratum_test_problem, load_errata

ROOT = Path(__file__).resolve().parents[1]
ERRATA = [(p, e) for p in registry.papers() for e in load_errata(ROOT / "data" / p / "errata.yaml")]


@pytest.mark.parametrize("paper, erratum", [pytest.param(p, e, id=f"{p}-{e['id']}") for p, e in ERRATA if "test" in e])
def test_erratum_test_exists(paper, erratum):
    assert erratum_test_problem(erratum["test"], ROOT) is None, (paper, erratum["id"], erratum["test"])


def test_damaren2000_errata_each_name_their_test():
    mine = [e for p, e in ERRATA if p == "damaren2000"]
    assert len(mine) >= 8
    assert all("test" in e for e in mine), [e["id"] for e in mine if "test" not in e]
