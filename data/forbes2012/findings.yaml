# The root causes of Forbes & Damaren 2012's deviations, each stated once (format: docs/formats.md
# "Findings"; loader src/replicate/findings.py). Deviating prediction and experimental rows of
# published.yaml name one of these (finding:), and not-reproduced claims of claims.yaml name
# those they rest on (because:). First cut (issue 27); the per-paper pass refines it.
paper: forbes2012
findings:
  - id: g1star_not_pr
    finding: "On both our link models the largest passive mu (0.163 calibrated, 0.306 with the printed geometry) lies below the mu = 0.6 the paper uses, so g1* is not positive real there."
    kind: model limitation
    evidence: [g1star_pr, g1star_pr_printed, mu_estimate, mu_estimate_printed]
    note: >-
      errata.yaml E4. At mu = 0.6 the flexible residues are negative and min Re g1* = -0.90
      m/(N s) at 19.05 rad/s (calibrated; -0.69 printed). No controller weight enters g1*, so
      it survives every weighting: the hybrid gain margin on g1* is finite (2.57 dB; at most
      14.83 dB over the 9 weight sets) and the smallest hybrid gain margin on g1 sits at mode 1
      (8.92 dB at 18.1 rad/s), not at the printed 14.3 dB at 66.0 rad/s. The mu_estimate rows
      compare the exact limit with the paper's "approximately 0.4", which the paper calls an
      estimate of [14]; they deviate because the model's limit is low. Kind: the cause is not
      established. The paper's Fig. 3 evidently showed a positive real g1* at mu = 0.6, and
      the printed data (already inconsistent with 19.5 rad/s, finding link_first_mode) do not
      fix the payload's geometry or the mode shapes that set the limit; a model the paper's
      numbers allow might be passive at 0.6. Were every model consistent with the printed
      numbers non-passive at 0.6, this would be a paper inconsistency.
  - id: link_first_mode
    finding: "The printed steel link (210 x 1.27 x 76.2 mm) with a 0.6 kg point payload and the 6.4e-2 kg m^2 hub has its first mode at 43.7 rad/s, and the printed 19.5 rad/s needs link and payload properties the paper does not give."
    kind: unstated choice
    evidence: [first_mode_printed]
    note: >-
      errata.yaml E3. The calibrated model fits EI x 0.257 and a payload rotary inertia of
      3.75e-3 kg m^2 to 19.5 and 66.0 rad/s. With handbook steel EI, a payload rotary inertia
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
  - id: h2_unstable_on_g1_model
    finding: "The H2 loop is unstable on the model g1 (plant with derivative filter), as the paper's own analysis says, yet ran on the test bed, which the paper attributes to its g1 model not capturing the test bed's dynamics (Sec. V-E)."
    kind: model limitation
    evidence: [h2_g1_unstable, rms_e_h2]
    note: >-
      The H2 tracking runs on the simulated test bed diverge (|e| > 10 m before 1 s), so both
      H2 RMS errors of Table I, their ratios to the hybrid ones and the test-bed orderings are
      null: Table I's H2 column cannot be re-enacted on any model that, like the paper's,
      makes g1 g2* unstable (h2_g1_unstable, reproduced).
  - id: testbed_unmodelled
    finding: "Our simulated plants lack the test bed's unmodelled dynamics, stiction and sensor noise, which Table I's measured tracking errors include."
    kind: model limitation
    evidence: [rms_e_hybrid, rms_edot_hybrid]
    note: >-
      The hybrid RMS errors are 2.2 (position) and 4.2 (rate) times below Table I; the
      test-bed effects of the simulation (noise, quantization, friction residual) are chosen,
      not measured (parameters.yaml). With the exact mu-tip rate both loops are stable and the
      ordering is reversed (H2 / hybrid 0.91 in position, 0.77 in rate): on a linear model
      without those effects the H2 controller is near optimal, and the paper explains the
      hybrid's advantage by its rejection of high-frequency unmodelled dynamics and noise
      (Sec. V-D). That this is why the ordering reverses is the paper's explanation, not
      established by our run.
