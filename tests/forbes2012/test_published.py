"""Every number of data/forbes2012/published.yaml against a fresh in-process computation, the
verdict of every claim of data/forbes2012/claims.yaml, and the numbers quoted in the texts.

A number outside its tolerance with a written deviation is a strict xfail carrying that
reason (visible with -ra); without one it fails. The verdict of each claim is computed
from those in-process statuses and must equal the one recorded in claims.yaml. Every
number a reason, deviation, claim note or erratum quotes as evidence is listed in
``QUOTES`` with how the run computes it, and must appear in the text as the run prints it.
"""
from pathlib import Path

import numpy as np
import pytest

from replicate.check import check_entry, load_published
from replicate.claims import load_claims, verdict
from replicate.params import load_yaml

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2012"
ENTRIES = load_published(DATA / "published.yaml")
BY_ID = {e["id"]: e for e in ENTRIES}
CLAIMS = load_claims(DATA / "claims.yaml", set(BY_ID))
ERRATA = {e["id"]: e for e in load_yaml(DATA / "errata.yaml")}


def _pick(v, e):
    v = v[e["key"]]
    idx = e.get("index")
    for j in [] if idx is None else ([idx] if isinstance(idx, int) else idx):
        v = v[j]
    return v


def _param(e):
    marks = [pytest.mark.xfail(strict=True, reason=f"known deviation: {' '.join(e['deviation'].split())[:200]}")] \
        if str(e.get("deviation", "")).strip() else []
    return pytest.param(e, marks=marks, id=e["id"])


@pytest.mark.parametrize("e", [_param(e) for e in ENTRIES])
def test_published_number(values, e):
    row = check_entry(e, _pick(values[e["result"]], e))
    assert row["status"] == "reproduced", (e["id"], row["reproduced"], e["value"], e["tolerance"])


@pytest.fixture(scope="module")
def status(values):
    return {e["id"]: check_entry(e, _pick(values[e["result"]], e))["status"] for e in ENTRIES}


@pytest.mark.parametrize("claim", CLAIMS, ids=[c["id"] for c in CLAIMS])
def test_claim_verdict_is_the_recorded_one(status, claim):
    v, why = verdict(claim, status, {e["id"]: e["kind"] for e in ENTRIES})
    assert v == claim["verdict"], f"{claim['id']}: computed {v!r} ({why}), recorded {claim['verdict']!r}"


def test_claims_cover_the_papers_principal_claims():
    ids = [c["id"] for c in CLAIMS]
    assert ids[:2] == ["hybrid_stabilizes_g1", "g1star_positive_real"]
    assert {"hybrid_margins_g1star", "hybrid_margins_g1", "hybrid_outperforms_h2"} <= set(ids)


def test_kinds_reviewed():
    """The labels issue 13 item 3 names, and every calibrated row names the code that fitted it."""
    kinds = {e["id"]: e["kind"] for e in ENTRIES}
    assert kinds["gamma1"] == "calibrated" and kinds["loop_mode2"] == "calibrated"
    assert kinds["h2_controller_stable"] == "by construction"
    assert all(kinds[k] == "calibrated" for k in ("h2_gm", "h2_gm_freq", "h2_pm", "h2_pm_freq", "omega_c"))
    assert all(e["kind"] == "experimental" for e in ENTRIES if e["result"] == "tracking"
               and not e["id"].startswith("input_"))
    for e in ENTRIES:
        if e.get("compare") in ("le", "ge"):
            assert "one-sided" in e["reason"] or "bound" in e["reason"], e["id"]
        if e["kind"] == "by construction":
            assert "by construction" in e["reason"].lower(), e["id"]


def test_h2_weights_fitted_to_all_four_printed_margins():
    """The `fit` of the H2 margins: calibration.fit_h2_weights uses exactly these four numbers."""
    from replicate.forbes2012.calibration import TARGETS

    printed = [BY_ID[k]["value"] for k in ("h2_gm", "h2_gm_freq", "h2_pm", "h2_pm_freq")]
    assert list(TARGETS["h2"]) == printed
    assert list(TARGETS["modes"]) == [BY_ID["first_mode_calibrated"]["value"], BY_ID["loop_mode2"]["value"]]
    assert TARGETS["omega_c"] == BY_ID["omega_c"]["value"]


# ---------------------------------------------------------------------------------------------
# numbers quoted in texts


def _near(xs, target):
    xs = np.asarray(xs)
    return int(np.argmin(np.abs(xs - target)))


def _e5(P):
    """Numbers of erratum E5 not in any summary: the printed scaling u = tau / J_theta."""
    from replicate.forbes2012 import design as D

    v = {}
    v["kp_resonance_printed"] = float(np.sort(np.abs(D.plants(P, input_lever=None).g1star.poles()))[0])
    from replicate.forbes2012.model import freqresp

    v["g1star_at_8_16"] = float(abs(freqresp(D.plants(P).g1star, [8.16])[0]))
    return v


@pytest.fixture(scope="module")
def computed(values, P):
    """Everything a text quotes, as the run computes it."""
    from replicate.forbes2012.calibration import h2_margin_residual

    m, hp, mg, tr = values["model"], values["hybrid_parameters"], values["margins"], values["tracking"]
    hs = mg["all_crossings"]["hybrid_g1star"]
    k = _near(hs["gain_crossovers"], 8.16)
    c = {
        "w1_printed": m["natural_frequencies_printed"][0], "w2_printed": m["natural_frequencies_printed"][1],
        "w1_ratio": m["natural_frequencies_printed"][0] / 19.5,
        "EI_factor": P.calibrated.EI_factor, "J_p_e3": P.calibrated.payload_rotary_inertia * 1e3,
        "loop_rigid": m["g1star_loop_frequencies"][0], "loop1": m["g1star_loop_frequencies"][1],
        "loop2": m["g1star_loop_frequencies"][2],
        "lim1": m["mu_passive_limit"][0], "lim2": m["mu_passive_limit"][1],
        "lim_printed": m["mu_passive_limit_binding_printed"],
        "min_re": m["g1star_min_re"], "min_re_freq": m["g1star_min_re_freq"],
        "min_re_printed": m["g1star_min_re_printed"], "rigid_mass": m["rigid_modified_mass"],
        "gamma1_printed_scaling": hp["gamma1_printed_input_scaling"], "gamma1": hp["gamma1"],
        "gamma1_ratio": P.hybrid.gamma1 / hp["gamma1_printed_input_scaling"],
        "gamma1_lo": hp["gamma1_range"][0], "gamma1_hi": hp["gamma1_range"][1],
        "omega_c": hp["omega_c"],
        "h2_gm": mg["h2_g1star_gm_db"], "h2_gm_freq": mg["h2_g1star_gm_freq"], "h2_pm": mg["h2_g1star_pm_deg"],
        "h2_pm_freq": mg["h2_g1star_pm_freq"],
        "h2_residual": h2_margin_residual(P, P.h2.sigma_d, P.h2.q_p, P.h2.q_v),
        "dc_hybrid": mg["hybrid_dc_gain"], "dc_h2": mg["hybrid_dc_gain_h2"], "J_rel": mg["hybrid_J_relative"],
        "cost100": mg["hybrid_closed_loop_h2_norm"], "cost30": mg["hybrid_closed_loop_h2_norm_omega_o_30"],
        "hs_pole": hs["max_closed_loop_pole_real"], "hs_wgc": hs["gain_crossovers"][k],
        "hs_pm_at_wgc": hs["phase_margins_deg"][k], "hs_gm": mg["hybrid_g1star_gm_db"],
        "hs_gm_freq": mg["hybrid_g1star_gm_freq"],
        "g1g2": hp["gamma1"] * mg["hybrid_gamma2"], "hg_wgc": mg["hybrid_g1_pm_freq"], "hg_pm": mg["hybrid_g1_pm_deg"],
        "hg_gm": mg["hybrid_g1_gm_db"], "hg_gm_freq": mg["hybrid_g1_gm_freq"],
        "modal_damping_pct": 100 * P.calibrated.modal_damping,
        "rms_e_e4": tr["rms_e_hybrid"] * 1e4, "rms_e_times": 2.664e-3 / tr["rms_e_hybrid"],
        "rms_edot_e3": tr["rms_edot_hybrid"] * 1e3, "rms_edot_times": 2.258e-2 / tr["rms_edot_hybrid"],
        "h2_phase": mg["h2_controller_min_phase_deg"], "hyb_phase": -mg["hybrid_controller_min_phase_deg"],
        "h2_peak1": mg["h2_controller_peak_mode1_freq"], "h2_peak2": mg["h2_controller_peak_mode2_freq"],
        "hyb_peak1": mg["hybrid_controller_peak_mode1_freq"], "hyb_peak2": mg["hybrid_controller_peak_mode2_freq"],
        "gain_ratio": mg["hybrid_over_h2_gain_max"],
        "ratio_e_ideal": tr["rms_e_ratio_h2_hybrid_ideal"], "ratio_edot_ideal": tr["rms_edot_ratio_h2_hybrid_ideal"],
        "J_printed": mg["hybrid_J_printed_lyapunov"], "J_int": mg["hybrid_J_frequency_integral"],
        "hg1_wgc_e5": mg["hybrid_g1_pm_freq"],
        "sweep_n": mg["weight_sweep_designs"], "sweep_gm_max": mg["hybrid_g1star_gm_db_max_over_weights"],
    }
    c.update(_e5(P))
    return c


H2_MARGIN_TEXT = ("7.06 dB", "h2_gm", "{:.2f} dB"), ("23.6 rad/s", "h2_gm_freq", "{:.1f} rad/s"), \
    ("52.7 deg", "h2_pm", "{:.1f} deg"), ("128 rad/s", "h2_pm_freq", "{:.0f} rad/s"), \
    ("residual 34.7", "h2_residual", "residual {:.1f}"), ("19.06", "loop1", "{:.2f}")
HYB_G1STAR = (("-0.90", "min_re", "{:.2f}"), ("1.17 N s/m", "dc_hybrid", "{:.2f} N s/m"),
              ("+0.022", "hs_pole", "{:+.3f}"), ("8.18 rad/s", "hs_wgc", "{:.2f} rad/s"),
              ("113 deg", "hs_pm_at_wgc", "{:.0f} deg"))
HYB_G1 = (("0.92", "g1g2", "{:.2f}"), ("8.08", "hg_wgc", "{:.2f}"), ("91.9", "hg_pm", "{:.1f}"),
          ("3.07 dB", "hg_gm", "{:.2f} dB"), ("18.6 rad/s", "hg_gm_freq", "{:.1f} rad/s"),
          ("1 %", "modal_damping_pct", "{:.0f} %"), ("0.989", "J_rel", "{:.3f}"))
# (where, id, [(quoted text, computed key, format)]): `where` is published, claims or errata
QUOTES = [
    ("published", "first_mode_printed", [("43.7", "w1_printed", "{:.1f}"), ("658", "w2_printed", "{:.0f}"),
                                         ("2.24", "w1_ratio", "{:.2f}"), ("0.257", "EI_factor", "{:.3f}"),
                                         ("3.75e-3", "J_p_e3", "{:.2f}e-3")]),
    ("published", "loop_mode1", [("19.06", "loop1", "{:.2f}"), ("6.75", "loop_rigid", "{:.2f}")]),
    ("published", "g1star_pr", [("0.357", "lim1", "{:.3f}"), ("0.163", "lim2", "{:.3f}"),
                                ("0.306", "lim_printed", "{:.3f}"), ("-0.90", "min_re", "{:.2f}"),
                                ("19.05", "min_re_freq", "{:.2f}")]),
    ("published", "g1star_pr_printed", [("0.306", "lim_printed", "{:.3f}"), ("-0.69", "min_re_printed", "{:.2f}")]),
    ("published", "mu_estimate", [("0.163", "lim2", "{:.3f}"), ("0.357", "lim1", "{:.3f}")]),
    ("published", "mu_estimate_printed", [("0.306", "lim_printed", "{:.3f}")]),
    ("published", "gamma1", [("0.066", "gamma1_printed_scaling", "{:.3f}"), ("0.46", "gamma1_lo", "{:.2f}"),
                             ("1.41", "gamma1_hi", "{:.2f}")]),
    *[("published", k, list(H2_MARGIN_TEXT)) for k in ("h2_gm", "h2_gm_freq", "h2_pm", "h2_pm_freq")],
    ("published", "hyb_omega_o_30", [("1.17", "dc_hybrid", "{:.2f}"), ("163", "dc_h2", "{:.0f}"),
                                     ("0.989", "J_rel", "{:.3f}"), ("340.1", "cost100", "{:.1f}"),
                                     ("339.6", "cost30", "{:.1f}")]),
    *[("published", k, list(HYB_G1STAR)) for k in ("hyb_g1star_gm", "hyb_g1star_pm", "hyb_g1star_pm_freq")],
    ("published", "hyb_g1star_gm", [("0.38 dB", "hs_gm", "{:.2f} dB"), ("19.1 rad/s", "hs_gm_freq", "{:.1f} rad/s")]),
    *[("published", k, list(HYB_G1)) for k in ("hyb_g1_gm", "hyb_g1_gm_freq", "hyb_g1_pm")],
    ("published", "hyb_g1_pm_freq", [("0.989", "J_rel", "{:.3f}")]),
    ("published", "rms_e_hybrid", [("8.0e-4", "rms_e_e4", "{:.1f}e-4"), ("3.3 times", "rms_e_times", "{:.1f} times")]),
    ("published", "rms_edot_hybrid", [("4.7e-3", "rms_edot_e3", "{:.1f}e-3"),
                                      ("4.8 times", "rms_edot_times", "{:.1f} times")]),
    ("published", "phase_h2_dip", [("-39.6", "h2_phase", "{:.1f}")]),
    ("published", "phase_hybrid_dip", [("163", "dc_h2", "{:.0f}"), ("1.17", "dc_hybrid", "{:.2f}"),
                                       ("4.2 deg", "hyb_phase", "{:.1f} deg")]),
    ("published", "h2_peak_mode1", [("23.67", "h2_peak1", "{:.2f}"), ("19.06", "loop1", "{:.2f}")]),
    ("published", "h2_peak_mode2", [("70.71", "h2_peak2", "{:.2f}"), ("65.97", "loop2", "{:.2f}")]),
    ("published", "hyb_peak_mode1", [("34.43", "hyb_peak1", "{:.2f}"), ("0.989", "J_rel", "{:.3f}"),
                                     ("23.67", "h2_peak1", "{:.2f}")]),
    ("published", "hyb_peak_mode2", [("70.89", "hyb_peak2", "{:.2f}")]),
    ("published", "hybrid_better_e_ideal", [("0.84", "ratio_e_ideal", "{:.2f}")]),
    ("published", "hybrid_better_edot_ideal", [("0.60", "ratio_edot_ideal", "{:.2f}")]),
    ("published", "hyb_g1star_gm_any_weight", [("9 weight sets", "sweep_n", "{:d} weight sets"),
                                               ("9.22 dB", "sweep_gm_max", "{:.2f} dB")]),
    ("published", "hyb_g1_gm_mode2_any_weight", [("9 weight sets", "sweep_n", "{:d} weight sets")]),
    ("claims", "hybrid_gm_infinite_g1star", [("9 weight sets", "sweep_n", "{:d} weight sets"),
                                             ("9.22 dB", "sweep_gm_max", "{:.2f} dB")]),
    ("claims", "hybrid_stabilizes_g1", [("0.92", "g1g2", "{:.2f}"), ("8.25", "omega_c", "{:.2f}")]),
    ("claims", "g1star_positive_real", [("0.163", "lim2", "{:.3f}"), ("0.306", "lim_printed", "{:.3f}")]),
    ("claims", "hybrid_margins_g1star", [("1.17", "dc_hybrid", "{:.2f}"), ("0.989", "J_rel", "{:.3f}"),
                                         ("8.18", "hs_wgc", "{:.2f}"), ("113 deg", "hs_pm_at_wgc", "{:.0f} deg")]),
    ("claims", "hybrid_margins_g1", [("0.989", "J_rel", "{:.3f}"), ("8.08", "hg_wgc", "{:.2f}"),
                                     ("91.9", "hg_pm", "{:.1f}"), ("3.07 dB", "hg_gm", "{:.2f} dB")]),
    ("claims", "hybrid_outperforms_h2", [("0.84", "ratio_e_ideal", "{:.2f}"), ("0.60", "ratio_edot_ideal", "{:.2f}")]),
    ("claims", "hybrid_spr", [("0.989", "J_rel", "{:.3f}")]),
    ("claims", "controller_shape", [("0.0129", "gain_ratio", "{:.4f}"), ("4.2 deg", "hyb_phase", "{:.1f} deg")]),
    ("claims", "dc_constraint_infeasible", [("163 N s/m", "dc_h2", "{:.0f} N s/m")]),
    ("claims", "omega_o_30_worse", [("340.1", "cost100", "{:.1f}"), ("339.6", "cost30", "{:.1f}")]),
    ("claims", "mu_estimate", [("0.163", "lim2", "{:.3f}"), ("0.306", "lim_printed", "{:.3f}"),
                               ("0.357", "lim1", "{:.3f}")]),
    ("errata", "E9", [("19.06 rad/s", "loop1", "{:.2f} rad/s")]),
    ("errata", "E1", [("3.6e-12", "J_printed", "{:.1e}"), ("9.42e+05", "J_int", "{:.2e}")]),
    ("errata", "E3", [("43.7", "w1_printed", "{:.1f}"), ("658", "w2_printed", "{:.0f}"),
                      ("0.26 EI", "EI_factor", "{:.2f} EI"), ("3.75e-3", "J_p_e3", "{:.2f}e-3")]),
    ("errata", "E4", [("0.31 (printed", "lim_printed", "{:.2f} (printed"), ("0.36 and 0.16", "lim1", "{:.2f} and"),
                      ("0.16 (calibrated", "lim2", "{:.2f} (calibrated"), ("-0.90", "min_re", "{:.2f}"),
                      ("19.05", "min_re_freq", "{:.2f}"), ("mode-1 limit 0.36", "lim1", "mode-1 limit {:.2f}")]),
    ("errata", "E5", [("2.19 kg", "rigid_mass", "{:.2f} kg"), ("3.0 rad/s", "kp_resonance_printed", "{:.1f} rad/s"),
                      ("0.066", "gamma1_printed_scaling", "{:.3f}"), ("13 times", "gamma1_ratio", "{:.0f} times"),
                      ("6.75 rad/s", "loop_rigid", "{:.2f} rad/s"), ("gamma1 = 0.78", "gamma1", "gamma1 = {:.2f}"),
                      ("0.46-1.41", "gamma1_lo", "{:.2f}-"), ("| = 0.86", "g1star_at_8_16", "| = {:.2f}"),
                      ("8.18 (g1*)", "hs_wgc", "{:.2f} (g1*)"), ("8.08 rad/s (g1)", "hg1_wgc_e5", "{:.2f} rad/s (g1)")]),
]


def _text(where, id_):
    if where == "published":
        e = BY_ID[id_]
        t = f"{e['reason']} {e.get('deviation', '')}"
    elif where == "claims":
        t = next(c for c in CLAIMS if c["id"] == id_).get("note", "")
    else:
        e = ERRATA[id_]
        t = f"{e['right']} {e['evidence']}"
    return " ".join(str(t).split())


@pytest.mark.parametrize("where,id_,quotes", QUOTES, ids=[f"{w}:{i}" for w, i, _ in QUOTES])
def test_quoted_numbers_are_the_runs(computed, where, id_, quotes):
    text = _text(where, id_)
    for quoted, key, fmt in quotes:
        assert quoted in text, f"{where} {id_}: the text no longer quotes {quoted!r}: drop it from QUOTES"
        now = fmt.format(computed[key])
        assert now in text, f"{where} {id_}: quotes {quoted!r}, the run gives {now!r} ({key} = {computed[key]})"


def test_quoted_stability_statements_are_the_runs(values):
    """Texts that state a sign or a threshold rather than a number."""
    mg, tr = values["margins"], values["tracking"]
    ok = [r for r in mg["weight_sweep"] if r[3] is not None]
    assert len(ok) == len(mg["weight_sweep"])  # every design of the sweep solved
    assert all(r[6] < 36.0 and r[6] <= mg["all_crossings"]["hybrid_g1"]["phase_crossovers"][-1] for r in ok)
    assert "sits below 36 rad/s" in _text("published", "hyb_g1_gm_mode2_any_weight")
    sens = {row[0]: row[1] for row in mg["max_pole_real_vs_modal_damping"]}  # zeta -> hybrid-g1* pole
    assert sens[0.005] > 0 and sens[0.01] > 0 and sens[0.02] < 0 and sens[0.05] < 0
    assert "unstable for zeta <= 0.01, stable for zeta >= 0.02" in _text("published", "hyb_g1star_pm")
    from replicate.forbes2012.tracking import DIVERGED

    assert DIVERGED == 10.0 and tr["diverged_h2"] and tr["t_end_h2"] < 1.0
    assert "|e| > 10 m before 1 s" in _text("published", "hybrid_better_e_testbed")
    assert mg["hybrid_g1_stable"] and not mg["h2_g1_stable"]
