"""The Fig. 4-6 results compute end to end from a Table 2 calibration (Entry.needs)."""
import pytest

from replicate.damaren2000.results import fig4, fig5, fig6

NEEDS = {"table2": {"zeta_calibrated": 0.0115}}


@pytest.mark.parametrize("mod", [fig4, fig5, fig6], ids=lambda m: m.__name__.rsplit(".", 1)[-1])
def test_result_computes(mod, damaren_data):
    r = mod.compute({"periods": 2}, damaren_data, NEEDS)
    assert r.status == "ok"
    assert set(r.units) <= set(r.values) | {"tip_error_peak_pd_deg"}
    assert all(s.t.size == int(round(2 * 2.0 / 0.003536)) for s in r.series)


def test_fig6_within_12_deg(damaren_data):
    v = fig6.compute({"periods": 3}, damaren_data, NEEDS).values
    assert v["tip_error_peak_steady_deg"] <= 12.5 and v["rho_mu_error_smaller"] is True
    assert v["zeta"] == 0.0115
