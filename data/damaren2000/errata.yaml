# What Damaren 2000 prints that does not follow from its own equations or tables. Each
# erratum names the test that shows the printed form failing (test:) and the published
# rows it bears on (entries:).
- id: eq41_adaptation_sign
  source: "eq. (41)"
  printed: "a_hat' = Gamma W(v_r') s_mu"
  right: "a_hat' = -Gamma W(v_r') s_mu"
  evidence: >-
    Eqs. (37) and (39) derive the adaptation law with a minus sign (the passive map from
    W^T Y^-1 s_mu to a~ needs it). With the printed plus sign the simulated loop of Fig. 4
    diverges (fig5 summary: printed_sign_tip_error_peak is null, i.e. non-finite).
  entries: [fig5_a_hat_converges]
  test: tests/damaren2000/test_errata.py::test_eq41_printed_adaptation_sign_diverges
- id: omega2_table1
  source: "Sec. 5 (calculated natural frequencies omega_1 = 8.3 Hz and omega_2 = 113 Hz, validated experimentally to within 1 %) vs Table 1"
  printed: "omega_2 = 113 Hz with Table 1's J2 = 0.008 g m^2"
  right: "one of the two: omega_2 = 132.2 Hz if Table 1 is right, or J2 = 0.011 g m^2 if 113 Hz is"
  evidence: >-
    An inconsistency with both readings. The eigenproblem (4) with M, K of eq. (40) and
    Table 1 gives 8.37 Hz and 132.2 Hz; the second mode is disk 2 between the wires,
    omega_2^2 ~ (k1 + k2)/J2, and 113 Hz needs J2 = 0.011 g m^2 (model summary:
    J2_for_printed_omega2), which leaves omega_1 and mu* unchanged at the printed digits.
    Since 113 Hz was validated experimentally to within 1 %, Table 1's J2 (or an inertia
    it leaves out, such as the wire clamps) may be what is wrong rather than the frequency.
    The model keeps Table 1 as printed.
  entries: [model_omega2]
  test: tests/damaren2000/test_errata.py::test_omega2_inconsistent_with_table1
- id: eq21_text_sign
  source: "Sec. 3, after eq. (21)"
  printed: "All modes are stabilized when mu < mu* (Y_mu < 0) and all of them are destabilized when mu > mu* (Y_mu < 0)"
  right: "stabilized when mu < mu* (Y_mu > 0)"
  evidence: "Y_mu = 1 - mu/mu* (eq. 21) is positive for mu < mu*; the closed-loop real part -eps Y_mu c^T c is negative then."
  test: tests/damaren2000/test_errata.py::test_eq21_text_sign
- id: eq35_a_tilde
  source: "Sec. 4, after eq. (35)"
  printed: "defining a~ = a~ - a"
  right: "a~ = a_hat - a"
  evidence: "a~ is the estimation error of a_hat; the printed definition is circular (it holds only for a = 0)."
  test: tests/damaren2000/test_errata.py::test_eq35_a_tilde_definition
- id: eq39_gamma_hat
  source: "eq. (39)"
  printed: "Gamma_hat = (1 - mu) Gamma"
  right: "Gamma_hat = Gamma / (1 - mu)"
  evidence: >-
    Eq. (37) adapts with Gamma W^T Y_mu^-1 s_mu; "Implementation Issues" approximates Y_mu
    by (1 - mu) 1 and absorbs it into Gamma, which gives Gamma Y_mu^-1 = Gamma / (1 - mu),
    not (1 - mu) Gamma: the printed gain is too small by (1 - mu)^2 (1/625 at mu = 0.96).
    Sec. 5 sets the gain of eq. (41) directly, so the experiments do not depend on it.
  test: tests/damaren2000/test_errata.py::test_eq39_gamma_hat
- id: ymu_implementation_sign
  source: "Sec. 4, Implementation Issues (Y_mu = 1 - mu (1 - M_nc^-1 M_co))"
  printed: "Y_mu = 1 - mu (1 - M_nc^-1 M_co)"
  right: "Y_mu = 1 - mu (1 + M_nc^-1 M_co) = (1 - mu) 1 - mu M_nc^-1 M_co, eq. (18)"
  evidence: >-
    The sign of M_nc^-1 M_co is wrong against eq. (18). The printed form does not vanish at
    mu* (SISO: it is 2 M_co / M_t there) and stays positive up to mu = 1 and beyond, which
    would make every mu passive, while the exact modal residue of mode 1 (eq. 10) changes
    sign at the passivity limit, where eq. (18) vanishes to first order.
  test: tests/damaren2000/test_errata.py::test_ymu_implementation_sign
- id: sec5_s_mu_rate
  source: "Sec. 5 (PD law f = -K_d s_mu, s_mu = rho_mu' + Lambda rho~_mu)"
  printed: "s_mu = rho_mu' + Lambda rho~_mu"
  right: "s_mu = rho~_mu' + Lambda rho~_mu (the error rate, as in eq. 39)"
  evidence: >-
    With rho_d = 0 (the stability tests) the two agree; for tracking they do not. The PD law
    of Fig. 4 built on rho_mu' as printed lags the trajectory with a peak tip error of about
    30 deg after the first period (fig4: tip_error_peak_pd_printed_s_deg), against the
    "order of +/- 4 deg" of Fig. 4 that the error-rate form reproduces (fig4_pd_peak).
  entries: [fig4_pd_peak]
  test: tests/damaren2000/test_errata.py::test_sec5_s_mu_printed_rate_fails_fig4
- id: kd_units
  source: "Sec. 5, K_d = 0.605 N m s/rad/s (and parameters.yaml controller Kd, whose source quoted it as N m s/rad)"
  printed: "K_d = 0.605 N m s/rad/s"
  right: "K_d = 0.605 N m s/rad"
  evidence: >-
    K_d maps s_mu [rad/s] to a torque [N m], so its unit is N m s/rad (= N m/(rad/s)); the
    printed N m s/rad/s reduces to N m/rad, a stiffness. The rigid-mode eigenvalues
    -15.7 +/- j10.4 rad/s of Sec. 5 follow with K_d in N m s/rad (model_rigid_eig_re, _im).
    parameters.yaml now quotes the printed units and states the corrected ones.
  entries: [used_Kd, model_rigid_eig_re, model_rigid_eig_im]
  test: tests/damaren2000/test_errata.py::test_kd_units
