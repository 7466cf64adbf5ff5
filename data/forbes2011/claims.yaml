# Forbes & Damaren 2011: the paper's principal claims, central ones first (format: replicate.claims).
# Verdicts are computed from the rows' statuses; `verdict` is the one recorded, which
# tests/forbes2011/test_published.py compares with the computed one.
paper: forbes2011
claims:
  - id: h2_not_spr
    claim: "the performance index we have chosen yields a traditional H2 controller that is not SPR, and hence
      not robust to mass and stiffness perturbations"
    source: "Sec. 4"
    evidence: [h2_not_spr, ws_h2_not_robust_tip_force, ws_h2_not_spr_position_noise, ws_h2_not_robust_position_noise]
    choices:
      "tip-force weights (chosen: fits the five printed J2 and keeps their decreasing trend)":
        [h2_not_spr, ws_h2_not_robust_tip_force]
      "position-noise weights (the paper's channels only; fits the printed J2 less closely and loses the trend)":
        [ws_h2_not_spr_position_noise, ws_h2_not_robust_position_noise]
    note: "The weights B1, C1, D12, D21 are not printed. Under the chosen family (it adds a tip-force disturbance
      the paper does not have) the unconstrained H2 controller is SPR and robust, so the paper's motivation for
      the constrained design is lost; under the position-noise set of the calibration search it is not SPR and
      is unstable over part of the tip-mass/EI map, as printed. Result weights_sensitivity; issue 12 compares
      the families as the calibration's primary choice."
    verdict: depends

  - id: ritz_order_decreases
    claim: >-
      "The optimization was first started with a controller of order one ... and the order was increased to a
      fifth order controller" (Table 2: J2 = 2.9226, 2.8656, 2.8497, 2.8043, 2.7925 for n = 1..5); "the
      controller gradually morphs from a simple low pass filter to a more complicated and better controller"
    source: "Sec. 5.2.1, Table 2"
    evidence: [ordering_ritz_strictly_decreasing]
    note: "Re-optimized under the fitted weights the sequence stalls at n = 2 and n = 4: the warm start that pads
      h_{n+1} = 0 is a stationary point of the order-(n+1) problem (structural; issue 12). Non-increasing holds
      only by construction (table2_monotone)."
    verdict: not reproduced

  - id: full_order_beats_third_order
    claim: >-
      "showing (through numerical studies) that richer controller parameterizations are more effective at
      minimizing the closed-loop H2-norm" (single link: full order J2 = 2.8049 against third order 2.8293)
    source: "Secs. 5.1.1, 5.3.1, 7"
    evidence: [ordering_full_third]
    note: "Our full-order optimum is close to the printed one, but our third-order optimum (started from the
      re-optimized Ritz n = 3 design, which eq. (5) contains) is lower still: the full-order search ends in a
      poorer local minimum (issue 12: start it from the embedded lower-order designs)."
    verdict: not reproduced

  - id: ritz45_beat_third_order
    claim: "the variable controllers of order four and five yield objective function values that are reduced
      more than the controller of Section 5.1. Again, this indicates that having a richer controller
      parameterization is better"
    source: "Sec. 5.2.1"
    evidence: [ordering_ritz45_third]
    note: "n = 5 is below the third-order design, n = 4 is not (it equals n = 3, see ritz_order_decreases)."
    verdict: not reproduced

  - id: twolink_ordering
    claim: "The controller parameterization that led to the lowest value of the objective function was the
      full-order formulation (Section 6.3) ... J2 = 80.9141, as compared to J2 = 5538.3361 for the
      diagonal-decoupled controller, and J2 = 99.0982 for the variable-order controller"
    source: "Sec. 7"
    evidence: [twolink_full_below_ritz5, twolink_decoupled_worst]
    note: "Under the two-link weights (identity-shaped torque + noise, one scale fitted to Table 4 row 1) the
      re-optimized g(s) Z designs of order 4-5 are below our full-order optimum, and our decoupled optimum is
      below the g(s) Z designs of order 1-3: neither printed ordering holds; the printed decoupled J2 is far
      from ours (twolink_decoupled_J2)."
    verdict: not reproduced

  - id: table4_decreases
    claim: "In Table 4, notice that the objective function steadily decreases from J2 = 166.2870 to 99.0982 as
      n is increased from one to five. This informs us that a higher order controller is more effective at
      minimizing the closed-loop H2-norm"
    source: "Sec. 6.2.1, Table 4"
    evidence: [table4_at_published_decreasing, twolink_ritz_strictly_decreasing, twolink_ritz_chain_strictly_decreasing]
    choices:
      "best over starts (the printed row n and the warm starts; table4 J2_optimized)": [twolink_ritz_strictly_decreasing]
      "the paper's warm-start chain n -> n+1 only (J2_optimized_chain)": [twolink_ritz_chain_strictly_decreasing]
    note: "J2 of the printed rows (Z, Kp re-optimized) decreases under either choice. The re-optimization
      decreases strictly only when the printed row is also a start; the paper's chain alone stalls at n = 4."
    verdict: depends

  - id: spr_designs_near_2_8
    claim: "The closed-loop H2-norm using the optimized SPR controllers was all very close, in the range of
      J2 = 2.8. This tells us that the three controller parameterizations are almost all equal with respect
      to finding the global optimum for an SPR controller"
    source: "Sec. 7"
    evidence: [ordering_near_2_8, third_order_J2, full_order_J2]
    note: "The J2 level is set by the weights fitted to Table 2, so 'near 2.8' is close to guaranteed; the
      third- and full-order J2 (not fitted) are predictions within 3 %."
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
    evidence: [pr_mu08, pr_mu1, twolink_mu1_not_passive, twolink_mu08_passive_kyp]
    note: "Holds for the single link; for the discretized two-link arm with its finite payload the mu = 0.8
      map is only nearly passive (no KYP certificate), closer to passive with a larger payload."
    verdict: not reproduced
