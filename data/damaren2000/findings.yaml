# The root causes of Damaren 2000's deviations, each stated once (format: docs/formats.md
# "Findings"; loader src/replicate/findings.py). Deviating prediction and experimental rows of
# published.yaml name one of these (finding:), and not-reproduced or depends claims of
# claims.yaml name those they rest on (because:). First cut (issue 27); the per-paper pass refines it.
paper: damaren2000
findings:
  - id: low_mu_collocated_rate_loop
    finding: "The printed gains and sample time cannot stabilize Table 2's row 1 at low mu: there the collocated sampled loop is a free J1 under zero-order hold with backward-difference rate feedback, stable only while (1 - mu) (Kd + a_hat Lambda) Ts / (2 J1) stays below Jury's threshold, which J1 = 0.508 g m^2 exceeds for mu below 0.66 (0.54 with a_hat = 0; with one sample of delay rows 2 and 7 too)."
    kind: paper inconsistency
    evidence: [table2_low_mu_closed_form_1, table2_low_mu_closed_form_2, table2_low_mu_closed_form_7]
    note: >-
      The closed form (model.low_mu_lower_bound) uses only the printed Kd, Lambda, Ts, J1 and
      M_t, the zero-order hold of the DSP and the "simple differencing" Sec. 5 states; it gives
      the sampled model's lower end within 0.01 in every row under every a_hat / delay choice
      (table2 mu_lower_closed_form_by_choice against mu_cr_lower_by_choice). So the literal
      reading of "stability was achieved for values of mu < mu_cr" cannot hold for row 1 with
      the printed numbers: a paper inconsistency, unless the apparatus filtered its rate
      estimate (not printed) or the experiment never ran row 1 at low mu (the plausible reading,
      which nothing printed can test). Before issue 28 this was a model limitation tested on
      row 1 alone.
  - id: omega2_table1
    finding: "Table 1's inertias and stiffnesses give a second natural frequency of 132.2 Hz through eq. (40), not the calculated 113 Hz the paper prints for the same configuration."
    kind: paper inconsistency
    evidence: [model_omega2]
    note: >-
      errata.yaml omega2_table1. The paper calls 113 Hz "calculated", so its own model and
      numbers must give it; they do not, even allowing for the rounding of every Table 1 entry
      (half a unit of each printed digit moves omega_2 over 127-138 Hz; computed from eq. (40)
      for this note, not yet a stored result). 113 Hz needs J2 = 0.011 g m^2
      (model J2_for_printed_omega2), which leaves omega_1 and mu* unchanged at the printed digits.
  - id: omega1_input_rounding
    finding: "The half-unit tolerance on omega_1 ignores the rounding of Table 1's two-digit stiffnesses, which alone moves the model's omega_1 over 8.29-8.46 Hz, a range that contains the printed 8.3 Hz."
    kind: method limitation
    evidence: [model_omega1]
    note: >-
      The model gives 8.37 Hz, outside 8.3 +- 0.05. With each Table 1 entry moved by half a
      unit of its last printed digit (k1 = 2.8 +- 0.05, k2 = 2.7 +- 0.05 N m/rad dominate) eq.
      (40) gives 8.29-8.46 Hz (computed for this note, not yet a stored result), so the
      paper's numbers can all hold; the paper may also have truncated 8.37 to 8.3. What would
      change it: a tolerance that carries the inputs' rounding, or the truncated rule.
  - id: zeta_per_configuration
    finding: "The paper prints no damping ratio, and the single modal damping ratio fitted to Table 2's rows 1-5 (1.1 %) does not carry to rows 6, 7 and 9, which each need their own (3.9 %, 0.47 %, 1.8 %)."
    kind: unstated choice
    evidence: [table2_mu_cr_6, table2_mu_cr_7, table2_mu_cr_9]
    note: >-
      table2 zeta_row_match. That a per-row damping reproduces each row shows the boundary is
      sensitive to the damping, not that damping is the physical cause: row 6 is the only row
      with disk 2 (the paper's worst case for mu* too), rows 7 and 9 have J3 = 1.9 g m^2 (row
      10, also J3 = 1.9, is reproduced), and row 9 is within the tolerance under a_hat = 0
      (status_changed_rows_by_choice). Outside the tolerance under every a_hat / delay
      choice for rows 6 and 7.
  - id: time_constant_undefined
    finding: "The paper does not say how its 'average time constant' of adaptation was measured, and none of the definitions tried gives its 0.63 s with the printed Gamma (they give 0.21-0.29 s)."
    kind: unstated choice
    evidence: [fig5_time_constant]
    note: >-
      First reach of 1 - 1/e 0.21 s, least-squares exponential 0.22 s, quasi-static
      Kd/(Gamma <rho_d''^2>) 0.29 s; 0.63 s needs Gamma ~ 5.7 g m^2 s^2, about half the
      printed value. The cause is not established: an untried definition, a misprinted
      Gamma, or an apparatus effect our model lacks (Fig. 5 is measured) would each explain
      it; the estimate does converge to M_t (fig5_a_hat_converges).
  - id: friction_unstated
    finding: "The friction b1 = b3 is not printed, and two of the paper's statements about it flip inside the range fixed first (0.2 to 5 times the chosen 2e-3 N m s/rad): the two-parameter estimate improves only from about 0.45 times the chosen value up, and friction carries most of a_hat's oscillation only from about the chosen value up."
    kind: unstated choice
    evidence: [fig5_two_param_improves_friction_0_2x, fig5_friction_oscillation_0_447x, fig5_friction_oscillation]
    note: >-
      fig5 friction_sensitivity over parameters.yaml choices.friction_range (criteria.yaml
      friction_range, fixed first). With the friction off (outside the range, inadmissible,
      fig5_two_param_improves_nofriction, an illustration) neither holds. Every other tracking
      claim holds, or fails, at every grid point (fig4, fig5 and fig6 *_over_range).
  - id: mode2_not_at_mu_star
    finding: "Sec. 3's statements on all vibration modes at mu* hold for mode 1 only: in the exact eq. (40) model with Table 1, mode 2's output coefficient vanishes at mu = 1.027, not at mu* = 0.973, so mode 2 stays observable at mu* and stable under small rate feedback for mu* < mu < 1.027."
    kind: paper inconsistency
    evidence: [model_mode2_unobservable]
    note: >-
      Eq. (21) is first-order perturbation theory (M_nc >> M_co) and gives one mu* for every
      mode; the exact residues of eqs. (9)-(10) give each mode its own limit (model
      mu_passive_limits: 0.9734, 1.0266). tests/damaren2000/test_errata.py test_eq21_text_sign
      holds mode 2 stable above mu* over the grid.
  - id: minimum_phase_beyond_mu_star
    finding: "In the eq. (40) model G(s) loses passivity at mu* but not minimum phase: its zeros stay on the imaginary axis (in the left half plane with damping) up to mu = 1, and the right-half-plane zero Sec. 3 expects above mu* appears only for mu > 1."
    kind: paper inconsistency
    evidence: [model_nonminimum_phase_above]
    note: >-
      For mu* < mu < 1 the zero pair of mode 1 moves above mode 1's frequency (interlacing of
      poles and zeros, hence passivity, is lost) without leaving the imaginary axis (model
      zeros_max_real_part; model.zeros_undamped, cross-checked against the transmission zeros
      of the state-space model in tests/damaren2000/test_model.py).
