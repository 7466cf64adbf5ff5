"""Each erratum of data/forbes2011/errata.yaml with a test that the printed version fails."""
import numpy as np

from replicate.core.passivity import default_grid, spr_frequency_check
from replicate.forbes2011 import controllers, design, table2
from replicate.params import load_yaml

DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "forbes2011"

PAPER = (DATA.parents[1] / ".." / "shared" / "papers" / "forbes2011_optimal_spr_controllers.txt")


def test_errata_file():
    errata = load_yaml(DATA / "errata.yaml")
    ids = {e["id"] for e in errata}
    assert {"state_space_form_eq5", "definition_2_1_reference", "weak_spr_grid_wording", "table3_second_moment"} <= ids
    for e in errata:
        assert set(e) == {"id", "source", "printed", "right", "evidence"}


def test_grid_only_check_misses_violation(M, P):
    # printed: Re g > 0 checked on N points per decade; one optimizer round on that grid
    # leaves Re g(j w) < 0 between the points (near 75 rad/s)
    r = P.table2[2]
    om = table2.optimizer_grid(P)
    d = design.optimize_ritz(M, np.array(list(r.h) + [r.a, r.Kp]), om, margin=P.optimizer.spr_margin, rounds=1)
    g, _ = controllers.ritz_freq(d.x[-2], d.x[:-2], om)
    assert np.all(g.real > 0)  # the grid the optimizer saw says SPR
    c = controllers.ritz(d.x[-2], d.x[:-2])
    f = spr_frequency_check(c.Ac, c.Bc, c.Cc, default_grid(1e-4, 1e7, 200))
    assert not f.is_spr and f.min_re < 0  # it is not


def test_eq5_is_a_transfer_function_not_the_plant(M):
    # printed: "the single-link manipulator can be represented in the state-space form of Eq. (5)";
    # Eq. (5) is the third-order controller g(s), the plant (order 6) has the form of Eq. (4)
    c = controllers.marquez_damaren(3.0, 3.0, 1.0, 1.0, 0.0, 1.0)
    assert c.Ac.shape == (3, 3) and M.plant(1.0).A.shape == (6, 6)


def test_table3_second_moment():
    h, w, printed = 0.050, 0.004, 5.2083e-10
    assert abs(h * w ** 3 / 12 - printed) / printed > 0.4  # the printed I is not h w^3 / 12
    assert abs(h * 0.005 ** 3 / 12 - printed) / printed < 1e-4  # it is with w = 5 mm
