# Forbes & Damaren 2011, two-link flexible manipulator (Sec. 3.1, Sec. 6, Table 3).
# Published values carry their source; every value the paper leaves open is under
# `choices` with the reason for the choice. SI units throughout.
table3:
  L:        {value: 0.5,       unit: m,      printed: "0.5", printed_unit: m, source: "Table 3, L1 = L2 = 0.5 m"}
  m_link:   {value: 0.3375,    unit: kg,     printed: "0.3375", printed_unit: kg, source: "Table 3, m1 = m2 = 0.3375 kg"}
  E:        {value: 70.0e+9,   unit: Pa,     printed: "70e9", printed_unit: Pa, source: "Table 3, E1 = E2 = 70e9 Pa"}
  h:        {value: 0.050,     unit: m,      printed: "50", printed_unit: mm, source: "Table 3, link height 50 mm"}
  w:        {value: 0.004,     unit: m,      printed: "4", printed_unit: mm, source: "Table 3, link base width 4 mm (inconsistent with I and m: errata forbes2011_twolink_table3_width)"}
  I:        {value: 5.2083e-10, unit: m^4,   printed: "5.2083e-10", printed_unit: m^4, source: "Table 3, I1 = I2 = hw^3/12 = 5.2083e-10 m^4"}
  m_tip1:   {value: 0.5,       unit: kg,     printed: "0.5", printed_unit: kg, source: "Table 3, link 1 payload mass (motor 2)"}
  J_tip1:   {value: 5.0e-4,    unit: kg m^2, printed: "5e-4", printed_unit: kg m^2, source: "Table 3, link 1 payload inertia"}
  m_tip2:   {value: 2.5,       unit: kg,     printed: "2.5", printed_unit: kg, source: "Table 3, link 2 payload mass"}
  J_tip2:   {value: 2.5e-3,    unit: kg m^2, printed: "2.5e-3", printed_unit: kg m^2, source: "Table 3, link 2 payload inertia"}
manoeuvre:
  theta_a_deg: {value: [0.0, 0.0],     unit: deg, source: "Sec. 6, theta_a = [0, 0] deg"}
  theta_b_deg: {value: [-15.0, -30.0], unit: deg, source: "Sec. 6, theta_b = [-15, -30] deg (also the linearization point)"}
  mu:          {value: 0.8,            unit: "",  printed: "0.8", printed_unit: "", source: "Sec. 3.1, mu = 0.8"}
choices:
  density:
    value: 2700.0
    unit: kg/m^3
    reason: "aluminium (E = 70 GPa). With h = 50 mm, w = 5 mm, L = 0.5 m it gives m_link = 0.3375 kg exactly, and w = 5 mm gives I = hw^3/12 = 5.2083e-10 m^4 exactly: Table 3's printed width 4 mm is the odd one out (it would give I = 2.667e-10 m^4 and m = 0.27 kg). Only used for the consistency check; the model uses m_link and I as printed."
  basis:
    value: clamped_free
    reason: "cantilever (clamped-free) eigenfunctions of each link, clamped at its hub; the classical assumed-mode basis of Damaren & Sharf (ref. 18). Normalized to unit mean square, int_0^L phi_j^2 dx = L, so q_e is a tip-scale deflection [m] (|phi_j(L)| = 2). J2 does not depend on the normalization because every weight below acts on physical signals (joint torques, tip position/rate, mu-tip rate, u), never on q_e."
  n_modes:
    value: [2, 2]
    reason: "two elastic coordinates per link as in the single-link plant of order six (one rigid + two elastic); the linearized plant has order 12 = 2 x (2 + 4). Sensitivity to 1 and 3 modes per link in result twolink_model."
  quadrature_points:
    value: 16
    reason: "Gauss-Legendre points per link for the mass integrals; exact to 1e-12 for the two-mode basis (checked in tests against 40 points)."
  J_hub1:
    value: 3.125e-4
    unit: kg m^2
    reason: "not in Table 3; the hub inertia of Table 1 (single-link rig). It is < 1e-3 of the rigid inertia about joint 1, so the results are insensitive to it."
  J_hub2:
    value: 0.0
    unit: kg m^2
    reason: "the motor-2 rotor is lumped into J_tip1 (Table 3 calls the link-1 payload 'Motor 2')."
  J_tip1_rotates_with:
    value: link1_tip
    reason: "the motor-2 stator is clamped to the tip of link 1, so J_tip1 rotates with theta_1 + phi_1'(L) q_1 (the tip slope of link 1)."
  link2_base_follows_slope:
    value: true
    reason: "link 2 is clamped to the motor-2 rotor, which sits on the deflected tip of link 1: link 2's base frame is rotated by theta_1 + w_1'(L_1) + theta_2 (joint angles are relative, as theta_b = [-15, -30] deg -> tip [0.8365, -0.4830] m shows)."
  gravity:
    value: 0.0
    unit: m/s^2
    reason: "planar manipulator in the horizontal plane; the paper's equations of motion have no gravity term."
  tb_minus_ta:
    value: 1.5
    unit: s
    reason: "not printed (Figs. 10, 12, 14 are not in the text copy). 1.5 s: peak tip speed ~0.6 m/s; it keeps the nine default nonlinear runs inside the DAG budget (the integrator is stability-limited by the undamped free-joint elastic modes, ~1e4 RHS calls per simulated second)."
  horizon:
    value: 2.5
    unit: s
    reason: "slew + 1 s of settling; longer runs: config option `horizon` [s] (e.g. 6 s shows the slow final convergence of the tip error)."
  integrator:
    method: LSODA
    rtol: 1.0e-5
    atol: 1.0e-7
    reason: "the closed loop is stiff and undamped at high frequency (free-joint elastic modes near 1.1e3 and 1.6e3 rad/s, closed-loop eigenvalues up to ~2.4e3 rad/s): every method is stability-limited (~1e4 RHS calls per simulated second whatever the tolerance, benchmark section 1), so the tolerance is nearly free. LSODA is the fastest (RK45 1.7x, BDF/Radau 3-4x the RHS calls), given the linearized closed-loop Jacobian. At rtol = 1e-5 the tip positions agree with an rtol = 1e-9 run to 1e-7 m and the unforced, undamped energy drifts 8e-4 per second (rtol = 1e-4: 0.5 %/s; 1e-6: 8e-5/s at 1.4x the cost) - the tracking errors are at the mm level."
  n_out:
    value: 301
    reason: "logged samples per run (120 Hz over the default 2.5 s)."
  spr_grid:
    per_decade: 10
    lo: 1.0e-2
    hi: 1.0e+6
    unit: rad/s
    reason: "Sec. 5.2: 'N logarithmically spaced points within each decade'; N = 10 for the optimizer. Certification never reuses it: a 200-per-decade sweep over 1e-4..1e8 rad/s plus the KYP LMI."
# The paper never prints B1, C1, D12, D21 ("a particular set of weights", Sec. 6.3).
# Issue 12: as the single-link primary family, noise on the position the Kp loop measures
# (sigma_p) penalizes Kp; without it (the family used before, option weights_family:
# torque_noise with weight_scale, benchmarks/bench_forbes2011_twolink_family.py) Kp ran to
# ~1e5 N/m. Identity-shaped as before: sigma_tau = sigma_n = sigma_p, one scale.
# Family (designs.Weights): w = [w1; w2; w3], B1 = [sigma_tau M^-1 B_hat, 0, -sigma_p B Kp], D21 = [0, sigma_n I, 0];
# z = [q_p rho_tip; q_v rho_tip'; r u], D12 = [0; 0; r I] (assumptions 3-4 of Sec. 4 hold).
weights:
  sigma_tau: {value: 9.5635, unit: N m, kind: calibrated, reason: "J2 is exactly proportional to a common scale of (sigma_tau, sigma_n, sigma_p), so the scale is the one calibrated number: fitted so that J2 of the printed Table 4 row n = 1 (a, h_1 as printed; the unprinted Z and Kp re-optimized) equals the printed 166.2870 (a run at 11.157 gave 193.993; 11.157 x 166.2870 / 193.993). Every other J2 is then a prediction. Computed in result table4 (J2_at_published[0]) and in the tests."}
  sigma_n: {value: 9.5635, unit: m/s, kind: calibrated, reason: "equal to sigma_tau (identity-shaped weights: B1 = [B 0 -B Kp], D21 = [0 I 0], the textbook H2 choice plus the Kp-loop sensor noise)."}
  sigma_p: {value: 9.5635, unit: m, kind: calibrated, reason: "position noise in the Kp loop, equal to sigma_n as in the single-link primary family (sigma_3 = 0.7237 against sigma_2 = 0.7280): the penalty that keeps Kp finite (issue 12)."}
  q_p: {value: 1.0, unit: 1/m, kind: choice, reason: "identity weight on the true tip position rho_{mu=1} (Sec. 4: z is the actual tip position and rate)"}
  q_v: {value: 1.0, unit: s/m, kind: choice, reason: "identity weight on the true tip rate"}
  r: {value: 1.0, unit: 1/N, kind: choice, reason: "identity control weight (D12 = [0; I])"}
# J2 printed for the other two designs (reference lines of the figures; the checks read published.yaml)
printed_J2:
  decoupled: {value: 5538.3361, source: "Sec. 6.1.1 (and Sec. 7)"}
  full_order: {value: 80.9141, source: "Sec. 6.3.1 (and Sec. 7)"}
# Table 4 as printed (the design inputs for J2_at_published; Z and Kp are not printed).
table4:
  source: "Table 4 (variable-order MIMO SPR controller optimization evolution)"
  rows:
    - {n: 1, J2: 166.2870, a: 104.4510, h: [124.5664]}
    - {n: 2, J2: 143.5452, a: 105.7637, h: [124.4330, 31.9724]}
    - {n: 3, J2: 136.0341, a: 105.4809, h: [137.5570, 59.7808, 2.1758]}
    - {n: 4, J2: 105.7945, a: 105.4107, h: [121.6304, 47.2990, 70.6868, 62.5926]}
    - {n: 5, J2: 99.0982, a: 105.4056, h: [122.2541, 49.1886, 72.1574, 60.6160, 31.1785]}
