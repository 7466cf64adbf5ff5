# Every number Forbes & Damaren 2012 print, with tolerance and reason (format: src/replicate/check.py).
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
  tolerance: &id001
    abs: 0.05
    rel: 0
  reason: fit target of EI_factor / payload rotary inertia (parameters.yaml); half a unit of the last printed digit
- id: second_mode_calibrated
  result: model
  key: natural_frequencies
  index: 1
  quantity: second flexible natural frequency (calibrated model)
  value: 66.0
  printed: '66.0'
  unit: rad/s
  source: Sec. V-C (Figs. 3-4 discussion)
  kind: calibrated
  tolerance: *id001
  reason: fit target (free modes 19.5 and 66.0 rad/s); half a unit of the last digit
- id: first_mode_printed
  result: model
  key: natural_frequencies_printed
  index: 0
  quantity: first natural frequency from the printed geometry and handbook steel
  value: 19.5
  printed: '19.5'
  unit: rad/s
  source: Sec. V-A
  kind: reproduced
  tolerance: *id001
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
  printed: '19.6'
  unit: rad/s
  source: Sec. V-C (modes excited at approximately 19.6 and 66.0 rad/s)
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit; checks the Kp/hub-damping shift of the calibrated free modes
  deviation: The calibrated model (free modes fitted to 19.5 rad/s) has its first resonance with the Kp loop and
    the fitted hub damping at 19.27 rad/s; the paper reads 19.6 approximately off Fig. 3.
- id: loop_mode2
  result: model
  key: g1star_loop_frequencies
  index: 2
  quantity: second flexible resonance of g1* (Kp loop closed)
  value: 66.0
  printed: '66.0'
  unit: rad/s
  source: Sec. V-C
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
- id: g1star_pr
  result: model
  key: g1star_is_pr
  quantity: g1* positive real at mu = 0.6
  value: true
  printed: clearly the ideal plant g1*(s) is positive real
  unit: ''
  source: Sec. V-B, Fig. 3; Sec. II-A (passive for 0 <= mu < 1 with a large payload)
  kind: reproduced
  compare: bool
  tolerance: &id002
    abs: 0
    rel: 0
  reason: a yes/no claim
  deviation: 'Premise fails on the beam model: the largest passive mu is 0.357 (mode 1) and 0.163 (mode 2) on the
    calibrated model (0.306 for mode 1 on the printed one), so at mu = 0.6 both flexible residues are negative and
    min Re g1* = -0.078 m/(N s) at 19.2 rad/s. Consequence: the hybrid loop on g1* has a finite gain margin (margins
    result; errata E4).'
- id: mu_estimate
  result: model
  key: mu_passive_limit
  index: 0
  quantity: mu bound from the mass ratios of [14] (approximately 0.4)
  value: 0.4
  printed: approximately 0.4
  unit: ''
  source: Sec. V-A
  kind: reproduced
  tolerance:
    abs: 0.05
    rel: 0
  reason: 'printed as approximately 0.4: +/- half a unit of the first digit; the model value is the passivity limit
    of mode 1'
- id: omega_c
  result: hybrid_parameters
  key: omega_c
  quantity: critical frequency where g1 stops being positive real
  value: 8.25
  printed: '8.25'
  unit: rad/s
  source: Sec. V-B (from Fig. 3)
  kind: calibrated
  tolerance:
    abs: 0.005
    rel: 0
  reason: the hub damping (not printed) is fitted to it; half a unit of the last digit. The design uses the printed
    value as a design input
- id: gamma1
  result: hybrid_parameters
  key: gamma1
  quantity: gain bound of g1 beyond omega_c
  value: 0.85
  printed: '0.85'
  unit: m/(N s)
  source: Sec. V-B (estimated from Fig. 3)
  kind: reproduced
  tolerance:
    abs: 0.0
    rel: 0.1
  reason: 'an estimate read from a plot: 10 %'
  deviation: The model gives sup_{w >= omega_c} |g1| = 0.066 m/(N s) (0.043-0.122 over the damping sensitivity),
    13 times below 0.85. The printed inertias give a rigid modified mass M_thth/J_theta^2 = 2.19 kg, so |g1*(j 8.2)|
    is about 0.06; 0.85 at 8.2 rad/s (also implied by the hybrid crossover at 8.16 rad/s with gamma2 < 1/0.85) needs
    about 0.42 kg (errata E5). The design uses 0.85 as printed (design input).
- id: D12
  result: h2
  key: D12tD12
  quantity: H2 control weight D12^T D12
  value: 0.01
  printed: 1 x 10^-2
  unit: ''
  source: Sec. V-C
  kind: design input
  tolerance:
    abs: 1.0e-12
    rel: 0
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
  tolerance:
    abs: 1.0e-12
    rel: 0
  reason: design input used as printed
- id: h2_controller_stable
  result: h2
  key: controller_stable
  quantity: 'H2 controller stable (A* Hurwitz: the hybrid parameterization keeps A*)'
  value: true
  printed: '(implied by Sec. IV: kappa_2 < inf with A*, B* of the H2 controller)'
  unit: ''
  source: Sec. IV
  kind: reproduced
  compare: bool
  tolerance: *id002
  reason: yes/no
- id: h2_gm
  result: margins
  key: h2_g1star_gm_db
  quantity: gain margin (decrease) of the H2 loop on g1*
  value: 5.1
  printed: '5.1'
  unit: dB
  source: Sec. V-C, Fig. 5
  kind: calibrated
  tolerance:
    abs: 0.05
    rel: 0
  reason: calibration target of the unprinted H2 weights; half a unit of the last digit
  deviation: B1, C1 are not printed; three weights (sigma_d, q_p, q_v) were fitted (Nelder-Mead) to the four printed
    H2 margins together; the best fit in this physically meaningful family (input-force disturbance, mu-tip position
    and rate penalties) is 7.27 dB (decrease) at 23.5 rad/s and 53.4 deg at 126 rad/s. The phase crossover is pinned
    near the first flexible resonance of the model (19.3 rad/s), which sits lower than in the paper.
- id: h2_gm_freq
  result: margins
  key: h2_g1star_gm_freq
  quantity: phase crossover of the H2 loop on g1*
  value: 25.0
  printed: '25.0'
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  tolerance: *id001
  reason: calibration target; half a unit of the last digit
  deviation: B1, C1 are not printed; three weights (sigma_d, q_p, q_v) were fitted (Nelder-Mead) to the four printed
    H2 margins together; the best fit in this physically meaningful family (input-force disturbance, mu-tip position
    and rate penalties) is 7.27 dB (decrease) at 23.5 rad/s and 53.4 deg at 126 rad/s. The phase crossover is pinned
    near the first flexible resonance of the model (19.3 rad/s), which sits lower than in the paper.
- id: h2_pm
  result: margins
  key: h2_g1star_pm_deg
  quantity: phase margin of the H2 loop on g1*
  value: 49.6
  printed: '49.6'
  unit: deg
  source: Sec. V-C
  kind: calibrated
  tolerance: *id001
  reason: calibration target; half a unit of the last digit
  deviation: B1, C1 are not printed; three weights (sigma_d, q_p, q_v) were fitted (Nelder-Mead) to the four printed
    H2 margins together; the best fit in this physically meaningful family (input-force disturbance, mu-tip position
    and rate penalties) is 7.27 dB (decrease) at 23.5 rad/s and 53.4 deg at 126 rad/s. The phase crossover is pinned
    near the first flexible resonance of the model (19.3 rad/s), which sits lower than in the paper.
- id: h2_pm_freq
  result: margins
  key: h2_g1star_pm_freq
  quantity: gain crossover of the H2 loop on g1*
  value: 131.0
  printed: '131'
  unit: rad/s
  source: Sec. V-C
  kind: calibrated
  tolerance:
    abs: 0.5
    rel: 0
  reason: calibration target; half a unit of the last digit
  deviation: B1, C1 are not printed; three weights (sigma_d, q_p, q_v) were fitted (Nelder-Mead) to the four printed
    H2 margins together; the best fit in this physically meaningful family (input-force disturbance, mu-tip position
    and rate penalties) is 7.27 dB (decrease) at 23.5 rad/s and 53.4 deg at 126 rad/s. The phase crossover is pinned
    near the first flexible resonance of the model (19.3 rad/s), which sits lower than in the paper.
- id: h2_g1_unstable
  result: margins
  key: h2_g1_stable
  quantity: 'H2 controller on g1 (with f(s)): closed loop stable?'
  value: false
  printed: the closed-loop is unstable
  unit: ''
  source: Sec. V-C
  kind: reproduced
  compare: bool
  tolerance: *id002
  reason: yes/no; checked with closed-loop poles
- id: hyb_spr
  result: margins
  key: hybrid_is_spr
  quantity: optimal hybrid controller is SPR at all frequencies
  value: true
  printed: the optimal hybrid controller is actually SPR over all frequencies
  unit: ''
  source: Sec. V-C
  kind: reproduced
  compare: bool
  tolerance: *id002
  reason: yes/no; grid-free certificate (no Re g2 = 0 crossing, DC and high-frequency limits positive)
- id: hyb_gain_constraint
  result: margins
  key: hybrid_gamma1_gamma2
  quantity: gamma1 gamma2 of the hybrid controller
  value: 1.0
  printed: gamma1 gamma2 < 1
  unit: ''
  source: Sec. IV constraints
  kind: design input
  compare: le
  tolerance: *id002
  reason: 'constraint of the design: must hold'
- id: hyb_delta
  result: margins
  key: hybrid_delta2
  quantity: delta2 of the hybrid controller
  value: 0.0
  printed: delta2 > 0
  unit: N s/m
  source: Sec. IV constraints
  kind: design input
  compare: ge
  tolerance: *id002
  reason: 'constraint of the design: must hold'
- id: hyb_dc_infeasible
  result: margins
  key: hybrid_dc_constraint_infeasible
  quantity: the DC-gain constraint |g2(0)| >= |g2*(0)| makes the design infeasible
  value: true
  printed: no solution was found
  unit: ''
  source: Sec. V-E
  kind: reproduced
  compare: bool
  tolerance: *id002
  reason: yes/no (cvxpy status infeasible)
- id: hyb_omega_o_30
  result: margins
  key: hybrid_omega_o_30_worse
  quantity: omega_o = 30 rad/s gives a worse controller than 100 rad/s
  value: true
  printed: the resultant controller did not perform as well
  unit: ''
  source: Sec. V-E
  kind: reproduced
  compare: bool
  tolerance: *id002
  reason: 'yes/no: closed-loop H2 cost on the nominal plant'
  deviation: 'On the model the gamma1 gamma2 < 1 constraint (gamma1 = 0.85 against a plant whose own gain is 0.066)
    forces a nearly constant controller of gain 1.15 N s/m for both omega_o; the closed-loop H2 costs are 2850.7
    (100 rad/s) and 2850.5 (30 rad/s): indistinguishable, so the claim cannot be seen here.'
- id: hyb_g1star_gm
  result: margins
  key: hybrid_g1star_gm_db
  quantity: gain margin of the hybrid loop on g1*
  value: null
  printed: infinite
  unit: dB
  source: Sec. V-C
  kind: reproduced
  tolerance: *id002
  reason: infinite (null) claimed
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5. Measured 21.4 dB at 19.5 rad/s.
- id: hyb_g1star_pm
  result: margins
  key: hybrid_g1star_pm_deg
  quantity: phase margin of the hybrid loop on g1*
  value: 86.9
  printed: '86.9'
  unit: deg
  source: Sec. V-C
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5.
- id: hyb_g1star_pm_freq
  result: margins
  key: hybrid_g1star_pm_freq
  quantity: gain crossover of the hybrid loop on g1*
  value: 8.16
  printed: '8.16'
  unit: rad/s
  source: Sec. V-C
  kind: reproduced
  tolerance:
    abs: 0.005
    rel: 0
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5.
- id: hyb_g1_gm
  result: margins
  key: hybrid_g1_gm_db
  quantity: gain margin of the hybrid loop on g1
  value: 14.3
  printed: '14.3'
  unit: dB
  source: Sec. V-C, Fig. 6
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5. Measured 22.8 dB at 18.5 rad/s.
- id: hyb_g1_gm_freq
  result: margins
  key: hybrid_g1_gm_freq
  quantity: phase crossover of the hybrid loop on g1
  value: 66.0
  printed: '66.0'
  unit: rad/s
  source: Sec. V-C
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5.
- id: hyb_g1_pm
  result: margins
  key: hybrid_g1_pm_deg
  quantity: phase margin of the hybrid loop on g1
  value: 64.3
  printed: '64.3'
  unit: deg
  source: Sec. V-C
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5.
- id: hyb_g1_pm_freq
  result: margins
  key: hybrid_g1_pm_freq
  quantity: gain crossover of the hybrid loop on g1
  value: 8.1
  printed: '8.1'
  unit: rad/s
  source: Sec. V-C
  kind: reproduced
  tolerance: *id001
  reason: half a unit of the last digit
  deviation: The constraint gamma2 < 1/0.85 makes g2 almost a constant 1.15 N s/m; with the model g1* gain about
    0.06 m/(N s) near 8 rad/s the loop gain never reaches 1, so there is no gain crossover (PM infinite, null) where
    the paper has one at 8.1-8.16 rad/s; and since g1* is not PR at mu = 0.6 the phase reaches -180 deg at the first
    flexible mode (finite GM). Both follow from errata E4-E5.
- id: rms_e_hybrid
  result: tracking
  key: rms_e_hybrid
  quantity: RMS tip-position error, hybrid control
  value: 0.002664
  printed: 2.664 x 10^-3
  unit: m
  source: Table I
  kind: experimental
  tolerance: &id003
    abs: 0
    rel: 0.5
  reason: 'experiment vs a model with chosen test-bed effects: within 50 % is agreement in magnitude only'
- id: rms_edot_hybrid
  result: tracking
  key: rms_edot_hybrid
  quantity: RMS tip-rate error, hybrid control
  value: 0.02258
  printed: 2.258 x 10^-2
  unit: m/s
  source: Table I
  kind: experimental
  tolerance: *id003
  reason: 'experiment vs model: magnitude only'
  deviation: 'The model gives 3.9e-3 m/s: the simulated test bed lacks the unmodelled high-frequency dynamics and
    rate noise of the real strain-gauge/encoder signals that dominate the measured rate error.'
- id: rms_e_h2
  result: tracking
  key: rms_e_h2
  quantity: RMS tip-position error, H2 control
  value: 0.013058
  printed: 13.058 x 10^-3
  unit: m
  source: Table I
  kind: experimental
  tolerance: *id003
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
  kind: experimental
  tolerance: *id003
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
  kind: experimental
  tolerance:
    abs: 0
    rel: 0.5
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
  kind: experimental
  tolerance:
    abs: 0
    rel: 0.5
  reason: the ordering is the honest check; 50 %
  deviation: 'Table I is measured on the test bed, where the H2 loop worked; on the model with the derivative filter
    (filtered and test-bed plants) the H2 loop is unstable, as the paper itself says of g1 g2*, and the run diverges
    (|e| > 10 m before 1 s): the RMS is null (diverged), not tuned away.'
