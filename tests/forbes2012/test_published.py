"""Every number of data/forbes2012/published.yaml against a fresh in-process computation, the
verdict of every claim of data/forbes2012/claims.yaml, and the numbers quoted in the texts.

The per-row and per-claim tests are the shared harness's (replicate.testing): a number
outside its tolerance with a written deviation is a strict xfail carrying that reason
(visible with -ra); without one it fails. The verdict of each claim is computed from those
in-process statuses and must equal the one recorded in claims.yaml. Every number a reason,
deviation, claim note or erratum quotes as evidence is listed in ``QUOTES`` with how the
run computes it, and must appear in the text as the run prints it.
"""
import numpy as np
import pytest

from replicate.params import load_yaml
from replicate.testing import Published

PUBLISHED = Published("forbes2012")
DATA = PUBLISHED.data
ENTRIES, BY_ID, CLAIMS = PUBLISHED.entries, PUBLISHED.by_id, PUBLISHED.claims
ERRATA = {e["id"]: e for e in load_yaml(DATA / "errata.yaml")}
FINDINGS = {f["id"]: f for f in load_yaml(DATA / "findings.yaml")["findings"]}
FIT = load_yaml(DATA / "weight_fit.yaml")  # written by replicate.forbes2012.weight_fit (its optimum: test_weight_fit)
NEAR = load_yaml(DATA / "near_optimal.yaml")  # written by replicate.forbes2012.near_optimal (issue 27, item 4)

# the shared harness's tests (replicate.testing), on conftest.py's in-process values
test_published_number = PUBLISHED.number_test("values")
test_claim_verdict_is_the_recorded_one = PUBLISHED.claim_test("values")


def test_claims_cover_the_papers_principal_claims():
    ids = [c["id"] for c in CLAIMS]
    assert ids[0] == "hybrid_stabilizes_g1" and "g1star_positive_real" in ids
    assert {"hybrid_margins_g1star", "hybrid_margins_g1", "hybrid_outperforms_h2"} <= set(ids)
    # the statements issue 30 found missing (item 8) and split off (item 7)
    assert {"first_mode", "g1_passive_below_omega_c", "h2_margins_g1star", "dc_tolerable_larger_omega_c",
            "open_loops_similar", "controller_features", "omega_o_30_reason"} <= set(ids)


def test_kinds_reviewed():
    """The labels issue 13 item 3 names, and every calibrated row names the code that fitted it."""
    kinds = {e["id"]: e["kind"] for e in ENTRIES}
    assert kinds["gamma1"] == "calibrated" and kinds["loop_mode2"] == "calibrated"
    assert kinds["h2_controller_stable"] == "by construction"
    assert all(kinds[k] == "calibrated" for k in ("h2_gm", "h2_gm_freq", "h2_pm", "h2_pm_freq", "omega_c"))
    # Table I cannot be re-enacted on the model (issue 30, item 6): its rows are illustrations
    assert all(e["kind"] == "illustration" for e in ENTRIES if e["result"] == "tracking"
               and not e["id"].startswith("input_"))
    for e in ENTRIES:
        if e.get("compare") in ("le", "ge"):
            assert "one-sided" in e["reason"] or "bound" in e["reason"], e["id"]
        if e["kind"] == "by construction":
            assert "by construction" in e["reason"].lower(), e["id"]


def test_calibrated_rows_are_the_fits_targets():
    """The `fit` of each calibrated row names the code whose targets are exactly these numbers:
    weight_fit.FIT_TARGETS (the H2 weights) and calibration.TARGETS (link, hub damping). Every
    fit target has its calibrated row, and the hybrid margins on g1* stay predictions."""
    from replicate.forbes2012.calibration import TARGETS
    from replicate.forbes2012.weight_fit import FIT_TARGETS, PREDICTIONS

    wf = {e["key"]: e for e in ENTRIES if e.get("fit") == "forbes2012/weight_fit"}
    assert set(wf) == set(FIT_TARGETS)
    for k, (v, kind, _) in FIT_TARGETS.items():
        assert wf[k]["kind"] == "calibrated" and wf[k]["value"] == v, k
        assert (wf[k].get("compare") == "le") == (kind == "le"), k
    for e in ENTRIES:
        if e["key"] in PREDICTIONS and e["result"] == "margins":
            assert e["kind"] == "prediction", e["id"]
    assert list(TARGETS["modes"]) == [BY_ID["first_mode_calibrated"]["value"], BY_ID["loop_mode2"]["value"]]
    assert TARGETS["omega_c"] == BY_ID["omega_c"]["value"]


# ---------------------------------------------------------------------------------------------
# numbers quoted in texts


def _near(xs, target):
    xs = np.asarray(xs)
    return int(np.argmin(np.abs(xs - target)))


def _e5(P):
    """Numbers of erratum E5 not in any summary: the printed scaling u = tau / J_theta."""
    from replicate.core.lti import poles
    from replicate.forbes2012 import design as D

    v = {}
    v["kp_resonance_printed"] = float(np.sort(np.abs(poles(D.plants(P, input_lever=None).g1star)))[0])
    from replicate.forbes2012.model import freqresp

    v["g1star_at_8_16"] = float(abs(freqresp(D.plants(P).g1star, [8.16])[0]))
    return v


@pytest.fixture(scope="module")
def computed(values, P):
    """Everything a text quotes, as the run computes it."""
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
        "sweep_sets": mg["weight_sweep_sets"], "h2_phase_sweep": mg["h2_controller_min_phase_deg_min_over_weights"],
        "peak1_sweep_lo": mg["h2_controller_peak_mode1_freq_range_over_weights"][0],
        "peak1_sweep_hi": mg["h2_controller_peak_mode1_freq_range_over_weights"][1],
        "gm_z08": mg["margins_vs_modal_damping_fixed_controllers"][0][1],
        "gm_z12": mg["margins_vs_modal_damping_fixed_controllers"][2][1],
        "hs_pm": mg["hybrid_g1star_pm_deg"], "hs_pm_short": 86.9 - mg["hybrid_g1star_pm_deg"],
        "hs_wgc_off": mg["hybrid_g1star_pm_freq"] - 8.16, "hg_pm_short": 64.3 - mg["hybrid_g1_pm_deg"],
        "spread_pm_lo": NEAR["spread"]["hybrid_g1star_pm_deg"][0],
        "spread_pm_hi": NEAR["spread"]["hybrid_g1star_pm_deg"][1],
        "spread_wgc_lo": NEAR["spread"]["hybrid_g1star_pm_freq"][0],
        "spread_wgc_hi": NEAR["spread"]["hybrid_g1star_pm_freq"][1],
        "mode2_100": mg["hybrid_mode2_damping"], "mode2_30": mg["hybrid_mode2_damping_omega_o_30"],
        "mr_printed": m["mu_star_mass_ratio_printed"], "mr_link_nc": m["mu_star_mass_ratio_printed_link_noncollocated"],
        "mr_cal": m["mu_star_mass_ratio"], "mr_Mt": m["mass_ratio_M_t_printed"],
        **{f"sol{i}_{k}": s[k] for i, s in enumerate(m["link_solutions"])
           for k in ("EI_factor", "payload_rotary_inertia", "mu_passive_limit_binding")},
        "dc_ratio": mg["hybrid_dc_gain_h2"] * P.hybrid.gamma1,
        "sol1_J_p_e2": m["link_solutions"][1]["payload_rotary_inertia"] * 1e2,
        "w_mu": mg["whatif_mu"], "w_pm": mg["whatif_hybrid_g1star_pm_deg"],
        "w_wgc": mg["whatif_hybrid_g1star_pm_freq"],
        "w_gm1": mg["whatif_hybrid_g1_gm_db"], "w_gm1_freq": mg["whatif_hybrid_g1_gm_freq"],
        "w_loop1": mg["whatif_g1star_loop_frequencies"][1],
        "w_loop2": mg["whatif_g1star_loop_frequencies"][2],
    }
    c.update(_e5(P))
    return c


H2_MARGIN_TEXT = (("7.81 dB", "h2_gm", "{:.2f} dB"), ("24.0 rad/s", "h2_gm_freq", "{:.1f} rad/s"),
                  ("62.5 deg", "h2_pm", "{:.1f} deg"), ("121 rad/s", "h2_pm_freq", "{:.0f} rad/s"),
                  ("19.06", "loop1", "{:.2f}"), ("from 6.24", "gm_z08", "from {:.2f}"), ("to 8.78", "gm_z12", "to {:.2f}"))
GM1 = (("8.92 dB", "hg_gm", "{:.2f} dB"), ("18.1 rad/s", "hg_gm_freq", "{:.1f} rad/s"))
SWEEP = (("9 weight sets", "sweep_n", "{:d} weight sets"),)
# (where, id, [(quoted text, computed key, format)]): `where` is published, claims, errata or findings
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
    ("published", "hyb_omega_o_30", [("628.1", "cost100", "{:.1f}"), ("731.0", "cost30", "{:.1f}")]),
    ("published", "hyb_g1star_gm", [("-0.90", "min_re", "{:.2f}"), ("2.57 dB", "hs_gm", "{:.2f} dB"),
                                    ("18.9 rad/s", "hs_gm_freq", "{:.1f} rad/s"), ("-0.138", "hs_pole", "{:+.3f}"),
                                    ("(8.19 rad/s)", "hs_wgc", "({:.2f} rad/s)")]),
    ("published", "hyb_g1star_pm", [("81.9 deg", "hs_pm", "{:.1f} deg"), ("at 8.19", "hs_wgc", "at {:.2f}"),
                                    ("4.96 deg", "hs_pm_short", "{:.2f} deg"),
                                    ("74-", "spread_pm_lo", "{:.0f}-"), ("-88 deg", "spread_pm_hi", "-{:.0f} deg")]),
    ("published", "hyb_g1star_pm_freq", [("at 8.19", "hs_wgc", "at {:.2f}"), ("8.188-", "spread_wgc_lo", "{:.3f}-"),
                                         ("-8.191", "spread_wgc_hi", "-{:.3f}"), ("0.03 rad/s", "hs_wgc_off", "{:.2f} rad/s")]),
    *[("published", k, list(GM1)) for k in ("hyb_g1_gm", "hyb_g1_gm_freq")],
    ("published", "hyb_g1_pm", [("60.1 deg", "hg_pm", "{:.1f} deg"), ("at 8.10", "hg_wgc", "at {:.2f}"),
                                ("4.2 deg below", "hg_pm_short", "{:.1f} deg below")]),
    ("published", "rms_e_hybrid", [("12.1e-4", "rms_e_e4", "{:.1f}e-4"), ("2.2 times", "rms_e_times", "{:.1f} times")]),
    ("published", "rms_edot_hybrid", [("5.3e-3", "rms_edot_e3", "{:.1f}e-3"),
                                      ("4.2 times", "rms_edot_times", "{:.1f} times")]),
    ("published", "phase_h2_dip", [("-64.9", "h2_phase", "{:.1f}"), ("-72.4", "h2_phase_sweep", "{:.1f}")]),
    ("published", "phase_hybrid_dip", [("dips to -31.3 deg", "hyb_phase", "dips to -{:.1f} deg"),
                                       ("(-64.9 deg)", "h2_phase", "({:.1f} deg)")]),
    ("published", "h2_peak_mode1", [("23.71", "h2_peak1", "{:.2f}"), ("19.06", "loop1", "{:.2f}"),
                                    ("between 23.66", "peak1_sweep_lo", "between {:.2f}"),
                                    ("and 23.89", "peak1_sweep_hi", "and {:.2f}")]),
    ("published", "h2_peak_mode2", [("70.55", "h2_peak2", "{:.2f}"), ("65.97", "loop2", "{:.2f}")]),
    ("published", "hyb_peak_mode1", [("23.74", "hyb_peak1", "{:.2f}"), ("against 23.71", "h2_peak1", "against {:.2f}")]),
    ("published", "hyb_peak_mode2", [("70.66", "hyb_peak2", "{:.2f}")]),
    ("published", "hyb_g1star_gm_any_weight", [*SWEEP, ("14.83 dB", "sweep_gm_max", "{:.2f} dB")]),
    ("published", "hyb_g1_gm_mode2_any_weight", list(SWEEP)),
    ("published", "mu_estimate_mass_ratio", [("0.285", "mr_printed", "{:.3f}"), ("0.310", "mr_link_nc", "{:.3f}"),
                                             ("0.274", "mr_cal", "{:.3f}"), ("2.10 kg", "mr_Mt", "{:.2f} kg")]),
    ("published", "hyb_omega_o_30_reason", [("0.0094", "mode2_100", "{:.4f}"), ("0.0098", "mode2_30", "{:.4f}")]),
    ("published", "hyb_g1star_pm_whatif", [("85.5 deg", "w_pm", "{:.1f} deg"), ("7.57 rad/s", "w_wgc", "{:.2f} rad/s"), ("(81.9 deg)", "hs_pm", "({:.1f} deg)")]),
    ("published", "hyb_g1star_pm_freq_whatif", [("7.57 rad/s", "w_wgc", "{:.2f} rad/s"), ("(8.19", "hs_wgc", "({:.2f}")]),
    ("published", "hyb_g1_gm_whatif", [("28.38 dB", "w_gm1", "{:.2f} dB"), ("32.3 rad/s", "w_gm1_freq", "{:.1f} rad/s"), *GM1]),
    ("published", "hyb_g1_gm_freq_whatif", [("At 32.3 rad/s", "w_gm1_freq", "At {:.1f} rad/s"),
                                            ("(19.81", "w_loop1", "({:.2f}"), ("and 66.00 rad/s", "w_loop2", "and {:.2f} rad/s")]),
    ("findings", "whatif_weights_held", [("0.147", "w_mu", "{:.3f}")]),
    *[("published", f"hyb_dc_tolerable_omega_c_{w}", [("994 N s/m", "dc_h2", "{:.0f} N s/m")]) for w in (100, 1000)],
    ("findings", "dc_constraint_any_omega_c", [("994 N s/m", "dc_h2", "{:.0f} N s/m"), ("845 times", "dc_ratio", "{:.0f} times")]),
    ("claims", "first_mode", [("43.7 rad/s", "w1_printed", "{:.1f} rad/s")]),
    ("claims", "g1_passive_below_omega_c", [("at 8.25 rad/s", "omega_c", "at {:.2f} rad/s"),
                                           ("0.78 m/(N s)", "gamma1", "{:.2f} m/(N s)")]),
    ("claims", "open_loops_similar", [("0.0093", "gain_ratio", "{:.4f}")]),
    ("claims", "dc_tolerable_larger_omega_c", [("994 N s/m", "dc_h2", "{:.0f} N s/m"), ("845 times", "dc_ratio", "{:.0f} times")]),
    ("published", "hybrid_better_e_ideal", [("0.91", "ratio_e_ideal", "{:.2f}")]),
    ("published", "hybrid_better_edot_ideal", [("0.77", "ratio_edot_ideal", "{:.2f}")]),
    ("claims", "hybrid_stabilizes_g1", [("0.92", "g1g2", "{:.2f}"), ("8.25", "omega_c", "{:.2f}")]),
    ("claims", "g1star_positive_real", [("0.163", "lim2", "{:.3f}"), ("0.306", "lim_printed", "{:.3f}"),
                                        ("0.285", "mr_printed", "{:.3f}")]),
    ("claims", "hybrid_gm_infinite_g1star", [("9 weight sets", "sweep_n", "{:d} weight sets"),
                                             ("14.83 dB", "sweep_gm_max", "{:.2f} dB"), ("mu = 0.147", "w_mu", "mu = {:.3f}")]),
    ("claims", "hybrid_margins_g1star", [("4.96 deg", "hs_pm_short", "{:.2f} deg"), ("81.9 deg", "hs_pm", "{:.1f} deg"),
                                         ("at 8.19", "hs_wgc", "at {:.2f}"), ("2.57 dB", "hs_gm", "{:.2f} dB"),
                                         ("18.9 rad/s", "hs_gm_freq", "{:.1f} rad/s"), ("85.5 deg", "w_pm", "{:.1f} deg"), ("7.57 rad/s", "w_wgc", "{:.2f} rad/s")]),
    ("claims", "hybrid_margins_g1", [("60.1 deg", "hg_pm", "{:.1f} deg"), ("8.10 rad/s", "hg_wgc", "{:.2f} rad/s"),
                                     ("8.92 dB", "hg_gm", "{:.2f} dB"), ("(18.1 rad/s)", "hg_gm_freq", "({:.1f} rad/s)"),
                                     ("28.38 dB", "w_gm1", "{:.2f} dB"), ("32.3 rad/s", "w_gm1_freq", "{:.1f} rad/s")]),
    ("claims", "hybrid_outperforms_h2", [("0.91", "ratio_e_ideal", "{:.2f}"), ("0.77", "ratio_edot_ideal", "{:.2f}"),
                                         ("2.33", "dc_hybrid", "{:.2f}"), ("994 N s/m", "dc_h2", "{:.0f} N s/m")]),
    ("claims", "controller_shape", [("0.0093", "gain_ratio", "{:.4f}")]),
    ("claims", "controller_features", [("(23.71", "h2_peak1", "({:.2f}"),
                                    ("70.55 rad/s", "h2_peak2", "{:.2f} rad/s"), ("-64.9 deg", "h2_phase", "{:.1f} deg"),
                                    ("-72.4 deg", "h2_phase_sweep", "{:.1f} deg"),
                                    ("dips to -31.3 deg", "hyb_phase", "dips to -{:.1f} deg")]),
    ("claims", "dc_constraint_infeasible", [("994 N s/m", "dc_h2", "{:.0f} N s/m")]),
    ("claims", "omega_o_30_worse", [("628.1", "cost100", "{:.1f}"), ("731.0", "cost30", "{:.1f}")]),
    ("claims", "omega_o_30_reason", [("0.0094", "mode2_100", "{:.4f}"), ("0.0098", "mode2_30", "{:.4f}")]),
    ("claims", "h2_margins_g1star", list(H2_MARGIN_TEXT[:4])),
    ("claims", "mu_estimate", [("0.163", "lim2", "{:.3f}"), ("0.306", "lim_printed", "{:.3f}"),
                               ("0.357", "lim1", "{:.3f}"), ("0.285", "mr_printed", "{:.3f}"),
                               ("0.310", "mr_link_nc", "{:.3f}"), ("0.274", "mr_cal", "{:.3f}")]),
    ("findings", "g1star_not_pr", [("0.285", "mr_printed", "{:.3f}"), ("0.306", "lim_printed", "{:.3f}"),
                                   ("0.163", "lim2", "{:.3f}"), ("0.310", "mr_link_nc", "{:.3f}"),
                                   ("2.57 dB", "hs_gm", "{:.2f} dB"), ("8.92 dB", "hg_gm", "{:.2f} dB"),
                                   ("18.1 rad/s", "hg_gm_freq", "{:.1f} rad/s"),
                                   ("EI x 0.6216", "sol1_EI_factor", "EI x {:.4f}"),
                                   ("0.02773 kg m^2", "sol1_payload_rotary_inertia", "{:.5f} kg m^2"),
                                   ("binds at 0.183", "sol1_mu_passive_limit_binding", "binds at {:.3f}"),
                                   ("(binding 0.744", "sol2_mu_passive_limit_binding", "(binding {:.3f}"),
                                   ("or 0.725)", "sol3_mu_passive_limit_binding", "or {:.3f})"),
                                   ("(EI x 0.05663", "sol2_EI_factor", "(EI x {:.5f}"),
                                   ("or 0.3522)", "sol3_EI_factor", "or {:.4f})")]),
    ("findings", "link_first_mode", [("(EI x 0.6216", "sol1_EI_factor", "(EI x {:.4f}"),
                                     ("0.02773 kg m^2", "sol1_payload_rotary_inertia", "{:.5f} kg m^2")]),
    ("findings", "mode2_untouched", [("0.0094", "mode2_100", "{:.4f}"), ("0.0098", "mode2_30", "{:.4f}")]),
    ("errata", "E9", [("19.06 rad/s", "loop1", "{:.2f} rad/s")]),
    ("errata", "E1", [("2.36e+06", "J_int", "{:.2e}")]),  # J_printed: a bound (test_quoted_stability_statements)
    ("errata", "E3", [("43.7", "w1_printed", "{:.1f}"), ("658", "w2_printed", "{:.0f}"),
                      ("0.26 EI", "EI_factor", "{:.2f} EI"), ("3.75e-3", "J_p_e3", "{:.2f}e-3"),
                      ("0.62 EI", "sol1_EI_factor", "{:.2f} EI"), ("2.77e-2", "sol1_J_p_e2", "{:.2f}e-2")]),
    ("errata", "E4", [("0.31 (printed", "lim_printed", "{:.2f} (printed"), ("0.36 and 0.16", "lim1", "{:.2f} and"),
                      ("0.16 (calibrated", "lim2", "{:.2f} (calibrated"), ("-0.90", "min_re", "{:.2f}"),
                      ("19.05", "min_re_freq", "{:.2f}"), ("mode-1 limit 0.36", "lim1", "mode-1 limit {:.2f}")]),
    ("errata", "E5", [("2.19 kg", "rigid_mass", "{:.2f} kg"), ("3.0 rad/s", "kp_resonance_printed", "{:.1f} rad/s"),
                      ("0.066", "gamma1_printed_scaling", "{:.3f}"), ("13 times", "gamma1_ratio", "{:.0f} times"),
                      ("6.75 rad/s", "loop_rigid", "{:.2f} rad/s"), ("gamma1 = 0.78", "gamma1", "gamma1 = {:.2f}"),
                      ("0.46-1.41", "gamma1_lo", "{:.2f}-"), ("| = 0.86", "g1star_at_8_16", "| = {:.2f}"),
                      ("8.19 (g1*)", "hs_wgc", "{:.2f} (g1*)"), ("8.10 rad/s (g1)", "hg1_wgc_e5", "{:.2f} rad/s (g1)")]),
]


def _text(where, id_):
    if where == "published":
        e = BY_ID[id_]
        t = f"{e['reason']} {e.get('deviation', '')}"
    elif where == "claims":
        t = next(c for c in CLAIMS if c["id"] == id_).get("note", "")
    elif where == "findings":
        f = FINDINGS[id_]
        t = f"{f['finding']} {f.get('note', '')}"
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
    assert len(ok) == len(mg["weight_sweep"]) == mg["weight_sweep_sets"]  # every design of the sweep solved
    assert all(r[6] < 36.0 for r in ok)
    assert "below 36 rad/s" in _text("published", "hyb_g1_gm_mode2_any_weight")
    assert mg["hybrid_g1star_stable"] and "The loop is stable" in _text("published", "hyb_g1star_gm")
    other = mg["hybrid_g1_pm_deg_by_scaling"]["tau_over_J_theta"], mg["hybrid_g1star_pm_deg_by_scaling"]["tau_over_J_theta"]
    assert other == (None, None) and "without any gain crossover" in _text("errata", "E5")
    from replicate.forbes2012.results.tracking import DIVERGED

    assert DIVERGED == 10.0 and tr["diverged_h2"] and tr["t_end_h2"] < 1.0
    assert "|e| > 10 m before 1 s" in _text("published", "hybrid_better_e_testbed")
    assert mg["hybrid_g1_stable"] and not mg["h2_g1_stable"]
    # E1: with the printed Lyapunov equation J is 0 exactly (the controller states are unobservable from
    # B_bar^T = [0, W.B^T]: W.D = 0), so the run's J_printed is a round-off residue (-7e-14 under Haswell,
    # -1.3e-13 under SkylakeX: 5e-20 J_int) and the text states a bound, not its digits. The bound: the quadratic
    # form of an L_bar block of the right one's scale carries round-off u |d|^T |L| |d| = 2.6e-9 (1e-15 J_int, d =
    # C - C*), so below 1e-12 J_int J is zero at every digit the computation determines, and the residue is 7
    # orders of magnitude inside
    assert "|J| < 1e-12 of the 2.36e+06" in _text("errata", "E1")
    assert abs(mg["hybrid_J_printed_lyapunov"]) < 1e-12 * mg["hybrid_J_frequency_integral"]


# ---------------------------------------------------------------------------------------------
# every stability word in the texts, against the run (issue 30, item 8)

STABILITY_WORD = r"\b(?:unstable|stable|diverges|diverged|diverge)\b"
# (where, id) -> [(phrase holding the word, (result, summary key, the value the phrase states))]
H2_UNSTABLE = ("the H2 loop is unstable", ("margins", "h2_g1_stable", False))
H2_DIVERGES = ("the run diverges", ("tracking", "diverged_h2", True))
HYB_G1STAR_STABLE = ("margins", "hybrid_g1star_stable", True)
STABILITY_PHRASES = {
    ("errata", "E4"): [("though the loop is stable at the fitted weights", HYB_G1STAR_STABLE)],
    ("published", "g1star_pr"): [("though that loop is stable at the fitted weights", HYB_G1STAR_STABLE)],
    ("published", "hyb_g1star_gm"): [("The loop is stable", HYB_G1STAR_STABLE)],
    **{("published", k): [H2_UNSTABLE, H2_DIVERGES, ("the RMS is null (diverged)", H2_DIVERGES[1])] for k in ("rms_e_h2", "rms_edot_h2", "rms_e_ratio", "rms_edot_ratio")},
    ("published", "hybrid_better_e_testbed"): [("the H2 loop diverges", H2_DIVERGES[1])],
    ("published", "hybrid_better_edot_testbed"): [("the H2 run diverges", H2_DIVERGES[1])],
    ("published", "hybrid_better_e_ideal"): [("both loops are stable", ("tracking", "diverged_h2_ideal", False)),
                                             ("both loops are stable", ("tracking", "diverged_hybrid_ideal", False))],
    ("claims", "hybrid_outperforms_h2"): [("the H2 loop on g1 is unstable", H2_UNSTABLE[1]),
                                          ("makes g1 g2* unstable", H2_UNSTABLE[1]),
                                          ("the H2 run diverges", H2_DIVERGES[1])],
}


def _all_texts():
    """Every text of the verdict files that states a result in our words (not the paper's own words:
    ``printed``, ``claim``, ``quantity``), as ``{(where, id): text}``."""
    out = {("published", e["id"]): " ".join(f"{e.get('reason', '')} {e.get('deviation', '')}".split())
           for e in ENTRIES}
    out.update({("claims", c["id"]): " ".join(str(c.get("note", "")).split()) for c in CLAIMS})
    out.update({("errata", k): " ".join(f"{e['right']} {e['evidence']}".split()) for k, e in ERRATA.items()})
    out.update({("findings", k): " ".join(f"{f['finding']} {f.get('note', '')}".split()) for k, f in FINDINGS.items()})
    return out


def test_every_stability_word_is_mapped_to_the_run(values):
    """Each 'stable' / 'unstable' / 'diverges' of errata, published, claims and findings texts sits in
    a phrase of STABILITY_PHRASES, whose summary key the run must give the stated value."""
    import re

    unmapped, wrong = [], []
    for where, text in _all_texts().items():
        phrases = STABILITY_PHRASES.get(where, [])
        spans = [(m.start(), m.end()) for p, _ in phrases for m in re.finditer(re.escape(p), text)]
        for p, (result, key, stated) in phrases:
            assert p in text, f"{where}: no longer says {p!r}: drop it from STABILITY_PHRASES"
            if values[result][key] != stated:
                wrong.append(f"{where}: {p!r} but {result} {key} = {values[result][key]!r}")
        for m in re.finditer(STABILITY_WORD, text, flags=re.I):
            if not any(a <= m.start() < b for a, b in spans):
                unmapped.append(f"{where}: ...{text[max(0, m.start() - 50):m.end() + 20]}...")
    assert not unmapped, "stability words not mapped to a summary key (add them to STABILITY_PHRASES):\n" + "\n".join(unmapped)
    assert not wrong, "stability words the run contradicts:\n" + "\n".join(wrong)


def test_the_stability_scan_catches_a_stale_word(values):
    """The scan is not vacuous: E4 saying the loop is 'slightly unstable' would be caught, twice."""
    import re

    text = _all_texts()[("errata", "E4")].replace("though the loop is stable", "and the loop is slightly unstable")
    spans = [(m.start(), m.end()) for p, _ in STABILITY_PHRASES[("errata", "E4")] for m in re.finditer(re.escape(p), text)]
    assert not spans and re.search(STABILITY_WORD, text)
    assert values["margins"]["hybrid_g1star_stable"] is True  # 'slightly unstable' would contradict the run
