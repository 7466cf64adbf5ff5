# What Forbes & Damaren 2012 print wrongly or inconsistently (tests: tests/forbes2012/test_errata.py).
- id: E1
  source: "Sec. IV, Lyapunov equation for L_bar"
  printed: "L_bar A_bar + A_bar^T L_bar = -B_bar B_bar^T"
  right: "A_bar L_bar + L_bar A_bar^T = -B_bar B_bar^T (controllability Gramian of (A_bar, B_bar))"
  evidence: "J(C) = (1/2 pi) int |H(jw)|^2 dw equals C_bar L_bar C_bar^T only for the controllability Gramian; with the printed equation the controller block of L_bar is zero (W has no feedthrough, so B_bar^T sees only the filter states, which the controller states do not drive), and J of the designed controller is 0 up to round-off, |J| < 1e-12 of the 2.36e+06 the integral gives (margins summary: hybrid_J_printed_lyapunov vs hybrid_J_frequency_integral)."
  test: tests/forbes2012/test_errata.py::test_e1_printed_lyapunov_equation_does_not_give_the_objective
- id: E2
  source: "Sec. IV, objective J(C)"
  printed: "J(C) = tr (C - C*)^T L (C - C*); SISO: (C - C*)^T L (C - C*) with C in R^{1 x n}"
  right: "J(C) = tr (C - C*) L (C - C*)^T; SISO: (C - C*) L (C - C*)^T"
  evidence: "With C a 1 x n row the printed product (n x 1)(n x n)(1 x n) is not defined; the transpose belongs on the right (test_errata)."
  test: tests/forbes2012/test_errata.py::test_e2_printed_transpose_is_not_defined
- id: E3
  source: "Sec. V-A, link geometry vs first natural frequency"
  printed: "steel link 210.00 x 1.27 x 76.20 mm, payload 0.6 kg, hub 6.4e-2 kg m^2; first natural frequency 19.5 rad/s"
  right: "these data give 43.7 rad/s (second mode 658 rad/s); 19.5 and 66.0 rad/s need link and payload properties that are not printed: about 0.26 EI and a payload rotary inertia of 3.75e-3 kg m^2 (the calibration every result uses), or 0.62 EI and 2.77e-2 kg m^2 (the fit's second solution in the searched box)"
  evidence: "model summary natural_frequencies_printed and link_solutions; parameters.yaml calibrated and link_solutions sections"
  test: tests/forbes2012/test_errata.py::test_e3_printed_geometry_does_not_give_19_5
- id: E4
  source: "Sec. II-A and V-B: g(s) / g1*(s) positive real for 0 <= mu < 1 with a large payload; mu = 0.6 used"
  printed: "clearly the ideal plant g1*(s) is positive real"
  right: "on a beam model of the printed apparatus the largest passive mu is 0.31 (printed, mode 1 binds) / 0.36 and 0.16 (calibrated, modes 1 and 2: mode 2 binds); at mu = 0.6 the modal residues are negative and g1* is not positive real"
  evidence: "model summary mu_passive_limit, modal_residues, g1star_min_re = -0.90 m/(N s) at 19.05 rad/s; the mass-ratio estimate of [14] quoted in Sec. V-A (approximately 0.4) agrees with neither binding limit (0.16 calibrated, 0.31 printed), only with the calibrated mode-1 limit 0.36 (model mu_passive_limit; published rows mu_estimate, mu_estimate_printed), and [14]'s own formula on the printed inertias gives 0.285 (row mu_estimate_mass_ratio): mu = 0.6, mu of about 0.4 and a positive real g1* cannot all hold (finding g1star_not_pr). Consequence: the hybrid loop on g1* is not guaranteed: its gain margin is finite (margins summary hybrid_g1star_gm_db), though the loop is stable at the fitted weights (hybrid_g1star_stable)."
  test: tests/forbes2012/test_errata.py::test_e4_mu_0_6_is_not_passive
- id: E5
  source: "Eq. (5) (u = tau / J_theta) vs Sec. V-B/V-C numbers (gamma1 = 0.85 m/(N s), hybrid crossover at 8.16 rad/s)"
  printed: "u = J_theta^-1 tau, K_p = 20 N/m on rho_mu"
  right: "a hypothesis, not an established erratum: the printed gamma1, omega_c and crossovers are consistent with u = tau (K_p = 20 acting as tau = -K_p rho_mu), while the printed units are consistent with u = tau / J_theta as eq. (5) states; every margin and tracking number is reported under both (margins, tracking: *_by_scaling). By the criterion of parameters.yaml scaling (committed with the fitting code, not shown fixed first: criteria.yaml input_scaling) the two tie, and u = tau stays primary"
  evidence: "For u = tau: with u = tau / J_theta the printed inertias give a rigid modified mass of 2.19 kg, a Kp resonance at 3.0 rad/s and, with the hub damping fitted to omega_c = 8.25, gamma1 = 0.066 (13 times below 0.85) and no hybrid gain crossover near 8 rad/s; with u = tau the same fit gives a 6.75 rad/s Kp resonance, gamma1 = 0.78 (0.46-1.41 over the damping sensitivity), |g1*(j 8.16)| = 0.86 and hybrid gain crossovers at 8.19 (g1*) and 8.10 rad/s (g1), matching 8.16 and 8.1. Against: eq. (5) defines u = J_theta^-1 tau in so many words, and the units the paper prints fit it: u = tau / J_theta is a force [N], so K_p rho_mu in N/m times m and gamma1 = |y/u| in m/(N s) are consistent, while with u = tau [N m] gamma1 would carry m/(N m s). With its own fitted weights, u = tau / J_theta leaves the hybrid loops on g1 and g1* without any gain crossover (margins hybrid_g1_pm_deg_by_scaling is null), so the printed 8.1 and 8.16 rad/s crossovers cannot appear under it. The test shows that the printed scaling misses gamma1, not which scaling the authors ran."
  test: tests/forbes2012/test_errata.py::test_e5_gamma1_needs_the_torque_input
- id: E6
  source: "Sec. V-E, DC-gain discussion"
  printed: "The controller cannot satisfy |g2(j0)| >= |g2(j0)| >= |g2(j0)| |g2*(j0)|, roll-off fast enough ... (as in the text available to us)"
  right: "The controller cannot satisfy |g2(j0)| >= |g2*(j0)|, roll-off fast enough ..."
  evidence: "Checked against the paper's text as we hold it (shared/papers/forbes2012_hybrid_passivity.txt): the inequality is garbled, but the same paragraph also renders g_2 as q_2 six times, a sign of optical character recognition, so the garbling may come from the text extraction rather than the typeset paper; the constraint stated two sentences earlier is |g2(j0)| >= |g2*(j0)|. Low confidence: not verified on the typeset page."
  test: tests/forbes2012/test_errata.py::test_e6_the_constraint_is_the_one_stated_before
- id: E7
  source: "Eq. (2), Sec. II-A"
  printed: "y := rho_mu' = J_theta theta + mu J_e q_e'"
  right: "y := rho_mu' = J_theta theta' + mu J_e q_e' (theta-dot: the rate of eq. (4)'s rho_mu = (1 - mu) J_theta theta + mu rho)"
  evidence: "The derivation right after eq. (2) writes J_theta theta' in every line, and eq. (4) integrates to rho_mu; the printed mix of a hub angle and an elastic rate is not the derivative of any output (test: along a simulated trajectory it differs from d rho_mu / dt)."
  test: tests/forbes2012/test_errata.py::test_e7_printed_output_is_not_the_rate_of_rho_mu
- id: E8
  source: "Sec. III-B, the step from eq. (9) with delta-bar = delta / 2 and eq. (10) to very strict passivity"
  printed: "epsilon-bar = delta-bar / epsilon^2"
  right: "epsilon-bar = delta-bar / kappa^2 (eq. (10) bounds the output energy by kappa^2 times the input energy)"
  evidence: "The step uses (10), int |y_T|^2 <= kappa^2 int |e_T|^2, so delta-bar int |e_T|^2 >= (delta-bar / kappa^2) int |y_T|^2; epsilon is the quantity being shown positive (zero for the input strictly passive system the step starts from), so delta-bar / epsilon^2 is undefined there. Test: on the hybrid controller, Re g2 >= delta-bar + (delta-bar / kappa^2) |g2|^2 holds at every frequency of the passive band."
  test: tests/forbes2012/test_errata.py::test_e8_epsilon_bar_is_delta_bar_over_kappa_squared
- id: E9
  source: "Sec. V-A (first natural frequency 19.5 rad/s) vs Sec. V-C (modes excited at approximately 19.6 and 66.0 rad/s)"
  printed: "19.5 rad/s (Sec. V-A) and 19.6 rad/s (Sec. V-C) for the first mode"
  right: "an inconsistency with two readings: 19.5 is the free (hub uncontrolled) mode and 19.6 the mode with the K_p loop closed, or one of them is a misprint; on the model the K_p loop moves the first resonance down (to 19.06 rad/s), not up, so the first reading does not explain the 0.1 rad/s. The calibration fits 19.5 (the stated natural frequency); the loop resonance 19.6 is then a prediction (published loop_mode1)"
  evidence: "model summary natural_frequencies[0] = 19.5 (fitted) and g1star_loop_frequencies[1] = 19.06 rad/s"
  test: tests/forbes2012/test_errata.py::test_e9_kp_loop_lowers_the_first_mode
