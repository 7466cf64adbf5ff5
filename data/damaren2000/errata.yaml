# What Damaren 2000 prints that does not follow from its own equations or tables.
- id: eq41_adaptation_sign
  source: "eq. (41)"
  printed: "a_hat' = Gamma W(v_r') s_mu"
  right: "a_hat' = -Gamma W(v_r') s_mu"
  evidence: >-
    Eqs. (37) and (39) derive the adaptation law with a minus sign (the passive map from
    W^T Y^-1 s_mu to a~ needs it). With the printed plus sign the simulated loop of Fig. 4
    diverges (fig5 summary: printed_sign_tip_error_peak is null, i.e. non-finite);
    tests/damaren2000/test_tracking.py::test_printed_adaptation_sign_diverges.
- id: omega2_table1
  source: "Sec. 5 (calculated natural frequencies omega_1 = 8.3 Hz and omega_2 = 113 Hz) vs Table 1"
  printed: "omega_2 = 113 Hz"
  right: "132.2 Hz from eq. (40) with Table 1"
  evidence: >-
    The eigenproblem (4) with M, K of eq. (40) and Table 1 gives 8.37 Hz and 132.2 Hz. The
    second mode is disk 2 between the wires, omega_2^2 ~ (k1 + k2)/J2; 113 Hz needs J2 = 0.011
    g m^2 rather than 0.008 (model summary: J2_for_printed_omega2). The paper's "calculated"
    value cannot come from the printed Table 1.
- id: eq21_text_sign
  source: "Sec. 3, after eq. (21)"
  printed: "All modes are stabilized when mu < mu* (Y_mu < 0) and all of them are destabilized when mu > mu* (Y_mu < 0)"
  right: "stabilized when mu < mu* (Y_mu > 0)"
  evidence: "Y_mu = 1 - mu/mu* (eq. 21) is positive for mu < mu*; the closed-loop real part -eps Y_mu c^T c is negative then."
- id: eq35_a_tilde
  source: "Sec. 4, after eq. (35)"
  printed: "defining a~ = a~ - a"
  right: "a~ = a_hat - a"
  evidence: "a~ is the estimation error of a_hat; the printed definition is circular."
