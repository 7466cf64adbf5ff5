# Damaren 2000, three-disk torsional apparatus (Educational Control Products model 205).
# Every value in SI units; "source" says where the paper prints it (in its units).
apparatus:
  J1: {value: 0.508e-3, unit: kg m^2, printed: "0.508", printed_unit: g m^2, source: "Table 1 (0.508 g m^2)"}
  J2: {value: 0.008e-3, unit: kg m^2, printed: "0.008", printed_unit: g m^2, source: "Table 1 (0.008 g m^2)"}
  J3: {value: 18.725e-3, unit: kg m^2, printed: "18.725", printed_unit: g m^2, source: "Table 1 (18.725 g m^2)"}
  k1: {value: 2.8, unit: N m/rad, printed: "2.8", printed_unit: N m/rad, source: "Table 1"}
  k2: {value: 2.7, unit: N m/rad, printed: "2.7", printed_unit: N m/rad, source: "Table 1"}
controller:
  Kd: {value: 0.605, unit: N m s/rad, printed: "0.605", printed_unit: N m s/rad/s, source: "Sec. 5 prints K_d = 0.605 N m s/rad/s; a gain from s_mu [rad/s] to torque [N m] is in N m s/rad (errata.yaml: kd_units)"}
  Lambda: {value: 11.3, unit: 1/s, printed: "11.3", printed_unit: s^-1, source: "Sec. 5 (Lambda = 11.3 s^-1)"}
  Ts: {value: 0.003536, unit: s, printed: "0.003536", printed_unit: s, source: "Sec. 5 (sampling period)"}
  Gamma: {value: 12.4e-3, unit: kg m^2 s^2, printed: "12.4", printed_unit: g m^2 s^2, source: "Sec. 5 (Gamma = 12.4 g m^2 s^2)"}
  encoder_counts: {value: 16000, unit: counts/rev, printed: "4000x4", printed_unit: counts/rev, source: "Sec. 5 (4000 x 4 counts per revolution)"}
trajectory:
  amplitude: {value: 3.141592653589793, unit: rad, printed: "180", printed_unit: deg, source: "Sec. 5 (0 -> 180 deg)"}
  T: {value: 1.0, unit: s, printed: "1", printed_unit: s, source: "Sec. 5 (T = 1 s each way, period 2 s)"}
# Choices the paper leaves open. Each has its reason; the sensitivity is computed by the
# result named in "sensitivity" and reported there.
choices:
  delay_samples:
    value: 0
    unit: samples
    reason: >-
      The paper states only the sampling period and that rates are differenced. The DSP
      computes f[k] from the samples at k and holds it (ZOH) until k+1: no extra delay.
    sensitivity: "table2: mu_cr_by_choice (converged_delay1: one sample of computational delay, zeta refitted)"
  a_hat_linearization:
    value: converged
    unit: ""
    reason: >-
      Table 2 was observed with the adaptive law (41). Its linearization about a regulated
      equilibrium is a PD loop with rate gain Kd + a_hat*Lambda; a_hat is taken at its
      converged value M_t (what the experiment ran with after adaptation).
    sensitivity: "table2: mu_cr_by_choice (zero_delay0: a_hat = 0, the plain PD law, zeta refitted)"
  friction_b1:
    value: 2.0e-3
    unit: N m s/rad
    reason: >-
      The paper attributes the oscillation of a_hat (Fig. 5) to drive and support friction
      without a value. Small viscous friction on disk 1 (drive) and disk 3 (support) is
      included in the tracking simulations only (Figs. 4-6), not in the Table 2 boundary.
      Every tracking claim is computed over the range fixed first (friction_range: 0.2 to 5
      times this value, b1 = b3, 5 grid points) and with the friction off, outside the range.
    sensitivity: "fig5: friction_sensitivity, *_over_range, friction_verdicts; fig4 and fig6: *_over_range"
  friction_b3:
    value: 2.0e-3
    unit: N m s/rad
    reason: "See friction_b1."
    sensitivity: "fig4: friction_sensitivity"
  modal_damping:
    value: calibrated
    unit: ""
    reason: >-
      No structural damping is stated. It is needed because of mode 1: undamped, the
      sampled loop's boundary sits at the passivity limit of the first mode
      (mu_cr_undamped_delay1 equals mu_passive_limit), below the measured mu_cr of rows 2-5
      by 0.003 to 0.022, and damping raises it towards them. Undamped with zero delay the
      loop is also unstable at every mu in nine of the ten rows, but that is a knife-edge of
      the zero-delay choice, not the reason: the 132 Hz second mode next to the 141 Hz
      Nyquist frequency, with spectral radius above 1 by less than 1e-3
      (undamped_radius_excess), removed by a damping ratio below 2e-4
      (zeta_removing_undamped_instability) and absent with one sample of delay
      (undamped_radius_excess_delay1). One modal damping ratio zeta, the same for both
      modes and all configurations, is fitted by least squares to the measured mu_cr of
      Table 2 rows 1-5 (the nominal disk 3); rows 6-10 are predictions. It is refitted under
      each combination of a_hat linearization and delay (zeta_by_choice, with the rows that
      change status in status_changed_rows_by_choice). Figs. 4-6 run with the chosen fit.
      The model result (eigenvalues, frequencies) is undamped.
    sensitivity: "table2: mu_cr_zeta_sensitivity (zeta = 0, 0.5, 1, 2, 5 %), zeta_row_match (the zeta each row alone needs) and zeta_by_choice"
  torque_loop:
    value: ideal
    unit: ""
    reason: >-
      Sec. 5: the motor torque is controlled by a high-gain PI current loop of 500 Hz
      bandwidth. The model applies the commanded f exactly (no current-loop state). 500 Hz
      is 3.5 times the 141 Hz Nyquist frequency and 60 times the 8.4 Hz first mode whose
      passivity sets mu_cr; a first-order 500 Hz loop lags 1 deg at 8.4 Hz, against the
      5 deg half-sample lag of the zero-order hold the model does include. At the 132 Hz
      second mode it lags 15 deg, which acts only on the knife-edge that the damping removes.
    sensitivity: "table2: mu_cr_current_loop (a first-order 500 Hz torque loop, chosen zeta)"
  friction_range:
    value: [0.4e-3, 10.0e-3]
    unit: N m s/rad
    reason: >-
      Criterion for every friction-dependent claim (issue 28, item 4), written and committed
      on its own before the sweep that applies it. The friction b1 (drive, disk 1) and b3
      (support, disk 3) is not printed and not measured in the paper. Physical reason for the
      range: viscous bearing friction on the support disk whose coast-down time constant
      J3/b3 lies between about 2 s and 50 s (b3 = 9.4e-3 to 3.7e-4 N m s/rad with J3 =
      18.725 g m^2), rounded to one fifth to five times the chosen 2e-3: small against the
      control's damping Kd = 0.605 N m s/rad (at most 1.7 % of it), so the PD design of Sec.
      5, which ignores friction, stays the design, and large enough to be the "unmodeled
      effect" the paper names. b1 and b3 move together, with one scale factor: the paper
      names "drive and support joint friction" together and nothing separates them. Grid: 5
      points evenly spaced in log10 from 0.2x to 5x the chosen value (0.2, 0.447, 1, 2.236, 5
      times 2e-3), the chosen value and the earlier 5x sensitivity included. Friction off (b1
      = b3 = 0) lies outside the range: the paper's premise has friction in the plant (a_hat
      oscillates "on account of ... friction"; D_t is "an effective viscous damping
      constant"), so it is shown as an inadmissible choice and never flips a verdict. Rule:
      a friction-dependent claim is 'depends' on the friction only if its verdict differs
      between grid points of the range; one that holds (or fails) at every grid point is
      decided so.
  mu_cr_tolerance_rule:
    value: leave-one-out
    unit: ""
    reason: >-
      Criterion for the tolerance of the Table 2 mu_cr rows (issue 28, item 6), written and
      committed on its own before the code that applies it. It replaces twice the in-sample
      residual sd of the zeta fit, which the calibration rows set themselves (row 3's
      residual dominated it, so row 3 passed by construction). Rule: for each calibration
      row i of rows 1-5, zeta is refitted by the same least squares on the other four rows
      and row i is predicted; the tolerance is twice the root mean square of these five
      out-of-sample errors, rounded up to the printed 0.001. It measures how well a one-zeta
      model fitted to four rows predicts a fifth it has not seen, which is what rows 6-10
      are, and no row's tolerance is set by its own residual. The same tolerance applies to
      all ten mu_cr rows (rows 1-5 stay calibrated: shown, not counted).
  Gamma_D:
    value: 12.4e-3
    unit: kg m^2
    reason: >-
      The adaptation gain of D_t_hat in the two-parameter law W = [v_r', v_r] (Sec. 5, after
      eq. 41) is not printed. D_t_hat' = -Gamma_D v_r s_mu, so Gamma_D is in kg m^2 where Gamma
      is in kg m^2 s^2. Chosen as the printed Gamma's number in SI (one gain for both
      parameters, the simplest reading of "modeled in the regressor"), written before its
      sensitivity was computed.
    sensitivity: "fig5: gamma_D_sensitivity (0.1 and 10 times, chosen friction)"
  agreement_quite_good:
    value: 0.1
    unit: ""
    reason: >-
      Criterion for Sec. 5's "The agreement is quite good despite the fact that mu* was
      determined using first order perturbation theory" (claims.yaml agreement_quite_good),
      written and committed on its own before the code that applies it. The agreement is
      between mu* and the stability boundary mu_cr, row by row over Table 2; "quite good" is
      read as |mu_cr - mu*| <= 0.1 in every row: a tenth of the range of mu ([0, 1]), the
      scale of Fig. 7's axes. Absolute, not relative, because mu* -> 0 in rows 9-10 makes a
      relative gap meaningless there. Table 2's printed numbers were known when this was
      written (they are the paper); no value of the model was computed under it. Applied to
      the printed pairs (a consistency row, shown) and to the sampled-data model's mu_cr
      against its mu* in all ten rows (the prediction row that decides the claim).
# Table 2: inertia configurations [g m^2] as printed (converted to SI in params.py); "printed": the
# digits as Table 2 prints them (1.900 keeps its zeros), printed_unit their unit (issue 31, item 1).
table2_configurations:
  source: "Table 2"
  unit: g m^2
  printed_unit: g m^2
  printed:
    - ["0.508", "0.008", "18.725"]
    - ["2.408", "0.008", "18.725"]
    - ["6.233", "0.008", "18.725"]
    - ["9.083", "0.008", "18.725"]
    - ["14.283", "0.008", "18.725"]
    - ["19.233", "1.908", "18.725"]
    - ["2.408", "0.008", "1.900"]
    - ["19.233", "0.008", "9.438"]
    - ["7.083", "0.008", "1.900"]
    - ["17.483", "0.008", "1.900"]
  rows:
    - [0.508, 0.008, 18.725]
    - [2.408, 0.008, 18.725]
    - [6.233, 0.008, 18.725]
    - [9.083, 0.008, 18.725]
    - [14.283, 0.008, 18.725]
    - [19.233, 1.908, 18.725]
    - [2.408, 0.008, 1.900]
    - [19.233, 0.008, 9.438]
    - [7.083, 0.008, 1.900]
    - [17.483, 0.008, 1.900]
# The near-optimal set of the modal damping fit (issue 27, item 4). Written and committed on its
# own, before the code that draws the set and before any of its points was evaluated. zeta is
# fitted by least squares to the measured mu_cr of Table 2 rows 1-5 (table2.calibrate_zeta);
# rows 6-10 are predictions. The set is every zeta whose sum of squared mu_cr residuals on rows
# 1-5 is within 'tolerance' of the optimum's: for one parameter an interval. Its ends are found
# by bisection in log zeta inside +-'domain_decades' of the optimum (an end that reaches the
# domain's edge is reported as such, and the domain is not widened after the run); the members
# are the optimum (member 0, carried over) and 'points' values evenly spaced in log zeta from one
# end to the other, ends included. Each member's mu_cr for rows 6-10 is stored; a prediction row
# shows spread: [lo, hi] over the set, and a claim is 'depends' on zeta only if one named member
# reproduces all of that claim's prediction rows together.
near_optimal:
  tolerance: {value: 0.10, unit: "", reason: "relative: sum of squares <= (1 + 0.10) x the optimum's (issue 27's default)"}
  sampler: {value: interval, unit: "", reason: "one parameter: the set is an interval; its ends by bisection, members evenly spaced in log zeta (no randomness, no seed needed)"}
  domain_decades: {value: 1.0, unit: decade, reason: "zeta within +-1 decade of the optimum (0.1x to 10x): the fit's residuals grow by far more than 10 % well inside it, a guess fixed before the run"}
  points: {value: 9, unit: "", reason: "9 members from end to end (ends included): a table2 sweep of the ten rows per member"}
  seed: {value: 0, unit: "", reason: "unused by the interval sampler (kept so every paper's near_optimal has the same keys)"}
  predictions_on: {value: 9, unit: "", reason: "every member"}
