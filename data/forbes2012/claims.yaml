# The principal claims of Forbes & Damaren 2012 and the rows of published.yaml that test them
# (format: src/replicate/claims.py). The verdict is computed from the row statuses;
# `verdict` records it and tests/forbes2012/test_published.py compares the two. Numbers in
# `note` are checked against the run by the same test.
paper: forbes2012
claims:
  - id: hybrid_stabilizes_g1
    claim: "when the H2 controller g2*(s) is used to control g1(s), the closed-loop is unstable ... When g2(s)
      is used to control g1(s) the closed-loop system is stable (as we would expect)"
    source: "Sec. V-C (and the hybrid theorem of Sec. III)"
    evidence: [h2_g1_unstable, hyb_g1_stable]
    note: Both closed loops are checked by their poles. The hybrid loop's stability is what the hybrid theorem predicts
      on the model (gamma1(model) gamma2 = 0.92 < 1, omega_c calibrated to 8.25 rad/s), so that half checks theorem
      and code together; the H2 half rests on the H2 weights, which are calibrated (weight_fit, to the H2 margins and
      the printed controller features). The robustness pseudo-paper re-tests both on the nominal plant (forbes2012_h2_nominal_unstable_filtered,
      forbes2012_hybrid_nominal_stable_filtered).
    verdict: reproduced
  - id: g1star_positive_real
    claim: "clearly the ideal plant g1*(s) is positive real (i.e., has phase bounded by +/-90 deg)"
    source: "Sec. V-B, Fig. 3, with mu = 0.6 of Sec. V-A (Sec. II-A: positive real provided 0 <= mu < 1 while
      carrying a large payload)"
    evidence: [g1star_pr, g1star_pr_printed]
    choices:
      "link calibrated to 19.5 and 66.0 rad/s (chosen)": [g1star_pr]
      "printed geometry, handbook steel": [g1star_pr_printed]
    note: "No controller weight enters g1*: the premise fails on the plant itself, under both link models (the
      binding passive mu is 0.163 calibrated, 0.306 printed, both below the mu = 0.6 used; errata E4). It is
      the deviation that survives any weighting: because of it the hybrid loop on g1* has a finite gain margin
      and g1's smallest gain margin sits at mode 1."
    because: [g1star_not_pr]
    verdict: not reproduced
  - id: hybrid_gm_infinite_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite"
    source: "Sec. V-C, Fig. 5 (premise: g1*(s) positive real, Sec. V-B)"
    evidence: [g1star_pr, g1star_pr_printed, hyb_g1star_gm_any_weight, hyb_g1_gm_mode2_any_weight]
    note: The deviation that survives any weighting. The premise fails on the plant itself (g1* is not positive real
      at mu = 0.6 under either link model), and g1* depends on no controller weight; over the 9 weight sets of the sweep
      (the fitted H2 weights and the corners of x 0.1 .. x 10 around them) every hybrid design has
      a finite gain margin on g1* (largest 14.83 dB) and puts the smallest gain margin on g1 at or below mode 1, never
      at the printed 66.0 rad/s.
    because: [g1star_not_pr]
    verdict: not reproduced
  - id: hybrid_margins_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite, while the phase margin is 86.9 deg (at 8.16 rad/s)"
    source: "Sec. V-C, Fig. 5"
    evidence: [hyb_g1star_gm, hyb_g1star_pm, hyb_g1star_pm_freq]
    note: 'The phase margin is a prediction (kept out of the weight fit) and lands 4.96 deg below the printed value:
      81.9 deg at 8.19 rad/s against 86.9 deg at 8.16 rad/s, outside the printing tolerance. The gain margin is finite
      (2.57 dB at 18.9 rad/s) because g1* is not positive real at mu = 0.6, which no weight changes (claim hybrid_gm_infinite_g1star).'
    because: [g1star_not_pr, h2_weights_unstated, g1star_crossover_plant]
    verdict: not reproduced
  - id: hybrid_margins_g1
    claim: "The gain margin is 14.3 dB (66.0 rad/s) while the phase margin is 64.3 deg (8.1 rad/s). These margins
      indicate the closed-loop system is quite robust"
    source: "Sec. V-C, Fig. 6"
    evidence: [hyb_g1_gm, hyb_g1_gm_freq, hyb_g1_pm, hyb_g1_pm_freq]
    note: 'The phase margin and crossover are fit targets of the H2 weights (calibrated): 60.1 deg at 8.10 rad/s. The
      gain margin is a prediction: 8.92 dB at the first mode (18.1 rad/s), not 14.3 dB at 66.0 rad/s, because mode 1
      is not passive on the model (errata E4) for every weight of the family.'
    because: [g1star_not_pr]
    verdict: not reproduced
  - id: hybrid_outperforms_h2
    claim: "The rms error is shown in Table I; the hybrid control outperforms the traditional H2 controller ... The
      hybrid controller is a better rate controller."
    source: "Sec. V-D, Table I"
    evidence: [hybrid_better_e_testbed, hybrid_better_edot_testbed, hybrid_better_e_ideal, hybrid_better_edot_ideal]
    choices:
      "simulated test bed, rate through f(s) (chosen)": [hybrid_better_e_testbed, hybrid_better_edot_testbed]
      "ideal mu-tip rate (g1*)": [hybrid_better_e_ideal, hybrid_better_edot_ideal]
    note: 'On the simulated test bed the H2 loop diverges, as the paper''s own analysis of g1 g2* says it should, while
      on the real test bed it worked: Table I cannot be re-enacted there. Where both loops are stable (ideal rate) the
      ordering is reversed (H2 / hybrid RMS 0.91 in position, 0.77 in rate): to satisfy gamma1 gamma2 < 1 the hybrid
      controller gives up most of the H2 controller''s low-frequency gain (DC gain 2.33 against 994 N s/m).'
    because: [h2_unstable_on_g1_model, testbed_unmodelled]
    verdict: not reproduced
  - id: hybrid_spr
    claim: "by chance (that is to say, not by design on our part), the optimal hybrid controller is actually SPR
      over all frequencies, not just at low frequency"
    source: "Sec. V-C"
    evidence: [hyb_spr]
    note: Holds with a grid-free certificate on the fitted design; the paper calls it chance, and on the model it follows
      from the passive-band constraint plus a controller that keeps A* and rolls off.
    verdict: reproduced
  - id: controller_shape
    claim: "The gain of the g2(s) is less than the gain of g2*(s) over all frequencies ... at approximately 19.6 and
      66.0 rad/s the magnitude of the H2 controller increases. The hybrid controller also has a slight increase
      in gain at these two frequencies. Similarly, at 19.6 rad/s the phase of g2*(s) dips below -135 deg, and
      g2(s) attempts to mimic the phase response by dipping to -65 deg."
    source: "Sec. V-C, Fig. 4"
    evidence: [hyb_gain_below_h2, h2_peak_mode1, h2_peak_mode2, hyb_peak_mode1, hyb_peak_mode2, phase_h2_dip,
               phase_hybrid_dip]
    note: '|g2| < |g2*| holds (the hybrid gain is at most 0.0093 of the H2 gain). The peak and phase features are fit
      targets of the H2 weights, and the fit cannot reach them: g2* peaks near the zeros of g1* (23.71 and 70.55 rad/s),
      not at its resonances, and its phase dips only to -64.9 deg (-72.4 deg at best over the weight sweep), not below
      -135 deg; g2 dips to -31.3 deg, not -65 deg. Calibrated rows never decide a verdict (docs/formats.md), so the
      verdict rests on hyb_gain_below_h2 alone; the peak and phase words are tested by nothing the fit did not target.'
    verdict: reproduced
  - id: dc_constraint_infeasible
    claim: "within the optimization formulation another constraint was added in which the DC gain of g2(s) had to
      be greater than or equal to the DC gain of g2*(s) ... It was found that this constraint severely conflicted
      with the constraint gamma1 gamma2 < 1, and as such the optimization procedure could not converge"
    source: "Sec. V-E"
    evidence: [hyb_dc_infeasible]
    note: 'Reproduced with a certificate, not a failure to converge: the exact SDP ends with status infeasible (were
      it not to certify, the gridded SOCP without back-off, a relaxation of it, would have to be infeasible); with an
      H2 DC gain of 994 N s/m against a gain bound of 1/0.85 beyond omega_c it follows from the paper''s argument.'
    verdict: reproduced
  - id: omega_o_30_worse
    claim: "the resultant controller did not perform as well (omega_o = 30 rad/s instead of 100 rad/s)"
    source: "Sec. V-E"
    evidence: [hyb_omega_o_30]
    note: 'On the fitted design the closed-loop H2 cost (rate through f(s), plant g1) is 628.1 with omega_o = 100 rad/s
      and 731.0 with 30 rad/s: 30 rad/s performs worse, as printed. The paper''s reason (mode-2 suppression) is not
      tested: the closed-loop mode-2 damping ratio barely differs (0.0094 and 0.0098).'
    verdict: reproduced
  - id: mu_estimate
    claim: "Guided by the theoretical developments of [14] mu was found to be approximately 0.4. However, [14] only
      provides an estimate of mu; in practice mu = 0.6 is used"
    source: "Sec. V-A"
    evidence: [mu_estimate, mu_estimate_printed]
    choices:
      "link calibrated to 19.5 and 66.0 rad/s (chosen)": [mu_estimate]
      "printed geometry, handbook steel": [mu_estimate_printed]
    note: "The binding (smallest per-mode) passivity limit is 0.163 (mode 2) on the calibrated link and 0.306
      (mode 1) on the printed one; only the calibrated mode-1 limit (0.357) would agree with 0.4."
    because: [g1star_not_pr]
    verdict: not reproduced
