"""The registered single-link results: summary keys the report reads, ordering of the
designs, SPR certificates, robustness (each compute runs once per session)."""
import numpy as np
import pytest


@pytest.fixture(scope="module")
def res(single_results):
    return single_results  # computed once per session (conftest), shared with test_published


def test_designs_spr_and_h2_not(res):
    """Under the primary weights every constrained design (Table 2 n = 1..5, Secs. 5.1 and
    5.3) carries an SPR certificate, the SPR designs' J2 lie within 5 % of the printed
    2.80-2.92 range (published.yaml checks each row at its own tolerance), and the H2
    optimum's certificate is the calibration's flag for the primary (SPR under the tip-force
    primary of issue 29: the deviation of row h2_not_spr, finding weights_unprinted)."""
    t2 = res["table2"].values
    assert t2["spr_certified"] == [True] * 5
    for name in ("third_order", "full_order"):
        assert res[name].values["spr_certified"] is True
        assert 0.95 * 2.8049 < res[name].values["J2"] < 1.05 * 2.8293
    cal = res["calibration"].values
    assert res["h2_optimal"].values["is_spr"] is cal["families"][cal["primary"]]["h2_optimum_spr"]
    assert all(0.95 * 2.80 < J < 1.05 * 2.92 for J in t2["J2_optimized"])


def test_premise(res):
    v = res["model"].values
    assert v["pr_at_mu08"] is True and v["pr_at_mu1"] is False
    assert v["plant_order"] == 6


def test_order_evolution(res):
    v = res["table2"].values
    J = np.array(v["J2_optimized"])
    assert np.all(np.diff(J) <= 1e-9 * J[:-1])  # never worse with n (up to Lyapunov round-off ~1e-10)
    assert np.all(J <= np.array(v["J2_at_published"]))  # not worse than printed, same weights
    assert all(v["spr_certified"]) and all(v["converged"])
    assert res["table2"].status == "ok"


def test_h2_is_lower_bound_and_spr_designs_robust(res):
    J_h2 = res["h2_optimal"].values["J2"]
    best_spr = min(res["table2"].values["J2_optimized"] + [res["third_order"].values["J2"],
                                                           res["full_order"].values["J2"]])
    assert J_h2 < best_spr
    # over the (tip mass, EI) grid every SPR design stays stable
    for name, key in (("table2", "robustness_map_n5"), ("third_order", "robustness_map"),
                      ("full_order", "robustness_map")):
        sa = np.array(res[name].values[key]["spectral_abscissa"])
        assert np.all(sa < 0)


def test_weights_sensitivity(res):
    v = res["weights_sensitivity"].values
    assert v["spr_designs_always_stable"]
    pos = next(s for s in v["sets"] if s["family"] == "torque + rate noise + position noise")
    assert not pos["h2_is_spr"] and pos["h2_unstable_cells"] > 0  # the paper's claim under these weights
    assert v["h2_is_spr_under_chosen_weights"] == res["h2_optimal"].values["is_spr"]


def test_tip_mass_perturbation_stable(res):
    for name in ("third_order", "full_order"):
        v = res[name].values
        assert v["tip_mass_x1.5"]["stable"] and v["nominal"]["stable"]
    for d in res["table2"].values["optimized"]:
        assert d["tip_mass_x1.5"]["stable"]


def test_dc_gain_about_10_db(res):
    """'approximately 10 dB' (Secs. 5.1.1, 5.3.1): the third-order design within 5 % (row
    third_order_dc); the full-order design, at the H2 optimum under the primary, is lower
    (row full_order_dc, a deviation), but both are positive and below 15 dB."""
    assert abs(res["third_order"].values["dc_gain_db"] - 10.0) < 0.5
    assert 0 < res["full_order"].values["dc_gain_db"] < 15


def test_series_and_systems(res):
    r = res["third_order"]
    (s,) = r.series
    assert set(s.channels) == {"/nominal", "/tip_mass_x1p5"}
    assert abs(s.channels["/nominal"]["rho"][0] - np.pi / 4) < 1e-12
    assert set(r.systems) == {"plant", "controller", "closed_loop"}
    assert len(res["table2"].systems["designs"]) == 5
