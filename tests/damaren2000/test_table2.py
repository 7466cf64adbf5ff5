"""Table 2: mu* reproduced, the sampled-data mu_cr calibrated/predicted."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.check import check_entry, load_published
from replicate.damaren2000 import table2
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
            assert check_entry(e, result.values["mu_star"][e["index"]])["status"] == "reproduced", e["id"]


def test_mu_cr_calibration_rows_within_tolerance(result, published):
    for e in published:
        if e["key"] == "mu_cr" and e["index"] in table2.CALIBRATION_ROWS:
            assert check_entry(e, result.values["mu_cr"][e["index"]])["status"] == "reproduced", e["id"]


def test_mu_cr_predictions_known_deviations_are_explained(result, published):
    """Every predicted row is either within tolerance or carries a written deviation."""
    for e in published:
        if e["key"] == "mu_cr" and e["index"] not in table2.CALIBRATION_ROWS:
            row = check_entry(e, result.values["mu_cr"][e["index"]])
            assert row["status"] in ("reproduced", "deviation"), e["id"]
            if row["status"] == "deviation":
                print(f"known deviation {e['id']}: {row['reproduced']:.3f} vs {e['value']}")


def test_conservative(result):
    """mu* <= mu_cr in every row (Sec. 5)."""
    assert result.values["mu_star_le_mu_cr"] is True
    assert np.all(np.array(result.values["mu_cr"]) >= np.array(result.values["mu_star"]) - 1e-9)


def test_undamped_sampled_loop_unstable(damaren_data):
    """Without damping the sampled loop is unstable at every mu for the nominal row: the
    reason the modal damping must be chosen (and is calibrated)."""
    P = load(damaren_data)
    (iv, m), = table2.sweep(P.table2[:1], P.controller, 0.0)
    assert iv == [] and m is None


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
