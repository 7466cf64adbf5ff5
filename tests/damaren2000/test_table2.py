"""Table 2: mu* reproduced, the sampled-data mu_cr calibrated/predicted."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.check import check_entry, load_published, plain
from replicate.damaren2000.results import table2
from replicate.damaren2000.params import load


@pytest.fixture(scope="module")
def result(damaren_data):
    return table2.compute({}, damaren_data)


@pytest.fixture(scope="module")
def published(damaren_data):
    return [e for e in load_published(damaren_data / "published.yaml") if e["result"] == "table2"]


def test_mu_star_all_rows(result, published):
    for e in published:
        if e["key"] == "mu_star":
            assert check_entry(plain(e), result.values["mu_star"][e["index"]])["status"] == "reproduced", e["id"]


def test_mu_cr_calibration_rows_within_tolerance(result, published):
    for e in published:
        if e["key"] == "mu_cr" and e["index"] in table2.CALIBRATION_ROWS:
            assert check_entry(plain(e), result.values["mu_cr"][e["index"]])["status"] == "reproduced", e["id"]


def test_mu_cr_predictions_known_deviations_are_explained(result, published):
    """Every predicted row is either within tolerance or carries a written deviation."""
    for e in published:
        if e["key"] == "mu_cr" and e["index"] not in table2.CALIBRATION_ROWS:
            row = check_entry(plain(e), result.values["mu_cr"][e["index"]])
            assert row["status"] in ("reproduced", "deviation"), e["id"]
            if row["status"] == "deviation":
                print(f"known deviation {e['id']}: {row['reproduced']:.3f} vs {e['value']}")


def test_conservative(result):
    """mu* <= mu_cr in every row (Sec. 5)."""
    assert result.values["mu_star_le_mu_cr"] is True
    assert np.all(np.array(result.values["mu_cr"]) >= np.array(result.values["mu_star"]) - 1e-9)


def test_undamped_zero_delay_is_a_knife_edge(damaren_data):
    """Undamped with zero delay the nominal row has no stable mu, but only just: one sample
    of delay, or a damping ratio of 2e-4, gives it a stable interval (not the reason for the
    damping; that is mode 1, test_undamped_boundary_is_mode1_passivity_limit)."""
    P = load(damaren_data)
    (iv, m), = table2.sweep(P.table2[:1], P.controller, 0.0)
    assert iv == [] and m is None
    (iv1, m1), = table2.sweep(P.table2[:1], P.controller, 0.0, delay=1)
    assert m1 is not None
    (ivz, mz), = table2.sweep(P.table2[:1], P.controller, 2e-4)
    assert mz is not None


def test_undamped_boundary_is_mode1_passivity_limit(result):
    """With the knife-edge removed (one sample of delay) the undamped boundary is the mode-1
    passivity limit, below the measured mu_cr of rows 2-5: why damping is needed."""
    v = result.values
    assert_allclose(v["mu_cr_undamped_delay1"], v["mu_passive_limit"], atol=1e-4)
    assert all(u < m for u, m in zip(v["mu_cr_undamped_delay1"][1:5], v["mu_cr_measured"][1:5]))


def test_mu_cr_lower():
    assert table2.mu_cr_lower([[0.0, 0.5]], 0.4) is None
    assert table2.mu_cr_lower([[0.1, 0.2], [0.3, 0.9]], 0.5) == 0.3
    assert table2.mu_cr_lower([], 0.5) is None


def test_tolerance_from_residuals():
    sd, tol = table2.tolerance_from_residuals([0.003, -0.003, 0.003, -0.003, 0.0])
    assert_allclose(sd, 0.003, rtol=1e-12)  # sqrt(4 * 9e-6 / 4)
    assert tol == pytest.approx(0.006)
    assert table2.tolerance_from_residuals([0.0031, 0.0031])[1] == pytest.approx(0.009)  # 2 x 0.00438 -> up


def test_choices_refit_each_and_report_statuses(result):
    v = result.values
    assert set(v["zeta_by_choice"]) == set(table2.CHOICES)
    assert v["zeta_by_choice"][v["choice_chosen"]] == v["zeta_calibrated"]
    assert v["mu_cr_by_choice"][v["choice_chosen"]] == v["mu_cr"]
    assert v["status_changed_rows_by_choice"][v["choice_chosen"]] == []
    assert all(len(x) == 10 for x in v["status_by_choice"].values())


def test_continuous_undamped_boundary_is_passivity_limit(result):
    assert_allclose(result.values["mu_cr_continuous_undamped"], result.values["mu_passive_limit"], atol=1e-4)


def test_zeta_calibrated_plausible(result):
    assert 0.001 < result.values["zeta_calibrated"] < 0.05


def test_stable_intervals_bisection():
    iv = table2.stable_intervals(lambda mu: (mu - 0.3) * (mu - 0.7), grid=np.linspace(0, 1, 11))
    assert_allclose(iv, [[0.3, 0.7]], atol=2e-5)
    assert table2.mu_cr(iv, 0.5) == pytest.approx(0.7, abs=2e-5)
    assert table2.mu_cr(iv, 0.2) is None


def test_local_search_agrees_with_interval_map(damaren_data):
    """mu_cr_local (used for calibration and sensitivity) equals mu_cr of the full map."""
    P = load(damaren_data)
    full = table2.sweep(P.table2, P.controller, 0.0115)
    local = table2.sweep(P.table2, P.controller, 0.0115, intervals=False)
    for (_, a), (_, b) in zip(full, local):
        assert a == pytest.approx(b, abs=2e-5)


def test_inertia_loop_threshold_is_jury_closed_form():
    """The zero-delay threshold (2 - r)/(2 + r) is where the cubic's roots cross the unit
    circle; with one sample of delay and r -> 0 the threshold tends to sqrt(2) - 1."""
    from replicate.damaren2000 import model

    for r in (1e-3, 0.03, 0.2):
        b = model.inertia_loop_rate_limit(r, 0)
        inside = np.max(np.abs(np.roots(model.inertia_loop_polynomial(0.999 * b, r, 0))))
        outside = np.max(np.abs(np.roots(model.inertia_loop_polynomial(1.001 * b, r, 0))))
        assert inside < 1.0 < outside, r
    assert model.inertia_loop_rate_limit(1e-6, 1) == pytest.approx(np.sqrt(2) - 1, abs=1e-4)
    assert model.inertia_loop_rate_limit(0.03, 1) < np.sqrt(2) - 1


def test_low_mu_closed_form_against_the_pure_inertia_loop():
    """The closed form is exact for a free inertia: the sampled loop of a single disk (J1 on
    no spring, sampled_loop_matrix on a 1-DOF ZOH model) changes stability at 1 - B_max / B0."""
    from scipy.linalg import expm

    from replicate.damaren2000 import model

    J, kp, kv, Ts = 0.508e-3, 6.8365, 0.822, 0.003536
    A, B = np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([[0.0], [1.0 / J]])
    E = expm(np.block([[A, B], [np.zeros((1, 3))]]) * Ts)
    Ad, Bd = E[:2, :2], E[:2, 2:]
    for delay in (0, 1):
        lo = model.low_mu_lower_bound(J, kp, kv, Ts, delay)
        for mu, stable in ((lo - 0.01, False), (lo + 0.01, True)):
            Z = model.sampled_loop_matrix(Ad, Bd, np.array([1.0 - mu, 0.0]), kp, kv, Ts, delay)
            assert (np.max(np.abs(np.linalg.eigvals(Z))) < 1.0) == stable, (delay, mu)
    assert model.low_mu_lower_bound(10 * J, kp, kv, Ts, 0) is None


def test_low_mu_closed_form_agrees_with_the_model(result):
    """Per row and choice, the closed form and the sampled model's lower end agree (both null,
    or within LOW_MU_AGREEMENT); a wrong threshold would break it."""
    v = result.values
    assert v["low_mu_closed_form_agrees"] == [True] * 10
    for k in table2.CHOICES:
        for cf, m in zip(v["mu_lower_closed_form_by_choice"][k], v["mu_cr_lower_by_choice"][k]):
            assert (cf is None) == (m is None)
            if cf is not None:
                assert abs(cf - m) < 0.01
    assert table2._lower_agrees(0.5, 0.56) is False and table2._lower_agrees(None, 0.1) is False


def test_leave_one_out_rule():
    from replicate.damaren2000 import cross_validation

    errs = cross_validation.leave_one_out_errors([0, 1, 2], fit=lambda rows: sum(rows),
                                                 predict=lambda i, p: p - i)
    assert errs == [3 - 0, 2 - 1, 1 - 2]
    rms, tol = cross_validation.tolerance([0.003, -0.003, 0.003, -0.003])
    assert rms == pytest.approx(0.003) and tol == pytest.approx(0.006)
    with pytest.raises(ValueError, match="no prediction"):
        cross_validation.tolerance([0.001, None])


def test_agreement_criterion():
    from replicate.damaren2000 import agreement

    assert agreement.quite_good([0.5, 0.2], [0.55, 0.29], 0.1)
    assert not agreement.quite_good([0.5, 0.2], [0.55, 0.31], 0.1)
    assert not agreement.quite_good([0.5], [None], 0.1)
