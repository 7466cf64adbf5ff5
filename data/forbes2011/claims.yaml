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
      fifth order controller" (Table 2: J2 = 2.9226, 2.8656, 2.8497, 2.8043, 2.7925 for n = 1..5); "the
      controller gradually morphs from a simple low pass filter to a more complicated and better controller"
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
    evidence: [ordering_full_third, family_full_below_third_position_noise, family_full_below_third_tip_force]
    note: "The search over every full-order SPR controller starts from the embedded lower-order designs (and the
      eq. (7) optimum), so full <= third holds by construction (ordering_full_le_third), and the strict '<' it
      gives is the containment's, not a test (ordering_full_third, by construction). The claim is about the
      paper's parameterizations: the eq. (7) full-order design against the third order is the test."
    verdict: untestable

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
