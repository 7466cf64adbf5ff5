"""J. R. Forbes and C. J. Damaren, "Single-Link Flexible Manipulator Control Accommodating
Passivity Violations: Theory and Experiments", IEEE Transactions on Control Systems
Technology 20(3) (2012) 652-662, doi:10.1109/TCST.2011.2122307.

The Quanser single-link flexible manipulator with the mu-tip rate output (mu = 0.6), a
proportional loop and a derivative filter: the hybrid parameters omega_c, gamma1 of
Sec. V-B, the H2 controller and the hybrid passivity/finite-gain controller of Sec. IV-V
(one SDP by the generalized KYP lemma via cvxpy; the gridded SOCP and the paper's SLSQP in
benchmarks/bench_forbes2012.py), the margins of
Figs. 5-6 and the tracking runs of Figs. 7-8 / Table I.
"""
from replicate.registry import COUNTERFACTUAL_OPTIONS, COUNTERFACTUAL_SUMMARY, Entry, Figure, Paper

PAPER = Paper(
    name="forbes2012",
    citation=(
        'J. R. Forbes and C. J. Damaren, "Single-Link Flexible Manipulator Control Accommodating '
        'Passivity Violations: Theory and Experiments", IEEE Transactions on Control Systems '
        'Technology 20(3) (2012) 652-662, doi:10.1109/TCST.2011.2122307.'
    ),
    robustness=("forbes2012",),
    results=(
        Entry("forbes2012", "model", systems=True,
              figures=(Figure("fig3", ("model", "hybrid_parameters"),
                              "Frequency response of the ideal g1* and the filtered g1 (paper Fig. 3)"),),
              summary="""Kp M_thetatheta all_residues_nonnegative g1star_is_pr g1star_is_pr_printed
                         g1star_loop_frequencies g1star_min_re g1star_min_re_freq g1star_min_re_printed
                         g1star_stable hub_inertia link_height link_length link_solutions link_thickness mass_ratio_M_nc_printed
                         mass_ratio_M_t_printed modal_residues
                         modal_residues_printed mu mu_passive_limit mu_passive_limit_binding
                         mu_passive_limit_binding_mode mu_passive_limit_binding_mode_printed
                         mu_passive_limit_binding_printed mu_passive_limit_printed
                         mu_star_mass_ratio mu_star_mass_ratio_printed mu_star_mass_ratio_printed_link_noncollocated
                         natural_frequencies natural_frequencies_printed omega_f payload_mass rigid_modified_mass zeta_f""",
              counterfactual="replicate.forbes2012.counterfactual:model_result"),
        Entry("forbes2012", "hybrid_parameters",
              summary="""delta1_at_design_omega_c gamma1 gamma1_at_design_omega_c gamma1_check_grid
                         gamma1_design gamma1_freq gamma1_printed_input_scaling gamma1_range
                         hub_damping_printed_input_scaling omega_c omega_c_check_grid omega_c_design
                         omega_c_range sensitivity"""),
        Entry("forbes2012", "h2", systems=True,
              summary="""D12tD12 D21D21t Kc Ke closed_loop_h2_norm controller_poles controller_stable dc_gain
                         riccati_X_rel_diff riccati_Y_rel_diff"""),
        Entry("forbes2012", "margins", systems=True,
              figures=(Figure("fig4", ("margins",), "H2 and hybrid controllers (paper Fig. 4)"),
                       Figure("fig5_6", ("margins",),
                              "Open loops g1* g2*, g1* g2 (Fig. 5) and g1 g2 (Fig. 6): Bode and Nyquist")),
              summary="""all_crossings filter_order h2_controller_min_phase_deg
                         h2_controller_min_phase_deg_by_scaling h2_controller_min_phase_deg_min_over_weights
                         h2_controller_peak_mode1_freq h2_controller_peak_mode1_freq_by_scaling
                         h2_controller_peak_mode1_freq_range_over_weights h2_controller_peak_mode2_freq
                         h2_controller_peak_mode2_freq_by_scaling h2_g1_gm_db h2_g1_gm_direction h2_g1_gm_freq
                         h2_g1_pm_deg h2_g1_pm_freq h2_g1_stable h2_g1_stable_by_scaling h2_g1star_gm_db
                         h2_g1star_gm_db_by_scaling h2_g1star_gm_direction h2_g1star_gm_freq
                         h2_g1star_gm_freq_by_scaling h2_g1star_pm_deg h2_g1star_pm_deg_by_scaling
                         h2_g1star_pm_freq h2_g1star_pm_freq_by_scaling h2_g1star_stable hybrid_C hybrid_J
                         hybrid_J_frequency_integral hybrid_J_printed_lyapunov hybrid_J_relative
                         hybrid_J_relative_by_scaling hybrid_J_zero_controller hybrid_closed_loop_h2_norm
                         hybrid_closed_loop_h2_norm_h2 hybrid_closed_loop_h2_norm_omega_o_30
                         hybrid_controller_min_phase_deg hybrid_controller_min_phase_deg_by_scaling
                         hybrid_controller_peak_mode1_freq hybrid_controller_peak_mode1_freq_by_scaling
                         hybrid_controller_peak_mode2_freq hybrid_controller_peak_mode2_freq_by_scaling
                         hybrid_dc_constraint_feasible_omega_c_100 hybrid_dc_constraint_feasible_omega_c_1000
                         hybrid_dc_constraint_infeasible hybrid_dc_constraint_status_omega_c_100
                         hybrid_dc_constraint_status_omega_c_1000 hybrid_dc_gain hybrid_dc_gain_h2 hybrid_delta2
                         hybrid_delta2_certified hybrid_delta2_gkyp hybrid_design_method hybrid_g1_gm_db
                         hybrid_g1_gm_db_by_scaling hybrid_g1_gm_direction hybrid_g1_gm_freq
                         hybrid_g1_gm_freq_by_scaling hybrid_g1_min_gm_at_mode2_any_weight hybrid_g1_pm_deg
                         hybrid_g1_pm_deg_by_scaling hybrid_g1_pm_freq hybrid_g1_pm_freq_by_scaling
                         hybrid_g1_stable hybrid_g1_stable_by_scaling hybrid_g1star_gm_db
                         hybrid_g1star_gm_db_by_scaling hybrid_g1star_gm_db_max_over_weights
                         hybrid_g1star_gm_direction hybrid_g1star_gm_freq hybrid_g1star_gm_freq_by_scaling
                         hybrid_g1star_gm_infinite_any_weight hybrid_g1star_pm_deg
                         hybrid_g1star_pm_deg_by_scaling hybrid_g1star_pm_freq hybrid_g1star_pm_freq_by_scaling
                         hybrid_g1star_stable hybrid_g1star_stable_by_scaling hybrid_gain_below_h2
                         hybrid_gain_below_h2_by_scaling hybrid_gamma1_gamma2 hybrid_gamma1_gamma2_by_scaling
                         hybrid_gamma2 hybrid_gamma2_gkyp hybrid_gamma_certified hybrid_is_spr
                         hybrid_is_spr_by_scaling hybrid_kappa2 hybrid_mode2_damping
                         hybrid_mode2_damping_omega_o_30 hybrid_omega_o_100_more_mode2_damping hybrid_omega_o_30_worse hybrid_over_h2_gain_hf
                         hybrid_over_h2_gain_max hybrid_rolloff margin_grid_warnings
                         margins_vs_modal_damping_fixed_controllers max_pole_real_vs_modal_damping omega_o
                         primary_scaling weight_sweep weight_sweep_designs weight_sweep_sets
                         whatif_g1star_is_pr whatif_g1star_loop_frequencies whatif_g1star_min_re
                         whatif_gamma1 whatif_h2_g1_stable whatif_h2_g1star_stable
                         whatif_hub_damping whatif_hybrid_J_relative whatif_hybrid_g1_gm_db
                         whatif_hybrid_g1_gm_freq whatif_hybrid_g1_pm_deg whatif_hybrid_g1_pm_freq
                         whatif_hybrid_g1_stable whatif_hybrid_g1star_gm_db
                         whatif_hybrid_g1star_gm_freq whatif_hybrid_g1star_pm_deg
                         whatif_hybrid_g1star_pm_freq whatif_hybrid_g1star_stable
                         whatif_hybrid_gamma1_gamma2 whatif_hybrid_is_spr whatif_mu
                         whatif_mu_fraction whatif_mu_passive_limit_binding
                         whatif_mu_passive_limit_binding_mode whatif_omega_c whatif_reading""",
              counterfactual="replicate.forbes2012.counterfactual:margins"),
        Entry("forbes2012", "near_optimal", data=("parameters.yaml", "near_optimal.yaml"),
              summary="""calibration coordinates edges member_objective member_sample member_weights members
                         n_members objective_optimum points_evaluated sampler spread"""),
        Entry("forbes2012", "tracking",
              logs=tuple(f"{p}_{c}" for p in ("ideal", "filtered", "testbed") for c in ("hybrid", "h2")),
              figures=(Figure("fig7_8", ("tracking",), "Tip position, rate and errors (paper Figs. 7-8)"),),
              summary="""diverged_h2 diverged_h2_filtered diverged_h2_ideal diverged_hybrid
                         diverged_hybrid_filtered diverged_hybrid_ideal dwell max_pole_real_h2_filtered
                         max_pole_real_h2_ideal max_pole_real_hybrid_filtered max_pole_real_hybrid_ideal
                         rms_e_h2 rms_e_h2_by_scaling rms_e_h2_filtered rms_e_h2_filtered_by_scaling
                         rms_e_h2_ideal rms_e_h2_ideal_by_scaling rms_e_hybrid rms_e_hybrid_by_scaling
                         rms_e_hybrid_filtered rms_e_hybrid_filtered_by_scaling rms_e_hybrid_ideal
                         rms_e_hybrid_ideal_by_scaling rms_e_ratio_h2_hybrid rms_e_ratio_h2_hybrid_by_scaling
                         rms_e_ratio_h2_hybrid_filtered rms_e_ratio_h2_hybrid_filtered_by_scaling
                         rms_e_ratio_h2_hybrid_ideal rms_e_ratio_h2_hybrid_ideal_by_scaling rms_edot_h2
                         rms_edot_h2_by_scaling rms_edot_h2_filtered rms_edot_h2_filtered_by_scaling
                         rms_edot_h2_ideal rms_edot_h2_ideal_by_scaling rms_edot_hybrid
                         rms_edot_hybrid_by_scaling rms_edot_hybrid_filtered rms_edot_hybrid_filtered_by_scaling
                         rms_edot_hybrid_ideal rms_edot_hybrid_ideal_by_scaling rms_edot_ratio_h2_hybrid
                         rms_edot_ratio_h2_hybrid_by_scaling rms_edot_ratio_h2_hybrid_filtered
                         rms_edot_ratio_h2_hybrid_filtered_by_scaling rms_edot_ratio_h2_hybrid_ideal
                         rms_edot_ratio_h2_hybrid_ideal_by_scaling t_end_h2 t_end_h2_filtered t_end_h2_ideal
                         t_end_hybrid t_end_hybrid_filtered t_end_hybrid_ideal t_f testbed_sensitivity_hybrid
                         theta_a theta_b"""),
        Entry("forbes2012", "counterfactual", data=("parameters.yaml", "published.yaml", "findings.yaml"),
              needs=("model", "hybrid_parameters", "margins"), options=COUNTERFACTUAL_OPTIONS, summary=COUNTERFACTUAL_SUMMARY,
              figures=(Figure("counterfactual", ("counterfactual",),
                              "The nearest consistent paper: the change each finding's rows need, per printed input"),)),
    ),
)
