from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2011"


@pytest.fixture(scope="session")
def P():
    from replicate.forbes2011.params import load

    return load(DATA)


@pytest.fixture(scope="session")
def M(P):
    from replicate.forbes2011.model import Model

    return Model(P.link, P.disc, P.mu, P.weights)


def _compute(names, data=DATA):
    """Results of ``names`` (registry order, each computed once, its ``needs`` from the earlier ones)."""
    import importlib

    from replicate.forbes2011 import RESULTS
    from replicate.io.tables import jsonable

    out, vals = {}, {}
    for e in RESULTS:
        if e.result not in names:
            continue
        mod = importlib.import_module(e.module)
        r = mod.compute({}, data, {n: vals[n] for n in e.needs}) if e.needs else mod.compute({}, data)
        out[e.result] = r
        vals[e.result] = jsonable(dict(r.values))
    return out


SINGLE = ("model", "calibration", "table2", "third_order", "full_order", "h2_optimal", "ritz_escape", "ordering",
          "weights_sensitivity", "design_spread")
TWOLINK = ("twolink_model", "twolink_decoupled", "table4", "twolink_full_order", "twolink_ordering",
           "twolink_tracking")


@pytest.fixture(scope="session")
def single_results():
    """Every single-link result, computed once per session (about 25 s)."""
    return _compute(SINGLE)


@pytest.fixture(scope="session")
def twolink_results():
    """Every two-link result, computed once per session (about 90 s: slow tests only)."""
    return _compute(TWOLINK)
