"""Every number of data/forbes2011/published.yaml against a fresh in-process computation,
the verdict of every claim of data/forbes2011/claims.yaml from those statuses, and the
numbers the rows' texts quote against the run.

The per-row and per-claim tests are the shared harness's (replicate.testing: a number
outside its tolerance with a written deviation is a strict xfail carrying that reason,
visible with -ra; without one it fails). Two-link rows and claims need the two-link
designs (about 90 s): they read ``values2`` and are marked slow.
"""
import numpy as np
import pytest

from replicate.io.tables import jsonable
from replicate.testing import Published

PUBLISHED = Published("forbes2011")
ENTRIES, BY_ID, CLAIMS = PUBLISHED.entries, PUBLISHED.by_id, PUBLISHED.claims
TWOLINK_RESULTS = ("twolink_model", "twolink_decoupled", "table4", "twolink_full_order", "twolink_ordering",
                   "twolink_tracking")


def _twolink(e) -> bool:
    """A two-link row, or a claim with two-link evidence."""
    if "result" in e:
        return e["result"] in TWOLINK_RESULTS
    return any(_twolink(BY_ID[x]) for x in PUBLISHED.evidence(e))


@pytest.fixture(scope="module")
def values(single_results):
    """``{result: summary values}`` of the single-link results."""
    return {k: jsonable(dict(r.values)) for k, r in single_results.items()}


@pytest.fixture(scope="module")
def values2(values, twolink_results):
    """:func:`values` and the two-link results (slow tests only)."""
    return dict(values, **{k: jsonable(dict(r.values)) for k, r in twolink_results.items()})


def _values(e) -> str:
    return "values2" if _twolink(e) else "values"


def _slow(e) -> list:
    return [pytest.mark.slow] if _twolink(e) else []


test_published_number = PUBLISHED.number_test(_values, _slow)
test_claim_verdict = PUBLISHED.claim_test(_values, _slow)


def test_claims_cover_the_issue():
    """At least four claims, each central claim of issue 11 present, and every evidence row
    predicted (never a design input, a calibrated or a by-construction row)."""
    ids = [c["id"] for c in CLAIMS]
    assert len(ids) >= 4 and ids[0] == "h2_not_spr"
    assert {"ritz_order_decreases", "full_order_beats_third_order", "twolink_ordering", "tip_mass_robust"} <= set(ids)
    for c in CLAIMS:
        for x in c.get("evidence", []):
            assert BY_ID[x]["kind"] in ("prediction", "experimental"), (c["id"], x, BY_ID[x]["kind"])


def test_calibrated_rows_name_their_fit():
    """The fit of every calibrated row is the module that fits it: the Table 2 weights in
    calibration (which reads the printed J2 and design variables), the two-link scale in table4."""
    from replicate.forbes2011.results import calibration

    assert calibration.LAMBDA > 0  # the printed Kp, a, h enter the fit through the stationarity term
    for e in ENTRIES:
        if e["kind"] != "calibrated":
            continue
        expect = {"table2": "forbes2011/calibration", "table4": "forbes2011/table4",
                  "twolink_model": "forbes2011/twolink_model"}[e["result"]]
        assert e["fit"] == expect, e["id"]


def _text(i):
    e = BY_ID[i]
    return " ".join((str(e.get("deviation", "")) + " " + str(e["reason"])).split())


def _sci(x, digits):
    """``-3.4e-3`` as the texts write it (no exponent padding)."""
    return f"{x:.{digits}e}".replace("e-0", "e-").replace("e+0", "e+")


def _quotes(i, fmt, x):
    s = fmt.format(x)
    assert s in _text(i), (i, s, x)


def test_single_link_texts_quote_the_run(values):
    """What the single-link rows' texts state about the run holds in the current run."""
    from replicate.forbes2011.results.ordering import STRICT

    o, ws, cal = values["ordering"], values["weights_sensitivity"], values["calibration"]
    ritz = o["J2_ritz"]
    # ordering_ritz_strictly_decreasing: stalls at n = 2 and n = 4 (the order-(n-1) design kept:
    # equal exactly), and the other steps lower J2 by more than STRICT
    d = np.array(o["ritz_decrease_per_order"]) / np.array(ritz[:-1])
    assert d[0] == 0 and d[2] == 0 and d[1] > STRICT and d[3] > STRICT
    # ordering_ritz45_third: n = 4 above the third-order design, n = 5 below
    assert ritz[3] > o["J2_third_order"] > ritz[4]
    # weights_unprinted (findings.yaml): the primary's re-optimized n = 1 within 3 % of the printed J2,
    # its H2 bound and fit residual as quoted
    assert abs(ritz[0] / 2.9226 - 1) < 0.03
    fams = cal["families_by_basis"]
    tip = fams["clamped_tip_mass"]["torque + rate noise + tip force"]
    assert f"{tip['h2_bound']:.4f}" == "2.7635" and f"{100 * tip['max_rel_err']:.2f}" == "0.25"
    pos = fams["clamped_tip_mass"]["torque + rate noise + position noise"]
    assert f"{pos['h2_bound']:.4f}" == "2.7947" and pos["weights_at_bound"] == ["c_v"]
    _quotes("ws_h2_not_robust_tip_force", "h2_unstable_cells_tip_force = {}", ws["h2_unstable_cells_tip_force"])
    # third_order_at_rest_7s
    t3 = values["third_order"]
    _quotes("third_order_at_rest_7s", "band in {:.1f} s", t3["settling_time_nominal"])
    _quotes("third_order_at_rest_7s", "(J2 {:.0f} % below", 100 * (1 - t3["J2"] / 2.8293))
    # family_near_2_8_rate_noise: Kp of order 1e3-1e4
    g = cal["families"]["torque + rate noise"]["designs"]["gains"]
    assert all(1e3 <= k < 1e4 for k in g["ritz_Kp"] + [g["third_order_Kp"], g["full_order_Kp"]])


@pytest.mark.slow
def test_twolink_texts_quote_the_run(values2):
    """The numbers written in the two-link rows' texts are the current run's."""
    t4, o = values2["table4"], values2["twolink_ordering"]
    dec, full = o["J2_decoupled"], o["J2_full_order"]
    _quotes("twolink_decoupled_J2", "J2 = {:.1f}", dec)
    _quotes("twolink_decoupled_J2", "{:.0f}x below", 5538.3361 / dec)
    sp = o["convention_ratio_spread_without_decoupled"]
    _quotes("twolink_decoupled_J2", "within a factor {:.2f} over", sp["J2"])
    _quotes("twolink_decoupled_J2", "against {:.2f} for J2 squared", sp["J2_squared"])
    _quotes("twolink_decoupled_J2", "= {:.2f}^2", 5538.3361 ** 0.5)
    _quotes("twolink_decoupled_J2", "is {:.2f}x the printed", dec ** 2 / 5538.3361)
    _quotes("twolink_decoupled_J2", "design ({:.1f}) below", 5538.3361 ** 0.5)
    assert o["mixed_convention_contradicts_ordering"]
    _quotes("twolink_decoupled_J2_squared", "{:.0f} % above", 100 * (dec ** 2 / 5538.3361 - 1))
    _quotes("twolink_decoupled_J2_squared", "(J2 {:.1f} against", dec)
    _quotes("twolink_full_order_J2", "J2 = {:.1f}", full)
    _quotes("twolink_full_order_J2", "{:.0f} % below", 100 * (1 - full / 80.9141))
    # J2_eq7 is determined only to ~1 %: SLSQP on eq. (7) (ftol 1e-10, a stopping test on the step in J2, no bound
    # on the distance to a minimizer) stops at different points of a flat valley as round-off moves its path; from
    # starts perturbed by 1e-12 it ended at 75.81-75.82 or 76.54-76.56 (20 starts under each of the Haswell and
    # SkylakeX kernels), so the text quotes that range, and the run must fall in it at its quoted digits (+-0.05)
    eq7 = o["J2_full_order_eq7"]
    assert "J2_eq7 in 75.8-76.6 from Q = R = Qc = I, 5-6 % below the printed" in _text("twolink_full_order_J2")
    assert 75.75 <= eq7 < 76.65 and 4.5 <= 100 * (1 - eq7 / 80.9141) < 6.5, eq7
    assert values2["twolink_full_order"]["winning_start"] == "eq7"  # "the eq. (7) start wins"
    assert full < o["J2_ritz"][4]  # twolink_full_below_ritz5 (reproduced now)
    _quotes("twolink_decoupled_worst", "(J2 = {:.1f})", dec)
    assert "({:.0f}, {:.0f}, {:.0f}, {:.0f}, {:.0f})".format(*o["J2_ritz"]) in _text("twolink_decoupled_worst")
    assert dec < min(o["J2_ritz"])
    _quotes("twolink_decoupled_worst", "and {:.0f} % above", 100 * (dec / full - 1))
    ro = o["rolloff_frequency"]
    e3 = lambda x: f"{x:.1e}".replace("e+0", "e")  # noqa: E731  (1.1e3 as the texts write it)
    _quotes("twolink_full_order_rolloff_1e4", "design from {} rad/s)", e3(ro["ritz_n5"]))
    _quotes("twolink_full_order_rolloff_1e4", "from {} rad/s (", e3(ro["full_order"]))
    assert o["full_order_rolls_off_last"]
    _quotes("twolink_two_orders_of_magnitude", "is {:.2f}x our", o["decoupled_over_full_order"])
    m = values2["twolink_model"]
    _quotes("twolink_mu08_passive_residues", "ratio {} (", _sci(m["passivity_mu08_residue_ratio_min"], 1))
    _quotes("twolink_mu08_passive_residues", "; {} with the payload x10", _sci(m["passivity_mu08_residue_ratio_min_payload_x10"], 0))
    r = t4["J2_at_published_over_printed"]
    _quotes("table4_J2_at_published_n3", "row 3: {:.0f} % above", 100 * (r[2] - 1))
    assert min(r[k] - 1 for k in (1, 2, 3, 4)) > 0.03 and abs(r[0] - 1) < 0.01
    assert t4["J2_at_published"][2] > t4["J2_at_published"][1]  # table4_at_published_decreasing
    assert max(max(np.linalg.eigvalsh(np.array(k))) for k in t4["Kp_at_published"]) < 4.0
    chain = o["J2_ritz_chain"]
    assert abs(chain[3] / chain[2] - 1) < 1e-6
    _quotes("twolink_ritz_chain_strictly_decreasing", "J2 {:.1f} at n = 3", chain[2])
    ritz = o["J2_ritz"]
    assert abs(ritz[1] / ritz[0] - 1) < 1e-5 and abs(ritz[3] / ritz[2] - 1) < 1e-5
    _quotes("twolink_ritz_strictly_decreasing", "J2 {:.1f} at n = 1 and 2", ritz[0])
    _quotes("twolink_ritz_strictly_decreasing", "and {:.1f} at n = 3 and 4", ritz[2])
    _quotes("twolink_decoupled_damping_4", "at {:.1f} rad/s", o["decoupled_damping_corner"])
