# What Forbes & Damaren 2012 print wrongly or inconsistently (tests: tests/forbes2012/test_errata.py).
- id: E1
  source: "Sec. IV, Lyapunov equation for L_bar"
  printed: "L_bar A_bar + A_bar^T L_bar = -B_bar B_bar^T"
  right: "A_bar L_bar + L_bar A_bar^T = -B_bar B_bar^T (controllability Gramian of (A_bar, B_bar))"
  evidence: "J(C) = (1/2 pi) int |H(jw)|^2 dw equals C_bar L_bar C_bar^T only for the controllability Gramian; with the printed equation J of the designed controller is 3.6e-12 instead of 9.42e+05 (margins summary: hybrid_J_printed_lyapunov vs hybrid_J_frequency_integral)."
- id: E2
  source: "Sec. IV, objective J(C)"
  printed: "J(C) = tr (C - C*)^T L (C - C*); SISO: (C - C*)^T L (C - C*) with C in R^{1 x n}"
  right: "J(C) = tr (C - C*) L (C - C*)^T; SISO: (C - C*) L (C - C*)^T"
  evidence: "With C a 1 x n row the printed product (n x 1)(n x n)(1 x n) is not defined; the transpose belongs on the right (test_errata)."
- id: E3
  source: "Sec. V-A, link geometry vs first natural frequency"
  printed: "steel link 210.00 x 1.27 x 76.20 mm, payload 0.6 kg, hub 6.4e-2 kg m^2; first natural frequency 19.5 rad/s"
  right: "these data give 43.7 rad/s (second mode 658 rad/s); 19.5 and 66.0 rad/s need about 0.26 EI and a payload rotary inertia of 3.75e-3 kg m^2, not printed"
  evidence: "model summary natural_frequencies_printed; parameters.yaml calibrated section"
- id: E4
  source: "Sec. II-A and V-B: g(s) / g1*(s) positive real for 0 <= mu < 1 with a large payload; mu = 0.6 used"
  printed: "clearly the ideal plant g1*(s) is positive real"
  right: "on a beam model of the printed apparatus the largest passive mu is 0.31 (printed, mode 1 binds) / 0.36 and 0.16 (calibrated, modes 1 and 2: mode 2 binds); at mu = 0.6 the modal residues are negative and g1* is not positive real"
  evidence: "model summary mu_passive_limit, modal_residues, g1star_min_re = -0.90 m/(N s) at 19.05 rad/s; the mass-ratio estimate of [14] quoted in Sec. V-A (approximately 0.4) agrees with neither binding limit (0.16 calibrated, 0.31 printed), only with the calibrated mode-1 limit 0.36 (published rows mu_estimate, mu_estimate_printed). Consequence: the hybrid loop on g1* is not guaranteed and is slightly unstable on the model (margins summary hybrid_g1star_stable)."
- id: E5
  source: "Eq. (5) (u = tau / J_theta) vs Sec. V-B/V-C numbers (gamma1 = 0.85 m/(N s), hybrid crossover at 8.16 rad/s)"
  printed: "u = J_theta^-1 tau, K_p = 20 N/m on rho_mu"
  right: "the printed gamma1, omega_c and crossovers are consistent with u = tau (K_p = 20 acting as tau = -K_p rho_mu), not with u = tau / J_theta"
  evidence: "with u = tau / J_theta the printed inertias give a rigid modified mass of 2.19 kg, a Kp resonance at 3.0 rad/s and, with the hub damping fitted to omega_c = 8.25, gamma1 = 0.066 (13 times below 0.85) and no hybrid gain crossover near 8 rad/s; with u = tau the same fit gives a 6.75 rad/s Kp resonance, gamma1 = 0.78 (0.46-1.41 over the damping sensitivity), |g1*(j 8.16)| = 0.86 and hybrid gain crossovers at 8.18 (g1*) and 8.08 rad/s (g1), matching 8.16 and 8.1 (test_errata.py::test_e5_gamma1_needs_the_torque_input)"
- id: E6
  source: "Sec. V-E, DC-gain discussion"
  printed: "The controller cannot satisfy |g2(j0)| >= |g2(j0)| >= |g2*(j0)|"
  right: "The controller cannot satisfy |g2(j0)| >= |g2*(j0)|"
  evidence: "typesetting duplication; the constraint stated two sentences earlier is |g2(j0)| >= |g2*(j0)|"
