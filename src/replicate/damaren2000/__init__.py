"""C. J. Damaren, "Passivity and Noncollocation in the Control of Flexible Multibody
Systems", ASME Journal of Dynamic Systems, Measurement, and Control 122 (2000) 11-17.

Three-disk torsional apparatus (one rigid degree of freedom, two vibration modes): the
mass matrix of eq. (40), mu* of eq. (21), the Table 2 stability boundary mu_cr, and the
PD / feedforward / adaptive tracking of Figs. 4-6 with the stability diagram of Fig. 7.
"""
from replicate.registry import COUNTERFACTUAL_OPTIONS, COUNTERFACTUAL_SUMMARY, Entry, Figure, Paper

_TRACKING = ("parameters.yaml",)
_NEEDS = ("table2",)  # the tracking runs use the modal damping calibrated on Table 2
#: trajectory periods of 2T to simulate (the tracking results' one option)
_PERIODS = {"periods": {"type": "integer", "minimum": 2, "maximum": 100,
                        "description": "trajectory periods of 2T to simulate (>= 2: the steady state is read "
                                       "after the first)"}}

PAPER = Paper(
    name="damaren2000",
    citation=(
        'C. J. Damaren, "Passivity and Noncollocation in the Control of Flexible Multibody Systems", '
        'ASME Journal of Dynamic Systems, Measurement, and Control 122 (2000) 11-17.'
    ),
    robustness=("damaren2000",),
    results=(
        Entry("damaren2000", "model", logs=("rigid_step",),
              figures=(Figure("modes", ("model",), "Mode shapes (eq. 40, Table 1) and the PD step at mu = mu*, undamped model"),),
              summary="""Gamma J1 J2 J2_for_printed_omega2 J3 Kd Lambda M_t Ts k1 k2 mass_matrix
                         mass_matrix_min_eig modal_residues_at_mu_star mode_shapes mu_passive_limits mu_star
                         natural_frequencies natural_frequencies_hz rigid_eigenvalues
                         rigid_eigenvalues_full_model minimum_phase_below_mu_star mode2_stable_above_mu_star_mu
                         nonminimum_phase_above_mu_star output_over_input_coefficient_at_mu_star sec3_mu_grid
                         small_rate_feedback_destabilizes_every_mode_above_mu_star small_rate_feedback_real_parts
                         small_rate_feedback_stabilizes_every_mode_below_mu_star
                         small_rate_feedback_stable_modes_above_mu_star zeros_max_real_part""",
              counterfactual="replicate.damaren2000.counterfactual:model_result"),
        Entry("damaren2000", "table2", data=("parameters.yaml", "published.yaml"),
              figures=(Figure("fig7", ("table2",), "Fig. 7: stability diagram, mu_cr against mu*"),
                       Figure("table2_sensitivity", ("table2",),
                              "Table 2: sensitivity of mu_cr to the unstated modal damping")),
              summary="""J_g_m2 calibration_rows choice_chosen mu_cr mu_cr_by_choice mu_cr_calibration_residuals
                         mu_cr_continuous mu_cr_continuous_undamped mu_cr_current_loop mu_cr_delay1 mu_cr_lower
                         mu_cr_lower_by_choice mu_cr_lower_converged_delay1 mu_cr_lower_current_loop
                         mu_cr_lower_zero_delay0 mu_cr_lower_zero_delay1 mu_cr_measured mu_cr_pd
                         mu_cr_residual_sd mu_cr_tolerance mu_cr_undamped_delay1 mu_cr_zeta_sensitivity
                         mu_passive_limit mu_star mu_star_le_mu_cr mu_star_le_mu_cr_by_choice
                         mu_star_le_mu_cr_measured passivity_gap_worst_row prediction_abs_error prediction_rows
                         stable_intervals stable_intervals_by_choice status_by_choice
                         status_changed_rows_by_choice undamped_radius_excess undamped_radius_excess_delay1
                         undamped_unstable_every_mu_rows undamped_unstable_hz unstable_intervals zeta_by_choice
                         zeta_calibrated zeta_calibration_rms zeta_calibration_rms_by_choice
                         zeta_removing_undamped_instability zeta_row_match agreement_gap_model agreement_gap_printed
                         agreement_quite_good_model agreement_quite_good_printed agreement_threshold
                         low_mu_closed_form_agrees low_mu_rate_gain_by_choice mu_cr_loo_errors mu_cr_loo_rms
                         mu_cr_tolerance_in_sample mu_lower_closed_form_by_choice stable_below_mu_cr_by_choice
                         stable_below_mu_cr_every_row_converged_delay0 stable_below_mu_cr_every_row_converged_delay1
                         stable_below_mu_cr_every_row_zero_delay0 stable_below_mu_cr_every_row_zero_delay1
                         unstable_below_mu_cr_rows_by_choice""",
              counterfactual="replicate.damaren2000.counterfactual:table2"),
        Entry("damaren2000", "near_optimal", needs=("table2",),
              summary="""calibration coordinates edges member_objective member_sample member_weights members
                         n_members objective_optimum points_evaluated sampler spread"""),
        Entry("damaren2000", "fig4", logs=("pd", "ff", "adaptive"), systems=True,
              data=_TRACKING, needs=_NEEDS, options=_PERIODS,
              figures=(Figure("fig4", ("fig4",), "Fig. 4: tracking errors, mu* = 0.973, mu = 0.96"),),
              summary="""adaptive_close_to_ff adaptive_close_to_ff_by_friction adaptive_over_ff b1 b3
                         ff_improves_on_pd friction_sensitivity mu mu_star periods tip_error_peak_adaptive
                         tip_error_peak_ff tip_error_peak_pd tip_error_peak_pd_deg
                         tip_error_peak_pd_printed_s_deg tip_error_rms_adaptive tip_error_rms_ff
                         tip_error_rms_pd zeta adaptive_close_to_ff_over_range ff_improves_on_pd_over_range
                         friction_grid tip_error_peak_pd_deg_over_range"""),
        Entry("damaren2000", "fig5", logs=("adaptive", "adaptive2", "printed_sign"),
              data=_TRACKING, needs=_NEEDS, options=_PERIODS,
              figures=(Figure("fig5", ("fig5",), "Fig. 5: parameter estimates, mu* = 0.973, mu = 0.96"),),
              summary="""D_t_hat_final_2param D_t_true M_t a_hat_final_over_Mt a_hat_final_over_Mt_2param
                         a_hat_final_over_Mt_nofriction a_hat_oscillation_from_friction
                         a_hat_oscillation_from_friction_5x a_hat_oscillation_over_Mt adaptation_time_constant
                         adaptation_time_constant_fit adaptation_time_constant_quasistatic friction_sensitivity
                         printed_sign_a_hat_final_over_Mt printed_sign_tip_error_peak
                         tip_error_2param_over_1param tip_error_2param_over_1param_friction5x
                         tip_error_2param_over_1param_nofriction tip_error_peak_1param tip_error_peak_2param
                         two_param_improves_estimate two_param_improves_estimate_friction5x
                         two_param_improves_estimate_nofriction Gamma_D a_hat_band_over_Mt
                         a_hat_oscillates_about_M_t a_hat_oscillates_about_M_t_over_range
                         a_hat_oscillation_from_friction_over_range adaptation_time_constant_by_reading
                         adaptation_time_constant_over_range friction_grid friction_grid_labels friction_verdicts
                         gamma_D_sensitivity tip_error_2param_over_1param_over_range
                         two_param_improves_estimate_over_range""",
              counterfactual="replicate.damaren2000.counterfactual:fig5"),
        Entry("damaren2000", "fig6", logs=("adaptive",),
              data=_TRACKING, needs=_NEEDS, options=_PERIODS,
              figures=(Figure("fig6", ("fig6",), "Fig. 6: tracking errors and estimate, mu* = 0.567, mu = 0.55"),),
              summary="""a_hat_final_over_Mt mu mu_star rho_mu_error_peak rho_mu_error_smaller
                         tip_error_peak_steady tip_error_peak_steady_deg zeta b1 b3 friction_grid
                         rho_mu_error_smaller_over_range tip_error_peak_steady_deg_over_range"""),
        Entry("damaren2000", "counterfactual", data=("parameters.yaml", "published.yaml", "findings.yaml"),
              needs=("model", "table2", "fig5"), options=COUNTERFACTUAL_OPTIONS, summary=COUNTERFACTUAL_SUMMARY,
              figures=(Figure("counterfactual", ("counterfactual",),
                              "The nearest consistent paper: the change each finding's rows need, per printed input"),)),
    ),
)
