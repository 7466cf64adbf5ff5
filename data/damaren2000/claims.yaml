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
  - id: all_modes_unobservable_at_mu_star
    claim: "When mu = mu*, the summation over the vibration modes vanishes (all vibration modes become unobservable) and the output p_mu* = C_r eta_r becomes proportional to the rigid body modal rate."
    source: "Sec. 3, after eq. (21)"
    evidence: [passivity_limit_nominal, model_mode2_unobservable]
    note: >-
      Mode 1's output coefficient vanishes at mu* to the printed digits; mode 2's vanishes only
      at mu = 1.027 (first-order perturbation theory gives one mu* for all modes; the exact
      residues of eq. 40 do not).
    because: [mode2_not_at_mu_star]
    verdict: not reproduced
  - id: small_rate_feedback_all_modes
    claim: "All modes are stabilized when mu < mu* (Y_mu < 0) and all of them are destabilized when mu > mu* (Y_mu < 0) assuming controllability and observability"
    source: "Sec. 3, after eq. (21)"
    evidence: [model_rate_feedback_stabilizes_below, model_rate_feedback_destabilizes_all_above]
    note: >-
      The first sign is a misprint (errata.yaml eq21_text_sign). Below mu* both modes are
      stabilized; above it mode 1 is destabilized but mode 2 stays stable up to its own limit
      1.027 (model mu_passive_limits; sampled above mu* in mode2_stable_above_mu_star_mu).
    because: [mode2_not_at_mu_star]
    verdict: not reproduced
  - id: minimum_phase_below_mu_star
    claim: "For mu < mu*, the I/O map is passive, hence minimum phase and causal inversion is possible. For mu > mu*, one expects nonminimum phase behavior and causal inversion would be impossible."
    source: "Sec. 3, end"
    evidence: [model_minimum_phase_below, model_nonminimum_phase_above]
    note: >-
      Minimum phase below mu* holds. Above mu* the model stays minimum phase up to mu = 1 and has
      a right-half-plane zero only beyond it: passivity is lost at mu*, minimum phase is not.
    because: [minimum_phase_beyond_mu_star]
    verdict: not reproduced
  - id: lemma1_multivariable
    claim: "Lemma 1. The transfer matrices G_hat = G Y_mu^T and G_bar = Y_mu^-1 G are positive real if mu < mu*."
    source: "Sec. 3, Lemma 1"
    untestable: >-
      a statement about multivariable maps (several rigid degrees of freedom, matrix Y_mu); the
      apparatus has one rigid degree of freedom, so G is SISO and the lemma reduces to
      passive_below_mu_star, which is tested; nothing in the paper gives a multivariable system
      to compute it on
    verdict: untestable
  - id: adaptive_tracking_converges
    claim: "Hence, s_mu in L2 and therefore rho~_mu, rho~_mu' in L2 so that rho~_mu(t) -> 0 as t -> infinity."
    source: "Sec. 4, after eq. (37)"
    untestable: >-
      an asymptotic statement for the continuous-time loop with the exact Y_mu^-1 in the
      adaptation law and no unmodeled effects; the experiment and our simulation of it (sampled
      at Ts, quantized encoders, friction, the approximations of eqs. 38-39) keep a residual
      error, and the paper states no criterion for how small it must become in a finite run,
      so no run decides it. What the paper reports of the experiment (tracking nearly as good as
      the fixed-parameter case, a_hat about M_t) is tested in adaptive_nearly_as_good and
      a_hat_oscillation_friction
    verdict: untestable
  - id: agreement_quite_good
    claim: "The agreement is quite good despite the fact that mu* was determined using first order perturbation theory which assumes that M_nc >> M_co."
    source: "Sec. 5, Table 2"
    evidence: [table2_agreement_printed, table2_agreement_model]
    note: >-
      Criterion fixed first (parameters.yaml choices.agreement_quite_good, criteria.yaml
      agreement_quite_good): |mu_cr - mu*| <= 0.1 in every row. The printed pairs meet it
      (largest gap 0.093, row 6: shown, a consistency row); the sampled-data model's boundary
      meets it against its mu* (largest gap 0.050, row 7), the row that decides.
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
    evidence: [table2_stable_below_mu_cr, table2_stable_below_mu_cr_delay1, table2_stable_below_mu_cr_pd,
               table2_stable_below_mu_cr_pd_delay1, table2_low_mu_closed_form_1, table2_low_mu_closed_form_2,
               table2_low_mu_closed_form_3, table2_low_mu_closed_form_4, table2_low_mu_closed_form_5,
               table2_low_mu_closed_form_6, table2_low_mu_closed_form_7, table2_low_mu_closed_form_8,
               table2_low_mu_closed_form_9, table2_low_mu_closed_form_10]
    choices:
      "every mu below mu_cr (literal)":
        rows: [table2_stable_below_mu_cr, table2_stable_below_mu_cr_delay1, table2_stable_below_mu_cr_pd,
               table2_stable_below_mu_cr_pd_delay1]
        reading: true
      "the mu that were tried (plausible)":
        rows: []
        reading: true
        untestable: >-
          the values of mu the experiment ran below each mu_cr are not printed (Table 2 gives only
          mu* and mu_cr), so nothing can be computed for them
      "a_hat = M_t, no delay (chosen)": [table2_stable_below_mu_cr]
      "a_hat = M_t, one sample of delay": [table2_stable_below_mu_cr_delay1]
      "a_hat = 0 (plain PD), no delay": [table2_stable_below_mu_cr_pd]
      "a_hat = 0 (plain PD), one sample of delay": [table2_stable_below_mu_cr_pd_delay1]
    primary: "every mu below mu_cr (literal)"
    primary_why: >-
      the sentence is unqualified ("in each case ... for values of mu < mu_cr") and Fig. 7, which
      the paper says summarizes Table 2 with eq. (21), draws everything below mu_cr as the stable
      region; the theory it validates (passivity for every mu < mu*) predicts stability at every
      mu below, not only at the ones tried
    note: >-
      Literal reading, over all ten rows under every a_hat / delay choice: row 1 (the smallest
      collocated inertia) is unstable at low mu under every choice, and with one sample of delay
      rows 2 and 7 are too. The cause has a closed form that the consistency rows check against
      the sampled model in every row: at low mu the collocated loop is a free J1 under
      zero-order hold with backward-difference rate feedback, stable only while (1 - mu) kv Ts /
      (2 J1) stays below a threshold of Jury's test, kv = Kd + a_hat Lambda; the printed Kd,
      Lambda, Ts and J1 of row 1 exceed it. The plausible reading ("the mu that were tried")
      cannot be tested.
    because: [low_mu_collocated_rate_loop]
    verdict: not reproduced
  - id: adaptive_nearly_as_good
    claim: "The tracking performance for a_hat(0) = 0 is also given in Fig. 4 and is nearly as good as the fixed parameter case."
    source: "Sec. 5, Fig. 4"
    evidence: [fig4_adaptive_close]
    note: >-
      Tested against the fixed-parameter feedforward, as the paper compares it; it holds at
      every grid point of the friction range fixed first and with the friction off (fig4:
      adaptive_close_to_ff_over_range, adaptive_close_to_ff_by_friction), so it does not
      depend on the friction.
    verdict: reproduced
  - id: mu_cr_equals_mu_star_nominal
    claim: "The stability boundary was found to occur experimentally at mu_cr = 0.973 which is identical to the calculated value of mu*."
    source: "Sec. 5"
    evidence: [mu_star_nominal, table2_mu_cr_1_uncalibrated]
    note: >-
      The calculated mu* (mu_star_nominal, the surviving row of the mu_star_nominal /
      table2_mu_star_1 pair) is reproduced, and so is the measured mu_cr against the model's
      boundary for Table 1 with nothing fitted (table2_mu_cr_1_uncalibrated: zeta = 0, one
      sample of delay; zeta is calibrated on rows 1-5, row 1 included, so table2_mu_cr_1 is a
      fit target and cannot test this). Undamped, that boundary is the exact passivity limit of
      mode 1 (0.9734), which is why it equals mu* to three decimals.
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
    evidence: [fig5_two_param_improves_friction_0_2x, fig5_two_param_improves_friction_0_447x, fig5_two_param_improves,
               fig5_two_param_improves_friction_2_24x, fig5_two_param_improves_friction5x,
               fig5_two_param_improves_nofriction]
    choices:
      "friction 0.2x (b1 = b3 = 4.0e-4 N m s/rad)": [fig5_two_param_improves_friction_0_2x]
      "friction 0.447x (8.9e-4)": [fig5_two_param_improves_friction_0_447x]
      "friction as chosen (2e-3)": [fig5_two_param_improves]
      "friction 2.24x (4.5e-3)": [fig5_two_param_improves_friction_2_24x]
      "friction 5x (1e-2)": [fig5_two_param_improves_friction5x]
      "friction off":
        rows: [fig5_two_param_improves_nofriction]
        admissible: false
        why: "outside the friction range fixed first (parameters.yaml choices.friction_range): the paper's premise has friction in the plant for D_t to absorb"
    note: >-
      Over the friction range fixed first (b1 = b3 from 0.2 to 5 times the chosen value) the
      estimate improves at every grid point but the lowest (fig5 two_param_improves_estimate_over_range,
      friction_verdicts: flips), so the verdict depends on the unprinted friction; with the
      friction off (inadmissible, shown) it does not improve either. Gamma_D, the second
      adaptation gain, is not printed: at 0.1 and 10 times the chosen value the estimate still
      improves (fig5 gamma_D_sensitivity).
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
    evidence: [fig5_a_hat_converges, fig5_friction_oscillation_0_2x, fig5_friction_oscillation_0_447x,
               fig5_friction_oscillation, fig5_friction_oscillation_2_24x, fig5_friction_oscillation_5x]
    choices:
      "friction 0.2x (b1 = b3 = 4.0e-4 N m s/rad)": [fig5_friction_oscillation_0_2x]
      "friction 0.447x (8.9e-4)": [fig5_friction_oscillation_0_447x]
      "friction as chosen (2e-3)": [fig5_friction_oscillation]
      "friction 2.24x (4.5e-3)": [fig5_friction_oscillation_2_24x]
      "friction 5x (1e-2)": [fig5_friction_oscillation_5x]
    note: >-
      a_hat oscillates about M_t at every friction of the range (the common row,
      fig5_a_hat_converges). That friction carries the oscillation (removing it leaves less
      than half) holds from the chosen value up and fails at 0.2x and 0.447x, inside the
      range fixed first: at the chosen value 40 % of the oscillation remains without it (fig5:
      friction_sensitivity.chosen.oscillation_share_without_friction).
    because: [friction_unstated]
    verdict: depends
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
  - id: all_predictions_validated
    claim: "An adaptive form of the tracking controller performed excellently for an experimental system with one rigid degree of freedom and all theoretical predictions were validated."
    source: "Concluding Remarks"
    summarizes: [mu_cr_equals_mu_star_nominal, mu_star_conservative, agreement_quite_good, stable_below_mu_cr,
                 rigid_eigenvalues, natural_frequencies, feedforward_improves, adaptive_nearly_as_good,
                 fig6_tracking]
    note: >-
      Derived from the claims it summarizes, the theoretical predictions Sec. 5 holds against
      the experiment: reproduced only if every one is. stable_below_mu_cr (literal reading) and
      natural_frequencies are not.
    because: [low_mu_collocated_rate_loop, omega1_input_rounding, omega2_table1]
    verdict: not reproduced
