# Forbes & Damaren 2011: the paper's principal claims, central ones first (format: replicate.claims).
# Verdicts are computed from the rows' statuses; `verdict` is the one recorded, which
# tests/forbes2011/test_published.py compares with the computed one.
paper: forbes2011
claims:
  - id: h2_not_spr
    claim: "the performance index we have chosen yields a traditional H2 controller that is not SPR, and hence
      not robust to mass and stiffness perturbations"
    source: "Sec. 4"
    evidence: [h2_not_spr, ws_h2_not_robust_tip_force, basis_cf_h2_not_spr]
    choices:
      "clamped with tip mass, tip force (the primary pair: the criterion of parameters.yaml families.criterion)":
        [h2_not_spr, ws_h2_not_robust_tip_force]
      "clamped-free, tip force (the other pair tied for the fewest hard points given up)": [basis_cf_h2_not_spr]
    note: "The weights B1, C1, D12, D21 are not printed. Under both admissible pairs of the criterion (the
      tip-force family, the only one that keeps the printed Table 2 J2 decreasing in n, above the H2 bound, with
      no weight at a bound of the fit; it gives up the paper's channels) the unconstrained H2 optimum is SPR and
      stable over the whole tip-mass/EI map: the paper's motivation for the constrained design is lost. Under the
      position-noise family (the paper's channels; inadmissible: it gives up three hard points) it is not SPR and
      loses part of the map, as printed (ws_h2_not_spr_position_noise, shown, not counted)."
    verdict: not reproduced
    because: [weights_unprinted]

  - id: ritz_order_decreases
    claim: >-
      "The optimization was first started with a controller of order one ... and the order was increased to a
      fifth order controller" (Table 2: J2 = 2.9226, 2.8656, 2.8497, 2.8043, 2.7925 for n = 1..5)
    source: "Sec. 5.2.1, Table 2"
    evidence: [ordering_ritz_strictly_decreasing, table2_escape_strictly_decreasing, basis_cf_ritz_strictly_decreasing]
    note: "Re-optimized under every pair the sequence stalls at some n: the warm start that pads h_{n+1} = 0 is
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
    evidence: [ordering_eq7_third]
    note: "Read on the paper's own full-order parameterization, eq. (7) (Sec. 5.3 optimizes it, 'Design variables:
      x = [diag{Q} r diag{Qc} Kp]', and prints J2 = 2.8049): under the primary pair the eq. (7) optimum (the better
      of full_order_start and the family's own best start of the same seeded 40-start study, full_order
      J2_eq7_best_by_family) is 2.805 against the third order's 2.7745, about 110 times the band, and it loses under
      the inadmissible families too (family_eq7_below_third_position_noise, shown). The project's own search over
      every full-order SPR controller starts from the embedded lower-order designs, so full <= third holds by
      construction (ordering_full_le_third) and its strict '<' is the containment's, not a test (ordering_full_third,
      by construction): it holds under every pair with finite gains."
    verdict: not reproduced
    because: [eq7_above_third_order]

  - id: ritz45_beat_third_order
    claim: "the variable controllers of order four and five yield objective function values that are reduced
      more than the controller of Section 5.1. Again, this indicates that having a richer controller
      parameterization is better"
    source: "Sec. 5.2.1"
    evidence: [ordering_ritz45_third, basis_cf_ritz45_below_third]
    choices:
      "clamped with tip mass, tip force (the primary pair)": [ordering_ritz45_third]
      "clamped-free, tip force": [basis_cf_ritz45_below_third]
    note: "n = 4 equals n = 3 (Ritz stall) and stays above the third-order design under both admissible pairs and
      every member of the near-optimal set; n = 5 is below it. Under the inadmissible families the same holds
      (position noise) or is not determined (torque + rate noise: every design runs to the Kp bound)."
    verdict: not reproduced
    because: [ritz_stall]

  - id: twolink_ordering
    claim: "The controller parameterization that led to the lowest value of the objective function was the
      full-order formulation (Section 6.3) ... J2 = 80.9141, as compared to J2 = 5538.3361 for the
      diagonal-decoupled controller, and J2 = 99.0982 for the variable-order controller"
    source: "Sec. 7"
    evidence: [twolink_eq7_below_ritz5, twolink_decoupled_worst]
    note: "Under the two-link weights (identity-shaped torque, rate noise and Kp-loop position noise as the single-link position-noise family,
      one scale fitted to Table 4 row 1) the full-order optimum is below the g(s) Z designs, as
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
    evidence: [ordering_near_2_8, third_order_J2, full_order_J2, basis_cf_near_2_8]
    choices:
      "clamped with tip mass, tip force (the primary pair)": [ordering_near_2_8, third_order_J2, full_order_J2]
      "clamped-free, tip force": [basis_cf_near_2_8]
    note: "The J2 level is set by the weights fitted to Table 2, so 'near 2.8' is close to guaranteed for a family
      with finite gains; the third- and full-order J2 (not fitted) are predictions within 3 % under the primary.
      Under the inadmissible paper-literal family (no Kp penalty) the re-optimized designs fall far below 2.8
      (family_near_2_8_rate_noise, shown, not counted)."
    verdict: reproduced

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
      "The input-output map between u = J_theta^-1 tau_1 and y = rho_mu' is passive for large payloads. The numerical
      simulations presented in future sections will use mu = 0.8, again ensuring a passive map between u and y. When
      mu = 1, the output is the true-tip rate, but the map between u and rho'_{mu=1} is not passive (that is, the
      transfer function is not PR)"
    source: "Sec. 3.2 (single link)"
    evidence: [pr_mu08, pr_mu1]
    note: "The single link with Table 1's tip mass: u -> rho_mu' is PR at mu = 0.8 and not at mu = 1 (model pr_at_mu08,
      pr_at_mu1). The two-link statements of Sec. 3.1 are the claims twolink_passivity_mu08 (the printed arm) and
      twolink_passivity_large_payload (ref. [20]'s limit; issue 29 split them off this claim)."
    verdict: reproduced

  - id: twolink_passivity_mu08
    claim: >-
      "The true-tip rate is captured by mu = 1, which as previously mentioned, when combined with u does not represent
      a passive map. ... The numerical simulation to be presented in future sections will use mu = 0.8, thus ensuring
      that the mapping u -> rho_mu' is passive"
    source: "Sec. 3.1 (two link, Table 3's payload)"
    evidence: [twolink_mu1_not_passive, twolink_mu08_passive_kyp, twolink_mu08_passive_residues]
    note: "In the linearized two-link model every elastic residue of u -> rho_mu' is rank one, R_k = c_k b_k^T
      (twolink.residues (R4); twolink_residue_rank_one, consistency), so PR needs c_k parallel to b_k with a positive
      coefficient ((R5)). With Table 3's payload the worst mode is misaligned by 0.116 rad (residue ratio -tan^2(theta/2)
      = -3.4e-3): the mu = 0.8 map is nearly, not exactly, passive (twolink_mu08_passive_residues). mu = 1 is not
      passive, as printed. The KYP LMI on the mu = 0.8 map stopped with a solver error (Clarabel NumericalError): that row
      is unresolved (inconclusive) and evidence neither way. The SPR designs still stabilize the nonlinear arm
      (spr_control_two_link)."
    verdict: not reproduced
    because: [passivity_large_payload]

  - id: weak_spr_unlikely
    claim: "it is highly unlikely that the optimal values of the design variables would render the transfer
      function weak SPR"
    source: "Sec. 5.2"
    evidence: [weak_spr_unlikely, basis_cf_weak_spr_unlikely]
    choices:
      "clamped with tip mass, tip force (the primary pair)": [weak_spr_unlikely]
      "clamped-free, tip force": [basis_cf_weak_spr_unlikely]
    note: "Our SPR constraint is weighted, (1 + w^2) Re g(jw) >= margin, so no design of ours can be weak SPR; what
      can be tested is whether the optimum sits on the constraint. Under both admissible pairs it does not (the
      unconstrained H2 optimum is SPR there, claim h2_not_spr), so the optima are strictly SPR with margin, as the
      paper expects. Under the inadmissible position-noise family the margin binds (calibration spr_active_by_family)."
    verdict: reproduced

  - id: optimal_spr_not_observer_based
    claim: "the evidence put forth in this paper suggests that an optimal SPR controller does not have to be
      observer-based"
    source: "Sec. 7 (and Sec. 1: it does not mean that optimal SPR controllers must be observer-based)"
    evidence: [ordering_not_observer_based]
    note: "Under the primary pair the unconstrained H2 controller, which is observer-based, is itself SPR and is the
      SPR optimum (the full-order search ends on its J2); the best controller that is not observer-based, the
      Ritz n = 5 design, stays 0.3 % above it. Read loosely ('very close'), claim spr_designs_near_2_8 holds."
    verdict: not reproduced
    because: [weights_unprinted]

  - id: printed_table2_optima
    claim: "Table 2: the optimal variable-order controllers (Kp, a, h_n and J2 for n = 1..5)"
    source: "Sec. 5.2.1, Table 2"
    evidence: [table2_J2_optimized_n1, table2_J2_optimized_n2, table2_J2_optimized_n3, table2_J2_optimized_n4,
               table2_J2_optimized_n5, table2_Kp_n1, table2_a_n1, table2_h1_n1, table2_Kp_n2, table2_a_n2,
               table2_h1_n2, table2_h2_n2, table2_Kp_n3, table2_a_n3, table2_h1_n3, table2_h2_n3, table2_h3_n3,
               table2_Kp_n4, table2_a_n4, table2_h1_n4, table2_h2_n4, table2_h3_n4, table2_h4_n4, table2_Kp_n5,
               table2_a_n5, table2_h1_n5, table2_h2_n5, table2_h3_n5, table2_h4_n5, table2_h5_n5]
    note: "Predictions under the calibration (only J2 at the printed controllers was fitted): re-optimized, the J2
      are within 3 % of the printed optima, but the designs are not the printed ones (Kp, a and h differ far beyond
      their printed digits, for every member of the near-optimal set): the printed rows are not optima of the
      fitted J2 (calibration stationarity_residual)."
    verdict: not reproduced
    because: [weights_unprinted]

  - id: twolink_passivity_large_payload
    claim: >-
      "In Damaren [20] it was shown that for manipulators carrying large payloads the modified input-output mapping
      between u = J_theta^-T tau and the mu-tip rate, rho_mu' = J_theta(theta, q_e) theta' + mu J_e(theta, q_e) q_e' =
      mu rho'_{mu=1} + (1 - mu) J_theta(theta, q_e) theta' (2), is passive when 0 <= mu < 1"
    source: "Sec. 3.1 (from ref. [20])"
    evidence: [twolink_mu08_misalignment_decreases, twolink_mu08_passive_limit, twolink_mu08_misalignment_decreases_mass_only,
               twolink_mu08_passive_limit_mass_only]
    choices:
      "payload mass and rotary inertia grow together (a heavier body of the same shape)":
        [twolink_mu08_misalignment_decreases, twolink_mu08_passive_limit]
      "payload mass alone grows (rotary inertia as Table 3)":
        [twolink_mu08_misalignment_decreases_mass_only, twolink_mu08_passive_limit_mass_only]
    note: "Tested on our two-link model as a limit (ref. [20] itself is not at hand): the link-2 payload x1, x10, x100,
      x1000 with 1, 2, 3 modes per link (twolink_model residue_sweep). The derivation (twolink.residues (R1)-(R10); its
      rank-one identity, rates and limit checked against the model by the consistency rows twolink_residue_rank_one,
      twolink_residue_rates_mass_and_inertia, twolink_residue_rates_mass_only, twolink_residue_limit_pencil) says passive iff every
      misalignment theta_k between c_k and b_k is zero, which no finite payload gives. With the mass alone every theta_k
      falls as 1/s (c_k -> (1 - mu) b_k, every mode tends to one of the arm with its tip pinned): passive in the limit, as
      stated. With mass and inertia together the worst misalignment falls too but tends to theta* = 0.0102, 0.0284,
      0.0351 rad (1, 2, 3 modes per link): the payload's rotation is an elastic mode the two joints do not hold, and the
      map is passive neither at a finite payload nor in the limit. 'Large payload' does not say which grows."
    verdict: depends
    because: [payload_rotation_mode]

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
