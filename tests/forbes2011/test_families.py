"""Weight families side by side (issue 12, item 1): the criterion's choice, the summary keys,
the full-order search containing the lower-order designs (item 2), and bad input."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from replicate.params import ParameterError

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2011"
KEYS = {"channels", "weights", "J2_at_published", "max_rel_err", "h2_optimum_spr", "spr_active",
        "stationarity_residual_max"}


@pytest.fixture(scope="module")
def cal(single_results):
    from replicate.io.tables import jsonable

    return jsonable(dict(single_results["calibration"].values))


def test_family_summary_keys(cal, P):
    assert len(cal["families"]) >= 2 and cal["primary"] in cal["families"]
    for name, f in cal["families"].items():
        assert KEYS <= set(f), name
        assert len(f["J2_at_published"]) == 5
        assert f["weights_match_fit"], name
        assert set(f["channels"]) == set(P.family(name).channels)


def test_primary_is_the_criterion_choice(cal):
    """The criterion (parameters.yaml families.criterion, issue 29) over every pair (basis,
    family): the primary is its choice; the choice is determined (points not evaluated cannot
    change it); the primary gives up what the summary says and nothing else."""
    c = cal["criterion_choice"]
    assert c["basis"] == cal["basis"] and c["family"] == cal["primary"] and c["determined"]
    hp = cal["primary_hard_points"]
    assert sorted(k for k, v in hp.items() if not v) == sorted(c["given_up"])
    assert cal["primary_meets_criterion"] == (not c["given_up"]) == c["admissible"]
    table = cal["families_by_basis"]
    assert set(table) == {"clamped_tip_mass", "clamped_free"}
    for b, fams in table.items():
        assert set(fams) == set(cal["families"]), b
    # every pair of the model's basis is redesigned, and so is every pair that could tie
    assert {f for b, f in cal["redesigned_pairs"] if b == cal["basis"]} == set(cal["families"])
    for b, f in cal["admissible_pairs"]:
        assert table[b][f]["redesigned"], (b, f)


def test_hard_points_follow_their_definitions(cal):
    """Each hard point recomputed from the pair's own numbers (bases.HARD_POINTS)."""
    from replicate.core.decide import improves
    from replicate.forbes2011 import bases
    from replicate.forbes2011.params import PAPER_CHANNELS

    J_pub = np.array(cal["J2_published"])
    for b, fams in cal["families_by_basis"].items():
        for name, e in fams.items():
            hp = e["hard_points"]
            assert set(hp) == set(bases.HARD_POINTS)
            J = e["J2_at_published"]
            assert hp["printed_J2_decreasing"] == all(improves(y, x) for x, y in zip(J, J[1:])), (b, name)
            assert hp["printed_above_h2_bound"] == bool(np.all(J_pub + bases.PRINTED_ROUNDING >= e["h2_bound"]))
            assert hp["paper_channels"] == all(c in PAPER_CHANNELS for c in e["channels"])
            assert hp["weights_interior"] == (not e["weights_at_bound"])
            if e["redesigned"]:
                assert hp["finite_gains"] is not None


def test_h2_bound_carried_into_the_designs(cal):
    """In the model's basis the pair's H2 bound and the design set's H2 optimum are one
    computation (families.h2_bound), so they agree bitwise."""
    for name, e in cal["families_by_basis"][cal["basis"]].items():
        assert e["h2_bound"] == cal["families"][name]["designs"]["h2_J2"], name


def test_choose_tie_breaks_and_fallback():
    """bases.choose on a hand-made table: an admissible pair wins over a better-fitting
    inadmissible one; with none admissible, the fewest points given up; then the J2 error; an
    unevaluated point that could change the choice makes it undetermined."""
    from replicate.forbes2011 import bases

    def e(err, **hp):
        pts = {k: True for k in bases.HARD_POINTS}
        pts.update(hp)
        return {"max_rel_err": err, "hard_points": pts}

    t = {"b1": {"f1": e(0.01), "f2": e(0.001, paper_channels=False)}}
    assert bases.choose(t)["family"] == "f1" and bases.choose(t)["admissible"]
    t = {"b1": {"f1": e(0.01, weights_interior=False, printed_J2_decreasing=False),
                "f2": e(0.02, paper_channels=False)}, "b2": {"f2": e(0.015, paper_channels=False)}}
    c = bases.choose(t)
    assert (c["basis"], c["family"], c["admissible"], c["given_up"]) == ("b2", "f2", False, ["paper_channels"])
    assert bases.admissible_pairs(t) == [["b1", "f2"], ["b2", "f2"]]
    t["b2"]["f2"]["hard_points"]["finite_gains"] = None  # unevaluated: b2 could give up one more
    c = bases.choose(t)
    assert (c["basis"], c["family"], c["determined"]) == ("b1", "f2", False)
    assert c["if_unevaluated_met"] == {"basis": "b2", "family": "f2"}
    # errors within ERR_BAND tie: the first pair in table order wins, not the last digit
    t = {"b1": {"f1": e(0.0100 + 0.5 * bases.ERR_BAND)}, "b2": {"f1": e(0.0100)}}
    assert (bases.choose(t)["basis"], bases.choose(t)["family"]) == ("b1", "f1")
    t["b1"]["f1"]["max_rel_err"] = 0.0100 + 2 * bases.ERR_BAND
    assert bases.choose(t)["basis"] == "b2"


def test_choice_does_not_depend_on_the_gain_threshold(cal):
    """Point (4)'s threshold (1e3) was set after exploratory fits (issue 12): the criterion
    picks the same pair at every threshold from 1e2 up to dropping point (4), and the
    primary's largest gain is below the criterion's threshold (at the lowest one tried, 1e2,
    the primary gives up point (4) too and is still the choice)."""
    from replicate.forbes2011.results.calibration import GAIN_THRESHOLDS

    by = cal["criterion_choice_by_gain_threshold"]
    assert set(by) == {f"{t:g}" for t in GAIN_THRESHOLDS} and "inf" in by
    assert set(by.values()) == {f"{cal['basis']}: {cal['primary']}"}
    from replicate.forbes2011.families import FINITE

    assert cal["max_gain_by_family"][cal["primary"]] < FINITE


def test_full_order_not_worse_than_any_embedded_design(cal):
    from replicate.core.decide import J2_BAND

    for name, f in cal["families"].items():
        J = f["J2"]
        assert J["full_order"] <= J["third_order"], name  # exact: the embedded design is a reference
        st = f["designs"]["full_order_starts"]
        # exact against each embedded start as the search evaluates it; against the Ritz J2 on
        # its own realization up to round-off (2e-6 relative for the family whose Kp runs to ~7e3)
        assert J["full_order"] <= min(s["J2_start"] for s in st.values() if s["J2_start"] is not None)
        assert J["full_order"] <= min(J["table2"]) * (1 + 1e-5), name
        win = f["designs"]["full_order_winning_start"]
        assert win.removesuffix(" (start)") in st
        # core.decide.select: within J2_BAND of the lowest run, the first start in order wins
        runs = {k: s["J2"] for k, s in st.items() if s["J2"] is not None}
        low = min(runs.values())
        assert J["full_order"] <= low * (1 + J2_BAND), name
        first = next(k for k, j in runs.items() if j <= low * (1 + J2_BAND))
        assert win == first and runs[win] == J["full_order"], name


def test_design_results_carry_j2_by_family(single_results, cal):
    for r, key in (("table2", "table2"), ("third_order", "third_order"), ("full_order", "full_order"),
                   ("h2_optimal", "h2_optimal")):
        v = single_results[r].values
        assert set(v["J2_by_family"]) == set(cal["families"])
    v = single_results["table2"].values
    assert v["J2_by_family"][cal["primary"]] == pytest.approx(v["J2_optimized"], rel=1e-9)
    assert single_results["full_order"].values["J2"] == pytest.approx(
        cal["families"][cal["primary"]]["J2"]["full_order"], rel=1e-8)


def test_embedding_keeps_the_transfer_function(P, M):
    from replicate.forbes2011 import controllers, embedding
    from replicate.forbes2011 import optimize

    r = P.table2[2]
    c = controllers.ritz(r.a, r.h)
    x = embedding.embed(c.Ac, c.Bc, c.Cc, r.Kp, M.n_states)
    assert embedding.objective(M, x, M.n_states)[0] == pytest.approx(optimize.j2(M, r.Kp, c), rel=1e-9)
    Ac, Bc, Cc, Kp = embedding.unpack(x, M.n_states)
    assert np.max(np.linalg.eigvalsh(Ac + Ac.T)) < 0 and np.allclose(Cc, Bc.T)


def test_embedding_gradient(P, M):
    from replicate.forbes2011 import controllers, embedding

    r = P.table2[1]
    c = controllers.ritz(r.a, r.h)
    n = M.n_states
    x = embedding.embed(c.Ac, c.Bc, c.Cc, r.Kp, n)
    J, g = embedding.objective(M, x, n)
    d = np.random.default_rng(0).standard_normal(x.size)
    h = 1e-4
    fd = (embedding.objective(M, x + h * d, n)[0] - embedding.objective(M, x - h * d, n)[0]) / (2 * h)
    assert fd == pytest.approx(g @ d, rel=1e-4)


def _broken(tmp_path, edit):
    d = tmp_path / "forbes2011"
    shutil.copytree(DATA, d)
    p = d / "parameters.yaml"
    p.write_text(edit(p.read_text()))
    return d


@pytest.mark.parametrize("edit, msg", [
    (lambda s: s.replace("channels: [torque, rate_noise, tip_force]", "channels: [torque, rate_noise, wind]"),
     "'wind', not a channel of the model"),
    (lambda s: s.replace("value: torque + rate noise + tip force", "value: nothing"),
     "key 'primary' names 'nothing'"),
    (lambda s: s.replace("sigma_2: 0.40521", "sigma_2: -0.40521"), "sigma_2"),
    (lambda s: s.replace("sigma_2: 0.40521", "sigma_2: .nan"), "sigma_2"),
])
def test_bad_family_input(tmp_path, edit, msg):
    from replicate.forbes2011.params import load

    d = _broken(tmp_path, edit)
    with pytest.raises(ParameterError) as exc:
        load(d)
    text = str(exc.value)
    assert msg in text and "parameters.yaml" in text and "\n" not in text


def test_design_sets_do_not_depend_on_workers(P):
    """The forked tasks (a family's main part, its eq. (7) part, its weight fit) give the
    serial numbers, whatever process runs them (two families, to keep it quick)."""
    from dataclasses import replace

    from replicate.forbes2011.results import calibration

    P1 = replace(P, families=P.families[:2])
    a = calibration._design_sets(P1, 1)
    b = calibration._design_sets(P1, 2)
    assert set(a) == set(b) == {f.name for f in P1.families}
    for k in a:
        assert a[k]["full_order_J2"] == b[k]["full_order_J2"] and a[k]["ritz_J2"] == b[k]["ritz_J2"]
        assert a[k]["full_order_x"] == b[k]["full_order_x"] and a[k]["third_order_x"] == b[k]["third_order_x"]
        assert a[k]["full_order_starts"] == b[k]["full_order_starts"]
        assert a[k]["full_order_winning_start"] == b[k]["full_order_winning_start"]


def test_pack_refuses_a_design_on_the_spr_boundary():
    """KYP coordinates need -(Ac + Ac^T) > 0: a design on the boundary (an eigenvalue -1e-8, as
    the eq. (7) start of 'torque + rate noise' with NumPy's AVX-512 dispatch disabled) is a
    DesignError naming the eigenvalue, which search_one turns into a skipped start."""
    from replicate.forbes2011 import controllers, embedding

    Ac = np.array([[-1.0, 2.0], [-2.0, 1e-8]])  # Ac + Ac^T = diag(-2, 2e-8)
    with pytest.raises(controllers.DesignError, match="smallest eigenvalue is -1e-08"):
        embedding.pack(Ac, np.ones((2, 1)), 3.0)
    x = embedding.pack(np.array([[-1.0, 2.0], [-2.0, -0.5]]), np.ones((2, 1)), 3.0)
    assert np.all(np.isfinite(x))
