"""The near-optimal set of the Table 2 zeta calibration (result near_optimal, issue 27 item 4)."""
import math

import pytest
from numpy.testing import assert_allclose

from replicate.damaren2000 import PAPER
from replicate.damaren2000.params import load
from replicate.damaren2000.results import near_optimal, table2
from replicate.io.tables import jsonable
from replicate.params import load_yaml
from replicate.params import near_optimal as registered

XTOL = 1e-6  # core.near_optimal.interval_members' bisection tolerance in log10 zeta


@pytest.fixture(scope="module")
def t2(damaren_data):
    """table2's values as summary.json holds them (what the DAG passes as needs)."""
    return jsonable(dict(table2.compute({}, damaren_data).values))


@pytest.fixture(scope="module")
def values(t2, damaren_data):
    return near_optimal.compute({}, damaren_data, {"table2": t2}).values


@pytest.fixture(scope="module")
def setup(t2, damaren_data):
    P = load(damaren_data)
    lin, delay = table2.CHOICES[t2["choice_chosen"]]
    no = registered(load_yaml(damaren_data / "parameters.yaml"), "parameters.yaml")
    J = near_optimal.objective(P.table2, P.controller, t2["mu_cr_measured"], lin=lin, delay=delay)
    return J, (1.0 + no.tolerance), no


def test_declared_keys(values):
    entry = next(e for e in PAPER.results if e.result == "near_optimal")
    assert set(values) == set(entry.summary) and entry.needs == ("table2",)


def test_member0_is_the_fit_carried_over(values, t2):
    assert values["member_sample"][0] is None
    assert values["member_weights"][0]["zeta"] == t2["zeta_calibrated"]  # bitwise: carried over, not re-fitted
    assert values["member_sample"][1:] == list(range(values["n_members"] - 1))


def test_optimum_is_the_fit_own(values, t2, setup):
    """J* is the objective at zeta*, and the fit's own rms at its optimum gives the same J*."""
    J, _, _ = setup
    assert values["objective_optimum"] == J(t2["zeta_calibrated"])
    assert_allclose(math.sqrt(values["objective_optimum"] / len(table2.CALIBRATION_ROWS)),
                    t2["zeta_calibration_rms"], rtol=1e-12)


def test_members_within_tolerance(values, setup):
    J, factor, no = setup
    limit = factor * values["objective_optimum"]
    assert values["n_members"] == 1 + no.points
    for w, j in zip(values["member_weights"], values["member_objective"]):
        assert j == J(w["zeta"])
        assert j <= limit * (1 + 1e-12), w


def test_interval_ends_at_the_limit(values, setup):
    """Each end not at the domain edge is where J crosses the limit: J <= limit there and
    > limit one bisection tolerance outward. J(end) is the limit only to ~1e-3 relative: mu_cr
    is itself a bisection to 1e-5 in mu, so J is a staircase in zeta."""
    J, factor, no = setup
    limit = factor * values["objective_optimum"]
    zetas = [w["zeta"] for w in values["member_weights"]]
    x0 = math.log10(zetas[0])
    for side, z, sign in (("lower", zetas[1], -1.0), ("upper", zetas[-1], 1.0)):
        x = math.log10(z)
        if f"zeta ({side})" in values["edges"]:
            assert_allclose(x, x0 + sign * no.domain_decades, atol=1e-12)
            continue
        assert abs(x - x0) < no.domain_decades
        assert J(z) <= limit
        assert J(10.0 ** (x + sign * XTOL)) > limit, side
        assert abs(J(z) / limit - 1.0) < 2e-3, side


def test_member0_predictions_are_table2s(values, t2):
    for i, m in enumerate(t2["mu_cr"]):
        got = values["members"][f"mu_cr_{i + 1}"][0]
        assert (got is None) == (m is None)
        if m is not None:
            assert_allclose(got, m, rtol=1e-12, atol=0)


def test_spread_contains_member0(values):
    assert set(values["members"]) == {f"mu_cr_{i + 1}" for i in range(10)}
    for k, v in values["members"].items():
        lo, hi = values["spread"][k]
        assert lo <= v[0] <= hi, k


def test_members_ordered_by_zeta(values):
    z = [w["zeta"] for w in values["member_weights"]]
    assert all(a < b for a, b in zip(z[1:], z[2:]))
    assert z[1] <= z[0] <= z[-1]
