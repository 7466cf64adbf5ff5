"""The link calibration's solutions (issue 30, item 3): the stored list is a fresh search's, each
solution's modes and passive limits are the model's, and the primary is what every result uses."""
import numpy as np
import pytest

from replicate.forbes2012.link_solutions import _solutions, describe, search, stored


@pytest.fixture(scope="module")
def crit(data_dir):
    return stored(data_dir)


def test_the_stored_solutions_are_a_fresh_search(P, crit):
    fresh = _solutions(P, crit)
    kept = crit["solutions"]
    assert [s["name"] for s in fresh] == [s["name"] for s in kept]
    for a, b in zip(fresh, kept):
        assert a["primary"] == b["primary"] and a["hub_inertia"] == b["hub_inertia"]
        np.testing.assert_allclose([a["EI_factor"], a["payload_rotary_inertia"]],
                                   [b["EI_factor"], b["payload_rotary_inertia"]], rtol=crit["same"], atol=0)


def test_each_solution_fits_both_modes_and_its_limits_are_the_models(P, crit):
    for s in crit["solutions"]:
        d = describe(P, s["EI_factor"], s["payload_rotary_inertia"], s["hub_inertia"])
        np.testing.assert_allclose(d["natural_frequencies"], [19.5, 66.0], rtol=1e-7, atol=0)
        np.testing.assert_allclose(d["natural_frequencies"], s["natural_frequencies"], rtol=1e-9, atol=0)
        np.testing.assert_allclose(d["mu_passive_limit"], s["mu_passive_limit"], rtol=1e-9, atol=0)


def test_the_primary_is_the_calibration_every_result_uses(P, crit):
    (primary,) = [s for s in crit["solutions"] if s["primary"]]
    assert primary["hub_inertia"] == P.link.hub_inertia
    np.testing.assert_allclose([primary["EI_factor"], primary["payload_rotary_inertia"]],
                               [P.calibrated.EI_factor, P.calibrated.payload_rotary_inertia], rtol=crit["same"], atol=0)


def test_no_printed_hub_solution_is_passive_at_0_6_the_misprint_reading_is(P, crit):
    """The mu cascade (finding g1star_not_pr) holds on every solution with the printed hub inertia;
    only the hub inertia ten times smaller makes mu = 0.6 passive, with a very different stiffness."""
    by_hub = {}
    for s in crit["solutions"]:
        by_hub.setdefault(s["hub_inertia"], []).append(min(x for x in s["mu_passive_limit"] if x is not None))
    assert len(by_hub[P.link.hub_inertia]) == 2 and max(by_hub[P.link.hub_inertia]) < P.loop.mu
    misprint = [h for h in by_hub if h != P.link.hub_inertia]
    assert misprint == [pytest.approx(P.link.hub_inertia / 10, rel=1e-12)]
    assert min(by_hub[misprint[0]]) > P.loop.mu


def test_a_box_without_the_second_solution_finds_one(P, crit):
    """The search is not a constant: shrinking J_p's box below the second solution drops it."""
    narrow = dict(crit, box=dict(crit["box"], payload_rotary_inertia=(1e-6, 1e-2)))
    assert len(search(P, narrow, P.link.hub_inertia)) == 1
