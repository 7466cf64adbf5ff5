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
    note: "Both closed loops are checked by their poles. The hybrid loop's stability is what the hybrid theorem
      predicts on the model (gamma1(model) gamma2 = 0.92 < 1, omega_c calibrated to 8.25 rad/s), so that half
      checks theorem and code together; the H2 half rests on the H2 weights, which are calibrated (to the H2
      margins) and sit in a corner of their family (issue 13). The robustness pseudo-paper re-tests both on the
      nominal plant (forbes2012_h2_nominal_unstable_filtered, forbes2012_hybrid_nominal_stable_filtered)."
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
    verdict: not reproduced
  - id: hybrid_gm_infinite_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite"
    source: "Sec. V-C, Fig. 5 (premise: g1*(s) positive real, Sec. V-B)"
    evidence: [g1star_pr, g1star_pr_printed, hyb_g1star_gm_any_weight, hyb_g1_gm_mode2_any_weight]
    note: "The deviation that survives any weighting. The premise fails on the plant itself (g1* is not positive
      real at mu = 0.6 under either link model), and g1* depends on no controller weight; over the 9 weight sets
      of the sweep (the chosen H2 weights and each corner of x 0.1 .. x 10) every hybrid design has a finite gain
      margin on g1* (largest 9.22 dB) and puts the smallest gain margin on g1 at or below mode 1, never at the
      printed 66.0 rad/s."
    verdict: not reproduced
  - id: hybrid_margins_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite, while the phase margin is 86.9 deg (at 8.16 rad/s)"
    source: "Sec. V-C, Fig. 5"
    evidence: [hyb_g1star_gm, hyb_g1star_pm, hyb_g1star_pm_freq]
    note: "Two causes, one of which no weighting removes: g1* is not positive real at mu = 0.6 (claim
      g1star_positive_real), so an SPR controller need not give an infinite gain margin; and the current hybrid
      design is degenerate (nearly a constant, DC gain 1.17 N s/m, J(C)/J(0) = 0.989: the H2 weights sit in a
      corner, issue 13), so the printed phase margin is not approached. The paper's crossover exists (|L| = 1 at
      8.18 rad/s with 113 deg) but the smallest margin is at mode 1, where the loop is slightly unstable."
    verdict: not reproduced
  - id: hybrid_margins_g1
    claim: "The gain margin is 14.3 dB (66.0 rad/s) while the phase margin is 64.3 deg (8.1 rad/s). These margins
      indicate the closed-loop system is quite robust"
    source: "Sec. V-C, Fig. 6"
    evidence: [hyb_g1_gm, hyb_g1_gm_freq, hyb_g1_pm, hyb_g1_pm_freq]
    note: "A consequence of the degenerate hybrid design (J(C)/J(0) = 0.989): the margins are those of a nearly
      constant gain on g1. The gain crossover agrees (8.08 rad/s against 8.1), the phase margin does not (91.9
      deg), and the smallest gain margin (3.07 dB) sits at mode 1, which is not passive on the model."
    verdict: not reproduced
  - id: hybrid_outperforms_h2
    claim: "The rms error is shown in Table I; the hybrid control outperforms the traditional H2 controller ... The
      hybrid controller is a better rate controller."
    source: "Sec. V-D, Table I"
    evidence: [hybrid_better_e_testbed, hybrid_better_edot_testbed, hybrid_better_e_ideal, hybrid_better_edot_ideal]
    choices:
      "simulated test bed, rate through f(s) (chosen)": [hybrid_better_e_testbed, hybrid_better_edot_testbed]
      "ideal mu-tip rate (g1*)": [hybrid_better_e_ideal, hybrid_better_edot_ideal]
    note: "On the simulated test bed the H2 loop diverges, as the paper's own analysis of g1 g2* says it should,
      while on the real test bed it worked: Table I cannot be re-enacted there. Where both loops are stable
      (ideal rate) the ordering is reversed (H2 / hybrid RMS 0.84 in position, 0.60 in rate), a consequence of
      the degenerate hybrid design (issue 13)."
    verdict: not reproduced
  - id: hybrid_spr
    claim: "by chance (that is to say, not by design on our part), the optimal hybrid controller is actually SPR
      over all frequencies, not just at low frequency"
    source: "Sec. V-C"
    evidence: [hyb_spr]
    note: "Holds with a grid-free certificate, but the current hybrid controller is nearly a constant gain
      (J(C)/J(0) = 0.989, issue 13), and a positive constant is SPR: the evidence is a consequence of the
      degenerate design and tests little."
    verdict: reproduced
  - id: controller_shape
    claim: "The gain of the g2(s) is less than the gain of g2*(s) over all frequencies ... at approximately 19.6 and
      66.0 rad/s the magnitude of the H2 controller increases. The hybrid controller also has a slight increase
      in gain at these two frequencies. Similarly, at 19.6 rad/s the phase of g2*(s) dips below -135 deg, and
      g2(s) attempts to mimic the phase response by dipping to -65 deg."
    source: "Sec. V-C, Fig. 4"
    evidence: [hyb_gain_below_h2, h2_peak_mode1, h2_peak_mode2, hyb_peak_mode1, hyb_peak_mode2, phase_h2_dip,
               phase_hybrid_dip]
    note: "|g2| < |g2*| holds trivially (the hybrid gain is at most 0.0129 of the H2 gain). The H2 controller's
      gain peaks sit near the zeros of g1*, not at its resonances, and its phase does not dip below -135 deg:
      the H2 weights were fitted to the margins only (issue 13). The hybrid controller is nearly constant, so
      its phase stays within 4.2 deg of zero."
    verdict: not reproduced
  - id: dc_constraint_infeasible
    claim: "within the optimization formulation another constraint was added in which the DC gain of g2(s) had to
      be greater than or equal to the DC gain of g2*(s) ... It was found that this constraint severely conflicted
      with the constraint gamma1 gamma2 < 1, and as such the optimization procedure could not converge"
    source: "Sec. V-E"
    evidence: [hyb_dc_infeasible]
    note: "Reproduced with a certificate, not a failure to converge: the exact SDP ends with status infeasible
      (were it not to certify, the gridded SOCP without back-off, a relaxation of it, would have to be infeasible);
      with an H2 DC gain of 163 N s/m against a gain bound of 1/0.85 beyond omega_c it follows from the
      degenerate H2 design as much as from the paper's argument."
    verdict: reproduced
  - id: omega_o_30_worse
    claim: "the resultant controller did not perform as well (omega_o = 30 rad/s instead of 100 rad/s)"
    source: "Sec. V-E"
    evidence: [hyb_omega_o_30]
    note: "Both designs are nearly the same constant gain on the model (closed-loop H2 costs 340.1 and 339.6),
      so the claim cannot be seen on the current, degenerate design."
    verdict: not reproduced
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
    verdict: not reproduced
