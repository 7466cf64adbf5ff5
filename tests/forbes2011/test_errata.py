"""Each erratum of data/forbes2011/errata.yaml with a test that the printed version fails."""
import re

import numpy as np

from replicate.core.passivity import certify_spr, default_grid
from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize
from replicate.forbes2011.results import table2  # noqa: F401
from replicate.params import load_yaml

DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "forbes2011"


def test_errata_file():
    doc = load_yaml(DATA / "errata.yaml")
    errata = doc["errata"]
    ids = {e["id"] for e in errata}
    assert {"state_space_form_eq5", "definition_2_1_reference", "definition_2_2_reference", "two_orders_of_magnitude",
            "table3_second_moment"} <= ids
    for e in errata:
        assert {"id", "source", "printed", "right", "evidence"} <= set(e) <= {"id", "source", "printed", "right",
                                                                               "evidence", "test"}
    # the grid wording is a methodological remark, not an erratum (issue 12)
    assert [n["id"] for n in doc["notes"]] == ["weak_spr_grid_wording"] and "weak_spr_grid_wording" not in ids


def test_definition_numbers(paper_text):
    # printed: "Definition 2.1" (Secs. 5.1, 5.2) and "Definition 2.2" (Sec. 5.3); Sec. 2 has Definitions 1 and 2
    # (skipped where the paper text is not beside the checkout)
    text = paper_text("forbes2011_optimal_spr_controllers.txt")
    assert "Definition 2.2" in text and "Definition 2.1" in text
    sec2 = text[:text.index("Definition 2.1")]  # Secs. 1-4: where the definitions are stated
    stated = set(re.findall(r"Definition (\d+(?:\.\d+)?)", sec2))
    assert stated == {"1", "2"}  # no Definition 2.1 or 2.2 is ever stated


def test_two_orders_of_magnitude():
    # printed: the decoupled J2 is "two orders of magnitude greater" than both other designs
    dec, ritz5, full = 5538.3361, 99.0982, 80.9141
    assert 55 < dec / ritz5 < 57 and 68 < dec / full < 69  # 1.7-1.8 orders, not 2
    assert np.log10(dec / ritz5) < 1.75 and np.log10(dec / full) < 1.85


def test_grid_only_check_misses_violation(P):
    # printed: Re g > 0 "checked at N logarithmically spaced points within each decade". A
    # narrow dip between two points of the optimizer's grid passes that check and is not SPR:
    # g = 1/(s + 1) - eps 2 zeta w0 s / (s^2 + 2 zeta w0 s + w0^2), w0 between grid points
    om = table2.optimizer_grid(P)
    w0 = np.sqrt(om[80] * om[81])
    zeta, eps = 1e-4, 2.0 / (1 + w0 ** 2)
    from scipy.signal import tf2ss

    num = np.polysub(np.polymul([1.0], [1.0, 2 * zeta * w0, w0 ** 2]), np.polymul([eps * 2 * zeta * w0, 0.0], [1.0, 1.0]))
    den = np.polymul([1.0, 1.0], [1.0, 2 * zeta * w0, w0 ** 2])
    A, B, C, _ = tf2ss(num, den)
    on_grid = certify_spr(A, B, C, om)
    assert on_grid.frequency_spr  # the grid the optimizer sees says SPR
    dense = certify_spr(A, B, C, default_grid(1e-4, 1e7, 2000))
    assert not dense.frequency_spr and dense.min_hermitian_part < 0  # it is not
    # the exchange step of optimize_ritz is what closes this gap (optimize._ritz_violations)
    assert optimize._ritz_violations is not None


def test_eq5_is_a_transfer_function_not_the_plant(M):
    # printed: "the single-link manipulator can be represented in the state-space form of Eq. (5)";
    # Eq. (5) is the third-order controller g(s), the plant (order 6) has the form of Eq. (4)
    c = controllers.marquez_damaren(3.0, 3.0, 1.0, 1.0, 0.0, 1.0)
    assert c.Ac.shape == (3, 3) and M.plant(1.0).A.shape == (6, 6)


def test_table3_second_moment():
    h, w, printed = 0.050, 0.004, 5.2083e-10
    assert abs(h * w ** 3 / 12 - printed) / printed > 0.4  # the printed I is not h w^3 / 12
    assert abs(h * 0.005 ** 3 / 12 - printed) / printed < 1e-4  # it is with w = 5 mm
