# Every number Forbes & Damaren 2012 print, with tolerance and reason (format: src/replicate/check.py).
# Tolerance rule (issue 27, item 9; docs/formats.md "Tolerances"). Every row names its rule in
# `tolerance_rule`, and its `tolerance` is the one that rule gives (src/replicate/tolerance.py,
# checked when this file is loaded and by tests/test_tolerances.py on every row):
#   half-unit      a printed number tolerates half a unit of its last printed digit (`digits`,
#                  or `printed` when it is a bare number); with compare le/ge, a printed bound
#   approximately  the paper says "approximately": 5 % (rel 0.05)
#   truncated      a value the paper truncated: one-sided (ge; le if negative), tolerance 0
#   exact          a yes/no statement, a count, an index, an infinite (null) value: 0
#   echo           a design input echoed from the project's own files: rel 1e-9 (round-off)
# Any other tolerance is {reason: ...} naming one of the reasons of docs/formats.md, with its
# fields: read from a figure (figure, resolution), calibrated fit residual (criterion,
# residual), order of magnitude (why; rel 0.5), reading of words (words, threshold).
# Free text in `reason` alone is not a reason.
paper: forbes2012
entries:
- id: first_mode_calibrated
  result: model
  key: natural_frequencies
  index: 0
  quantity: first flexible natural frequency (calibrated model)
  value: 19.5
  printed: '19.5'
  unit: rad/s
  source: Sec. V-A
  kind: calibrated
  fit: forbes2012/calibration
  tolerance: &id001
    abs: 0.05
    rel: 0
  tolerance_rule: half-unit
  reason: fit target of EI_factor / payload rotary inertia (parameters.yaml); half a unit of the last printed digit
- id: second_mode_calibrated
  result: model
  key: natural_frequencies
  index: 1
  quantity: second flexible natural frequency (calibrated model)
  value: 66.0
  printed: "approximately 66.0 rad/s"
  unit: rad/s
  source: Sec. V-C (Figs. 3-4 discussion)
  kind: calibrated
  fit: forbes2012/calibration
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "fit target (free modes 19.5 and 66.0 rad/s); the paper gives 66.0 as 'approximately': 5 % (this file's header)"
- id: first_mode_printed
  result: model
  key: natural_frequencies_printed
  index: 0
  quantity: first natural frequency from the printed geometry and handbook steel
  value: 19.5
  printed: '19.5'
  unit: rad/s
  source: Sec. V-A
  kind: prediction
  finding: link_first_mode
  counterfactual: {parameters: [link.youngs_modulus, link.thickness, link.payload_mass, link.length, link.hub_inertia, link.height]}
  tolerance: *id001
  tolerance_rule: half-unit
  reason: half a unit of the last printed digit
  deviation: The printed link (210 x 1.27 x 76.2 mm steel, E = 200 GPa) with a 0.6 kg point payload and 6.4e-2 kg
    m^2 hub gives 43.7 rad/s (second mode 658 rad/s), 2.24 times the quoted value; the calibrated model needs EI
    x 0.257 and a payload rotary inertia of 3.75e-3 kg m^2 (errata E3).
- id: loop_mode1
  result: model
  key: g1star_loop_frequencies
  index: 1
  quantity: first flexible resonance of g1* (Kp loop closed)
  value: 19.6
  printed: "approximately 19.6 rad/s"
  unit: rad/s
  source: Sec. V-C (modes excited at approximately 19.6 and 66.0 rad/s)
  kind: prediction
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 19.6' (Sec. V-C): 5 % (this file's header; the +-0.05 used before was the half-unit rule on words that say approximately); checks the Kp/hub-damping shift of the calibrated free modes. Under the +-0.05 this row was a deviation (the torque-input Kp loop, errata E5, adds a rigid resonance that couples with mode 1 and lowers it to 19.06 rad/s, with the 6.75 rad/s rigid resonance of that loop); within 5 % of the printed words it is reproduced"
- id: loop_mode2
  result: model
  key: g1star_loop_frequencies
  index: 2
  quantity: second flexible resonance of g1* (Kp loop closed)
  value: 66.0
  printed: "approximately 66.0 rad/s"
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  fit: forbes2012/calibration
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 66.0' (Sec. V-C): 5 % (this file's header); the printed 66.0 is the second target of calibration.fit_link"
- id: g1star_pr
  result: model
  key: g1star_is_pr
  quantity: g1* positive real at mu = 0.6
  value: true
  printed: clearly the ideal plant g1*(s) is positive real
  unit: ''
  source: Sec. V-B, Fig. 3; Sec. II-A (passive for 0 <= mu < 1 with a large payload)
  kind: prediction
  finding: g1star_not_pr
  counterfactual:
    parameters: [link.hub_inertia, loop.mu, link.payload_mass]
    residual: {key: min_flexible_residue, compare: ge, value: 0.0, why: "the smallest flexible modal residue c_alpha b_alpha of eq. (5) at mu: g1* of the modal model is positive real only when every one is >= 0"}
  compare: bool
  tolerance: &id002
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: a yes/no claim
  deviation: 'Premise fails on the beam model: the largest passive mu is 0.357 (mode 1) and 0.163 (mode 2) on the
    calibrated model (0.306 for mode 1 on the printed one), so at mu = 0.6 both flexible residues are negative and
    min Re g1* = -0.90 m/(N s) at 19.05 rad/s. Consequence: the hybrid controller (SPR) does not give an infinite
    gain margin on g1*, though that loop is stable at the fitted weights (margins hybrid_g1star_stable; errata E4).'
- id: g1star_pr_printed
  result: model
  key: g1star_is_pr_printed
  quantity: g1* positive real at mu = 0.6, printed geometry and handbook steel (no link calibration)
  value: true
  printed: clearly the ideal plant g1*(s) is positive real
  unit: ''
  source: Sec. V-B, Fig. 3; Sec. II-A (passive for 0 <= mu < 1 with a large payload)
  kind: prediction
  finding: g1star_not_pr
  counterfactual:
    parameters: [link.hub_inertia, loop.mu, link.payload_mass]
    residual: {key: min_flexible_residue_printed, compare: ge, value: 0.0, why: "as g1star_pr, on the printed link"}
  compare: bool
  tolerance: *id002
  tolerance_rule: exact
  reason: a yes/no claim; the same premise on the uncalibrated link, to show the link calibration is not what
    breaks it
  deviation: 'Without the link calibration the premise fails too: the mode-1 residue is negative above mu = 0.306
    (mode 2 is passive for every mu), so at mu = 0.6 min Re g1* = -0.69 m/(N s) (errata E4).'
- id: mu_estimate
  result: model
  key: mu_passive_limit_binding
  quantity: mu bound from the mass ratios of [14] (approximately 0.4) against the binding passivity limit
  value: 0.4
  printed: approximately 0.4
  unit: ''
  source: Sec. V-A
  kind: prediction
  finding: g1star_not_pr
  counterfactual: {parameters: [link.hub_inertia, loop.mu, link.payload_mass]}
  tolerance: &id005 {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "printed as approximately 0.4: 5 % (this file's header; the +/- half a unit of the first digit used before is the half-unit rule, not the one for 'approximately'). [14] bounds mu from above; the model value is the largest mu for which every modal residue of eq. (5) is nonnegative (the smallest per-mode limit)"
  deviation: 'On the calibrated model mode 2 binds at 0.163; mode 1 alone would allow 0.357, which is within the
    tolerance of 0.4, but g1* is not positive real above the smaller limit. The mu = 0.6 used is above both
    (errata E4).'
- id: mu_estimate_printed
  result: model
  key: mu_passive_limit_binding_printed
  quantity: mu bound of [14] (approximately 0.4) against the binding passivity limit, printed geometry
  value: 0.4
  printed: approximately 0.4
  unit: ''
  source: Sec. V-A
  kind: prediction
  finding: g1star_not_pr
  counterfactual: {parameters: [link.hub_inertia, loop.mu, link.payload_mass]}
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "as mu_estimate (approximately: 5 %), on the uncalibrated link (printed geometry, handbook steel)"
  deviation: On the printed geometry mode 1 binds at 0.306 (mode 2 is passive for every mu); 0.4 is not within
    the tolerance and the mu = 0.6 used is above the limit (errata E4).
- id: mu_estimate_mass_ratio
  result: model
  key: mu_star_mass_ratio_printed
  quantity: "mu bound of [14] (approximately 0.4): its mass-ratio formula mu* = min eig (M_nc, M_t), eq. (24) of [14], on the printed inertias"
  value: 0.4
  printed: approximately 0.4
  unit: ''
  source: Sec. V-A
  kind: prediction
  finding: g1star_not_pr
  counterfactual: {parameters: [link.hub_inertia, loop.mu, link.payload_mass]}
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "printed as approximately 0.4: 5 %. The sentence says mu was found 'guided by the theoretical developments of [14]', whose result is this bound (core.noncollocation.mass_ratio_bound); M_nc and M_t are read off the mass matrix of eq. (1) (model.mass_ratio_masses: M_t = M_thetatheta / J_theta^2, M_nc = the payload's point mass), with the printed hub inertia, payload mass and link and no payload rotary inertia (not printed)"
  deviation: "[14]'s bound on the printed inertias is 0.285 (0.310 with the link's rigid inertia counted noncollocated, the most favourable split; 0.274 on the calibrated link), not 0.4: with a 6.4e-2 kg m^2 hub the 0.6 kg payload is 0.6 of 2.10 kg referred to the tip, not a large payload. The mu = 0.6 used is above it by a factor of two."
- id: omega_c
  result: hybrid_parameters
  key: omega_c
  quantity: critical frequency where g1 stops being positive real
  value: 8.25
  printed: "approximately 8.25 rad/s"
  unit: rad/s
  source: Sec. V-B (from Fig. 3)
  kind: calibrated
  fit: forbes2012/calibration
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'positive real up until approximately 8.25 rad/s' (Sec. V-B): 5 % (this file's header; the half unit used before ignored 'approximately'). The hub damping (not printed) is fitted to it; the design uses the printed value"
- id: gamma1
  result: hybrid_parameters
  key: gamma1
  quantity: gain bound of g1 beyond omega_c
  value: 0.85
  printed: '0.85'
  unit: m/(N s)
  source: Sec. V-B (estimated from Fig. 3)
  kind: calibrated
  fit: forbes2012/hybrid_parameters
  tolerance:
    abs: 0.0
    rel: 0.1
  tolerance_rule: {reason: read from a figure, figure: Fig. 3, resolution: {rel: 0.1}}
  reason: 'an estimate read from a plot: 10 %. Calibrated: of the two input scalings, u = tau (errata E5) was chosen
    partly because it brings gamma1 near this number (u = tau / J_theta gives 0.066, hybrid_parameters
    gamma1_printed_input_scaling), and the hub damping is fitted to omega_c. It also depends on the unstated
    damping: 0.46-1.41 over the sensitivity grid'
- id: D12
  result: h2
  key: D12tD12
  quantity: H2 control weight D12^T D12
  value: 0.01
  printed: 1 x 10^-2
  unit: ''
  source: Sec. V-C
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: D21
  result: h2
  key: D21D21t
  quantity: H2 noise weight D21 D21^T
  value: 0.0001
  printed: 1 x 10^-4
  unit: ''
  source: Sec. V-C
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: h2_controller_stable
  result: h2
  key: controller_stable
  quantity: 'H2 controller stable (A* Hurwitz: the hybrid parameterization keeps A*)'
  value: true
  printed: '(implied by Sec. IV: kappa_2 < inf with A*, B* of the H2 controller)'
  unit: ''
  source: Sec. IV
  kind: by construction
  compare: bool
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no. Holds by construction: design.h2_controller raises (the result fails) when A* is not Hurwitz, and
    the weight fit (weight_fit.objective) scores a failed synthesis or design at its maximum, so a built result always
    has it'
- id: h2_gm
  result: margins
  key: h2_g1star_gm_db
  quantity: gain margin (decrease) of the H2 loop on g1*
  value: 5.1
  printed: '5.1'
  unit: dB
  source: Sec. V-C, Fig. 5
  kind: calibrated
  fit: forbes2012/weight_fit
  tolerance:
    abs: 0.05
    rel: 0
  tolerance_rule: half-unit
  reason: fit target of the unprinted H2 weights (weight_fit, with the printed controller features); half a unit of
    the last digit
  deviation: 'B1, C1 are not printed; the three weights (sigma_d, q_p, q_v) are fitted (weight_fit) to the four H2
    margins together with every printed controller feature, and the margins give way: 7.81 dB (decrease) at 24.0 rad/s
    and 62.5 deg at 121 rad/s. The phase crossover sits where the controller''s lightly damped poles nearly cancel
    the zeros of g1*, above the first flexible resonance of the model (19.06 rad/s). With the controllers held fixed
    the gain margin moves from 6.24 to 8.78 dB as the unstated modal damping goes from 0.8 % to 1.2 % (margins_vs_modal_damping_fixed_controllers):
    the 5.1 dB target is fragile.'
- id: h2_gm_freq
  result: margins
  key: h2_g1star_gm_freq
  quantity: phase crossover of the H2 loop on g1*
  value: 25.0
  printed: '25.0'
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  fit: forbes2012/weight_fit
  tolerance: *id001
  tolerance_rule: half-unit
  reason: fit target of the unprinted H2 weights (weight_fit, with the printed controller features); half a unit of
    the last digit
  deviation: 'B1, C1 are not printed; the three weights (sigma_d, q_p, q_v) are fitted (weight_fit) to the four H2
    margins together with every printed controller feature, and the margins give way: 7.81 dB (decrease) at 24.0 rad/s
    and 62.5 deg at 121 rad/s. The phase crossover sits where the controller''s lightly damped poles nearly cancel
    the zeros of g1*, above the first flexible resonance of the model (19.06 rad/s). With the controllers held fixed
    the gain margin moves from 6.24 to 8.78 dB as the unstated modal damping goes from 0.8 % to 1.2 % (margins_vs_modal_damping_fixed_controllers):
    the 5.1 dB target is fragile.'
- id: h2_pm
  result: margins
  key: h2_g1star_pm_deg
  quantity: phase margin of the H2 loop on g1*
  value: 49.6
  printed: '49.6'
  unit: deg
  source: Sec. V-C
  kind: calibrated
  fit: forbes2012/weight_fit
  tolerance: *id001
  tolerance_rule: half-unit
  reason: fit target of the unprinted H2 weights (weight_fit, with the printed controller features); half a unit of
    the last digit
  deviation: 'B1, C1 are not printed; the three weights (sigma_d, q_p, q_v) are fitted (weight_fit) to the four H2
    margins together with every printed controller feature, and the margins give way: 7.81 dB (decrease) at 24.0 rad/s
    and 62.5 deg at 121 rad/s. The phase crossover sits where the controller''s lightly damped poles nearly cancel
    the zeros of g1*, above the first flexible resonance of the model (19.06 rad/s). With the controllers held fixed
    the gain margin moves from 6.24 to 8.78 dB as the unstated modal damping goes from 0.8 % to 1.2 % (margins_vs_modal_damping_fixed_controllers):
    the 5.1 dB target is fragile.'
- id: h2_pm_freq
  result: margins
  key: h2_g1star_pm_freq
  quantity: gain crossover of the H2 loop on g1*
  value: 131.0
  printed: '131'
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  fit: forbes2012/weight_fit
  tolerance:
    abs: 0.5
    rel: 0
  tolerance_rule: half-unit
  reason: fit target of the unprinted H2 weights (weight_fit, with the printed controller features); half a unit of
    the last digit
  deviation: 'B1, C1 are not printed; the three weights (sigma_d, q_p, q_v) are fitted (weight_fit) to the four H2
    margins together with every printed controller feature, and the margins give way: 7.81 dB (decrease) at 24.0 rad/s
    and 62.5 deg at 121 rad/s. The phase crossover sits where the controller''s lightly damped poles nearly cancel
    the zeros of g1*, above the first flexible resonance of the model (19.06 rad/s). With the controllers held fixed
    the gain margin moves from 6.24 to 8.78 dB as the unstated modal damping goes from 0.8 % to 1.2 % (margins_vs_modal_damping_fixed_controllers):
    the 5.1 dB target is fragile.'
- id: h2_g1_unstable
  result: margins
  key: h2_g1_stable
  quantity: 'H2 controller on g1 (with f(s)): closed loop stable?'
  value: false
  printed: the closed-loop is unstable
  unit: ''
  source: Sec. V-C
  kind: prediction
  compare: bool
  spread: {result: near_optimal, key: members, index: h2_g1_stable}
  tolerance: *id002
  tolerance_rule: exact
  reason: yes/no; checked with closed-loop poles
- id: hyb_g1_stable
  result: margins
  key: hybrid_g1_stable
  quantity: 'hybrid controller on g1 (with f(s)): closed loop stable?'
  value: true
  printed: the closed-loop system is stable (as we would expect)
  unit: ''
  source: Sec. V-C
  kind: prediction
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_g1_stable}
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no; checked with closed-loop poles, not with the hybrid theorem that predicts it (the design imposes
    gamma1 gamma2 < 1 against the printed gamma1 = 0.85, the model g1 has its own gamma1 and omega_c)'
- id: hyb_spr
  result: margins
  key: hybrid_is_spr
  quantity: optimal hybrid controller is SPR at all frequencies
  value: true
  printed: the optimal hybrid controller is actually SPR over all frequencies
  unit: ''
  source: Sec. V-C
  kind: prediction
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_is_spr}
  tolerance: *id002
  tolerance_rule: exact
  reason: yes/no; grid-free certificate (no Re g2 = 0 crossing, DC and high-frequency limits positive)
- id: hyb_gain_constraint
  result: margins
  key: hybrid_gamma1_gamma2
  quantity: gamma1 gamma2 of the hybrid controller
  value: 1.0
  printed: gamma1 gamma2 < 1
  unit: ''
  source: Sec. IV constraints
  kind: by construction
  compare: le
  tolerance: *id002
  tolerance_rule: exact
  reason: 'one-sided because the paper states the constraint as an inequality. Holds by construction: the GKYP SDP
    (design.hybrid_gkyp) imposes |g2| <= 1/gamma1 for every |w| >= omega_c as an LMI, and hybrid.claims fails the
    result unless the grid-free certificate holds'
- id: hyb_delta
  result: margins
  key: hybrid_delta2
  quantity: delta2 of the hybrid controller
  value: 0.0
  printed: delta2 > 0
  unit: N s/m
  source: Sec. IV constraints
  kind: by construction
  compare: ge
  tolerance: *id002
  tolerance_rule: exact
  reason: 'one-sided because the paper states the constraint as an inequality. Holds by construction: the GKYP SDP
    imposes Re g2 >= delta_min for every |w| <= omega_c as an LMI, and hybrid.claims fails the result unless the
    grid-free certificate holds'
- id: hyb_dc_infeasible
  result: margins
  key: hybrid_dc_constraint_infeasible
  quantity: the DC-gain constraint |g2(0)| >= |g2*(0)| makes the design infeasible
  value: true
  printed: no solution was found
  unit: ''
  source: Sec. V-E
  kind: prediction
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_dc_constraint_infeasible}
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no: the exact SDP''s status infeasible (or, were the solver not to certify it, infeasibility of the
    gridded SOCP without back-off, a relaxation of it)'
- id: hyb_dc_tolerable_omega_c_100
  result: margins
  key: hybrid_dc_constraint_feasible_omega_c_100
  quantity: "the DC-gain constraint |g2(0)| >= |g2*(0)| is feasible with omega_c = 100 rad/s (gamma1 = 0.85 m/(N s) and the H2 controller held)"
  value: true
  printed: "if omega_c were much larger (e.g., 100 or 1000 rad/s), then including |g2(j0)| >= |g2*(j0)| may be tolerable"
  unit: ''
  source: Sec. V-E
  kind: prediction
  finding: dc_constraint_any_omega_c
  certificate: {key: hybrid_dc_constraint_status_omega_c_100}
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_dc_constraint_feasible_omega_c_100}
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: "yes/no, read as feasibility of the same GKYP design with omega_c = 100 rad/s, the printed gamma1 and the same g2* (the remark names no other change): the exact SDP's status, or the gridded SOCP without back-off, a relaxation, when the SDP does not certify (hybrid_design.dc_feasibility)"
  deviation: "Infeasible, with a certificate: with the H2 controller's DC gain of 994 N s/m the constraint conflicts with gamma1 gamma2 < 1 at omega_c = 100 rad/s too."
- id: hyb_dc_tolerable_omega_c_1000
  result: margins
  key: hybrid_dc_constraint_feasible_omega_c_1000
  quantity: "the DC-gain constraint |g2(0)| >= |g2*(0)| is feasible with omega_c = 1000 rad/s (gamma1 = 0.85 m/(N s) and the H2 controller held)"
  value: true
  printed: "if omega_c were much larger (e.g., 100 or 1000 rad/s), then including |g2(j0)| >= |g2*(j0)| may be tolerable"
  unit: ''
  source: Sec. V-E
  kind: prediction
  finding: dc_constraint_any_omega_c
  certificate: {key: hybrid_dc_constraint_status_omega_c_1000}
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_dc_constraint_feasible_omega_c_1000}
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: "yes/no, read as feasibility of the same GKYP design with omega_c = 1000 rad/s, the printed gamma1 and the same g2* (the remark names no other change): the exact SDP's status, or the gridded SOCP without back-off, a relaxation, when the SDP does not certify (hybrid_design.dc_feasibility)"
  deviation: "Infeasible, with a certificate: with the H2 controller's DC gain of 994 N s/m the constraint conflicts with gamma1 gamma2 < 1 at omega_c = 1000 rad/s too."
- id: hyb_omega_o_30
  result: margins
  key: hybrid_omega_o_30_worse
  quantity: omega_o = 30 rad/s gives a worse controller than 100 rad/s
  value: true
  printed: the resultant controller did not perform as well
  unit: ''
  source: Sec. V-E
  kind: prediction
  proxy: true
  why: "the paper's 'did not perform as well' is the test bed's closed-loop performance, which the model cannot re-enact (Table I's rows are illustrations); the model's closed-loop H2 cost of the same weights, with the rate through f(s) on plant g1, stands in for it"
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_omega_o_30_worse}
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no: closed-loop H2 cost (same weights, rate through f(s), plant g1): 628.1 with omega_o = 100 rad/s
    against 731.0 with omega_o = 30 rad/s'
- id: hyb_omega_o_30_reason
  result: margins
  key: hybrid_omega_o_100_more_mode2_damping
  quantity: "the paper's reason: with omega_o = 100 rad/s the hybrid controller suppresses the second mode (66.0 rad/s), with 30 rad/s it ignores it (closed-loop mode-2 damping, 100 above 30)"
  value: true
  printed: "The reason is related to having the controller suppress the second vibration mode of the link ... the resultant hybrid controller essentially ignores the vibration mode at 66.0 rad/s"
  unit: ''
  source: Sec. V-E
  kind: prediction
  finding: mode2_untouched
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_omega_o_100_more_mode2_damping}
  tolerance: *id002
  tolerance_rule: exact
  reason: "yes/no: the damping ratio of the closed-loop pole nearest 66.0 rad/s (hybrid controller on g1*) with omega_o = 100 rad/s against 30 rad/s"
  deviation: "The closed-loop mode-2 damping is 0.0094 with omega_o = 100 rad/s and 0.0098 with 30 rad/s: both near the chosen 1 % structural damping, and the 30 rad/s design damps mode 2 slightly more, not less."
- id: hyb_g1star_gm
  result: margins
  key: hybrid_g1star_gm_db
  quantity: gain margin of the hybrid loop on g1*
  value: null
  printed: infinite
  unit: dB
  source: Sec. V-C
  kind: prediction
  group: g1star_gm_infinite
  finding: g1star_not_pr
  spread: {result: near_optimal, key: members, index: hybrid_g1star_gm_db}
  tolerance: *id002
  tolerance_rule: exact
  reason: infinite (null) claimed
  deviation: 'On the model g1* is not positive real at mu = 0.6 (errata E4): near the first flexible mode Re g1* =
    -0.90 m/(N s), and the loop g1* g2 crosses -180 deg there, so the gain margin is finite: 2.57 dB (decrease) at
    18.9 rad/s. The loop is stable (largest closed-loop pole real part -0.138 1/s) and has the paper''s gain crossover
    (8.19 rad/s). No weight of the family gives an infinite margin (row hyb_g1star_gm_any_weight).'
- id: hyb_g1star_pm
  result: margins
  key: hybrid_g1star_pm_deg
  quantity: phase margin of the hybrid loop on g1*
  value: 86.9
  printed: '86.9'
  unit: deg
  source: Sec. V-C
  kind: prediction
  finding: h2_weights_unstated
  spread: {result: near_optimal, key: members, index: hybrid_g1star_pm_deg}
  tolerance: *id001
  tolerance_rule: half-unit
  reason: half a unit of the last digit; a prediction (the weights were fitted without the hybrid margins on g1*)
  deviation: '81.9 deg at 8.19 rad/s, 4.96 deg below the printed 86.9 at the fitted weights: within the 5 deg the weight
    fit aimed at, outside the printing tolerance. Over the registered near-optimal set of the weight fit (result
    near_optimal, parameters.yaml near_optimal) it ranges over about 74-88 deg, and one member reproduces 86.9 (the
    spread note names it); the claim still fails for every member, on the gain margin and the crossover.'
- id: hyb_g1star_pm_freq
  result: margins
  key: hybrid_g1star_pm_freq
  quantity: gain crossover of the hybrid loop on g1*
  value: 8.16
  printed: '8.16'
  unit: rad/s
  source: Sec. V-C
  kind: prediction
  finding: g1star_crossover_plant
  counterfactual:
    parameters: [hybrid.omega_c, calibrated.hub_damping, hybrid.gamma1]
    expensive: true
    pairs: []
    why: "a hybrid design (H2 synthesis and GKYP SDP) per evaluation: about a second; the omega_c row (hybrid_parameters) is re-evaluated with it"
  spread: {result: near_optimal, key: members, index: hybrid_g1star_pm_freq}
  tolerance:
    abs: 0.005
    rel: 0
  tolerance_rule: half-unit
  reason: half a unit of the last digit; a prediction
  deviation: The gain crossover is at 8.19 rad/s against the printed 8.16; over the registered near-optimal set of the
    weight fit it stays within 8.188-8.191 rad/s (the spread note), so the 0.03 rad/s is the model's (plant, Kp loop,
    calibrated hub damping), not the weights'.
- id: hyb_g1star_gm_any_weight
  result: margins
  key: hybrid_g1star_gm_infinite_any_weight
  quantity: 'some H2 weighting gives the hybrid loop on g1* an infinite gain margin (weight sweep: the chosen
    sigma_d, q_p, q_v and each corner of x 0.1 .. x 10 around them, each redesigned)'
  value: true
  printed: the gain margin is infinite
  unit: ''
  source: Sec. V-C, Fig. 5
  kind: prediction
  group: g1star_gm_infinite
  finding: g1star_not_pr
  compare: bool
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no: dense-grid phase crossovers of g1* g2 for every design of the sweep (margins weight_sweep). A
    sweep is evidence, not a proof, that no weight changes the outcome; the cause below is weight-free'
  deviation: 'Every one of the 9 weight sets gives a finite gain margin on g1* (the largest 14.83 dB): the cause is the plant, which no weight enters. g1*
    is not positive real at mu = 0.6 (rows g1star_pr, g1star_pr_printed; errata E4), so near its first mode the loop
    g1* g2 reaches the negative real axis whatever C the design picks.'
- id: hyb_g1_gm_mode2_any_weight
  result: margins
  key: hybrid_g1_min_gm_at_mode2_any_weight
  quantity: 'some H2 weighting puts the smallest gain margin of the hybrid loop on g1 at the second mode (36-130
    rad/s), as printed (14.3 dB at 66.0 rad/s); same sweep'
  value: true
  printed: The gain margin is 14.3 dB (66.0 rad/s)
  unit: ''
  source: Sec. V-C, Fig. 6
  kind: prediction
  group: g1_gm_at_mode2
  finding: g1star_not_pr
  compare: bool
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no: frequency of the smallest |GM| of g1 g2 (dense grid) for every design of the sweep, against
    the mode-2 band of the controller-shape rows'
  deviation: Every one of the 9 weight sets puts the smallest gain margin of the hybrid loop on g1 below 36 rad/s, at or below the first mode, which is not
    passive on the model at mu = 0.6 (errata E4); the printed mode-2 gain margin is never the binding one.
- id: hyb_g1_gm
  result: margins
  key: hybrid_g1_gm_db
  quantity: gain margin of the hybrid loop on g1
  value: 14.3
  printed: '14.3'
  unit: dB
  source: Sec. V-C, Fig. 6
  kind: prediction
  finding: g1star_not_pr
  spread: {result: near_optimal, key: members, index: hybrid_g1_gm_db}
  tolerance: *id001
  tolerance_rule: half-unit
  reason: half a unit of the last digit; a prediction (kept out of the weight fit)
  deviation: 'The smallest gain margin of the hybrid loop on g1 is 8.92 dB at 18.1 rad/s, at the first flexible mode,
    which is not passive on the model at mu = 0.6 (errata E4); the printed 14.3 dB is at 66.0 rad/s, the second mode.
    No weight of the family moves the smallest margin to the second mode (row hyb_g1_gm_mode2_any_weight), which is
    why it was kept out of the fit: a prediction.'
- id: hyb_g1_gm_freq
  result: margins
  key: hybrid_g1_gm_freq
  quantity: phase crossover of the hybrid loop on g1
  value: 66.0
  printed: '66.0'
  unit: rad/s
  source: Sec. V-C
  kind: prediction
  group: g1_gm_at_mode2
  finding: g1star_not_pr
  spread: {result: near_optimal, key: members, index: hybrid_g1_gm_freq}
  tolerance: *id001
  tolerance_rule: half-unit
  reason: half a unit of the last digit; a prediction (kept out of the weight fit)
  deviation: 'The smallest gain margin of the hybrid loop on g1 is 8.92 dB at 18.1 rad/s, at the first flexible mode,
    which is not passive on the model at mu = 0.6 (errata E4); the printed 14.3 dB is at 66.0 rad/s, the second mode.
    No weight of the family moves the smallest margin to the second mode (row hyb_g1_gm_mode2_any_weight), which is
    why it was kept out of the fit: a prediction.'
- id: hyb_g1_pm
  result: margins
  key: hybrid_g1_pm_deg
  quantity: phase margin of the hybrid loop on g1
  value: 64.3
  printed: '64.3'
  unit: deg
  source: Sec. V-C
  kind: calibrated
  tolerance: *id001
  tolerance_rule: half-unit
  reason: fit target of the H2 weights (weight_fit); half a unit of the last digit
  deviation: 'Fitted with the other controller features: 60.1 deg at 8.10 rad/s, 4.2 deg below the printed 64.3 (within
    the 5 deg the weight fit aimed at); the fit trades it against the H2 margins and the controller shape (weight_fit.yaml
    residuals).'
  fit: forbes2012/weight_fit
- id: hyb_g1_pm_freq
  result: margins
  key: hybrid_g1_pm_freq
  quantity: gain crossover of the hybrid loop on g1
  value: 8.1
  printed: '8.1'
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  tolerance: *id001
  tolerance_rule: half-unit
  reason: fit target of the H2 weights (weight_fit); half a unit of the last digit
  fit: forbes2012/weight_fit
# The passive-mu what-if reading (issue 30, item 2; margins keys whatif_*, replicate.forbes2012.whatif): mu = 0.9 x the
# binding passive limit of the calibrated model, hub damping refitted to omega_c = 8.25 rad/s, H2
# weights held, H2 and hybrid controllers redesigned. Predictions under that documented reading:
# do the consequences of the mu cascade (finding g1star_not_pr) flip where g1* is positive real?
- id: g1star_pr_whatif
  result: margins
  key: whatif_g1star_is_pr
  quantity: g1* positive real under the what-if reading (mu = 0.9 x the binding passive limit)
  value: true
  printed: clearly the ideal plant g1*(s) is positive real
  unit: ''
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: by construction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: "yes/no. Holds by construction: the reading puts mu below every per-mode passive limit, so every modal residue of eq. (5) is positive and the Kp loop keeps g1* positive real; checked on the model result's grid"
- id: hyb_g1star_gm_whatif
  result: margins
  key: whatif_hybrid_g1star_gm_db
  quantity: gain margin of the hybrid loop on g1*, under the what-if reading
  value: null
  printed: infinite
  unit: dB
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: prediction
  spread: {result: near_optimal, key: members, index: whatif_hybrid_g1star_gm_db}
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: infinite (null) claimed; dense grid (40001 points), as the margins result
- id: hyb_g1star_pm_whatif
  result: margins
  key: whatif_hybrid_g1star_pm_deg
  quantity: phase margin of the hybrid loop on g1*, under the what-if reading
  value: 86.9
  printed: '86.9'
  unit: deg
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: prediction
  finding: whatif_weights_held
  spread: {result: near_optimal, key: members, index: whatif_hybrid_g1star_pm_deg}
  tolerance: {abs: 0.05, rel: 0}
  tolerance_rule: half-unit
  reason: half a unit of the last digit
  deviation: "85.5 deg at 7.57 rad/s: closer to the printed 86.9 deg than at mu = 0.6 (81.9 deg), still outside the printing tolerance, with weights fitted to the mu = 0.6 plant and held."
- id: hyb_g1star_pm_freq_whatif
  result: margins
  key: whatif_hybrid_g1star_pm_freq
  quantity: gain crossover of the hybrid loop on g1*, under the what-if reading
  value: 8.16
  printed: '8.16'
  unit: rad/s
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: prediction
  finding: whatif_weights_held
  spread: {result: near_optimal, key: members, index: whatif_hybrid_g1star_pm_freq}
  tolerance: {abs: 0.005, rel: 0}
  tolerance_rule: half-unit
  reason: half a unit of the last digit
  deviation: "The gain crossover moves to 7.57 rad/s (8.19 rad/s at mu = 0.6): the what-if changes the plant the held weights were fitted to."
- id: hyb_g1_gm_whatif
  result: margins
  key: whatif_hybrid_g1_gm_db
  quantity: gain margin of the hybrid loop on g1, under the what-if reading
  value: 14.3
  printed: '14.3'
  unit: dB
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: prediction
  finding: whatif_weights_held
  spread: {result: near_optimal, key: members, index: whatif_hybrid_g1_gm_db}
  tolerance: {abs: 0.05, rel: 0}
  tolerance_rule: half-unit
  reason: half a unit of the last digit
  deviation: "The smallest gain margin of the hybrid loop on g1 leaves mode 1 (8.92 dB at 18.1 rad/s at mu = 0.6) but goes to 28.38 dB at 32.3 rad/s, not to 14.3 dB at the second mode."
- id: hyb_g1_gm_freq_whatif
  result: margins
  key: whatif_hybrid_g1_gm_freq
  quantity: phase crossover of the smallest gain margin of the hybrid loop on g1, under the what-if reading
  value: 66.0
  printed: '66.0'
  unit: rad/s
  source: "Sec. V-C, under the passive-mu what-if reading (margins whatif_*; replicate.forbes2012.whatif; issue 30, item 2)"
  kind: prediction
  finding: whatif_weights_held
  spread: {result: near_optimal, key: members, index: whatif_hybrid_g1_gm_freq}
  tolerance: {abs: 0.05, rel: 0}
  tolerance_rule: half-unit
  reason: half a unit of the last digit
  deviation: "At 32.3 rad/s, between the two flexible modes of g1* (19.81 and 66.00 rad/s at this mu), not at 66.0 rad/s."
# Table I: 10 rows from 4 printed numbers, all of kind illustration (issue 30, item 6): shown,
# not counted. Table I was measured on the test bed, where both loops ran; on the model the H2
# loop on g1 is unstable, as the paper itself says of g1 g2* (row h2_g1_unstable, a reproduced
# prediction), so the simulated test bed cannot re-enact it, and the ideal-rate runs (plant g1*,
# no derivative filter, no noise) are another experiment than the paper's, without the filter
# and the noise the paper credits for the hybrid's advantage. Claim hybrid_outperforms_h2 is
# therefore untestable on the model.
- id: rms_e_hybrid
  result: tracking
  key: rms_e_hybrid
  quantity: RMS tip-position error, hybrid control
  value: 0.002664
  printed: 2.664 x 10^-3
  unit: m
  source: Table I
  kind: illustration
  tolerance: &id003
    abs: 0
    rel: 0.5
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: 'experiment vs a model with chosen test-bed effects: within 50 % is agreement in magnitude only'
  deviation: 'The model gives 12.1e-4 m, 2.2 times below the measurement: the test-bed effects are chosen (not measured)
    and the simulated friction is fully known to the feedforward except a 0.01 N m residual; the measured error
    includes unmodelled stiction and dynamics (Sec. V-D).'
- id: rms_edot_hybrid
  result: tracking
  key: rms_edot_hybrid
  quantity: RMS tip-rate error, hybrid control
  value: 0.02258
  printed: 2.258 x 10^-2
  unit: m/s
  source: Table I
  kind: illustration
  tolerance: *id003
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: 'experiment vs model: magnitude only'
  deviation: 'The model gives 5.3e-3 m/s (4.2 times below): the simulated test bed (chosen noise, quantization,
    friction: parameters.yaml) lacks the unmodelled dynamics and rate noise of the real strain-gauge/encoder signals
    that dominate the measured rate error.'
- id: rms_e_h2
  result: tracking
  key: rms_e_h2
  quantity: RMS tip-position error, H2 control
  value: 0.013058
  printed: 13.058 x 10^-3
  unit: m
  source: Table I
  kind: illustration
  tolerance: *id003
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: 'experiment vs model: magnitude only'
  deviation: 'Table I is measured on the test bed, where the H2 loop worked; on the model with the derivative filter
    (filtered and test-bed plants) the H2 loop is unstable, as the paper itself says of g1 g2*, and the run diverges
    (|e| > 10 m before 1 s): the RMS is null (diverged), not tuned away.'
- id: rms_edot_h2
  result: tracking
  key: rms_edot_h2
  quantity: RMS tip-rate error, H2 control
  value: 0.107074
  printed: 10.7074 x 10^-2
  unit: m/s
  source: Table I
  kind: illustration
  tolerance: *id003
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: 'experiment vs model: magnitude only'
  deviation: 'Table I is measured on the test bed, where the H2 loop worked; on the model with the derivative filter
    (filtered and test-bed plants) the H2 loop is unstable, as the paper itself says of g1 g2*, and the run diverges
    (|e| > 10 m before 1 s): the RMS is null (diverged), not tuned away.'
- id: rms_e_ratio
  result: tracking
  key: rms_e_ratio_h2_hybrid
  quantity: RMS position-error ratio H2 / hybrid
  value: 4.902
  printed: 13.058/2.664 (Table I)
  unit: ''
  source: Table I (ratio of printed values)
  kind: illustration
  tolerance:
    abs: 0
    rel: 0.5
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: the ordering (ratio > 1) is the honest check; 50 %
  deviation: 'Table I is measured on the test bed, where the H2 loop worked; on the model with the derivative filter
    (filtered and test-bed plants) the H2 loop is unstable, as the paper itself says of g1 g2*, and the run diverges
    (|e| > 10 m before 1 s): the RMS is null (diverged), not tuned away.'
- id: rms_edot_ratio
  result: tracking
  key: rms_edot_ratio_h2_hybrid
  quantity: RMS rate-error ratio H2 / hybrid
  value: 4.742
  printed: 10.7074/2.258 (Table I)
  unit: ''
  source: Table I (ratio of printed values)
  kind: illustration
  tolerance:
    abs: 0
    rel: 0.5
  tolerance_rule: {reason: order of magnitude, why: 'experiment against a model with chosen test-bed effects: magnitude only'}
  reason: the ordering is the honest check; 50 %
  deviation: 'Table I is measured on the test bed, where the H2 loop worked; on the model with the derivative filter
    (filtered and test-bed plants) the H2 loop is unstable, as the paper itself says of g1 g2*, and the run diverges
    (|e| > 10 m before 1 s): the RMS is null (diverged), not tuned away.'
- id: hybrid_better_e_testbed
  result: tracking
  key: rms_e_ratio_h2_hybrid
  quantity: 'Table I ordering on the simulated test bed: RMS position error H2 / hybrid > 1'
  value: 1.0
  printed: the hybrid control outperforms the traditional H2 controller (13.058/2.664 > 1)
  unit: ''
  source: Sec. V-D, Table I
  kind: illustration
  compare: ge
  tolerance: *id002
  tolerance_rule: exact
  reason: one-sided because the paper's claim is the ordering (hybrid outperforms H2), not the size of the ratio
  deviation: 'On the simulated test bed the H2 loop diverges (|e| > 10 m before 1 s), as the paper itself predicts
    for g1 g2*; the ratio is null: the ordering holds only in the sense that H2 fails, which is not what Table I
    measured (both loops worked on the real test bed).'
- id: hybrid_better_edot_testbed
  result: tracking
  key: rms_edot_ratio_h2_hybrid
  quantity: 'Table I ordering on the simulated test bed: RMS rate error H2 / hybrid > 1'
  value: 1.0
  printed: the hybrid controller is a better rate controller (10.7074/2.258 > 1)
  unit: ''
  source: Sec. V-D, Table I
  kind: illustration
  compare: ge
  tolerance: *id002
  tolerance_rule: exact
  reason: one-sided because the paper's claim is the ordering
  deviation: As hybrid_better_e_testbed; the H2 run diverges and the ratio is null.
- id: hybrid_better_e_ideal
  result: tracking
  key: rms_e_ratio_h2_hybrid_ideal
  quantity: 'Table I ordering with the ideal rate (plant g1*, both loops stable): RMS position error H2 / hybrid > 1'
  value: 1.0
  printed: the hybrid control outperforms the traditional H2 controller (13.058/2.664 > 1)
  unit: ''
  source: Sec. V-D, Table I
  kind: illustration
  compare: ge
  tolerance: *id002
  tolerance_rule: exact
  reason: one-sided because the paper's claim is the ordering
  deviation: 'With the exact mu-tip rate both loops are stable and the order is reversed: H2 / hybrid = 0.91.'
- id: hybrid_better_edot_ideal
  result: tracking
  key: rms_edot_ratio_h2_hybrid_ideal
  quantity: 'Table I ordering with the ideal rate (plant g1*): RMS rate error H2 / hybrid > 1'
  value: 1.0
  printed: the hybrid controller is a better rate controller (10.7074/2.258 > 1)
  unit: ''
  source: Sec. V-D, Table I
  kind: illustration
  compare: ge
  tolerance: *id002
  tolerance_rule: exact
  reason: one-sided because the paper's claim is the ordering
  deviation: 'With the exact mu-tip rate the order is reversed: H2 / hybrid = 0.77.'
- id: phase_h2_dip
  result: margins
  key: h2_controller_min_phase_deg
  quantity: phase of g2* near 19.6 rad/s dips below -135 deg
  value: -135.0
  printed: below -135 deg
  unit: deg
  source: Sec. V-C (Fig. 4 discussion)
  kind: calibrated
  compare: le
  tolerance: {abs: 0.5, rel: 0}
  tolerance_rule: half-unit
  digits: "-135"
  reason: "a printed bound: min phase over 10-30 rad/s must be <= -135 deg, half a unit of the printed digit; a fit target (weight_fit, one-sided)"
  deviation: 'A feature no weight of the family matches: at the fitted weights the lowest phase of g2* in 10-30 rad/s
    is -64.9 deg, and the lowest over the weight sweep (x 0.1 .. x 10 around them) is -72.4 deg, far from below -135
    deg.'
  fit: forbes2012/weight_fit
- id: phase_hybrid_dip
  result: margins
  key: hybrid_controller_min_phase_deg
  quantity: phase of g2 dips to about -65 deg near 19.6 rad/s
  value: -65.0
  printed: -65 deg
  unit: deg
  source: Sec. V-C
  kind: calibrated
  tolerance:
    abs: 5.0
    rel: 0
  tolerance_rule: {reason: read from a figure, figure: Fig. 4, resolution: {abs: 5.0}}
  reason: 'read off Fig. 4: 5 deg; a fit target (weight_fit)'
  deviation: 'Fitted: at the fitted weights the hybrid controller''s phase dips to -31.3 deg in 10-30 rad/s (printed
    -65 deg); it follows g2*''s own dip (-64.9 deg), which no weight of the family makes much deeper (row phase_h2_dip).'
  fit: forbes2012/weight_fit
- id: hyb_rolloff
  result: margins
  key: hybrid_rolloff
  quantity: roll-off of the hybrid controller above omega_c, |g2(j 10 omega_c)| / |g2(0)|
  value: 0.5
  printed: above omega_c ... the controller rolls-off
  unit: ''
  source: Sec. V-D
  kind: calibrated
  fit: forbes2012/weight_fit
  compare: le
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'one-sided because the paper states a roll-off, not its size; the bound (at most half the DC gain a decade above
    omega_c) is the weight fit''s reading of it, a fit target'
- id: hyb_gain_below_h2
  result: margins
  key: hybrid_gain_below_h2
  quantity: '|g2(jw)| < |g2*(jw)| at all frequencies'
  value: true
  printed: The gain of the g2(s) is less than the gain of g2*(s) over all frequencies
  unit: ''
  source: Sec. V-C (Fig. 4 discussion)
  kind: prediction
  compare: bool
  spread: {result: near_optimal, key: members, index: hybrid_gain_below_h2}
  tolerance: *id002
  tolerance_rule: exact
  reason: 'yes/no: dense grid 1e-3 to 1e5 rad/s and the limit w -> inf (margins hybrid_over_h2_gain_max)'
- id: h2_peak_mode1
  result: margins
  key: h2_controller_peak_mode1_freq
  quantity: frequency of the gain increase of g2* near the first mode
  value: 19.6
  printed: approximately 19.6 rad/s
  unit: rad/s
  source: Sec. V-C (Fig. 4 discussion)
  kind: calibrated
  tolerance: &id006
    abs: 0
    rel: 0.05
  tolerance_rule: approximately
  reason: 'printed as approximately, read against the log-frequency axis of Fig. 4: 5 %. Model value: the largest
    local maximum of |g2*| in 10-36 rad/s'
  deviation: 'A feature no weight of the family matches: g2* peaks at 23.71 rad/s at the fitted weights, between 23.66
    and 23.89 rad/s over the weight sweep: its lightly damped poles sit near the zeros of g1*, not at the plant resonance
    19.06 rad/s.'
  fit: forbes2012/weight_fit
- id: h2_peak_mode2
  result: margins
  key: h2_controller_peak_mode2_freq
  quantity: frequency of the gain increase of g2* near the second mode
  value: 66.0
  printed: approximately 66.0 rad/s
  unit: rad/s
  source: Sec. V-C (Fig. 4 discussion)
  kind: calibrated
  tolerance: *id006
  tolerance_rule: approximately
  reason: as h2_peak_mode1; largest local maximum of |g2*| in 36-130 rad/s; a fit target (weight_fit)
  deviation: g2* peaks at 70.55 rad/s, near the second zero pair of g1*, above the plant resonance (65.97 rad/s).
  fit: forbes2012/weight_fit
- id: hyb_peak_mode1
  result: margins
  key: hybrid_controller_peak_mode1_freq
  quantity: frequency of the slight gain increase of g2 near the first mode
  value: 19.6
  printed: a slight increase in gain at these two frequencies (19.6 and 66.0 rad/s)
  unit: rad/s
  source: Sec. V-C (Fig. 4 discussion)
  kind: calibrated
  tolerance: *id006
  tolerance_rule: approximately
  reason: as h2_peak_mode1; largest local maximum of |g2| in 10-36 rad/s; a fit target (weight_fit)
  deviation: The hybrid controller keeps A* of g2*, so its slight gain increase sits where that of g2* does (23.74
    rad/s against 23.71).
  fit: forbes2012/weight_fit
- id: hyb_peak_mode2
  result: margins
  key: hybrid_controller_peak_mode2_freq
  quantity: frequency of the slight gain increase of g2 near the second mode
  value: 66.0
  printed: a slight increase in gain at these two frequencies (19.6 and 66.0 rad/s)
  unit: rad/s
  source: Sec. V-C (Fig. 4 discussion)
  kind: calibrated
  tolerance: *id006
  tolerance_rule: approximately
  reason: as h2_peak_mode1; largest local maximum of |g2| in 36-130 rad/s; a fit target (weight_fit)
  deviation: The hybrid controller keeps A* of g2*, so its slight gain increase sits where that of g2* does (70.66
    rad/s).
  fit: forbes2012/weight_fit
- id: input_mu
  result: model
  key: mu
  quantity: mu as used
  value: 0.6
  printed: '0.6'
  unit: ''
  source: Sec. V-A
  kind: design input
  tolerance: &id004 {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_Kp
  result: model
  key: Kp
  quantity: Kp as used
  value: 20.0
  printed: '20'
  unit: N/m
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_omega_f
  result: model
  key: omega_f
  quantity: omega_f as used
  value: 45.0
  printed: '45'
  unit: rad/s
  source: Sec. V-A, eq. (6)
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_zeta_f
  result: model
  key: zeta_f
  quantity: zeta_f as used
  value: 1.15
  printed: '1.15'
  unit: ''
  source: Sec. V-A, eq. (6)
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_link_length
  result: model
  key: link_length
  quantity: link_length as used
  value: 0.21
  printed: 210.00 mm
  unit: m
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_link_thickness
  result: model
  key: link_thickness
  quantity: link_thickness as used
  value: 0.00127
  printed: 1.27 mm
  unit: m
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_link_height
  result: model
  key: link_height
  quantity: link_height as used
  value: 0.0762
  printed: 76.20 mm
  unit: m
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_payload_mass
  result: model
  key: payload_mass
  quantity: payload_mass as used
  value: 0.6
  printed: 0.6 kg
  unit: kg
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_hub_inertia
  result: model
  key: hub_inertia
  quantity: hub_inertia as used
  value: 0.064
  printed: 6.4 x 10^-2 kg m^2
  unit: kg m^2
  source: Sec. V-A
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_omega_o
  result: margins
  key: omega_o
  quantity: Butterworth cutoff omega_o
  value: 100.0
  printed: 100 rad/s
  unit: rad/s
  source: Sec. V-C
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_filter_order
  result: margins
  key: filter_order
  quantity: order of the Butterworth weight w(s)
  value: 4
  printed: fourth order lowpass Butterworth
  unit: ''
  source: Sec. V-C
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_omega_c
  result: hybrid_parameters
  key: omega_c_design
  quantity: omega_c used in the design
  value: 8.25
  printed: '8.25'
  unit: rad/s
  source: Sec. V-B
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_gamma1
  result: hybrid_parameters
  key: gamma1_design
  quantity: gamma1 used in the design
  value: 0.85
  printed: '0.85'
  unit: m/(N s)
  source: Sec. V-B
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_theta_a
  result: tracking
  key: theta_a
  quantity: theta_a of the trajectory
  value: -0.7853981633974483
  printed: -pi/4
  unit: rad
  source: Sec. V-D
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_theta_b
  result: tracking
  key: theta_b
  quantity: theta_b of the trajectory
  value: 0.7853981633974483
  printed: pi/4
  unit: rad
  source: Sec. V-D
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_t_f
  result: tracking
  key: t_f
  quantity: t_f of the trajectory
  value: 2.0
  printed: 2 s
  unit: s
  source: Sec. V-D
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
- id: input_dwell
  result: tracking
  key: dwell
  quantity: dwell of the trajectory
  value: 2.0
  printed: 2 s
  unit: s
  source: Sec. V-D
  kind: design input
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: design input used as printed
