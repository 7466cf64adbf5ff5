"""replicate.core.near_optimal: the samplers and the set of a calibration (issue 27, item 4)."""
import numpy as np
import pytest

from replicate.core import near_optimal as N


def test_sobol_points_are_a_seeded_box_around_the_optimum():
    x = N.sobol_points([0.0, 2.0], 1.0, 256, seed=27)
    assert x.shape == (256, 2)
    assert np.allclose(x, N.sobol_points([0.0, 2.0], 1.0, 256, seed=27))  # reproducible from the seed
    assert not np.allclose(x, N.sobol_points([0.0, 2.0], 1.0, 256, seed=28))
    assert (x[:, 0] >= -1).all() and (x[:, 0] <= 1).all() and (x[:, 1] >= 1).all() and (x[:, 1] <= 3).all()
    # low discrepancy: every quarter of each coordinate's range holds a quarter of the points
    for j, c in enumerate((0.0, 2.0)):
        counts = np.histogram(x[:, j], bins=4, range=(c - 1, c + 1))[0]
        assert (counts == 64).all()
    assert (N.sobol_points([0.0], 1.0, 64, 1, lo=-0.5, hi=0.25) >= -0.5).all()
    with pytest.raises(ValueError, match="power of two"):
        N.sobol_points([0.0], 1.0, 100, 1)


def test_the_set_is_the_objective_within_tolerance_and_never_a_failed_point():
    m = N.in_set([1.0, 1.05, 1.1, 1.2, np.nan, np.inf], 1.0, 0.10)
    assert m.tolist() == [True, True, True, False, False, False]


def test_interval_ends_are_where_the_objective_crosses_the_limit():
    # J = 1 + (log10 x)^2: J <= 1.1 for |log10 x| <= sqrt(0.1)
    J = lambda x: 1.0 + np.log10(x) ** 2  # noqa: E731
    xs, touched = N.interval_members(J, 0.0, 1.0, 0.10, 1.0, 5)
    assert touched == []
    assert xs[0] == pytest.approx(-np.sqrt(0.1), abs=1e-5) and xs[-1] == pytest.approx(np.sqrt(0.1), abs=1e-5)
    assert len(xs) == 5 and np.allclose(np.diff(xs), np.diff(xs)[0])
    # a set wider than the domain ends at the domain's edge, and says so
    xs, touched = N.interval_members(J, 0.0, 1.0, 0.10, 0.2, 3)
    assert touched == ["lower", "upper"] and xs[0] == -0.2 and xs[-1] == 0.2


def test_edges_name_the_coordinates_at_the_domain_edge():
    assert N.edges([[0.0, 0.0], [0.5, 1.0]], [0.0, 0.0], 1.0, ["a", "b"]) == ["b"]
    assert N.edges([[0.0, -0.5]], [0.0, 0.0], 1.0, ["a", "b"], lo=-0.5) == ["b"]


def test_summary_derives_the_spread_and_refuses_ragged_members():
    s = N.summary("c", ["a"], {"sampler": "sobol"}, 8, 1.0, [1.0, 1.05], [{"a": 1.0}, {"a": 2.0}], [None, 3], [],
                  {"pm": [80.0, 86.0], "gm": [None, None]})
    assert set(s) == set(N.SUMMARY_KEYS)
    assert s["spread"] == {"pm": [80.0, 86.0], "gm": None}
    with pytest.raises(ValueError, match="do not all have 2"):
        N.summary("c", ["a"], {}, 8, 1.0, [1.0, 1.05], [{"a": 1.0}], [None, 3], [], {})
    # predictions of the first members only (predictions_on), never padded with "not computed"
    assert N.summary("c", ["a"], {}, 8, 1.0, [1.0, 1.05], [{"a": 1.0}, {"a": 2.0}], [None, 3], [],
                     {"pm": [80.0]})["spread"] == {"pm": [80.0, 80.0]}
    with pytest.raises(ValueError, match="lists of one length"):
        N.summary("c", ["a"], {}, 8, 1.0, [1.0, 1.05], [{"a": 1.0}, {"a": 2.0}], [None, 3], [],
                  {"pm": [80.0], "gm": [1.0, 2.0]})
    with pytest.raises(ValueError, match="member 0 is the optimum"):
        N.summary("c", ["a"], {}, 8, 1.0, [1.0], [{"a": 1.0}], [0], [], {})


def test_the_local_box_follows_a_sharp_and_flat_valley():
    # residuals r = [100 x0, 0.01 x1] in natural-log coordinates: sharp in x0, flat in x1
    Jr = np.diag([100.0, 0.01])
    J_opt = 0.5  # 0.5 |r*|^2 with some residual at the optimum
    x, t, h, V = N.local_points([0.0, 0.0], Jr, J_opt, 0.10, 2.0, 1.0, 256, seed=27)
    a0 = np.sqrt(2 * 0.10 * J_opt) / 100.0  # semi-axis of 0.5 (100 d)^2 <= 0.1 J*
    assert h[np.argmax(np.abs(V[0]))] == pytest.approx(2 * a0)  # the sharp axis: twice the semi-axis
    assert h[np.argmax(np.abs(V[1]))] == pytest.approx(np.log(10.0))  # the flat axis: capped at 1 decade
    assert np.abs(x[:, 0]).max() <= 2 * a0 / np.log(10.0) + 1e-15 and np.abs(x[:, 1]).max() <= 1.0 + 1e-12
    # about pi/16 of the points lie inside the quadratic model's ellipse (semi-axes h/2 in the sharp
    # direction; the flat one is capped, so the whole flat extent is in) -- here the strip |d0| <= a0
    inside = np.abs(t[:, np.argmax(np.abs(V[0]))]) <= a0
    assert 0.4 < inside.mean() < 0.6
    assert N.local_edges(t[inside], h, V, ["x0", "x1"]) == [f"axis {np.argmax(np.abs(V[1]))} (x1)"]
    assert (V[np.abs(V).argmax(axis=0), range(2)] > 0).all()  # canonical sign of each axis


def test_a_stored_set_is_summarized_again_and_its_spread_derived():
    s = N.summary("c", ["a"], {"sampler": "sobol"}, 8, 1.0, [1.0, 1.05], [{"a": 1.0}, {"a": 2.0}], [None, 3], [],
                  {"pm": [80.0, 86.0]})
    assert N.from_stored(s) == s
    edited = dict(s, spread={"pm": [0.0, 100.0]})
    assert N.from_stored(edited)["spread"] == {"pm": [80.0, 86.0]}
    with pytest.raises(ValueError):
        N.from_stored(dict(s, member_sample=[None]))
