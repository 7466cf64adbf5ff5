# The principal claims of Damaren 2000, in its own words, with the published.yaml rows that
# test each (format: src/replicate/claims.py). The verdict is computed from the rows'
# statuses; the one recorded here is what tests/damaren2000/test_published.py compares it with.
paper: damaren2000
claims:
  - id: passive_below_mu_star
    claim: "Therefore G(s) is passive if and only if mu < mu*"
    source: "Sec. 3, eq. (21)"
    evidence: [passivity_limit_nominal, mu_star_nominal]
    note: >-
      The exact passivity limit of the three-disk model (modal residues of eqs. 9-10 with the
      full mass matrix) equals the first-order mu* of eq. (21) to the printed digits for the
      Table 1 apparatus.
    verdict: reproduced
  - id: mu_star_conservative
    claim: "The most important feature of the diagram aside from the closeness of mu_cr and mu* is the conservative nature of the prediction from Eq. (21), i.e., mu* <= mu_cr in all cases."
    source: "Sec. 5, Fig. 7, Table 2"
    evidence: [table2_mu_star_1, table2_mu_star_2, table2_mu_star_3, table2_mu_star_4, table2_mu_star_5,
               table2_mu_star_6, table2_mu_star_7, table2_mu_star_8, table2_mu_star_9, table2_mu_star_10,
               table2_conservative_measured, table2_conservative]
    note: >-
      Every computed mu* equals the printed one and lies at or below the measured mu_cr (row 1
      is equality at three decimals). The sampled-data model's own boundary is above mu* in
      every row, under every a_hat / delay choice (table2: mu_star_le_mu_cr_by_choice).
    verdict: reproduced
  - id: stable_below_mu_cr
    claim: "In each case, stability was achieved for values of mu < mu_cr."
    source: "Sec. 5, Table 2"
    evidence: [table2_mu_cr_lower_1, table2_mu_cr_lower_1_delay1, table2_mu_cr_lower_1_pd, table2_mu_cr_lower_1_pd_delay1]
    choices:
      "a_hat = M_t, no delay (chosen)": [table2_mu_cr_lower_1]
      "a_hat = M_t, one sample of delay": [table2_mu_cr_lower_1_delay1]
      "a_hat = 0 (plain PD), no delay": [table2_mu_cr_lower_1_pd]
      "a_hat = 0 (plain PD), one sample of delay": [table2_mu_cr_lower_1_pd_delay1]
    note: >-
      Rows 2-10 are stable down to mu = 0 in the chosen configuration, but row 1 (the
      smallest collocated inertia) is unstable at low mu under every documented choice, with
      a 500 Hz torque loop, and at any damping ratio tried: its collocated rate loop is
      unstable under sampling with the printed gains. Table 2 prints only mu_cr, so the paper
      may not have run row 1 at low mu.
    because: [row1_low_mu_unstable]
    verdict: not reproduced
  - id: adaptive_nearly_as_good
    claim: "The tracking performance for a_hat(0) = 0 is also given in Fig. 4 and is nearly as good as the fixed parameter case."
    source: "Sec. 5, Fig. 4"
    evidence: [fig4_adaptive_close]
    note: >-
      Tested against the fixed-parameter feedforward, as the paper compares it; it holds with
      the friction off, as chosen and at five times the chosen value (fig4:
      adaptive_close_to_ff_by_friction).
    verdict: reproduced
  - id: mu_cr_equals_mu_star_nominal
    claim: "The stability boundary was found to occur experimentally at mu_cr = 0.973 which is identical to the calculated value of mu*."
    source: "Sec. 5"
    evidence: [mu_star_nominal, table2_mu_star_1]
    note: >-
      The calculated mu* is reproduced. The model's mu_cr of this row is calibrated (the
      damping is fitted to rows 1-5), so it is not evidence here.
    verdict: reproduced
  - id: disk2_worst_case
    claim: "The worst case occurs for mu* = 0.470 which corresponds to including disk 2. This is not surprising since delta M_re = [J2 0] which was neglected in the analysis."
    source: "Sec. 5, Table 2"
    evidence: [table2_mu_star_6, table2_disk2_worst_case]
    note: >-
      The exact passivity limit departs most from mu* in the row with disk 2, as the
      neglected delta M_re predicts. The sampled-data model with one damping ratio does not
      reach that row's measured mu_cr either (table2_mu_cr_6, a deviation).
    verdict: reproduced
  - id: feedforward_improves
    claim: "The use of the simple PD law for tracking is shown in Fig. 4 (mu = 0.96) and the tracking error is on the order of +/- 4 deg. If this is augmented with the feedforward given in Eq. (30) ... the tracking performance is greatly improved as shown in Fig. 4."
    source: "Sec. 5, Fig. 4"
    evidence: [fig4_pd_peak, fig4_ff_better]
    note: "With s_mu built on the error rate; built on rho_mu' as Sec. 5 prints it, the PD error is far larger (errata.yaml sec5_s_mu_rate)."
    verdict: reproduced
  - id: two_param_improves_estimate
    claim: "If this is modeled in the regressor by taking W = [v_r', v_r], a_hat = col{M_t, D_t} where D_t is interpreted as an effective viscous damping constant, the estimate M_t improves to that given in Fig. 5."
    source: "Sec. 5, after eq. (41), Fig. 5"
    evidence: [fig5_two_param_improves, fig5_two_param_improves_nofriction, fig5_two_param_improves_friction5x]
    choices:
      "friction b1 = b3 = 2e-3 N m s/rad (chosen)": [fig5_two_param_improves]
      "friction off": [fig5_two_param_improves_nofriction]
      "friction 5x": [fig5_two_param_improves_friction5x]
    note: >-
      The friction is not printed. With friction in the plant the damping parameter absorbs
      it and the estimate improves; without friction there is nothing to absorb and it does
      not, so the claim rests on the friction the paper names.
    because: [friction_unstated]
    verdict: depends
  - id: two_param_tracking_little_change
    claim: "The tracking error in Fig. 4 showed little change"
    source: "Sec. 5, after eq. (41)"
    evidence: [fig5_two_param_tracking]
    verdict: reproduced
  - id: a_hat_oscillation_friction
    claim: "Notice that it oscillates about the true value on account of unmodeled effects such as drive and support joint friction."
    source: "Sec. 5, Fig. 5"
    evidence: [fig5_a_hat_converges, fig5_friction_oscillation, fig5_friction_oscillation_5x]
    choices:
      "friction b1 = b3 = 2e-3 N m s/rad (chosen)": [fig5_friction_oscillation]
      "friction 5x": [fig5_friction_oscillation_5x]
    note: >-
      Removing the friction removes most of the oscillation at either friction level, but
      the friction is not printed: at the chosen value 40 % of the oscillation remains
      without it (fig5: friction_sensitivity.chosen.oscillation_share_without_friction), so
      a much smaller friction would not carry the attribution.
    verdict: reproduced
  - id: adaptation_time_constant
    claim: "was implemented with Gamma = 12.4 g m^2 s^2, which yields an average time constant for the adaptation of 0.63 s."
    source: "Sec. 5, after eq. (41)"
    evidence: [fig5_time_constant]
    note: "Every definition of an average time constant gives 0.2-0.3 s with the printed Gamma; 0.63 s needs about half of it."
    because: [time_constant_undefined]
    verdict: not reproduced
  - id: fig6_tracking
    claim: "Notice that theta3 tracks rho_d to within 12 deg in the steady state ... The error rho~_mu is also shown in Fig. 6 and is considerably smaller."
    source: "Sec. 5, Fig. 6"
    evidence: [fig6_tip_within_12deg, fig6_rho_mu_smaller]
    verdict: reproduced
  - id: rigid_eigenvalues
    claim: "This places the eigenvalues of the rigid mode at -15.7 +/- j10.4 rad/s when mu = mu*."
    source: "Sec. 5"
    evidence: [model_rigid_eig_re, model_rigid_eig_im]
    verdict: reproduced
  - id: natural_frequencies
    claim: "The calculated natural frequencies for this configuration were omega_1 = 8.3 Hz and omega_2 = 113 Hz, both of which were validated experimentally to within 1%."
    source: "Sec. 5, Table 1"
    evidence: [model_omega1, model_omega2]
    note: "Table 1 gives 132.2 Hz for the second mode; 113 Hz needs J2 = 0.011 g m^2 (errata.yaml omega2_table1)."
    because: [omega1_input_rounding, omega2_table1]
    verdict: not reproduced
