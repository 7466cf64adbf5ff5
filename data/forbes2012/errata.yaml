# What Forbes & Damaren 2012 print wrongly or inconsistently (tests: tests/forbes2012/test_errata.py).
- id: E1
  source: "Sec. IV, Lyapunov equation for L_bar"
  printed: "L_bar A_bar + A_bar^T L_bar = -B_bar B_bar^T"
  right: "A_bar L_bar + L_bar A_bar^T = -B_bar B_bar^T (controllability Gramian of (A_bar, B_bar))"
  evidence: "J(C) = (1/2 pi) int |H(jw)|^2 dw equals C_bar L_bar C_bar^T only for the controllability Gramian; with the printed equation J of the designed controller is ~1e-9 instead of 2.189e7 (margins summary: hybrid_J_printed_lyapunov vs hybrid_J_frequency_integral)."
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
  right: "on a beam model of the printed apparatus the largest passive mu is 0.31 (printed) / 0.36 and 0.16 (calibrated, modes 1 and 2); at mu = 0.6 the modal residues are negative and g1* is not positive real"
  evidence: "model summary mu_passive_limit, modal_residues, g1star_min_re = -0.078 m/(N s); the mass-ratio estimate of [14] quoted in Sec. V-A (approximately 0.4) agrees with the mode-1 limit"
- id: E5
  source: "Sec. V-B/V-C: gamma1 = 0.85 m/(N s) and the hybrid crossover at 8.16 rad/s vs the printed inertias and Kp"
  printed: "gamma1 = 0.85 m/(N s); PM 86.9 deg at 8.16 rad/s"
  right: "with u = tau / J_theta, J_theta = L and the printed inertias, M_thth / J_theta^2 = 2.19 kg and |g1*(j 8.2)| is about 0.06 m/(N s); 0.85 needs about 0.42 kg (a five times smaller rigid inertia, or a different input scaling than eq. (5) states)"
  evidence: "hybrid_parameters summary gamma1 = 0.066 (0.043-0.122 over the damping sensitivity); model summary rigid_modified_mass"
- id: E6
  source: "Sec. V-E, DC-gain discussion"
  printed: "The controller cannot satisfy |g2(j0)| >= |g2(j0)| >= |g2*(j0)|"
  right: "The controller cannot satisfy |g2(j0)| >= |g2*(j0)|"
  evidence: "typesetting duplication; the constraint stated two sentences earlier is |g2(j0)| >= |g2*(j0)|"
