from pathlib import Path

import pytest

from replicate.testing import compute_results

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2011"


@pytest.fixture(scope="session")
def P():
    from replicate.forbes2011.params import load

    return load(DATA)


@pytest.fixture(scope="session")
def M(P):
    from replicate.forbes2011.model import Model

    return Model(P.link, P.disc, P.mu, P.weights)


SINGLE = ("model", "calibration", "table2", "third_order", "full_order", "h2_optimal", "ritz_escape", "ordering",
          "weights_sensitivity", "design_spread", "near_optimal")
TWOLINK = ("twolink_model", "twolink_decoupled", "table4", "twolink_full_order", "twolink_ordering",
           "twolink_tracking")


@pytest.fixture(scope="session")
def single_results():
    """Every single-link result, computed once per session (about 25 s)."""
    return compute_results("forbes2011", DATA.parents[1], SINGLE)


@pytest.fixture(scope="session")
def twolink_results():
    """Every two-link result, computed once per session (about 90 s: slow tests only)."""
    return compute_results("forbes2011", DATA.parents[1], TWOLINK)
