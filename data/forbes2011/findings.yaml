# The root causes of Forbes & Damaren 2011's deviations, each stated once (format: docs/formats.md
# "Findings"; loader src/replicate/findings.py). Deviating prediction and experimental rows of
# published.yaml name one of these (finding:), and not-reproduced or depends claims of claims.yaml
# name those they rest on (because:). First cut (issue 27); the Forbes 2011 pass (issue 29) refines it.
paper: forbes2011
findings:
  - id: weights_unprinted
    finding: "The paper does not print its H2 weights B1, C1, D12, D21, the weight family we fit decides the designs' gains and whether the H2 optimum is SPR, and the primary family cannot be the paper's, since the printed n = 5 J2 (2.7925) lies below its H2 lower bound (2.7947)."
    kind: unstated choice
    evidence: [h2_lower_bound, table2_J2_published_params_n3, table2_J2_published_params_n4, ws_h2_not_spr_tip_force]
    note: >-
      Sec. 4 names the channels but not the weights; the calibration fits three families to the
      printed Table 2 J2 at the printed controllers. Under the primary (torque + rate noise +
      position noise) the printed J2 is not monotone in n at the printed controllers (2.8228 at
      n = 3, 2.8293 at n = 4: calibration trend_preserved false) and its H2 bound 2.7947 lies
      above the printed n = 5 value 2.7925, which no controller can beat (h2_lower_bound hides it
      behind its 3 % slack; issue 29 makes it a consistency row): these weights cannot be the
      paper's. The family decides: (i) whether the unconstrained H2 optimum is SPR and robust
      (not under the primary, SPR and stable on the whole tip-mass/EI map under the tip-force
      family, which fits Table 2 closest but adds a channel the paper does not name:
      ws_h2_not_spr_tip_force, ws_h2_not_robust_tip_force); (ii) whether the orderings are
      determined at all (the paper-literal torque + rate noise family has no Kp penalty, every
      design runs to the optimizers' Kp bound and J2 falls far below 2.8:
      family_*_rate_noise); (iii) the gains, hence the DC gain: our re-optimized designs have
      Kp 3.6-4.1 N/m against the printed 2.2-3.5 and DC gains of 12.5 dB (Ritz n = 5, third and full order), outside
      'approximately 10 dB' under the 5 % rule (the printed Table 2 controllers themselves give
      6.8-11.5 dB, table2 dc_gain_db_published, so the words are looser than the rule: that the
      weights alone explain the DC gains is not established). Issue 29 also names the tip-rate
      weight at the fit's lower bound and the undocumented modal basis (clamped with tip mass or
      clamped-free, eigenfunction scaling), which changes J2 by an order of magnitude under the
      same weights: both are further unstated choices of the same J2, to be tabulated there.
  - id: ritz_stall
    finding: "Under every weight set we fitted, on the single link and on the two-link arm, the order-(n+1) Ritz search finds nothing below the order-n optimum at n = 2 and n = 4 (the padded start h_{n+1} = 0 is stationary and no escape start lowers J2 beyond the 1e-4 band), so J2 does not decrease strictly in n as Tables 2 and 4 print."
    kind: unstated choice
    evidence: [ordering_ritz_strictly_decreasing, table2_escape_strictly_decreasing, twolink_ritz_chain_strictly_decreasing]
    note: >-
      Established: at an order-n optimum the start that pads h_{n+1} = 0 is stationary
      (dJ/da = n h_n/(2a) dJ/dh_{n+1}; table2 docstring, tests/forbes2011/test_ritz_stall.py), so
      J2(2) = J2(1) and J2(4) = J2(3) exactly (single link, primary: 2.8256, 2.8256, 2.8010,
      2.8010, 2.8002; two link: 139.6, 139.6, 111.6, 111.6, 96.5); joint escape starts lower J2
      by less than J2_BAND (ritz_escape; escape_lowers flips between CPUs, issue 29 re-measures
      it); n = 4 therefore stays above the third-order design (ordering_ritz45_third). It holds
      under all three single-link families and the two-link weights. Not established: why the
      paper's J2 decreased. Under every fitted family the printed higher-order controllers are
      worse than our lower-order optima (primary: printed n = 4 at 2.8293 against our n = 3 at
      2.8010; tip force: printed n = 2 at 2.8727 against our n = 1 at 2.8390), and the printed
      rows are not stationary points of any fitted J2 (calibration stationarity_residual up to
      0.17), so under the J2 we have the printed decrease is not in J2 itself: the kind is the
      unprinted weights (and search starts) the paper's decrease must have depended on. Were a
      J2 found under which the printed rows are optima and the search still stalled, this would
      be a method limitation.
  - id: twolink_weights
    finding: "The two-link weights and the Z and Kp of each Table 4 row are not printed, and under the weights fitted to Table 4 row 1 alone J2 at the printed rows 2-5 lies 10-33 % above the printed values and rises from row 2 to row 3."
    kind: unstated choice
    evidence: [table4_J2_at_published_n3, table4_at_published_decreasing]
    note: >-
      table4 J2_at_published_over_printed = 1.00, 1.10, 1.18, 1.33, 1.30 (row 1 is the
      calibration; Z and Kp re-optimized per printed row, Kp finite). One fitted scale cannot
      carry the level of other rows or other parameterizations: our full-order optimum is 69.3
      against the printed 80.9141 (the eq. (7) search alone ends at 75.8-76.6, also below it), and
      our full-order controller rolls off from 1.8e3 rad/s, not above 1e4 (a different design
      from the printed one). That the weights, rather than the paper's local optima (Sec. 6.3.1's
      29-variable eq. (7) problem), account for the full-order rows is not established.
  - id: decoupled_J2_unexplained
    finding: "The printed diagonal-decoupled design (J2 = 5538.3361, 68 times our optimum of the same parameterization) is not reproduced under any J2 convention we tried, and its cause is not established."
    kind: unstated choice
    evidence: [twolink_decoupled_J2, twolink_decoupled_J2_squared]
    note: >-
      The decoupled controller itself is not printed (only its J2, Fig. 9 and 'adds damping at
      approximately 4 rad/s'), nor are the two-link weights: those are the unstated values the
      kind names, but no tested value of them explains the gap. Our SLSQP optimum is J2 = 81.9,
      below every g(s) Z design and 1.18x our full order, so Sec. 7's ordering (decoupled worst,
      'two orders of magnitude', itself 56-68x by the printed numbers: erratum
      two_orders_of_magnitude) and the 4 rad/s damping corner (ours 1.8 rad/s) fail with it.
      Ruled out: reading the printed value as J2 squared (ours 1.21x, and it puts the decoupled
      design below the printed full order); the other two-link designs follow J2 within a factor
      1.55 (twolink_ordering convention_ratio_spread). The paper calls its design 'a local
      optimum'; an early stop of the paper's search was suggested before and has no support.
  - id: passivity_large_payload
    finding: "The mu-tip passivity of Sec. 3.1 is ref. [20]'s large-payload result, and with the printed finite two-link payload the mu = 0.8 map is not passive (the worst modal residue is indefinite), only nearly so."
    kind: paper inconsistency
    evidence: [twolink_mu08_passive_residues]
    note: >-
      Worst residue min/max eigenvalue ratio -3.4e-3 with the Table 3 payload, -3e-4 with 10x
      the payload (passivity_mu08_residue_ratio_min_payload_x10): passive in the large-payload
      limit only. In an undamped modal model each residue R_k = c_k b_k^T is rank one, so it is
      symmetric positive semidefinite only if c_k is parallel to b_k, which no finite payload
      gives for 0 < mu < 1 (issue 29's reading; its derivation on rows, a payload sweep and the
      modes per link are issue 29 item 4). The KYP solve on this map stops with NumericalError
      (twolink_mu08_passive_kyp, unresolved). The single-link premise holds (pr_mu08, pr_mu1),
      and the SPR designs still stabilize the nonlinear arm. Kind: the paper's printed payload
      and its printed premise cannot both hold in the paper's (undamped) model class; should
      structural damping or another discretization make the printed arm passive, this would
      become a model limitation.
  - id: third_order_not_printed
    finding: "The paper neither prints its third-order design nor defines 'at rest', so its 'comes to rest after approximately 7 s' cannot be evaluated, and our design settles into the 2 % band in 3.7 s."
    kind: unstated choice
    evidence: [third_order_at_rest_7s]
    note: >-
      Our third-order design has J2 2.8003, 1 % below the printed 2.8293 (third_order_J2,
      reproduced); the settling time depends on the band and on the design, neither printed.
  - id: settling_band_sensitive
    finding: "A 2 % settling time tells apart responses whose curves almost coincide: the printed n = 4 and n = 5 responses differ by at most 0.7 % of rho(0) and 2.6 % of rho'(0), yet they settle into the 2 % band at 4.05 s and 2.73 s."
    kind: method limitation
    evidence: [table2_n45_tip_identical, table2_n45_settling_close]
    note: >-
      Issue 29 read "almost identical" by the settling times; the claim's primary reading is the
      curves of Fig. 6 (table2_n45_tip_identical, table2_n45_rate_identical), which hold. The
      settling time is the last exit from a band, and the first undershoot of the tip position
      leaves the band for n = 4 and stays just inside it for n = 5 (responses_published), so the
      statistic moves by that whole undershoot: it, not the responses, separates the two designs.
