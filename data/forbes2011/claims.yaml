# Forbes & Damaren 2011: the paper's principal claims, central ones first (format: replicate.claims).
# Verdicts are computed from the rows' statuses; `verdict` is the one recorded, which
# tests/forbes2011/test_published.py compares with the computed one.
paper: forbes2011
claims:
  - id: h2_not_spr
    claim: "the performance index we have chosen yields a traditional H2 controller that is not SPR, and hence
      not robust to mass and stiffness perturbations"
    source: "Sec. 4"
    evidence: [h2_not_spr, ws_h2_not_spr_position_noise, ws_h2_not_robust_position_noise, ws_h2_not_spr_tip_force,
               ws_h2_not_robust_tip_force]
    choices:
      "torque + rate noise + position noise (primary: the only family meeting the criterion of parameters.yaml)":
        [h2_not_spr, ws_h2_not_spr_position_noise, ws_h2_not_robust_position_noise]
      "torque + rate noise + tip force (fits the printed J2 closest; the tip force is not in the paper)":
        [ws_h2_not_spr_tip_force, ws_h2_not_robust_tip_force]
    note: "The weights B1, C1, D12, D21 are not printed. Under the primary family (the paper's channels, chosen by
      the criterion of parameters.yaml, committed with the fits, not before them: criteria.yaml) the unconstrained H2 optimum is not SPR and is unstable over part of
      the tip-mass/EI map, as printed; under the tip-force family it is SPR and robust, and the paper's motivation
      for the constrained design is lost. The paper-literal family (torque + rate noise) has no Kp penalty and no
      finite optimum (calibration families)."
    verdict: depends
    because: [weights_unprinted]

  - id: ritz_order_decreases
    claim: >-
      "The optimization was first started with a controller of order one ... and the order was increased to a
      fifth order controller" (Table 2: J2 = 2.9226, 2.8656, 2.8497, 2.8043, 2.7925 for n = 1..5); "the
      controller gradually morphs from a simple low pass filter to a more complicated and better controller"
    source: "Sec. 5.2.1, Table 2"
    evidence: [ordering_ritz_strictly_decreasing, table2_escape_strictly_decreasing, family_ritz_strictly_decreasing_rate_noise,
               family_ritz_strictly_decreasing_position_noise, family_ritz_strictly_decreasing_tip_force]
    note: "Re-optimized under every family the sequence stalls at some n: the warm start that pads h_{n+1} = 0 is
      a stationary point of the order-(n+1) problem (dJ/da = n h_n/(2a) dJ/dh_{n+1}; structural, issue 12).
      Starts off the padded point (h_{n+1} and a perturbed jointly, ritz_escape J2_escape) do not escape it either.
      Non-increasing holds only by construction (table2_monotone)."
    verdict: not reproduced
    because: [ritz_stall]

  - id: full_order_beats_third_order
    claim: >-
      "showing (through numerical studies) that richer controller parameterizations are more effective at
      minimizing the closed-loop H2-norm" (single link: full order J2 = 2.8049 against third order 2.8293)
    source: "Secs. 5.1.1, 5.3.1, 7"
    evidence: [ordering_full_third, family_full_below_third_position_noise, family_full_below_third_tip_force]
    note: "The full-order search runs over every full-order SPR controller from the embedded lower-order designs
      (and the eq. (7) optimum), so full <= third holds by construction (ordering_full_le_third); it is strictly
      lower under the primary and the tip-force families. Under 'torque + rate noise' (no Kp penalty) the ordering
      is not determined (family_full_below_third_rate_noise: every design runs to the Kp bound, the searches are
      path-dependent and the difference is ~1e-5), so that row is not evidence. The eq. (7) parameterization
      alone, from its stored start, ends higher (full_order J2_eq7). Over the registered near-optimal set of
      the weight calibration (result near_optimal, the optimum and 15 members with designs) full < third holds
      for 15 and lies inside the band for one, so the primary family's rows are unresolved (issue 27, item 3)
      and the verdict rests on the tip-force family's row alone."
    verdict: reproduced

  - id: ritz45_beat_third_order
    claim: "the variable controllers of order four and five yield objective function values that are reduced
      more than the controller of Section 5.1. Again, this indicates that having a richer controller
      parameterization is better"
    source: "Sec. 5.2.1"
    evidence: [ordering_ritz45_third, family_ritz45_below_third_position_noise, family_ritz45_below_third_tip_force]
    choices:
      "torque + rate noise + position noise (primary)": [ordering_ritz45_third, family_ritz45_below_third_position_noise]
      "torque + rate noise + tip force": [family_ritz45_below_third_tip_force]
    note: "n = 4 equals n = 3 (Ritz stall) and stays above the third-order design under the primary and the
      tip-force families. Without a Kp penalty ('torque + rate noise') every design runs towards the Kp bound,
      the searches are path-dependent and n = 4, 5 and the third-order design differ by ~1e-5: not determined
      (family_ritz45_below_third_rate_noise), so that family is no admissible choice for this claim (it was the
      only one under which the claim held: verdict 'depends' until issue 23's perturbation test showed it flips).
      Over the registered near-optimal set of the weight calibration (result near_optimal, 16 designed members)
      n = 4 is above the third order for 13 and inside the band for 3, so the primary family's rows are
      unresolved (issue 27, item 3) and the verdict rests on the tip-force family's row."
    verdict: not reproduced
    because: [ritz_stall]

  - id: twolink_ordering
    claim: "The controller parameterization that led to the lowest value of the objective function was the
      full-order formulation (Section 6.3) ... J2 = 80.9141, as compared to J2 = 5538.3361 for the
      diagonal-decoupled controller, and J2 = 99.0982 for the variable-order controller"
    source: "Sec. 7"
    evidence: [twolink_eq7_below_ritz5, twolink_decoupled_worst]
    note: "Under the two-link weights (identity-shaped torque, rate noise and Kp-loop position noise as the single-link
      primary family, one scale fitted to Table 4 row 1) the full-order optimum is below the g(s) Z designs, as
      printed (the eq. (7) optimum by search, the evidence; the search over every full-order SPR controller by
      construction, twolink_full_below_ritz5), but our
      decoupled optimum is below every g(s) Z design and only 18 % above the full order; the printed
      decoupled J2 is far from ours (twolink_decoupled_J2, cause unknown). Under the torque + noise weights used
      before issue 12 (no Kp penalty) neither ordering held."
    verdict: not reproduced
    because: [decoupled_J2_unexplained]

  - id: table4_decreases
    claim: "In Table 4, notice that the objective function steadily decreases from J2 = 166.2870 to 99.0982 as
      n is increased from one to five. This informs us that a higher order controller is more effective at
      minimizing the closed-loop H2-norm"
    source: "Sec. 6.2.1, Table 4"
    evidence: [table4_at_published_decreasing, twolink_ritz_strictly_decreasing, twolink_ritz_chain_strictly_decreasing]
    choices:
      "best over starts (the printed row n and the warm starts; table4 J2_optimized)": [twolink_ritz_strictly_decreasing]
      "the paper's warm-start chain n -> n+1 only (J2_optimized_chain)": [twolink_ritz_chain_strictly_decreasing]
    note: "Under the position-noise weights J2 of the printed rows (Z, Kp re-optimized) rises from row 2 to row 3, and
      the re-optimization stalls at n = 2 and n = 4 under either choice of starts (the padded start is stationary,
      as in the single link). Under the torque + noise weights used before issue 12 the best over starts did
      decrease strictly."
    verdict: not reproduced
    because: [ritz_stall, twolink_weights]

  - id: spr_designs_near_2_8
    claim: "The closed-loop H2-norm using the optimized SPR controllers was all very close, in the range of
      J2 = 2.8. This tells us that the three controller parameterizations are almost all equal with respect
      to finding the global optimum for an SPR controller"
    source: "Sec. 7"
    evidence: [ordering_near_2_8, third_order_J2, full_order_J2, family_near_2_8_position_noise,
               family_near_2_8_tip_force, family_near_2_8_rate_noise]
    choices:
      "torque + rate noise + position noise (primary)": [ordering_near_2_8, third_order_J2, full_order_J2,
                                                         family_near_2_8_position_noise]
      "torque + rate noise + tip force": [family_near_2_8_tip_force]
      "torque + rate noise (no Kp penalty, gains not finite)": [family_near_2_8_rate_noise]
    note: "The J2 level is set by the weights fitted to Table 2, so 'near 2.8' is close to guaranteed for a family
      with finite gains; the third- and full-order J2 (not fitted) are predictions within 3 % under the primary.
      Without a Kp penalty the re-optimized designs fall far below 2.8."
    verdict: depends
    because: [weights_unprinted]

  - id: tip_mass_robust
    claim: "In Fig. 3 we also show the system response when the tip mass has been increased 1.5 times ...
      the system is regulated to zero, although there is a slight increase in the amount of overshoot and
      settling time"
    source: "Sec. 5.1.1 (Fig. 3)"
    evidence: [third_order_tip_mass_stable, third_order_tip_mass_overshoot, third_order_tip_mass_settling,
               ws_spr_designs_robust]
    note: "Directions only ('slight' is not quantified). The SPR designs stay stable over the whole tip-mass/EI
      map under every fitted weight set."
    verdict: reproduced

  - id: spr_control_two_link
    claim: "clearly showing that SPR controllers that are not observer-based can effectively control
      interesting systems such as flexible manipulators"
    source: "Sec. 7 (contribution 2), Figs. 10, 12, 14"
    evidence: [twolink_tracking_stable]
    note: "Every two-link design tracks the slew on the nonlinear arm and stays stable with the link-2 payload
      x0.5, x1 and x1.5 (our perturbation; the paper shows the nominal payload)."
    verdict: reproduced

  - id: passivity_premise
    claim: >-
      "for manipulators carrying large payloads the modified input-output mapping between u = J_theta^-T tau
      and the mu-tip rate ... is passive when 0 <= mu < 1"; "The true-tip rate is captured by mu = 1, which ...
      when combined with u does not represent a passive map"
    source: "Secs. 3.1, 3.2 (from ref. [20])"
    evidence: [pr_mu08, pr_mu1, twolink_mu1_not_passive, twolink_mu08_passive_kyp, twolink_mu08_passive_residues]
    note: "Holds for the single link; for the discretized two-link arm with its finite payload the mu = 0.8
      map is only nearly passive (a modal residue is indefinite, twolink_mu08_passive_residues), closer to
      passive with a larger payload. The KYP solve on that map stops with a solver error, no certificate
      either way (twolink_mu08_passive_kyp: unresolved, not counted)."
    verdict: not reproduced
    because: [passivity_large_payload]

  # Issue 29, item 7: the time-response claims (rows at the end of published.yaml, their readings fixed
  # before the quantities were computed: criteria.yaml time_response_readings).
  - id: ritz_time_response_improves
    claim: >-
      "The controller is "better" in that, when looking at the system response in Fig. 6, there is less
      overshoot and the settling time decreases as the controller order increases and is optimized"
    source: "Sec. 5.2.1 (Fig. 6)"
    evidence: [table2_fig6_settling, table2_fig6_overshoot]
    note: "The time-response half of the Ritz statement (the J2 half is ritz_order_decreases). Fig. 6 shows the
      printed Table 2 controllers, so the rows are their responses from [pi/4, 1] (table2 settling_published,
      overshoot_published); the re-optimized designs stall (n = 4 is the n = 3 design) and are drawn beside them
      in fig3_6_8."
    verdict: reproduced

  - id: n45_almost_identical
    claim: "The system response as controlled by the n = 4 and n = 5 order controllers is almost identical"
    source: "Sec. 5.2.1 (Fig. 6)"
    evidence: [table2_n45_tip_identical, table2_n45_rate_identical, table2_n45_settling_close]
    choices:
      "the response curves of Fig. 6 coincide":
        rows: [table2_n45_tip_identical, table2_n45_rate_identical]
        reading: true
      "the settling times agree":
        rows: [table2_n45_settling_close]
        reading: true
    primary: "the response curves of Fig. 6 coincide"
    primary_why: "the paper reads it off Fig. 6, which shows the tip position and rate curves; it prints no settling time"
    note: "The curves hold: the printed n = 4 and n = 5 responses differ by at most 0.7 % of rho(0) in tip position and
      2.6 % of rho'(0) in tip rate. The settling times do not (2.73 s against 4.05 s, finding
      settling_band_sensitive): the first undershoot leaves the 2 % band for n = 4 and not for n = 5."
    verdict: reproduced

  - id: twolink_decoupled_residual_vibration
    claim: >-
      "The system response is satisfactory, although there is a residual vibration in the x direction of the
      manipulator (as shown in the velocity plot of Fig. 10), which is undesirable" (decoupled design); the
      full-order design: "There is only a moderate amount of overshoot at the end of the manipulator maneuver,
      with no residual vibration"
    source: "Secs. 6.1.1, 6.3.1 (Figs. 10, 14)"
    evidence: [twolink_decoupled_residual_x_vibration]
    note: "With feedforward and feedback, as in Figs. 10 and 14: after the slew the decoupled design's tip x rate
      (RMS) is 2.6 times the full order's. Without feedforward (twolink_tracking feedback_only_*, fig10_12_14) no
      design settles within 10 s."
    verdict: reproduced

  - id: twolink_ritz_full_same_time
    claim: "However, the performance of the variable-order and full-order SPR controller is essentially the same"
    source: "Sec. 6.3.1 (Figs. 12, 14)"
    evidence: [twolink_ritz_full_same_time]
    note: "The RMS tip tracking error of the Ritz n = 5 design is 1.05 times the full order's (nominal payload,
      feedforward and feedback)."
    verdict: reproduced

  - id: twolink_full_beats_decoupled_time
    claim: "The full-order SPR controller outperforms the diagonal-decoupled SPR controller significantly"
    source: "Sec. 6.3.1 (Figs. 10, 14)"
    evidence: [twolink_full_beats_decoupled_time]
    note: "Our decoupled design is not the printed one (J2 81.9 against 5538.3361): its RMS tip tracking error is 0.75
      times the full order's, so it tracks better, not worse."
    verdict: not reproduced
    because: [decoupled_J2_unexplained]
