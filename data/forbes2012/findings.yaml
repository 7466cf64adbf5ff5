# The root causes of Forbes & Damaren 2012's deviations, each stated once (format: docs/formats.md
# "Findings"; loader src/replicate/findings.py). Deviating prediction and experimental rows of
# published.yaml name one of these (finding:), and not-reproduced claims of claims.yaml name
# those they rest on (because:). First cut (issue 27); the per-paper pass refines it.
paper: forbes2012
findings:
  - id: g1star_not_pr
    finding: "The paper's mu = 0.6, its mu of approximately 0.4 from [14] and its g1* that is clearly positive real cannot all hold on the printed inertias: [14]'s mass-ratio bound on them is 0.285 and the exact passive limit 0.306 (0.163 on the calibrated link), both below the 0.6 used, so g1* is not positive real there."
    kind: paper inconsistency
    evidence: [mu_estimate_mass_ratio, g1star_pr, g1star_pr_printed, mu_estimate, mu_estimate_printed]
    note: >-
      The mu cascade (issue 30, item 1; errata E4), one root cause counted once. Sec. II-A and
      [14] make the mu-tip map passive for mu below a mass ratio; the printed hub inertia
      (6.4e-2 kg m^2) and 0.6 kg payload put that ratio at 0.285 ([14]'s eq. (24), row
      mu_estimate_mass_ratio; 0.310 with the link's rigid inertia counted noncollocated), and
      the exact limit of the beam model is 0.306 on the printed link and 0.163 on the
      calibrated one (mode 2 binds): the "about 0.4" of [14] agrees with none of them, and the
      mu = 0.6 used is above all of them, so g1* cannot be positive real at it whatever the
      link's stiffness. Its consequences are the claims that name it (because):
      g1star_positive_real, hybrid_gm_infinite_g1star, the gain-margin halves of
      hybrid_margins_g1star (a finite 2.57 dB) and hybrid_margins_g1 (the smallest margin at
      mode 1, 8.92 dB at 18.1 rad/s, not at 66.0 rad/s), and mu_estimate. No controller weight
      enters g1*, so it survives every weighting. What would reconcile the printed numbers is
      not printed. The link fit has a second solution with the printed hub (EI x 0.6216, a
      payload rotary inertia of 0.02773 kg m^2), which binds at 0.183; a hub inertia ten times
      smaller (a misprint reading) makes mu = 0.6 passive (binding 0.744 or 0.725), but only
      with a very different link stiffness (EI x 0.05663 or 0.3522): parameters.yaml
      link_solutions, model summary link_solutions. The passive-mu what-if (margins
      whatif_*, rows *_whatif) shows which consequences flip where g1* is positive real.
  - id: link_first_mode
    finding: "The printed steel link (210 x 1.27 x 76.2 mm) with a 0.6 kg point payload and the 6.4e-2 kg m^2 hub has its first mode at 43.7 rad/s, and the printed 19.5 rad/s needs link and payload properties the paper does not give."
    kind: unstated choice
    evidence: [first_mode_printed]
    note: >-
      errata.yaml E3. The calibrated model fits EI x 0.257 and a payload rotary inertia of
      3.75e-3 kg m^2 to 19.5 and 66.0 rad/s; the same fit has a second solution in the searched box
      (EI x 0.6216, 0.02773 kg m^2: a payload radius of gyration longer than the link), kept as a
      documented choice (parameters.yaml link_solutions). With handbook steel EI, a payload rotary inertia
      alone would need about 0.07 kg m^2 for 19.5 rad/s (a radius of gyration of 0.34 m for 0.6
      kg, longer than the link) and cannot bring the second mode below about 76 rad/s
      (computed with replicate.forbes2012.model for this note, not yet a stored result): the
      printed data and the two quoted frequencies are hard to reconcile, but the paper does not
      print the payload's inertia or the clamp's compliance, so it is not counted a paper
      inconsistency.
  - id: h2_weights_unstated
    finding: "The H2 weights (B1, C1) are not printed, and the hybrid phase margin on g1* spans 74-88 deg over the registered near-optimal set of the weight fit, so the fitted point's 81.9 deg against the printed 86.9 deg is decided by a value the paper omits."
    kind: unstated choice
    evidence: [hyb_g1star_pm]
    note: >-
      Result near_optimal (parameters.yaml near_optimal; 26 members of 1024 Sobol points within
      10 % of the fit's objective). One member reproduces the printed 86.9 deg (the row's spread
      note names it), but no member reproduces the claim's other rows (the crossover at 8.16
      rad/s, the infinite gain margin), so hybrid_margins_g1star stays not reproduced.
  - id: g1star_crossover_plant
    finding: "The hybrid loop on g1* crosses over at 8.19 rad/s against the printed 8.16 rad/s on every near-optimal weight (8.188-8.191 rad/s), so the 0.03 rad/s is set by the plant model, whose hub damping and input scaling the paper does not print."
    kind: unstated choice
    evidence: [hyb_g1star_pm_freq]
    note: >-
      The hub damping is calibrated to omega_c = "approximately 8.25" rad/s (a 5 % target),
      and the input scaling is a hypothesis (errata E5: under u = tau / J_theta there is no
      gain crossover at all). Which omitted value moves the crossover by 0.4 % is not
      established; a sensitivity of the crossover to the hub damping within the omega_c
      tolerance would settle it.
  - id: mode2_untouched
    finding: "On the model neither hybrid controller acts on the second mode (closed-loop mode-2 damping 0.0094 with omega_o = 100 rad/s, 0.0098 with 30 rad/s, against the chosen 1 % structural damping), so the paper's reason for 30 rad/s performing worse cannot show, and which unstated value would make it show is not established."
    kind: unstated choice
    evidence: [hyb_omega_o_30_reason]
    note: >-
      The hybrid controller keeps about 1 % of the H2 controller's gain (hybrid_over_h2_gain_max,
      claim controller_shape) to meet gamma1 gamma2 < 1, so its effect on a lightly damped mode
      at 66 rad/s is small with either cutoff. The H2 weights and the modal damping, both
      unstated, set how much gain there is to give up; neither has been varied for this row.
  - id: whatif_weights_held
    finding: "The passive-mu what-if reading holds the H2 weights fitted to the mu = 0.6 plant and refits only the hub damping, so the hybrid margins it predicts belong to a design tuned to another plant, and their misses are not a test of the paper's numbers."
    kind: method limitation
    evidence: [hyb_g1star_pm_whatif, hyb_g1_gm_whatif]
    note: >-
      Margins keys whatif_* (replicate.forbes2012.whatif: mu = 0.9 x the binding passive limit, 0.147). What the reading
      does decide is the cascade: g1* is positive real there, and the hybrid gain margin on g1*
      becomes infinite as the paper says (row hyb_g1star_gm_whatif), and the smallest gain
      margin on g1 leaves the first mode. The phase margin on g1* and the gain margin on g1 then
      depend on weights that no fit at this mu has chosen; refitting the weights at the
      what-if's mu would take a weight fit (minutes, by hand), outside the DAG's budget.
  - id: dc_constraint_any_omega_c
    finding: "On the model the DC-gain constraint stays infeasible with omega_c = 100 and 1000 rad/s (each certified, gamma1 = 0.85 and the H2 controller held), because the H2 controller's DC gain of 994 N s/m, set by weights the paper does not print, is 845 times the gain bound 1/gamma1, and whether other weights would make it tolerable is not established."
    kind: unstated choice
    evidence: [hyb_dc_tolerable_omega_c_100, hyb_dc_tolerable_omega_c_1000]
    note: >-
      Sec. V-E's remark is hedged ("may be tolerable") and names no other change than omega_c;
      the reading holds gamma1 = 0.85 m/(N s) and g2* (which does not depend on omega_c). The
      hybrid controller keeps A* and B* of g2*, so the only freedom is the row C: the remark's
      argument (g2 would not have to roll off as fast) does not make a fixed-pole controller
      reach 994 N s/m at DC and 1/0.85 N s/m beyond 100 rad/s.
