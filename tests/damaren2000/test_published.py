"""Every number of data/damaren2000/published.yaml against a fresh in-process computation.

A number outside its tolerance with a written deviation is a strict xfail carrying that
reason (visible with -ra in every test run); without one it fails.
"""
from pathlib import Path

import pytest

from replicate.check import check_entry, load_published
from replicate.damaren2000 import fig4, fig5, fig6, modal, table2
from replicate.io.tables import jsonable

DATA = Path(__file__).resolve().parents[2] / "data" / "damaren2000"
ENTRIES = load_published(DATA / "published.yaml")


@pytest.fixture(scope="module")
def values():
    t2 = jsonable(dict(table2.compute({}, DATA).values))
    needs = {"table2": t2}
    out = {"model": modal.compute({}, DATA).values, "table2": t2}
    for name, mod in (("fig4", fig4), ("fig5", fig5), ("fig6", fig6)):
        out[name] = mod.compute({"periods": 5}, DATA, needs).values
    return {k: jsonable(dict(v)) for k, v in out.items()}


def _pick(v, e):
    v = v[e["key"]]
    idx = e.get("index")
    for j in [] if idx is None else ([idx] if isinstance(idx, int) else idx):
        v = v[j]
    return v


def _param(e):
    marks = [pytest.mark.xfail(strict=True, reason=f"known deviation: {' '.join(e['deviation'].split())[:200]}")] \
        if str(e.get("deviation", "")).strip() else []
    return pytest.param(e, marks=marks, id=e["id"])


@pytest.mark.parametrize("e", [_param(e) for e in ENTRIES])
def test_published_number(values, e):
    row = check_entry(e, _pick(values[e["result"]], e))
    assert row["status"] == "reproduced", (e["id"], row["reproduced"], e["value"], e["tolerance"])
