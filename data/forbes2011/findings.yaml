# The root causes of Forbes & Damaren 2011's deviations, each stated once (format: docs/formats.md
# "Findings"; loader src/replicate/findings.py). Deviating prediction and experimental rows of
# published.yaml name one of these (finding:), and not-reproduced or depends claims of claims.yaml
# name those they rest on (because:). First cut (issue 27); the Forbes 2011 pass (issue 29) refines it.
paper: forbes2011
findings:
  - id: weights_unprinted
    finding: "The paper prints neither its H2 weights B1, C1, D12, D21 nor its modal basis, and no pair (basis, weight family) we fit meets every hard point of the criterion: on the paper's channels the printed Table 2 J2 do not decrease with n at the printed parameters and a weight sits at the fit's bound, and the pair that fits (the tip-force family) adds a channel the paper does not have and makes the unconstrained H2 optimum SPR."
    kind: unstated choice
    evidence: [calibration_primary_meets_criterion, h2_not_spr, basis_cf_h2_not_spr, third_order_rolloff]
    note: >-
      Issue 29's criterion (parameters.yaml families.criterion, committed in afc3d7d before the
      clamped-free fits) is applied to every family in two bases, clamped with the tip mass and
      clamped-free, both scaled phi_i(L) = 1 (calibration families_by_basis). The position-noise
      family (the primary before issue 29) gives up three hard points in both bases: J2 at the
      printed controllers 2.9228, 2.8349, 2.8228, 2.8293, 2.8225 (not decreasing), its H2 bound
      2.7947 above the printed n = 5 value 2.7925 (which no controller can beat), and c_v at the
      fit's lower bound. The paper-literal family (torque + rate noise) puts r at the bound, has
      no Kp penalty and runs to the Kp bound. The tip-force family gives up only the paper's
      channels: its fit is 0.25 % at the printed controllers, decreasing in n (2.9199, 2.8727,
      2.8434, 2.8045, 2.7942), above its H2 bound 2.7635, with every weight inside the fit's box
      and finite gains; the clamped-free basis gives the same within 0.03 %, so the basis is not
      what decides. It is the primary. Under it (and under every member of its near-optimal set,
      and in the clamped-free basis) the unconstrained H2 optimum is SPR, so the SPR constraint
      is never active, the best full-order SPR design is the H2 optimum itself (J2 2.7635), and
      the H2 controller is robust: the paper's Sec. 4 statement fails where its Table 2 fits,
      and holds only where Table 2 does not (shown, not counted: ws_h2_not_spr_position_noise).
      The weights also set the re-optimized designs' gains, roll-off (third order from 54
      rad/s, printed after 100 rad/s) and DC gains. What we cannot establish: whether other
      weights (a family we did not fit, or state weights) reconcile Table 2 with Sec. 4.
  - id: ritz_stall
    finding: "Under every weight set we fitted, on the single link and on the two-link arm, the order-(n+1) Ritz search finds nothing below the order-n optimum at n = 2 and n = 4 (the padded start h_{n+1} = 0 is stationary and no escape start lowers J2 beyond the 1e-4 band), so J2 does not decrease strictly in n as Tables 2 and 4 print."
    kind: unstated choice
    evidence: [ordering_ritz_strictly_decreasing, table2_escape_strictly_decreasing, twolink_ritz_chain_strictly_decreasing]
    note: >-
      Established: at an order-n optimum the start that pads h_{n+1} = 0 is stationary
      (dJ/da = n h_n/(2a) dJ/dh_{n+1}; table2 docstring, tests/forbes2011/test_ritz_stall.py), so
      J2(2) = J2(1) and J2(4) = J2(3) exactly (single link, primary: 2.8390, 2.8390, 2.7915,
      2.7915, 2.7722; two link: 139.6, 139.6, 111.6, 111.6, 96.5); joint escape starts lower J2
      by less than J2_BAND (ritz_escape escape_lowers: false at every order under the primary,
      the same under both BLAS kernels, re-measured for issue 29 on two kernel builds); n = 4 therefore stays above the third-order design (ordering_ritz45_third). It holds
      under all three single-link families, in both bases, and under the two-link weights. Not established: why the
      paper's J2 decreased. Under every fitted family the printed higher-order controllers are
      worse than our lower-order optima (primary, tip force: printed n = 2 at 2.8727 against our
      n = 1 at 2.8390; position noise: printed n = 4 at 2.8293 against our n = 3 at 2.8010), and
      the printed rows are not stationary points of any fitted J2 (calibration
      stationarity_residual up to 0.15 under the primary), so under the J2 we have the printed decrease is not in J2 itself: the kind is the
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
  - id: table3_width
    finding: "Table 3 prints the link base width as 4 mm, and with it neither the printed I = h w^3/12 = 5.2083e-10 m^4 (4 mm gives 2.667e-10) nor the printed link mass 0.3375 kg (rho L h w = 0.27 kg for aluminium) follows, while w = 5 mm gives both."
    kind: paper inconsistency
    evidence: [twolink_I_from_printed_w, twolink_m_from_printed_w, twolink_I_consistent, twolink_m_consistent]
    note: >-
      errata table3_second_moment. The model uses the printed I and m (the width enters neither),
      so the slip moves no model number. The counterfactual result (issue 31) asks which single
      printed value of Table 3 makes both rows agree: the width's one digit 4 -> 5 does, for the
      second moment and the mass together; the height or the length would have to change by a
      factor (97.7 mm, or 62.5 mm and 0.625 m) that no typographic pattern gives, and the
      printed I and m are no typo of the numbers 4 mm gives.
  - id: passivity_large_payload
    finding: "The mu-tip passivity of Sec. 3.1 is ref. [20]'s large-payload result, and with the printed finite two-link payload the mu = 0.8 map is not passive: its elastic residues are rank one, c_k b_k^T, passivity needs every c_k parallel to b_k, and the worst mode is misaligned by 0.116 rad (residue ratio -3.4e-3), so the map is only nearly passive."
    kind: paper inconsistency
    evidence: [twolink_mu08_passive_residues, twolink_residue_rank_one]
    note: >-
      Derived in twolink.residues (R1)-(R7): R_k = c_k b_k^T with b_k = J_theta phi_theta,k
      and c_k = (1 - mu) b_k + mu t_k (t_k the true tip's modal motion), so the misalignment is
      the tip's modal motion across b_k; lambda_min of the symmetric part is -|b||c|
      sin^2(theta/2) < 0 for every theta != 0. No finite payload makes every theta_k zero
      (twolink_model residue_sweep: x10 gives a worst ratio -3e-4). The KYP solve on this map
      stops with NumericalError (twolink_mu08_passive_kyp, unresolved: no evidence either way).
      The single-link premise holds (pr_mu08, pr_mu1), and the SPR designs still stabilize the
      nonlinear arm. Kind: the paper's printed payload and its printed "thus ensuring that the
      mapping is passive" cannot both hold in the paper's (undamped) model class; should
      structural damping or another discretization make the printed arm passive, this would
      become a model limitation. Whether the limit itself holds is payload_rotation_mode.
  - id: payload_rotation_mode
    finding: "When the two-link payload's mass and rotary inertia grow together, one elastic mode is the payload rotating on the arm's elasticity, and its misalignment between c_k and b_k tends to a nonzero limit (0.010-0.035 rad for 1-3 modes per link), so ref. [20]'s large-payload passivity holds in our model only when the payload's mass alone grows."
    kind: unstated choice
    evidence: [twolink_mu08_passive_limit, twolink_mu08_passive_limit_mass_only, twolink_residue_limit_pencil]
    note: >-
      Derived in twolink.residues (R8)-(R10) and checked on the sweep (consistency rows
      twolink_residue_rates_*, twolink_residue_limit_pencil): with the mass alone every mode
      tends to a mode of the arm with its tip pinned and theta_k = O(1/s); with the mass and
      inertia, three constraints (the payload's two translations and its rotation) and two
      joints leave one mode of frequency O(s^-1/2) whose shape tends to the closed form (R9),
      theta* = 0.0102, 0.0284, 0.0351 rad for 1, 2, 3 modes per link (it does not shrink with
      the discretization), and lambda_min / rigid residue stays near -0.009. "Large payload"
      leaves open which of the two grows: that is the kind. Not established: ref. [20]'s own
      model of the payload (not at hand), e.g. whether its output included the payload's
      rotation or its arm had as many joints as the payload has planar coordinates.
  - id: eq7_above_third_order
    finding: "Under every weight family we fitted with finite gains, the optimum of the paper's own full-order parameterization, eq. (7), lies above our third-order design, so the printed full-order advantage (2.8049 < 2.8293) holds only for our search over every full-order SPR controller, which contains the third-order design."
    kind: unstated choice
    evidence: [ordering_eq7_third, family_eq7_below_third_tip_force, full_order_eq7_J2, third_order_J2]
    note: >-
      eq. (7) from the better of two stored starts (full_order_start, the best of a seeded
      40-start study under the tip-force weights, and the same study's best under the
      position-noise weights, parameters.yaml full_order_eq7_starts): J2 2.805 against the third
      order's 2.7745 under the primary pair (tip force; 2.804 under the SkylakeX kernel), 2.8048
      against 2.8003 under the position-noise family. The eq. (7) side reproduces the printed
      2.8049 (full_order_eq7_J2); the third-order side is what moves: ours (started from our
      Ritz n = 3 design, which eq. (5) contains) is 2 % below the printed 2.8293, within the
      3 % of third_order_J2 but enough to reverse a 0.9 % printed gap. Neither the paper's
      weights nor its third-order start are printed: that is the kind. Not established: whether
      some eq. (7)
      point beyond our 40 seeded starts beats the third order (the landscape has many local
      minima), or whether the paper's third-order search ended above its parameterization's optimum.
  - id: third_order_not_printed
    finding: "The paper neither prints its third-order design nor defines 'at rest', so its 'comes to rest after approximately 7 s' cannot be evaluated, and our design settles into the 2 % band in 5.1 s."
    kind: unstated choice
    evidence: [third_order_at_rest_7s]
    note: >-
      Our third-order design has J2 2.7745, 2 % below the printed 2.8293 (third_order_J2,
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
