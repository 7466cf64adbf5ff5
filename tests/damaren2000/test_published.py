"""Every number of data/damaren2000/published.yaml against a fresh in-process computation,
every claim of claims.yaml (its verdict computed from those rows equals the recorded one),
and the numbers the rows' texts quote against the run.

The per-row and per-claim tests are the shared harness's (replicate.testing: a number
outside its tolerance with a written deviation is a strict xfail carrying that reason,
visible with -ra; without one it fails); ``paper_values`` is every result computed
in-process with workflow/config.yaml's options (the tracking runs over 5 periods).
"""
import numpy as np

from replicate.testing import Published

PUBLISHED = Published("damaren2000")
DATA = PUBLISHED.data
ENTRIES, CLAIMS = PUBLISHED.entries, PUBLISHED.claims

test_published_number = PUBLISHED.number_test()
test_claim_verdict = PUBLISHED.claim_test()


def test_claims_cover_the_central_statements():
    ids = [c["id"] for c in CLAIMS]
    assert len(ids) >= 4
    for need in ("mu_star_conservative", "stable_below_mu_cr", "adaptive_nearly_as_good",
                 "two_param_improves_estimate", "two_param_tracking_little_change", "a_hat_oscillation_friction"):
        assert need in ids


def test_mu_cr_tolerance_is_the_leave_one_out_rule(paper_values):
    """published.yaml's mu_cr tolerance is the rule fixed first (parameters.yaml
    choices.mu_cr_tolerance_rule), applied to the fit as it is now: twice the rms
    leave-one-out error of rows 1-5, rounded up to 0.001; not the in-sample residual rule."""
    import math

    t2 = paper_values["table2"]
    loo = t2["mu_cr_loo_errors"]
    assert len(loo) == 5 and all(e is not None for e in loo)
    rms = math.sqrt(sum(e * e for e in loo) / 5)
    assert abs(rms - t2["mu_cr_loo_rms"]) < 1e-12
    assert t2["mu_cr_tolerance"] == math.ceil(round(2 * rms / 1e-3, 6)) * 1e-3
    for e in ENTRIES:
        if e["result"] == "table2" and e["key"] == "mu_cr":
            assert e["tolerance"] == {"abs": t2["mu_cr_tolerance"], "rel": 0}, e["id"]
            assert e["tolerance_rule"]["residual"] == {"abs": t2["mu_cr_tolerance"]}, e["id"]


def _text(path, *keys):
    from replicate.params import load_yaml

    node = load_yaml(path)
    for k in keys:
        node = node[k] if not isinstance(node, list) else next(e for e in node if e.get("id") == k)
    return " ".join(str(node).split())


def test_damping_reason_numbers_are_the_run(paper_values):
    """The numbers of parameters.yaml choices.modal_damping, from the run."""
    t2 = paper_values["table2"]
    text = _text(DATA / "parameters.yaml", "choices", "modal_damping", "reason")
    gap = [m - u for m, u in zip(t2["mu_cr_measured"][1:5], t2["mu_cr_undamped_delay1"][1:5])]
    assert f"by {min(gap):.3f} to {max(gap):.3f}" in text
    for u, p in zip(t2["mu_cr_undamped_delay1"], t2["mu_passive_limit"]):
        assert abs(u - p) < 1e-4
    assert len(t2["undamped_unstable_every_mu_rows"]) == 9 and "nine of the ten rows" in text
    unstable = [i for i, x in enumerate(t2["undamped_radius_excess"]) if x > 0]
    assert len(unstable) == 9
    assert all(round(t2["undamped_unstable_hz"][i]) == 132 for i in unstable) and "132 Hz" in text
    assert round(1 / (2 * paper_values["model"]["Ts"])) == 141 and "141 Hz" in text
    assert max(t2["undamped_radius_excess"]) < 1e-3 and "less than 1e-3" in text
    assert max(t2["zeta_removing_undamped_instability"]) < 2e-4 and "below 2e-4" in text
    assert max(t2["undamped_radius_excess_delay1"]) < 0


def test_torque_loop_reason_numbers_are_the_run(paper_values):
    import math

    m, t2 = paper_values["model"], paper_values["table2"]
    f1, f2 = m["natural_frequencies_hz"]
    nyq = 1 / (2 * m["Ts"])
    text = _text(DATA / "parameters.yaml", "choices", "torque_loop", "reason")
    assert f"{500 / nyq:.1f} times the {nyq:.0f} Hz" in text
    assert f"{round(500 / f1, -1):.0f} times the {f1:.1f} Hz" in text
    assert f"lags {math.degrees(math.atan(f1 / 500)):.0f} deg" in text
    assert f"the {math.degrees(2 * math.pi * f1 * m['Ts'] / 2):.0f} deg half-sample lag" in text
    assert f"{f2:.0f} Hz second mode it lags {math.degrees(math.atan(f2 / 500)):.0f} deg" in text
    assert max(abs(a - b) for a, b in zip(t2["mu_cr_current_loop"], t2["mu_cr"])) < 1e-3


def test_mu_cr_deviation_numbers_are_the_run(paper_values):
    t2 = paper_values["table2"]
    z = t2["zeta_calibrated"] * 100
    for row, zm in ((6, "3.9"), (7, "0.47"), (9, "1.8")):
        text = _text(DATA / "published.yaml", "entries", f"table2_mu_cr_{row}", "deviation")
        assert f"{t2['mu_cr'][row - 1]:.3f} against {t2['mu_cr_measured'][row - 1]:.3f} measured" in text, row
        assert f"zeta = {zm} %" in text and round(t2["zeta_row_match"][row - 1] * 100, len(zm) - 2) == float(zm)
        assert f"{z:.1f} % fitted" in text
    text = _text(DATA / "published.yaml", "entries", "table2_mu_cr_9", "deviation")
    assert f"refitted to {t2['zeta_by_choice']['zero_delay0'] * 100:.1f} %" in text
    assert f"predicted {t2['mu_cr_by_choice']['zero_delay0'][8]:.3f}" in text
    assert t2["status_changed_rows_by_choice"] == {"converged_delay0": [], "converged_delay1": [],
                                                   "zero_delay0": [9], "zero_delay1": [9]}
    for row in (6, 7):  # outside under every choice, as their texts say
        assert all(v[row - 1] == "outside tolerance" for v in t2["status_by_choice"].values())


def test_low_mu_deviation_numbers_are_the_run(paper_values):
    """The low-mu instability, as the texts of the table2_stable_below_mu_cr rows state it."""
    from dataclasses import replace

    from replicate.damaren2000 import model
    from replicate.damaren2000.results import table2
    from replicate.damaren2000.params import load

    t2 = paper_values["table2"]
    P = load(DATA)
    c = P.controller
    low, cf, kv = t2["mu_cr_lower_by_choice"], t2["mu_lower_closed_form_by_choice"], t2["low_mu_rate_gain_by_choice"]
    text = _text(DATA / "published.yaml", "entries", "table2_stable_below_mu_cr", "deviation")
    iv = t2["stable_intervals"][0]
    assert len(iv) == 1 and f"[{iv[0][0]:.3f}, {iv[0][1]:.3f}]" in text
    assert f"below {low['converged_delay0'][0]:.3f} the collocated" in text
    assert f"(the sampled model: {low['converged_delay0'][0]:.3f})" in text
    assert f"unstable below {cf['converged_delay0'][0]:.3f}" in text
    assert f"kv = Kd + M_t Lambda = {kv['converged_delay0'][0]:.3f} N m s/rad" in text
    r = c.Kd * c.Lambda * c.Ts / kv["converged_delay0"][0]
    assert f"= {kv['converged_delay0'][0] * c.Ts / (2 * P.table2[0].J1):.2f} against " \
           f"{model.inertia_loop_rate_limit(r, 0):.3f}" in text
    assert f"{t2['mu_cr_lower_current_loop'][0]:.3f} with a 500 Hz" in text
    assert t2["unstable_below_mu_cr_rows_by_choice"]["converged_delay0"] == [1] and "rows 2-10 are stable" in text
    for k, eid in (("converged_delay1", "table2_stable_below_mu_cr_delay1"),
                   ("zero_delay1", "table2_stable_below_mu_cr_pd_delay1")):
        text = _text(DATA / "published.yaml", "entries", eid, "deviation")
        assert t2["unstable_below_mu_cr_rows_by_choice"][k] == [1, 2, 7], k
        for i in (0, 1, 6):
            assert f"row {i + 1} below {low[k][i]:.3f}" in text, (k, i)
        assert "(closed form " + ", ".join(f"{cf[k][i]:.3f}" for i in (0, 1, 6)) + ")" in text
    text = _text(DATA / "published.yaml", "entries", "table2_stable_below_mu_cr_delay1", "deviation")
    r = c.Kd * c.Lambda * c.Ts / kv["converged_delay1"][0]
    assert f"threshold falls to {model.inertia_loop_rate_limit(r, 1):.3f}" in text
    text = _text(DATA / "published.yaml", "entries", "table2_stable_below_mu_cr_pd", "deviation")
    assert f"unstable below {low['zero_delay0'][0]:.3f} (closed form {cf['zero_delay0'][0]:.3f})" in text
    r = c.Kd * c.Lambda * c.Ts / c.Kd
    assert f"{c.Kd * c.Ts / (2 * P.table2[0].J1):.2f} in row 1 against {model.inertia_loop_rate_limit(r, 0):.3f}" in text
    text = _text(DATA / "published.yaml", "entries", "table2_stable_below_mu_cr", "deviation")
    a = replace(P.table2[0], zeta=t2["zeta_calibrated"])
    Ad, Bd, _ = model.discretize(a, 0.0, c.Ts, damped=True)
    rr = np.concatenate([model.output_rows(0.0)["rho_mu"], np.zeros(3)])
    ev = np.linalg.eigvals(model.sampled_loop_matrix(Ad, Bd, rr, c.Kd * c.Lambda, c.Kd + a.M_t * c.Lambda, c.Ts))
    k = int(np.argmax(np.abs(ev)))
    hz = abs(np.angle(ev[k])) / (2 * np.pi * c.Ts)
    assert f"about {hz:.0f} Hz with spectral radius {abs(ev[k]):.2f} at mu = 0" in text
    for zeta in (0.05, 0.2):  # "stays above 0.6 for damping up to 20 %"
        (ivz, _), = table2.sweep(P.table2[:1], c, zeta)
        assert table2.mu_cr_lower(ivz, a.mu_star) > 0.6 and "above 0.6 for damping up to 20 %" in text


def test_sec3_and_agreement_texts_are_the_run(paper_values):
    m, t2 = paper_values["model"], paper_values["table2"]
    text = _text(DATA / "published.yaml", "entries", "model_mode2_unobservable", "deviation")
    ratio = m["output_over_input_coefficient_at_mu_star"]
    assert f"mu = {m['mu_passive_limits'][1]:.3f}, not at mu* = {m['mu_star']:.3f}" in text
    assert f"{ratio[1] * 100:.1f} % of its collocated value b_2, against {ratio[0] * 100:.2f} % for mode 1" in text
    text = _text(DATA / "published.yaml", "entries", "model_rate_feedback_destabilizes_all_above", "deviation")
    stable2 = m["mode2_stable_above_mu_star_mu"]
    assert f"mu = {stable2[0]:.2f} to {stable2[-1]:.2f}" in text and f"limit {m['mu_passive_limits'][1]:.3f}" in text
    note = _text(DATA / "claims.yaml", "claims", "agreement_quite_good", "note")
    gp, gm = t2["agreement_gap_printed"], t2["agreement_gap_model"]
    assert f"largest gap {max(gp):.3f}, row {gp.index(max(gp)) + 1}" in note
    assert f"largest gap {max(gm):.3f}, row {gm.index(max(gm)) + 1}" in note
    assert t2["agreement_threshold"] == 0.1 and "<= 0.1 in every row" in note


def test_tracking_texts_are_the_run(paper_values):
    f4, f5 = paper_values["fig4"], paper_values["fig5"]
    ev = _text(DATA / "errata.yaml", "sec5_s_mu_rate", "evidence")
    assert f"about {round(f4['tip_error_peak_pd_printed_s_deg'], -1):.0f} deg" in ev
    dev = _text(DATA / "published.yaml", "entries", "fig5_time_constant", "deviation")
    for key in ("adaptation_time_constant", "adaptation_time_constant_fit", "adaptation_time_constant_quasistatic"):
        assert f"({f5[key]:.2f} s)" in dev, key
    gamma_063 = paper_values["model"]["Gamma"] * f5["adaptation_time_constant_quasistatic"] / 0.63 * 1e3
    assert f"Gamma ~ {gamma_063:.1f} g m^2 s^2" in dev


def test_claim_notes_numbers_are_the_run(paper_values):
    share = paper_values["fig5"]["friction_sensitivity"]["chosen"]["oscillation_share_without_friction"]
    note = _text(DATA / "claims.yaml", "claims", "a_hat_oscillation_friction", "note")
    assert f"{share * 100:.0f} % of the oscillation remains" in note


def test_friction_and_time_constant_texts_are_the_run(paper_values):
    """The friction sweep as the rows, claims and finding quote it, and the time-constant
    readings; and the claims the texts call friction-independent hold at every grid point."""
    f4, f5, f6 = paper_values["fig4"], paper_values["fig5"], paper_values["fig6"]
    fs = f5["friction_sensitivity"]
    assert f5["friction_grid_labels"] == ["0.2x", "0.447x", "chosen", "2.24x", "5x"]
    assert f5["friction_verdicts"] == {"two_param_improves_estimate": "flips",
                                       "a_hat_oscillation_from_friction": "flips", "a_hat_oscillates_about_M_t": "holds"}
    assert f5["two_param_improves_estimate_over_range"] == [False, True, True, True, True]
    assert f5["a_hat_oscillation_from_friction_over_range"] == [False, False, True, True, True]
    for lab, eid in (("0.2x", "fig5_friction_oscillation_0_2x"), ("0.447x", "fig5_friction_oscillation_0_447x")):
        text = _text(DATA / "published.yaml", "entries", eid, "deviation")
        assert f"leaves {fs[lab]['oscillation_share_without_friction'] * 100:.0f} %" in text, lab
    # friction-independent over the range: the other tracking claims hold at every grid point
    assert all(f4["adaptive_close_to_ff_over_range"]) and all(f4["ff_improves_on_pd_over_range"])
    assert all(2.0 <= x <= 6.0 for x in f4["tip_error_peak_pd_deg_over_range"])  # fig4_pd_peak's 2-6 deg
    assert all(abs(x - 1) <= 0.25 for x in f5["tip_error_2param_over_1param_over_range"])
    assert all(x <= 12.5 for x in f6["tip_error_peak_steady_deg_over_range"]) and all(f6["rho_mu_error_smaller_over_range"])
    assert all(f5["a_hat_oscillates_about_M_t_over_range"])
    assert all(g["two_param_improves_estimate"] for g in f5["gamma_D_sensitivity"].values())
    tau = f5["adaptation_time_constant_over_range"]
    dev = _text(DATA / "published.yaml", "entries", "fig5_time_constant", "deviation")
    assert f"stays {min(tau):.2f}-{max(tau):.2f} s over the friction range" in dev
    r = f5["adaptation_time_constant_by_reading"]
    assert f"Gamma as eq. (41) uses it {r['Gamma as printed in eq. (41)']:.2f} s" in dev
    assert f"(1 - mu) Gamma, {r['eq. (39) as printed: (1 - mu) Gamma']:.2f} s" in dev
    assert f"Gamma / (1 - mu), {r['eq. (39) corrected: Gamma / (1 - mu)']:.3f} s" in dev


def test_findings_and_notes_numbers_are_the_run(paper_values):
    """The numbers findings.yaml and the claims' notes quote (issue 28 texts), from the run."""
    m, t2, f5 = paper_values["model"], paper_values["table2"], paper_values["fig5"]
    low = t2["mu_cr_lower_by_choice"]
    text = _text(DATA / "findings.yaml", "findings", "low_mu_collocated_rate_loop", "finding")
    assert f"for mu below {t2['mu_lower_closed_form_by_choice']['converged_delay0'][0]:.2f}" in text
    assert f"({t2['mu_lower_closed_form_by_choice']['zero_delay0'][0]:.2f} with a_hat = 0" in text
    assert t2["unstable_below_mu_cr_rows_by_choice"]["converged_delay1"] == [1, 2, 7] and "rows 2 and 7 too" in text
    note = _text(DATA / "findings.yaml", "findings", "low_mu_collocated_rate_loop", "note")
    gap = max(abs(a - b) for k in low for a, b in zip(t2["mu_lower_closed_form_by_choice"][k], low[k])
              if a is not None)
    assert gap < 0.01 and "within 0.01 in every row" in note
    lim = m["mu_passive_limits"]
    for where in (("findings.yaml", "findings", "mode2_not_at_mu_star", "finding"),
                  ("claims.yaml", "claims", "all_modes_unobservable_at_mu_star", "note"),
                  ("claims.yaml", "claims", "small_rate_feedback_all_modes", "note")):
        assert f"{lim[1]:.3f}" in _text(DATA / where[0], *where[1:]), where
    assert f"mu* = {m['mu_star']:.3f}" in _text(DATA / "findings.yaml", "findings", "mode2_not_at_mu_star", "finding")
    note = _text(DATA / "findings.yaml", "findings", "mode2_not_at_mu_star", "note")
    assert f"{lim[0]:.4f}, {lim[1]:.4f}" in note
    assert f"limit of mode 1 ({t2['mu_cr_undamped_delay1'][0]:.4f})" in _text(DATA / "claims.yaml", "claims",
                                                                    "mu_cr_equals_mu_star_nominal", "note")
    # friction_unstated: the first grid point where each statement holds
    labels, b = f5["friction_grid_labels"], f5["friction_grid"]
    chosen = b[labels.index("chosen")]
    first = {k: b[f5[f"{k}_over_range"].index(True)] / chosen
             for k in ("two_param_improves_estimate", "a_hat_oscillation_from_friction")}
    text = _text(DATA / "findings.yaml", "findings", "friction_unstated", "finding")
    assert f"from about {round(first['two_param_improves_estimate'], 2):.2f} times" in text
    assert first["a_hat_oscillation_from_friction"] == 1.0 and "only from about the chosen value up" in text


def test_friction_range_reason_numbers():
    """The numbers of parameters.yaml choices.friction_range's reason, from its inputs."""
    from replicate.damaren2000.params import load

    P = load(DATA)
    a, c = P.apparatus, P.controller
    lo, hi = P.choices.friction_range
    text = _text(DATA / "parameters.yaml", "choices", "friction_range", "reason")
    assert (lo, hi) == (0.2 * a.b1, 5 * a.b1) and a.b1 == a.b3
    def e(x):  # "9.4e-3", as the text writes it
        return f"{x:.1e}".replace("e-0", "e-")

    assert f"b3 = {e(a.J3 / 2)} to {e(a.J3 / 50)} N m s/rad" in text
    assert f"at most {hi / c.Kd * 100:.1f} % of it" in text
