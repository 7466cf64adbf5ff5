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
  - id: first_mode
    claim: "The flexible link is made of steel, is 210.00 mm long, 1.27 mm thick, and 76.20 mm high. The payload mass
      is 0.6 kg, while the hub inertia (including the gearbox) is 6.4e-2 kg m^2. The flexible links first natural
      frequency is 19.5 rad/s."
    source: "Sec. V-A"
    evidence: [first_mode_printed, first_mode_calibrated]
    note: 'The printed link with handbook steel, the 0.6 kg payload as a point mass and the printed hub give 43.7 rad/s,
      not 19.5 (errata E3); the calibrated row is a fit target, shown. The link calibration that reaches 19.5 and 66.0
      rad/s has two solutions in the searched box (parameters.yaml link_solutions), neither printed.'
    because: [link_first_mode]
    verdict: not reproduced
  - id: g1_passive_below_omega_c
    claim: "The system g1(s) is positive real up until approximately 8.25 rad/s. Above this frequency g1(s) has finite
      gain, but does not behave passively."
    source: "Sec. V-B, Fig. 3"
    evidence: [omega_c, gamma1]
    note: 'Untestable, as intended: omega_c is a fit target (the unprinted hub damping is fitted to it) and gamma1 is
      calibrated (the input scaling was chosen partly to match it, errata E5), so nothing predicts them; on the fitted
      model g1 loses positive realness at 8.25 rad/s and its gain beyond it is 0.78 m/(N s).'
    verdict: untestable
  - id: g1star_positive_real
    claim: "clearly the ideal plant g1*(s) is positive real (i.e., has phase bounded by +/-90 deg)"
    source: "Sec. V-B, Fig. 3, with mu = 0.6 of Sec. V-A (Sec. II-A: positive real provided 0 <= mu < 1 while
      carrying a large payload)"
    evidence: [g1star_pr, g1star_pr_printed]
    choices:
      "link calibrated to 19.5 and 66.0 rad/s (chosen)": [g1star_pr]
      "printed geometry, handbook steel": [g1star_pr_printed]
      "mu = 0.6 as printed":
        rows: [g1star_pr, g1star_pr_printed]
        reading: true
      "mu = 0.9 x the binding passive limit (what-if)":
        rows: []
        reading: true
        untestable: "the what-if chooses mu below every per-mode passive limit, so g1* is positive real there by
          construction (row g1star_pr_whatif): nothing predicts it"
    primary: "mu = 0.6 as printed"
    primary_why: "the paper uses mu = 0.6 (Sec. V-A); the what-if (margins whatif_*, replicate.forbes2012.whatif) is our reading of where
      the premise holds, to show which consequences of the mu cascade flip there"
    note: "No controller weight enters g1*: the premise fails on the plant itself, under both link models (the
      binding passive mu is 0.163 calibrated, 0.306 printed, both below the mu = 0.6 used; errata E4), and
      [14]'s own mass-ratio bound on the printed inertias is 0.285 (finding g1star_not_pr, the mu cascade:
      mu = 0.6, mu of about 0.4 from [14] and a positive real g1* cannot all hold). It is the deviation that
      survives any weighting: because of it the hybrid loop on g1* has a finite gain margin and g1's smallest
      gain margin sits at mode 1."
    because: [g1star_not_pr]
    verdict: not reproduced
  - id: hybrid_gm_infinite_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite"
    source: "Sec. V-C, Fig. 5 (premise: g1*(s) positive real, Sec. V-B)"
    evidence: [g1star_pr, g1star_pr_printed, hyb_g1star_gm_any_weight, hyb_g1_gm_mode2_any_weight, hyb_g1star_gm_whatif]
    choices:
      "mu = 0.6 as printed":
        rows: [g1star_pr, g1star_pr_printed, hyb_g1star_gm_any_weight, hyb_g1_gm_mode2_any_weight]
        reading: true
      "mu = 0.9 x the binding passive limit (what-if)":
        rows: [hyb_g1star_gm_whatif]
        reading: true
    primary: "mu = 0.6 as printed"
    primary_why: "the paper uses mu = 0.6 (Sec. V-A); the what-if (margins whatif_*, replicate.forbes2012.whatif) is our reading of where
      the premise holds, to show which consequences of the mu cascade flip there"
    note: The deviation that survives any weighting. The premise fails on the plant itself (g1* is not positive real
      at mu = 0.6 under either link model), and g1* depends on no controller weight; over the 9 weight sets of the sweep
      (the fitted H2 weights and the corners of x 0.1 .. x 10 around them) every hybrid design has
      a finite gain margin on g1* (largest 14.83 dB) and puts the smallest gain margin on g1 at or below mode 1, never
      at the printed 66.0 rad/s. Under the passive-mu what-if reading (mu = 0.147, 0.9 x the binding limit, where g1*
      is positive real) the gain margin on g1* is infinite, as printed, so this consequence flips where the premise
      holds.
    because: [g1star_not_pr]
    verdict: not reproduced
  - id: hybrid_margins_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust;
      the gain margin is infinite, while the phase margin is 86.9 deg (at 8.16 rad/s)"
    source: "Sec. V-C, Fig. 5"
    evidence: [hyb_g1star_gm, hyb_g1star_pm, hyb_g1star_pm_freq, hyb_g1star_gm_whatif, hyb_g1star_pm_whatif,
               hyb_g1star_pm_freq_whatif]
    choices:
      "mu = 0.6 as printed":
        rows: [hyb_g1star_gm, hyb_g1star_pm, hyb_g1star_pm_freq]
        reading: true
      "mu = 0.9 x the binding passive limit (what-if)":
        rows: [hyb_g1star_gm_whatif, hyb_g1star_pm_whatif, hyb_g1star_pm_freq_whatif]
        reading: true
    primary: "mu = 0.6 as printed"
    primary_why: "the paper uses mu = 0.6 (Sec. V-A); the what-if (margins whatif_*, replicate.forbes2012.whatif) is our reading of where
      the premise holds, to show which consequences of the mu cascade flip there"
    note: 'The phase margin is a prediction (kept out of the weight fit) and lands 4.96 deg below the printed value:
      81.9 deg at 8.19 rad/s against 86.9 deg at 8.16 rad/s, outside the printing tolerance. The gain margin is finite
      (2.57 dB at 18.9 rad/s) because g1* is not positive real at mu = 0.6, which no weight changes (claim hybrid_gm_infinite_g1star).
      Under the passive-mu what-if reading the gain margin is infinite and the phase margin 85.5 deg at 7.57 rad/s,
      with the weights fitted at mu = 0.6 held (finding whatif_weights_held).'
    because: [g1star_not_pr, h2_weights_unstated, g1star_crossover_plant, whatif_weights_held]
    verdict: not reproduced
  - id: hybrid_margins_g1
    claim: "The gain margin is 14.3 dB (66.0 rad/s) while the phase margin is 64.3 deg (8.1 rad/s). These margins
      indicate the closed-loop system is quite robust"
    source: "Sec. V-C, Fig. 6"
    evidence: [hyb_g1_gm, hyb_g1_gm_freq, hyb_g1_pm, hyb_g1_pm_freq, hyb_g1_gm_whatif, hyb_g1_gm_freq_whatif]
    choices:
      "mu = 0.6 as printed":
        rows: [hyb_g1_gm, hyb_g1_gm_freq, hyb_g1_pm, hyb_g1_pm_freq]
        reading: true
      "mu = 0.9 x the binding passive limit (what-if)":
        rows: [hyb_g1_gm_whatif, hyb_g1_gm_freq_whatif]
        reading: true
    primary: "mu = 0.6 as printed"
    primary_why: "the paper uses mu = 0.6 (Sec. V-A); the what-if (margins whatif_*, replicate.forbes2012.whatif) is our reading of where
      the premise holds, to show which consequences of the mu cascade flip there"
    note: 'The phase margin and crossover are fit targets of the H2 weights (calibrated): 60.1 deg at 8.10 rad/s. The
      gain margin is a prediction: 8.92 dB at the first mode (18.1 rad/s), not 14.3 dB at 66.0 rad/s, because mode 1
      is not passive on the model (errata E4) for every weight of the family. Under the passive-mu what-if reading the
      smallest gain margin leaves mode 1 but sits at 28.38 dB at 32.3 rad/s, not at the second mode.'
    because: [g1star_not_pr, whatif_weights_held]
    verdict: not reproduced
  - id: h2_margins_g1star
    claim: "When controlled by the H2 controller g2*(jw), the ideal system can tolerate a gain decrease of 5.1 dB
      (at 25.0 rad/s) before instability, while the phase margin is 49.6 deg (at 131 rad/s)."
    source: "Sec. V-C, Fig. 5"
    evidence: [h2_gm, h2_gm_freq, h2_pm, h2_pm_freq]
    note: 'Untestable, as intended: the four H2 margins on g1* are fit targets of the unprinted H2 weights (weight_fit),
      so nothing predicts them. The miss is shown: the fit gives 7.81 dB (decrease) at 24.0 rad/s and 62.5 deg at
      121 rad/s, against 5.1 dB at 25.0 rad/s and 49.6 deg at 131 rad/s.'
    verdict: untestable
  - id: open_loops_similar
    claim: "Notice that the overall shape of the two frequency responses is similar. Because the hybrid controller
      g2(s) was designed to mimic the H2 controller g2*(s), it is logical that the open-loop frequency response
      g1*(s)g2(s) mimics the open-loop frequency response of g1*(s)g2*(s)."
    source: "Sec. V-C, Fig. 5"
    untestable: "'overall shape ... similar' names no measure of shape and no threshold, and none was written before
      the run; a threshold chosen now, with the responses seen, would decide the verdict after the fact"
    note: 'What the run shows (figure fig5_6): the hybrid open loop g1* g2 lies far below g1* g2* at every frequency (the
      hybrid gain is at most 0.0093 of the H2 gain, claim controller_shape), with the same resonance pattern, since g2
      keeps the poles of g2*.'
    verdict: untestable
  - id: hybrid_outperforms_h2
    claim: "The rms error is shown in Table I; the hybrid control outperforms the traditional H2 controller ... The
      hybrid controller is a better rate controller."
    source: "Sec. V-D, Table I"
    evidence: [hybrid_better_e_testbed, hybrid_better_edot_testbed, hybrid_better_e_ideal, hybrid_better_edot_ideal]
    choices:
      "simulated test bed, rate through f(s) (chosen)": [hybrid_better_e_testbed, hybrid_better_edot_testbed]
      "ideal mu-tip rate (g1*)": [hybrid_better_e_ideal, hybrid_better_edot_ideal]
    note: 'Untestable on the model: the H2 loop on g1 is unstable there, as the paper itself says of g1 g2* (row
      h2_g1_unstable, a reproduced prediction), while on the real test bed it worked, so Table I cannot be
      re-enacted on any model that, like the paper''s, makes g1 g2* unstable. Its rows are illustrations, shown and
      not counted: on the simulated test bed the H2 run diverges; the ideal-rate runs (plant g1*, no derivative
      filter, no sensor noise) are another experiment than the paper''s, without the filter and the noise the paper
      credits for the hybrid''s advantage, and there the ordering is reversed (H2 / hybrid RMS 0.91 in position,
      0.77 in rate): to satisfy gamma1 gamma2 < 1 the hybrid controller gives up most of the H2 controller''s
      low-frequency gain (DC gain 2.33 against 994 N s/m).'
    verdict: untestable
  - id: hybrid_spr
    claim: "by chance (that is to say, not by design on our part), the optimal hybrid controller is actually SPR
      over all frequencies, not just at low frequency"
    source: "Sec. V-C"
    evidence: [hyb_spr]
    note: Holds with a grid-free certificate on the fitted design; the paper calls it chance, and on the model it follows
      from the passive-band constraint plus a controller that keeps A* and rolls off.
    verdict: reproduced
  - id: controller_shape
    claim: "The gain of the g2(s) is less than the gain of g2*(s) over all frequencies. Because gamma1 gamma2 < 1
      must be satisfied above omega_c, the gain of g2(s) is reduced over all frequencies (including DC)."
    source: "Sec. V-C, Fig. 4"
    evidence: [hyb_gain_below_h2]
    note: 'Decided by a prediction alone: |g2| < |g2*| holds on a dense grid and as w -> inf (the hybrid gain is at
      most 0.0093 of the H2 gain). The peak and phase words of the same paragraph are fit targets of the H2 weights
      and are claim controller_features (untestable).'
    verdict: reproduced
  - id: controller_features
    claim: "at approximately 19.6 and 66.0 rad/s the magnitude of the H2 controller increases. The hybrid controller
      also has a slight increase in gain at these two frequencies. Similarly, at 19.6 rad/s the phase of g2*(s) dips
      below -135 deg, and g2(s) attempts to mimic the phase response by dipping to -65 deg."
    source: "Sec. V-C, Fig. 4"
    evidence: [h2_peak_mode1, h2_peak_mode2, hyb_peak_mode1, hyb_peak_mode2, phase_h2_dip, phase_hybrid_dip]
    note: 'Untestable, as intended: every one of these features is a fit target of the unprinted H2 weights
      (weight_fit), so nothing the fit did not target predicts them; the miss is shown: g2* peaks near the zeros of
      g1* (23.71 and 70.55 rad/s), not at its resonances, and its phase dips only to -64.9 deg (-72.4 deg at best
      over the weight sweep), not below -135 deg; g2 dips to -31.3 deg, not -65 deg.'
    verdict: untestable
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
  - id: dc_tolerable_larger_omega_c
    claim: "However, if omega_c were much larger (e.g., 100 or 1000 rad/s), then including |g2(j0)| >= |g2*(j0)| may
      be tolerable because g2(s) would not have to roll-off as fast in the low frequency passive/positive real
      frequency band."
    source: "Sec. V-E"
    evidence: [hyb_dc_tolerable_omega_c_100, hyb_dc_tolerable_omega_c_1000]
    choices:
      "omega_c = 100 rad/s": [hyb_dc_tolerable_omega_c_100]
      "omega_c = 1000 rad/s": [hyb_dc_tolerable_omega_c_1000]
    note: 'Tested with the design code (issue 30, item 8): the same GKYP design with the DC-gain constraint, omega_c
      = 100 and 1000 rad/s, gamma1 = 0.85 and g2* held, is infeasible at both, each with a certificate; the H2
      DC gain (994 N s/m) is 845 times the gain bound 1/gamma1.'
    because: [dc_constraint_any_omega_c]
    verdict: not reproduced
  - id: omega_o_30_worse
    claim: "the resultant controller did not perform as well (omega_o = 30 rad/s instead of 100 rad/s)"
    source: "Sec. V-E"
    evidence: [hyb_omega_o_30]
    note: 'Reproduced on a proxy: the paper''s words are about the test bed''s performance; on the fitted design the
      model''s closed-loop H2 cost (rate through f(s), plant g1) is 628.1 with omega_o = 100 rad/s and 731.0 with 30
      rad/s, so 30 rad/s performs worse, as printed. The paper''s reason is claim omega_o_30_reason.'
    verdict: reproduced
  - id: omega_o_30_reason
    claim: "The reason is related to having the controller suppress the second vibration mode of the link ... when
      the cutoff of w(s) is set to 30 rad/s ... the resultant hybrid controller essentially ignores the vibration
      mode at 66.0 rad/s that should be suppressed, which was found to lead to a decrease in closed-loop
      performance."
    source: "Sec. V-E"
    evidence: [hyb_omega_o_30_reason]
    note: 'The closed-loop mode-2 damping ratio (hybrid controller on g1*) is 0.0094 with omega_o = 100 rad/s and
      0.0098 with 30 rad/s: neither design acts on mode 2 beyond the structural damping, and the 30 rad/s one damps it
      slightly more.'
    because: [mode2_untouched]
    verdict: not reproduced
  - id: mu_estimate
    claim: "Guided by the theoretical developments of [14] mu was found to be approximately 0.4. However, [14] only
      provides an estimate of mu; in practice mu = 0.6 is used"
    source: "Sec. V-A"
    evidence: [mu_estimate_mass_ratio, mu_estimate, mu_estimate_printed]
    choices:
      "[14]'s mass-ratio bound on the printed inertias":
        rows: [mu_estimate_mass_ratio]
        reading: true
      "the exact passivity limit of the model":
        rows: [mu_estimate, mu_estimate_printed]
        reading: true
    primary: "[14]'s mass-ratio bound on the printed inertias"
    primary_why: "the sentence says mu was found guided by the theoretical developments of [14], whose result is the
      bound mu* = M_nc / M_t (eqs. (21), (24) of [14]); the exact limit of a model is what that bound estimates"
    note: "[14]'s mass-ratio bound on the printed inertias is 0.285 (0.310 with the link's rigid inertia counted
      noncollocated, 0.274 on the calibrated link), not 0.4. The exact binding (smallest per-mode) passivity limit
      is 0.163 (mode 2) on the calibrated link and 0.306 (mode 1) on the printed one; only the calibrated mode-1
      limit (0.357) would agree with 0.4. Every one of them is below the mu = 0.6 used (finding g1star_not_pr)."
    because: [g1star_not_pr]
    verdict: not reproduced
