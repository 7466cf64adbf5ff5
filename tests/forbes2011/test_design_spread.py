"""The near-optimal sets of the searched single-link optima (result ``design_spread``,
issue 24): the criterion as written, member 0 carried over exactly, membership by the
band, slots that left the band repeating member 0, and the spreads computed from the
members' own maps."""
import numpy as np
import pytest

from replicate.forbes2011.results import design_spread as ds


@pytest.fixture(scope="module")
def res(single_results):
    return single_results["design_spread"]


def test_criterion_is_the_committed_one(P):
    s = P.design_spread
    assert (s.designs, s.members, s.sigma, s.band, s.seed, s.claim_design) == (
        ("table2_n5", "third_order", "full_order"), 6, 0.01, 1e-5, 24, "worst")


def test_starts_are_a_function_of_seed_design_and_slot(P):
    x = np.array([1.0, -2.0, 3.0])
    a, b = ds.starts("full_order", x, P.design_spread), ds.starts("full_order", x, P.design_spread)
    assert len(a) == P.design_spread.members
    assert all(np.array_equal(u, w) for u, w in zip(a, b))
    other = ds.starts("third_order", x, P.design_spread)
    assert not np.array_equal(a[0], other[0])
    # a multiplicative perturbation keeps every sign, and a zero stays zero
    assert all(np.array_equal(np.sign(u), np.sign(x)) for u in a)
    z = ds.starts("table2_n5", np.array([0.0, 2.0]), P.design_spread)
    assert all(u[0] == 0.0 for u in z)


def test_spread_semantics():
    assert ds.spread([1.0, 3.0, 2.0]) == [1.0, 3.0]
    assert ds.spread([1.0, None]) == [1.0, None]  # unstable for some member: hi is null
    assert ds.spread([None, None]) == [None, None]


def test_member_0_is_the_reported_design_exactly(res, single_results, P, M):
    fam = single_results["calibration"].values["families"][P.primary]["designs"]
    for d in res.values["designs"]:
        x, J = ds.reported(fam, d)
        slot0 = res.values[d]["slots"][0]
        assert slot0["J2"] == J and slot0["in_band"]
        Ac, Bc, Cc, Kp = ds.controller_of(d, x, M.n_states)
        stored = res.systems[d][0]
        assert np.array_equal(np.asarray(stored["controller"]["A"]), Ac)
        assert stored["plant"]["parameters"]["Kp"] == Kp


def test_membership_is_the_band(res):
    band = res.values["band"]
    for d in res.values["designs"]:
        e = res.values[d]
        J0 = e["slots"][0]["J2"]
        for s in e["slots"][1:]:
            inside = s["J2"] is not None and abs(s["J2"] - J0) <= band * J0 and ds.in_family(d, s["x"])
            assert s["in_band"] == inside, (d, s)
            if not s["in_band"]:  # the slot repeats member 0, so [lo, hi] is unchanged
                assert res.systems[d][s["slot"]] == res.systems[d][0]
        assert e["n_in_band"] == sum(s["in_band"] for s in e["slots"]) >= 2
        lo, hi = e["J2_spread"]
        assert hi - lo <= 2 * band * J0
        assert len(res.systems[d]) == res.values["members"] + 1


def test_map_spread_contains_the_reported_map(res, single_results):
    """The reported design is a member: its own map lies inside [lo, hi] in every cell."""
    maps = {"table2_n5": single_results["table2"].values["robustness_map_n5"],
            "third_order": single_results["third_order"].values["robustness_map"],
            "full_order": single_results["full_order"].values["robustness_map"]}
    for d in res.values["designs"]:
        cells = res.values[d]["robustness_map"]["design_spread"]
        J = maps[d]["J2"]
        for row_c, row_j in zip(cells, J):
            for (lo, hi), j in zip(row_c, row_j):
                if j is None:
                    assert hi is None
                else:
                    assert lo is not None and lo <= j and (hi is None or j <= hi)


def test_report_note_is_computed(res):
    note = res.values["report_note"]
    worst = max(v["robustness_map_worst_cell"] for v in res.values["determined"].values())
    assert f"{100 * worst:.2g} %" in note and "1e-05" in note


def test_members_are_stationary_or_held_by_the_spr_constraint(res, M, P):
    """The unconstrained full-order search ends below the stated gradient tolerance (band /
    sigma) in every member; a member of a constrained search is stationary too or ends on its
    SPR constraint (Table 2: the grid condition within 1e-4 of its margin; Sec. 5.1: the k2
    condition's relative slack within 1e-4), which is what holds its gradient away from zero
    (under the primary weights of issue 29 the constraint is not active: every member is
    stationary)."""
    from replicate.forbes2011 import optimize
    from replicate.forbes2011.results import table2

    tol = res.values["stationarity_tol"]
    assert tol == res.values["band"] / 0.01
    for d in res.values["designs"]:
        e = res.values[d]
        xs = [np.array(s["x"]) for s in e["slots"] if s["in_band"]]
        for x, g in zip(xs, e["relative_gradient"]):
            assert g == pytest.approx(ds.relative_gradient(M, d, x), rel=1e-9)
        if d == "full_order":
            assert not e["constrained"] and e["stationary"] and max(e["relative_gradient"]) <= tol
        elif d == "table2_n5":  # on the optimizer's grid, to SLSQP's feasibility tolerance
            om = table2.optimizer_grid(P)
            assert all(g <= tol or -1e-5 <= optimize.ritz_spr_slack(x, P.optimizer.spr_margin, om) <= 1e-4
                       for x, g in zip(xs, e["relative_gradient"]))
        else:
            assert all(g <= tol or -1e-9 <= optimize.md_spr_slack(x) <= 1e-4 for x, g in zip(xs, e["relative_gradient"]))
