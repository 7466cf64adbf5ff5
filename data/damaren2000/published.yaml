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
paper: damaren2000
entries:
  - id: mu_star_nominal
    result: model
    key: mu_star
    quantity: "mu* for Table 1 parameters"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Sec. 5 (mu* = M_nc/(M_nc + M_co) = 0.973)"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: passivity_limit_nominal
    result: model
    key: mu_passive_limits
    index: 0
    quantity: "exact passivity limit of G(s) (eqs. 9-10, full M of eq. 40), Table 1: the mu where mode 1's residue changes sign"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Sec. 3, eq. (21) (G(s) is passive if and only if mu < mu*), with mu* = 0.973 of Sec. 5"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "eq. (21) is first-order perturbation theory; the exact limit of the model, computed from the modal residues without eq. (21), must equal the printed mu* to its three decimals (half a unit in the last digit)"
  - id: table2_mu_star_1
    result: table2
    key: mu_star
    index: 0
    quantity: "mu* (J1, J2, J3 = 0.508, 0.008, 18.725 g m^2)"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Table 2, row 1"
    kind: prediction
    same_as: mu_star_nominal
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_2
    result: table2
    key: mu_star
    index: 1
    quantity: "mu* (J1, J2, J3 = 2.408, 0.008, 18.725 g m^2)"
    value: 0.886
    printed: "0.886"
    unit: ""
    source: "Table 2, row 2"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_3
    result: table2
    key: mu_star
    index: 2
    quantity: "mu* (J1, J2, J3 = 6.233, 0.008, 18.725 g m^2)"
    value: 0.75
    printed: "0.750"
    unit: ""
    source: "Table 2, row 3"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_4
    result: table2
    key: mu_star
    index: 3
    quantity: "mu* (J1, J2, J3 = 9.083, 0.008, 18.725 g m^2)"
    value: 0.673
    printed: "0.673"
    unit: ""
    source: "Table 2, row 4"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_5
    result: table2
    key: mu_star
    index: 4
    quantity: "mu* (J1, J2, J3 = 14.283, 0.008, 18.725 g m^2)"
    value: 0.567
    printed: "0.567"
    unit: ""
    source: "Table 2, row 5"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_6
    result: table2
    key: mu_star
    index: 5
    quantity: "mu* (J1, J2, J3 = 19.233, 1.908, 18.725 g m^2)"
    value: 0.47
    printed: "0.470"
    unit: ""
    source: "Table 2, row 6"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_7
    result: table2
    key: mu_star
    index: 6
    quantity: "mu* (J1, J2, J3 = 2.408, 0.008, 1.9 g m^2)"
    value: 0.44
    printed: "0.440"
    unit: ""
    source: "Table 2, row 7"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_8
    result: table2
    key: mu_star
    index: 7
    quantity: "mu* (J1, J2, J3 = 19.233, 0.008, 9.438 g m^2)"
    value: 0.329
    printed: "0.329"
    unit: ""
    source: "Table 2, row 8"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_9
    result: table2
    key: mu_star
    index: 8
    quantity: "mu* (J1, J2, J3 = 7.083, 0.008, 1.9 g m^2)"
    value: 0.211
    printed: "0.211"
    unit: ""
    source: "Table 2, row 9"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_10
    result: table2
    key: mu_star
    index: 9
    quantity: "mu* (J1, J2, J3 = 17.483, 0.008, 1.9 g m^2)"
    value: 0.098
    printed: "0.098"
    unit: ""
    source: "Table 2, row 10"
    kind: prediction
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_cr_1
    result: table2
    key: mu_cr
    index: 0
    quantity: "mu_cr (J1, J2, J3 = 0.508, 0.008, 18.725 g m^2)"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Table 2, row 1"
    kind: calibrated
    fit: damaren2000/table2
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of that fit (each of rows 1-5 predicted by zeta refitted on the other four), rounded up to the printed 0.001 (table2: mu_cr_loo_errors, mu_cr_tolerance; a test holds this tolerance to it). Before issue 28: twice the in-sample residual sd, 0.012, which this row and row 3 set themselves"
  - id: table2_mu_cr_2
    result: table2
    key: mu_cr
    index: 1
    quantity: "mu_cr (J1, J2, J3 = 2.408, 0.008, 18.725 g m^2)"
    value: 0.889
    printed: "0.889"
    unit: ""
    source: "Table 2, row 2"
    kind: calibrated
    fit: damaren2000/table2
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of that fit (each of rows 1-5 predicted by zeta refitted on the other four), rounded up to the printed 0.001 (table2: mu_cr_loo_errors, mu_cr_tolerance; a test holds this tolerance to it). Before issue 28: twice the in-sample residual sd, 0.012, which this row and row 3 set themselves"
  - id: table2_mu_cr_3
    result: table2
    key: mu_cr
    index: 2
    quantity: "mu_cr (J1, J2, J3 = 6.233, 0.008, 18.725 g m^2)"
    value: 0.772
    printed: "0.772"
    unit: ""
    source: "Table 2, row 3"
    kind: calibrated
    fit: damaren2000/table2
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of that fit (each of rows 1-5 predicted by zeta refitted on the other four), rounded up to the printed 0.001 (table2: mu_cr_loo_errors, mu_cr_tolerance; a test holds this tolerance to it). Before issue 28: twice the in-sample residual sd, 0.012, which this row and row 3 set themselves"
  - id: table2_mu_cr_4
    result: table2
    key: mu_cr
    index: 3
    quantity: "mu_cr (J1, J2, J3 = 9.083, 0.008, 18.725 g m^2)"
    value: 0.688
    printed: "0.688"
    unit: ""
    source: "Table 2, row 4"
    kind: calibrated
    fit: damaren2000/table2
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of that fit (each of rows 1-5 predicted by zeta refitted on the other four), rounded up to the printed 0.001 (table2: mu_cr_loo_errors, mu_cr_tolerance; a test holds this tolerance to it). Before issue 28: twice the in-sample residual sd, 0.012, which this row and row 3 set themselves"
  - id: table2_mu_cr_5
    result: table2
    key: mu_cr
    index: 4
    quantity: "mu_cr (J1, J2, J3 = 14.283, 0.008, 18.725 g m^2)"
    value: 0.584
    printed: "0.584"
    unit: ""
    source: "Table 2, row 5"
    kind: calibrated
    fit: damaren2000/table2
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of that fit (each of rows 1-5 predicted by zeta refitted on the other four), rounded up to the printed 0.001 (table2: mu_cr_loo_errors, mu_cr_tolerance; a test holds this tolerance to it). Before issue 28: twice the in-sample residual sd, 0.012, which this row and row 3 set themselves"
  - id: table2_mu_cr_6
    result: table2
    key: mu_cr
    index: 5
    quantity: "mu_cr (J1, J2, J3 = 19.233, 1.908, 18.725 g m^2)"
    value: 0.563
    printed: "0.563"
    unit: ""
    source: "Table 2, row 6"
    kind: experimental
    finding: zeta_per_configuration
    counterfactual: {parameters: [table2_configurations.rows.5.0, table2_configurations.rows.5.1, table2_configurations.rows.5.2, apparatus.k1, apparatus.k2], pairs: [[table2_configurations.rows.5.0, table2_configurations.rows.5.2]]}
    spread: {result: near_optimal, key: members, index: mu_cr_6}
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of the fit on rows 1-5, rounded up to the printed 0.001 (table2: mu_cr_tolerance): a prediction counts if it is as close as a one-zeta model fitted to four rows predicts the fifth. Before issue 28: twice the in-sample residual sd, 0.012"
    deviation: >-
      Predicted 0.516 against 0.563 measured. Row 6 is the only configuration with disk 2 in place (J2 = 1.908 g m^2). The model includes J2 exactly, and reproducing this row alone needs modal damping zeta = 3.9 % (zeta_row_match) against the 1.1 % fitted on rows 1-5: one damping ratio for all configurations is the model's limit here. Outside the tolerance under every a_hat / delay choice (status_by_choice). The paper calls this row its worst case for mu* too.
  - id: table2_mu_cr_7
    result: table2
    key: mu_cr
    index: 6
    quantity: "mu_cr (J1, J2, J3 = 2.408, 0.008, 1.9 g m^2)"
    value: 0.462
    printed: "0.462"
    unit: ""
    source: "Table 2, row 7"
    kind: experimental
    finding: zeta_per_configuration
    counterfactual: {parameters: [table2_configurations.rows.6.0, table2_configurations.rows.6.1, table2_configurations.rows.6.2, apparatus.k1, apparatus.k2], pairs: [[table2_configurations.rows.6.0, table2_configurations.rows.6.2]]}
    spread: {result: near_optimal, key: members, index: mu_cr_7}
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of the fit on rows 1-5, rounded up to the printed 0.001 (table2: mu_cr_tolerance): a prediction counts if it is as close as a one-zeta model fitted to four rows predicts the fifth. Before issue 28: twice the in-sample residual sd, 0.012"
    deviation: >-
      Predicted 0.490 against 0.462 measured: this row alone needs zeta = 0.47 % (zeta_row_match), a lighter-damped configuration (J3 = 1.9 g m^2: higher first-mode frequency, different wire clamping) than the 1.1 % fitted on rows 1-5. Outside the tolerance under every a_hat / delay choice (status_by_choice).
  - id: table2_mu_cr_8
    result: table2
    key: mu_cr
    index: 7
    quantity: "mu_cr (J1, J2, J3 = 19.233, 0.008, 9.438 g m^2)"
    value: 0.37
    printed: "0.370"
    unit: ""
    source: "Table 2, row 8"
    kind: experimental
    spread: {result: near_optimal, key: members, index: mu_cr_8}
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of the fit on rows 1-5, rounded up to the printed 0.001 (table2: mu_cr_tolerance): a prediction counts if it is as close as a one-zeta model fitted to four rows predicts the fifth. Before issue 28: twice the in-sample residual sd, 0.012"
  - id: table2_mu_cr_9
    result: table2
    key: mu_cr
    index: 8
    quantity: "mu_cr (J1, J2, J3 = 7.083, 0.008, 1.9 g m^2)"
    value: 0.277
    printed: "0.277"
    unit: ""
    source: "Table 2, row 9"
    kind: experimental
    finding: zeta_per_configuration
    counterfactual: {parameters: [table2_configurations.rows.8.0, table2_configurations.rows.8.1, table2_configurations.rows.8.2, apparatus.k1, apparatus.k2], pairs: [[table2_configurations.rows.8.0, table2_configurations.rows.8.2]]}
    spread: {result: near_optimal, key: members, index: mu_cr_9}
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of the fit on rows 1-5, rounded up to the printed 0.001 (table2: mu_cr_tolerance): a prediction counts if it is as close as a one-zeta model fitted to four rows predicts the fifth. Before issue 28: twice the in-sample residual sd, 0.012"
    deviation: >-
      Predicted 0.255 against 0.277 measured: this row alone needs zeta = 1.8 % (zeta_row_match), against the 1.1 % fitted on rows 1-5. With the plain PD linearization (a_hat = 0, zeta refitted to 1.8 %) the row is predicted 0.269, within the tolerance (status_changed_rows_by_choice: zero_delay0, zero_delay1).
  - id: table2_mu_cr_10
    result: table2
    key: mu_cr
    index: 9
    quantity: "mu_cr (J1, J2, J3 = 17.483, 0.008, 1.9 g m^2)"
    value: 0.135
    printed: "0.135"
    unit: ""
    source: "Table 2, row 10"
    kind: experimental
    spread: {result: near_optimal, key: members, index: mu_cr_10}
    tolerance: {abs: 0.015, rel: 0}
    tolerance_rule: {reason: calibrated fit residual, criterion: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule, residual: {abs: 0.015}}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only. Tolerance (parameters.yaml choices.mu_cr_tolerance_rule, fixed first): twice the rms leave-one-out error of the fit on rows 1-5, rounded up to the printed 0.001 (table2: mu_cr_tolerance): a prediction counts if it is as close as a one-zeta model fitted to four rows predicts the fifth. Before issue 28: twice the in-sample residual sd, 0.012"
  - id: model_mode2_unobservable
    result: model
    key: mu_passive_limits
    index: 1
    quantity: "mu at which mode 2 becomes unobservable in rho_mu (its residue c_2 b_2 of eqs. 9-10 vanishes), Table 1"
    value: 0.973
    printed: "When mu = mu*, the summation over the vibration modes vanishes (all vibration modes become unobservable)"
    digits: "0.973"
    unit: ""
    source: "Sec. 3, after eq. (21), with mu* = 0.973 of Sec. 5"
    kind: prediction
    finding: mode2_not_at_mu_star
    counterfactual: {parameters: [apparatus.J1, apparatus.J2, apparatus.J3, apparatus.k1, apparatus.k2]}
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "'all vibration modes' at mu*: mode 2's residue must vanish at the printed mu* too (mode 1's is passivity_limit_nominal); half a unit of the printed 0.973"
    deviation: >-
      Mode 2's residue vanishes at mu = 1.027, not at mu* = 0.973: at mu* its output
      coefficient c_2 is 5.2 % of its collocated value b_2, against 0.02 % for mode 1
      (output_over_input_coefficient_at_mu_star), so mode 2 stays observable. Eq. (21) is first-order perturbation theory, one mu* for every mode;
      the exact residues of eq. (40) give each mode its own.
  - id: model_rate_feedback_stabilizes_below
    result: model
    key: small_rate_feedback_stabilizes_every_mode_below_mu_star
    compare: bool
    quantity: "small rate feedback u = -eps rho_mu' (eps = 1e-3) stabilizes both vibration modes at every mu < mu* (grid 0-1.2, step 0.01)"
    value: true
    printed: "All modes are stabilized when mu < mu*"
    unit: ""
    source: "Sec. 3, after eq. (21)"
    kind: prediction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no statement over every mode and every mu below mu*, on the undamped eq. (40) model"
  - id: model_rate_feedback_destabilizes_all_above
    result: model
    key: small_rate_feedback_destabilizes_every_mode_above_mu_star
    compare: bool
    quantity: "small rate feedback destabilizes both vibration modes at every mu > mu* (grid up to 1.2)"
    value: true
    printed: "all of them are destabilized when mu > mu*"
    unit: ""
    source: "Sec. 3, after eq. (21)"
    kind: prediction
    finding: mode2_not_at_mu_star
    counterfactual:
      parameters: [apparatus.J1, apparatus.J2, apparatus.J3, apparatus.k1, apparatus.k2]
      residual: {key: mode2_limit_minus_mu_star, compare: le, value: 0.0, why: "mode 2 is destabilized just above mu* only if its own passive limit is not above mu*"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no statement over every mode and every mu above mu*, on the undamped eq. (40) model"
    deviation: >-
      Mode 1 is destabilized above mu*, but mode 2 stays stable for mu = 0.98 to 1.02 of the
      grid (mode2_stable_above_mu_star_mu), up to its own limit 1.027: only mode 1's residue
      changes sign at mu*.
  - id: model_minimum_phase_below
    result: model
    key: minimum_phase_below_mu_star
    compare: bool
    quantity: "G(s) = rho_mu / f has no right-half-plane zero at every mu < mu* (undamped eq. 40, grid step 0.01)"
    value: true
    printed: "For mu < mu*, the I/O map is passive, hence minimum phase and causal inversion is possible"
    unit: ""
    source: "Sec. 3, end"
    kind: prediction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no statement; zeros from the modal expansion (model.zeros_undamped), right half plane meaning real part above 1e-6 of the largest natural frequency"
  - id: model_nonminimum_phase_above
    result: model
    key: nonminimum_phase_above_mu_star
    compare: bool
    quantity: "G(s) has a right-half-plane zero at every mu > mu* (grid to 1.2, mu = 1 skipped)"
    value: true
    printed: "For mu > mu*, one expects nonminimum phase behavior and causal inversion would be impossible"
    unit: ""
    source: "Sec. 3, end"
    kind: prediction
    finding: minimum_phase_beyond_mu_star
    counterfactual:
      parameters: [apparatus.J1, apparatus.J2, apparatus.J3, apparatus.k1, apparatus.k2]
      residual: {key: nonminimum_phase_margin, compare: ge, value: 0.0, why: "the largest real part of G's zeros at mu* + 0.01 above the model result's threshold 1e-6 w_max"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no statement ('one expects') over mu above mu*"
    deviation: >-
      For mu* < mu < 1 the zeros stay on the imaginary axis (undamped; in the left half plane
      with the calibrated damping): G(s) loses passivity at mu* but stays minimum phase, the
      zero pair of mode 1 moving above mode 1's frequency instead of leaving the axis. The
      right-half-plane zero appears only for mu > 1, beyond the tip.
  - id: model_rigid_eig_re
    result: model
    key: rigid_eigenvalues
    index: [0, 0]
    quantity: "rigid-mode closed-loop eigenvalue, real part (mu = mu*)"
    value: -15.7
    printed: "-15.7"
    unit: rad/s
    source: "Sec. 5 (eigenvalues of the rigid mode at -15.7 +/- j10.4 rad/s when mu = mu*)"
    kind: prediction
    tolerance: {abs: 0.05, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to one decimal: half a unit in the last digit"
  - id: model_rigid_eig_im
    result: model
    key: rigid_eigenvalues
    index: [0, 1]
    quantity: "rigid-mode closed-loop eigenvalue, imaginary part (mu = mu*)"
    value: 10.4
    printed: "10.4"
    unit: rad/s
    source: "Sec. 5"
    kind: prediction
    tolerance: {abs: 0.05, rel: 0}
    tolerance_rule: half-unit
    reason: "printed to one decimal: half a unit in the last digit"
  - id: model_omega1
    result: model
    key: natural_frequencies_hz
    index: 0
    quantity: "first natural frequency"
    value: 8.3
    printed: "8.3"
    unit: Hz
    source: "Sec. 5 (calculated natural frequencies omega_1 = 8.3 Hz and omega_2 = 113 Hz)"
    kind: prediction
    finding: omega1_input_rounding
    tolerance: {abs: 0.05, rel: 0}
    tolerance_rule: half-unit
    reason: "printed 8.3 Hz: half a unit of the last printed digit (tolerance rule of this file's header). The paper's 'validated experimentally to within 1 %' (the 1 % used before) is the experiment's agreement with the model, not the printing of the model's number"
    deviation: "Under the half-unit rule (issue 27, item 9) the model's first natural frequency does not round to the printed 8.3 Hz (it is within the 1 % to which the paper says the frequencies were validated experimentally, the tolerance used before; that 1 % is the experiment's agreement with the model, not the printing of the model's number). The same Table 1 model misses omega_2 too (model_omega2)."
  - id: model_omega2
    result: model
    key: natural_frequencies_hz
    index: 1
    quantity: "second natural frequency"
    value: 113
    printed: "113"
    unit: Hz
    source: "Sec. 5 (omega_2 = 113 Hz)"
    kind: prediction
    finding: omega2_table1
    counterfactual: {parameters: [apparatus.J1, apparatus.J2, apparatus.J3, apparatus.k1, apparatus.k2]}
    tolerance: {abs: 0.5, rel: 0}
    tolerance_rule: half-unit
    reason: "printed 113 Hz: half a unit of the last printed digit (the 1 % used before is the paper's experimental validation, not the printing of the model's number)"
    deviation: >-
      Eq. (40) with the Table 1 values gives 132.2 Hz: the second mode is disk 2 (0.008 g m^2)
      between the two wires, omega_2^2 ~ (k1 + k2)/J2. 113 Hz needs J2 = 0.011 g m^2 (key
      J2_for_printed_omega2 of the model summary), e.g. wire clamps not in Table 1. See
      errata.yaml (omega2_table1). The first mode and mu* are insensitive to it.
  - id: fig4_pd_peak
    result: fig4
    key: tip_error_peak_pd_deg
    quantity: "PD tracking error theta3 - rho_d, peak after the first period"
    value: 4.0
    printed: "on the order of +/- 4 deg"
    unit: deg
    source: "Sec. 5, Fig. 4 ('the tracking error is on the order of +/- 4 deg')"
    kind: experimental
    tolerance: {abs: 0, rel: 0.5}
    tolerance_rule: {reason: order of magnitude, why: the paper says 'on the order of +/- 4 deg'}
    reason: "an experimental order of magnitude ('on the order of'): within 50 % of 4 deg (2 to 6 deg) counts"
  - id: fig4_ff_better
    result: fig4
    key: ff_improves_on_pd
    compare: bool
    quantity: "feedforward greatly improves on PD (peak error below half the PD peak)"
    value: true
    printed: "the tracking performance is greatly improved"
    unit: ""
    source: "Sec. 5, Fig. 4"
    kind: experimental
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a qualitative claim, checked as a boolean with the threshold stated in the summary units"
  - id: fig4_adaptive_close
    result: fig4
    key: adaptive_close_to_ff
    compare: bool
    quantity: "adaptive feedforward (a_hat(0) = 0) nearly as good as the fixed-parameter feedforward"
    value: true
    printed: "nearly as good as the fixed parameter case"
    unit: ""
    source: "Sec. 5, Fig. 4"
    kind: experimental
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the paper compares adaptive with the fixed-parameter (feedforward) case, so that is the test: 'nearly as good' read, before the result was computed, as a peak tip error after the first period at most 1.5 times the feedforward peak (fig4: adaptive_over_ff, NEARLY_AS_GOOD)"
  - id: fig5_time_constant
    result: fig5
    key: adaptation_time_constant
    quantity: "average adaptation time constant (Gamma = 12.4 g m^2 s^2)"
    value: 0.63
    printed: "0.63 s"
    unit: s
    source: "Sec. 5, after eq. (41)"
    kind: prediction
    finding: time_constant_undefined
    counterfactual:
      parameters: [controller.Gamma, controller.Kd, trajectory.T, trajectory.amplitude]
      residual:
        - {key: adaptation_time_constant_by_reading, index: "Gamma as printed in eq. (41)", reading: "Gamma as eq. (41) uses it", why: "the quasi-static time constant Kd / (Gamma <rho_d''^2>) of fig5 stands in for the simulated one (0.29 s against 0.21 s as printed)"}
        - {key: adaptation_time_constant_by_reading, index: "eq. (39) as printed: (1 - mu) Gamma", reading: "eq. (39) as printed, (1 - mu) Gamma"}
        - {key: adaptation_time_constant_by_reading, index: "eq. (39) corrected: Gamma / (1 - mu)", reading: "eq. (39) corrected, Gamma / (1 - mu)"}
    tolerance: {abs: 0.005, rel: 0}
    tolerance_rule: half-unit
    digits: "0.63"
    reason: "printed 0.63 s: half a unit of the last printed digit (the 30 % used before named no reason of the header's list; the paper does not say how it measured the 'average' time constant)"
    deviation: >-
      With the printed Gamma, Kd and trajectory every definition gives 0.2-0.3 s: first reach
      of 1 - 1/e (0.21 s), least-squares exponential (0.22 s), quasi-static Kd/(Gamma
      <rho_d''^2>) (0.29 s). 0.63 s would need Gamma ~ 5.7 g m^2 s^2, about half the printed
      value. The estimate does converge to M_t (a_hat_final_over_Mt). The readings of the
      adaptation gain give, in the closed form Kd / (Gamma_eff <rho_d''^2>)
      (adaptation_time_constant_by_reading): Gamma as eq. (41) uses it 0.29 s; eq. (39) as
      printed, (1 - mu) Gamma, 7.21 s; eq. (39) corrected, Gamma / (1 - mu), 0.012 s. None is
      0.63 s, and the simulated value stays 0.19-0.21 s over the friction range
      (adaptation_time_constant_over_range).
  - id: fig5_a_hat_converges
    result: fig5
    key: a_hat_oscillates_about_M_t
    compare: bool
    quantity: "a_hat oscillates about the true value M_t: M_t lies inside the band a_hat spans over the last period"
    value: true
    printed: "it oscillates about the true value"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the literal meaning of 'oscillates about the true value', a yes/no statement: the true value is inside [min, max] of a_hat over the last period. Before issue 28: |mean a_hat / M_t - 1| <= 0.05 'read from Fig. 5', a resolution the text does not give (the figure is not in the text)"
  - id: fig6_tip_within_12deg
    result: fig6
    key: tip_error_peak_steady_deg
    compare: le
    quantity: "theta3 tracks rho_d within 12 deg in steady state"
    value: 12.0
    printed: "within 12 deg"
    unit: deg
    source: "Sec. 5, Fig. 6"
    kind: experimental
    tolerance: {abs: 0.5, rel: 0}
    tolerance_rule: half-unit
    digits: "12"
    reason: "one-sided because the paper states a bound ('tracks rho_d to within 12 deg'), not a value: the steady peak must not exceed it; half a degree of reading accuracy on the printed bound"
  - id: fig6_rho_mu_smaller
    result: fig6
    key: rho_mu_error_smaller
    compare: bool
    quantity: "the error rho~_mu is considerably smaller than theta3 - rho_d"
    value: true
    printed: "considerably smaller"
    unit: ""
    source: "Sec. 5, Fig. 6"
    kind: experimental
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a qualitative claim, checked as a boolean"
  - id: table2_conservative_measured
    result: table2
    key: mu_star_le_mu_cr_measured
    compare: bool
    quantity: "computed mu* (to the printed three decimals) <= measured mu_cr in all ten rows"
    value: true
    printed: "mu* <= mu_cr in all cases"
    unit: ""
    source: "Sec. 5, discussion of Fig. 7"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "consistency (issue 28: the printed table checked against itself; our mu* equals the printed one to its three decimals, so nothing of the model is tested here). The paper's statement is about the measured mu_cr: the computed mu* of eq. (21) against the mu_cr Table 2 prints, every row (row 1 is equality at three decimals, as printed)"
  - id: table2_conservative
    result: table2
    key: mu_star_le_mu_cr
    compare: bool
    quantity: "the sampled-data model's mu_cr >= mu* in all ten rows (the prediction of eq. 21 is conservative for the model too)"
    value: true
    printed: "mu* <= mu_cr in all cases"
    unit: ""
    source: "Sec. 5, discussion of Fig. 7"
    kind: prediction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a statement about all ten rows, checked as a boolean on the computed mu_cr. zeta is fitted to the mu_cr values of rows 1-5, not to this inequality, and neither the sampling nor the fit guarantees it; it holds under every a_hat / delay choice (mu_star_le_mu_cr_by_choice)"
  - id: table2_stable_below_mu_cr
    result: table2
    key: stable_below_mu_cr_every_row_converged_delay0
    compare: bool
    quantity: "every Table 2 row stable for every mu in [0, mu_cr): a_hat = M_t, no delay (the chosen configuration)"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: experimental
    group: stable_below_mu_cr_literal
    finding: low_mu_collocated_rate_loop
    counterfactual:
      parameters: [controller.Kd, controller.Lambda, controller.Ts, table2_configurations.rows.0.0]
      residual: {key: low_mu_rate_excess_by_choice, index: converged_delay0, compare: le, value: 0.0, why: "max over the rows of B0 / B_max - 1 (model.low_mu_lower_bound's closed form, a consistency row of the sampled model): every row stable down to mu = 0 when <= 0"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the literal reading of the statement (every mu below mu_cr, every row), under the choice converged_delay0 of parameters.yaml (delay_samples, a_hat_linearization); one statement under four choices, so one group"
    deviation: >-
      Row 1 (J1 = 0.508 g m^2, the smallest collocated inertia) is stable only for mu in
      [0.662, 0.974]: below 0.662 the collocated rate loop is unstable, at about 98 Hz with
      spectral radius 1.71 at mu = 0; rows 2-10 are stable down to mu = 0. The closed form
      (model.low_mu_lower_bound): at low mu the loop is a free J1 under zero-order hold with
      backward-difference rate feedback, stable while (1 - mu) kv Ts / (2 J1) < (2 - r) / (2 +
      r), r = kp Ts / kv; with kv = Kd + M_t Lambda = 0.822 N m s/rad row 1 has kv Ts / (2 J1)
      = 2.86 against 0.971, so it is unstable below 0.661 (the sampled model: 0.662). It also
      stays above 0.6 for damping up to 20 %, and is 0.708 with a 500 Hz torque loop
      (mu_cr_lower_current_loop).
  - id: table2_stable_below_mu_cr_delay1
    result: table2
    key: stable_below_mu_cr_every_row_converged_delay1
    compare: bool
    quantity: "every Table 2 row stable for every mu in [0, mu_cr): a_hat = M_t, one sample of delay (zeta refitted)"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: experimental
    group: stable_below_mu_cr_literal
    finding: low_mu_collocated_rate_loop
    counterfactual:
      parameters: [controller.Kd, controller.Lambda, controller.Ts, table2_configurations.rows.0.0]
      residual: {key: low_mu_rate_excess_by_choice, index: converged_delay1, compare: le, value: 0.0, why: "max over the rows of B0 / B_max - 1 (model.low_mu_lower_bound's closed form, a consistency row of the sampled model): every row stable down to mu = 0 when <= 0"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the literal reading of the statement (every mu below mu_cr, every row), under the choice converged_delay1 of parameters.yaml (delay_samples, a_hat_linearization); one statement under four choices, so one group"
    deviation: >-
      With one sample of delay the threshold falls to 0.398 and three rows are unstable at
      low mu: row 1 below 0.866, row 2 below 0.363, row 7 below 0.186 (closed form 0.861,
      0.358, 0.181).
  - id: table2_stable_below_mu_cr_pd
    result: table2
    key: stable_below_mu_cr_every_row_zero_delay0
    compare: bool
    quantity: "every Table 2 row stable for every mu in [0, mu_cr): a_hat = 0 (plain PD), no delay (zeta refitted)"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: experimental
    group: stable_below_mu_cr_literal
    finding: low_mu_collocated_rate_loop
    counterfactual:
      parameters: [controller.Kd, controller.Lambda, controller.Ts, table2_configurations.rows.0.0]
      residual: {key: low_mu_rate_excess_by_choice, index: zero_delay0, compare: le, value: 0.0, why: "max over the rows of B0 / B_max - 1 (model.low_mu_lower_bound's closed form, a consistency row of the sampled model): every row stable down to mu = 0 when <= 0"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the literal reading of the statement (every mu below mu_cr, every row), under the choice zero_delay0 of parameters.yaml (delay_samples, a_hat_linearization); one statement under four choices, so one group"
    deviation: >-
      With a_hat = 0 the rate gain is Kd = 0.605 N m s/rad, kv Ts / (2 J1) = 2.11 in row 1
      against 0.961: row 1 is unstable below 0.545 (closed form 0.544).
  - id: table2_stable_below_mu_cr_pd_delay1
    result: table2
    key: stable_below_mu_cr_every_row_zero_delay1
    compare: bool
    quantity: "every Table 2 row stable for every mu in [0, mu_cr): a_hat = 0 and one sample of delay (zeta refitted)"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: experimental
    group: stable_below_mu_cr_literal
    finding: low_mu_collocated_rate_loop
    counterfactual:
      parameters: [controller.Kd, controller.Lambda, controller.Ts, table2_configurations.rows.0.0]
      residual: {key: low_mu_rate_excess_by_choice, index: zero_delay1, compare: le, value: 0.0, why: "max over the rows of B0 / B_max - 1 (model.low_mu_lower_bound's closed form, a consistency row of the sampled model): every row stable down to mu = 0 when <= 0"}
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the literal reading of the statement (every mu below mu_cr, every row), under the choice zero_delay1 of parameters.yaml (delay_samples, a_hat_linearization); one statement under four choices, so one group"
    deviation: >-
      With a_hat = 0 and one sample of delay: row 1 below 0.821, row 2 below 0.126, row 7
      below 0.125 (closed form 0.814, 0.118, 0.118).
  - id: table2_low_mu_closed_form_1
    result: table2
    key: low_mu_closed_form_agrees
    index: 0
    compare: bool
    quantity: "row 1: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_2
    result: table2
    key: low_mu_closed_form_agrees
    index: 1
    compare: bool
    quantity: "row 2: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_3
    result: table2
    key: low_mu_closed_form_agrees
    index: 2
    compare: bool
    quantity: "row 3: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_4
    result: table2
    key: low_mu_closed_form_agrees
    index: 3
    compare: bool
    quantity: "row 4: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_5
    result: table2
    key: low_mu_closed_form_agrees
    index: 4
    compare: bool
    quantity: "row 5: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_6
    result: table2
    key: low_mu_closed_form_agrees
    index: 5
    compare: bool
    quantity: "row 6: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_7
    result: table2
    key: low_mu_closed_form_agrees
    index: 6
    compare: bool
    quantity: "row 7: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_8
    result: table2
    key: low_mu_closed_form_agrees
    index: 7
    compare: bool
    quantity: "row 8: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_9
    result: table2
    key: low_mu_closed_form_agrees
    index: 8
    compare: bool
    quantity: "row 9: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_low_mu_closed_form_10
    result: table2
    key: low_mu_closed_form_agrees
    index: 9
    compare: bool
    quantity: "row 10: the closed-form low-mu condition (model.low_mu_lower_bound) gives the sampled model's lower end of the stable interval, under every a_hat / delay choice"
    value: true
    printed: "In each case, stability was achieved for values of mu < mu_cr"
    unit: ""
    source: "Sec. 5, Table 2 discussion (our derivation against our model)"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "our derivation checked against our model: a free J1 under zero-order hold with backward-difference rate feedback is stable while (1 - mu) kv Ts / (2 J1) < B_max, kv = Kd + a_hat Lambda; agreement means both null (stable down to 0) or within table2.LOW_MU_AGREEMENT = 0.05, fixed before either was computed"
  - id: table2_mu_cr_1_uncalibrated
    result: table2
    key: mu_cr_undamped_delay1
    index: 0
    quantity: "mu_cr of row 1 (Table 1's inertias) by the sampled-data model without the calibrated damping (zeta = 0, one sample of delay)"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Sec. 5 (The stability boundary was found to occur experimentally at mu_cr = 0.973 which is identical to the calculated value of mu*)"
    kind: experimental
    tolerance: {abs: 0.0005, rel: 0}
    tolerance_rule: half-unit
    reason: "the measured mu_cr of Table 1's configuration against the model's boundary with nothing fitted: zeta is calibrated on rows 1-5 (row 1 included), so table2_mu_cr_1 cannot test this row; undamped with zero delay the loop is knife-edge unstable at every mu (parameters.yaml modal_damping), so the uncalibrated boundary is the one with one sample of delay, the other delay the paper leaves open. Printed to three decimals: half a unit in the last digit"
  - id: table2_agreement_printed
    result: table2
    key: agreement_quite_good_printed
    compare: bool
    quantity: "every Table 2 row: |printed mu_cr - printed mu*| <= 0.1 (parameters.yaml choices.agreement_quite_good)"
    value: true
    printed: "The agreement is quite good despite the fact that mu* was determined using first order perturbation theory"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: consistency
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the printed numbers checked against each other under the criterion fixed first (a threshold of a written criterion: exact)"
  - id: table2_agreement_model
    result: table2
    key: agreement_quite_good_model
    compare: bool
    quantity: "every Table 2 row: |model mu_cr - mu*| <= 0.1, the sampled-data model in the chosen configuration (parameters.yaml choices.agreement_quite_good)"
    value: true
    printed: "The agreement is quite good despite the fact that mu* was determined using first order perturbation theory"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: prediction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the model's boundary against the first-order mu* under the criterion fixed first (exact: a threshold of a written criterion). zeta is fitted to the mu_cr values of rows 1-5, not to this gap"
  - id: table2_disk2_worst_case
    result: table2
    key: passivity_gap_worst_row
    quantity: "the Table 2 row where the exact passivity limit departs most from the first-order mu* (1-based)"
    value: 6
    printed: "The worst case occurs for mu* = 0.470 which corresponds to including disk 2 ... delta M_re = [J2 0] which was neglected"
    unit: ""
    source: "Sec. 5, Table 2 discussion"
    kind: prediction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the paper's explanation of its worst row: the first-order theory (eq. 21) neglects delta M_re = [J2 0], so the row with disk 2 (row 6) must be where the exact limit (eqs. 9-10 with the full M) departs most from mu*; an index, no tolerance"
  - id: fig5_two_param_improves
    result: fig5
    key: two_param_improves_estimate
    compare: bool
    quantity: "W = [v_r', v_r] improves the estimate of M_t (rms of M_t_hat/M_t - 1 over the last period smaller)"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: experimental
    group: two_param_improves_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "'improves' read, before the result was computed, as a smaller rms departure of M_t_hat from M_t over the last period (bias and oscillation together), friction as chosen"
  - id: fig5_two_param_improves_nofriction
    result: fig5
    key: two_param_improves_estimate_nofriction
    compare: bool
    quantity: "the same with the friction b1, b3 off"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: illustration
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the claim with the friction off, outside the range fixed first (parameters.yaml choices.friction_range): not the paper's experiment, whose premise has friction in the plant, so an illustration (shown, not counted) and an inadmissible choice of the claim"
    deviation: >-
      Without friction there is nothing for the damping parameter D_t to absorb, and the
      two-parameter estimate is no better than the one-parameter one (fig5
      friction_sensitivity.off): the claim needs friction in the plant, as the paper's
      explanation of it says.
  - id: fig5_two_param_improves_friction5x
    result: fig5
    key: two_param_improves_estimate_friction5x
    compare: bool
    quantity: "the same with five times the chosen friction (the top of the range)"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: experimental
    group: two_param_improves_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the claim under the alternative friction 5 b1, 5 b3"
  - id: fig5_two_param_tracking
    result: fig5
    key: tip_error_2param_over_1param
    quantity: "peak tip error after the first period, two-parameter over one-parameter regressor"
    value: 1.0
    printed: "The tracking error in Fig. 4 showed little change"
    unit: ""
    source: "Sec. 5, after eq. (41)"
    kind: experimental
    tolerance: {abs: 0.25, rel: 0}
    tolerance_rule: {reason: reading of words, words: little change, threshold: {abs: 0.25}}
    reason: "'little change' read, before the result was computed, as a peak tip error within 25 % of the one-parameter peak, either way"
  - id: fig5_friction_oscillation
    result: fig5
    key: a_hat_oscillation_from_friction
    compare: bool
    quantity: "a_hat oscillates on account of friction: with b1 = b3 = 0 its peak-to-peak oscillation is below half of that with friction as chosen"
    value: true
    printed: "it oscillates about the true value on account of unmodeled effects such as drive and support joint friction"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    group: a_hat_oscillation_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the paper's attribution, tested in the model by removing the friction; 'on account of' read as: most of the oscillation goes with it (share left below one half, fig5 FRICTION_SHARE), decided before the result was computed"
  - id: fig5_friction_oscillation_5x
    result: fig5
    key: a_hat_oscillation_from_friction_5x
    compare: bool
    quantity: "the same against five times the chosen friction"
    value: true
    printed: "it oscillates about the true value on account of unmodeled effects such as drive and support joint friction"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    group: a_hat_oscillation_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the attribution under the alternative friction 5 b1, 5 b3"
  - id: fig5_two_param_improves_friction_0_2x
    result: fig5
    key: two_param_improves_estimate_over_range
    index: 0
    compare: bool
    quantity: "the same with b1 = b3 = 4.0e-4 N m s/rad (0.2x the chosen value, a grid point of the friction range)"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: experimental
    group: two_param_improves_over_friction
    finding: friction_unstated
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the claim at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
    deviation: >-
      At the low end of the range the friction is too small for D_t to absorb more than the
      estimate's own noise: the two-parameter estimate is no better than the one-parameter
      one (fig5 friction_sensitivity['0.2x']), as with the friction off.
  - id: fig5_two_param_improves_friction_0_447x
    result: fig5
    key: two_param_improves_estimate_over_range
    index: 1
    compare: bool
    quantity: "the same with b1 = b3 = 8.9e-4 N m s/rad (0.447x the chosen value, a grid point of the friction range)"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: experimental
    group: two_param_improves_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the claim at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
  - id: fig5_two_param_improves_friction_2_24x
    result: fig5
    key: two_param_improves_estimate_over_range
    index: 3
    compare: bool
    quantity: "the same with b1 = b3 = 4.5e-3 N m s/rad (2.24x the chosen value, a grid point of the friction range)"
    value: true
    printed: "the estimate M_t improves to that given in Fig. 5"
    unit: ""
    source: "Sec. 5, after eq. (41), Fig. 5"
    kind: experimental
    group: two_param_improves_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the claim at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
  - id: fig5_friction_oscillation_0_2x
    result: fig5
    key: a_hat_oscillation_from_friction_over_range
    index: 0
    compare: bool
    quantity: "a_hat oscillates on account of friction, at b1 = b3 = 4.0e-4 N m s/rad (0.2x the chosen value, a grid point of the friction range)"
    value: true
    printed: "it oscillates about the true value on account of unmodeled effects such as drive and support joint friction"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    group: a_hat_oscillation_over_friction
    finding: friction_unstated
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the attribution at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
    deviation: >-
      At 0.2 times the chosen friction removing it leaves 91 % of a_hat's oscillation
      (fig5 friction_sensitivity['0.2x'].oscillation_share_without_friction): most of it is
      then the sampling, quantization and trajectory, not friction.
  - id: fig5_friction_oscillation_0_447x
    result: fig5
    key: a_hat_oscillation_from_friction_over_range
    index: 1
    compare: bool
    quantity: "a_hat oscillates on account of friction, at b1 = b3 = 8.9e-4 N m s/rad (0.447x the chosen value, a grid point of the friction range)"
    value: true
    printed: "it oscillates about the true value on account of unmodeled effects such as drive and support joint friction"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    group: a_hat_oscillation_over_friction
    finding: friction_unstated
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the attribution at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
    deviation: >-
      At 0.447 times the chosen friction removing it leaves 76 % of the oscillation
      (friction_sensitivity['0.447x']): friction carries most of it only from about the
      chosen value up.
  - id: fig5_friction_oscillation_2_24x
    result: fig5
    key: a_hat_oscillation_from_friction_over_range
    index: 3
    compare: bool
    quantity: "a_hat oscillates on account of friction, at b1 = b3 = 4.5e-3 N m s/rad (2.24x the chosen value, a grid point of the friction range)"
    value: true
    printed: "it oscillates about the true value on account of unmodeled effects such as drive and support joint friction"
    unit: ""
    source: "Sec. 5, Fig. 5"
    kind: experimental
    group: a_hat_oscillation_over_friction
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the attribution at a grid point of the friction range fixed first (parameters.yaml choices.friction_range)"
  - id: used_J1
    result: model
    key: J1
    quantity: "J1 as used (SI)"
    value: 0.000508
    printed: "0.508 g m^2"
    unit: "kg m^2"
    source: "Table 1"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_J2
    result: model
    key: J2
    quantity: "J2 as used (SI)"
    value: 8.0e-06
    printed: "0.008 g m^2"
    unit: "kg m^2"
    source: "Table 1"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_J3
    result: model
    key: J3
    quantity: "J3 as used (SI)"
    value: 0.018725
    printed: "18.725 g m^2"
    unit: "kg m^2"
    source: "Table 1"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_k1
    result: model
    key: k1
    quantity: "k1 as used (SI)"
    value: 2.8
    printed: "2.8 N m/rad"
    unit: "N m/rad"
    source: "Table 1"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_k2
    result: model
    key: k2
    quantity: "k2 as used (SI)"
    value: 2.7
    printed: "2.7 N m/rad"
    unit: "N m/rad"
    source: "Table 1"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_Kd
    result: model
    key: Kd
    quantity: "Kd as used (SI)"
    value: 0.605
    printed: "0.605 N m s/rad/s"
    unit: "N m s/rad"
    source: "Sec. 5"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI (the printed units N m s/rad/s are an erratum, errata.yaml kd_units)"
  - id: used_Lambda
    result: model
    key: Lambda
    quantity: "Lambda as used (SI)"
    value: 11.3
    printed: "11.3 s^-1"
    unit: "1/s"
    source: "Sec. 5"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_Ts
    result: model
    key: Ts
    quantity: "Ts as used (SI)"
    value: 0.003536
    printed: "0.003536 s"
    unit: "s"
    source: "Sec. 5"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
  - id: used_Gamma
    result: model
    key: Gamma
    quantity: "Gamma as used (SI)"
    value: 0.0124
    printed: "12.4 g m^2 s^2"
    unit: "kg m^2 s^2"
    source: "Sec. 5"
    kind: design input
    tolerance: {abs: 0, rel: 1.0e-09}
    tolerance_rule: echo
    reason: "a design input echoed from the computation: shows the parameter file carries the printed value, converted to SI"
