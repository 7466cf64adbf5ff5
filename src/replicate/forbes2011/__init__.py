"""J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using
numerical optimization for the control of flexible robotic systems", Journal of the
Franklin Institute 348 (2011) 2191-2215.

Single link (Secs. 2-5): model and PR premise, calibration of the unstated weights,
Table 2 order evolution (Ritz controllers), third-order (Sec. 5.1), full-order (Sec. 5.3)
and unconstrained H2 designs, with responses and robustness maps. Two-link results
(Sec. 6) live in :mod:`replicate.forbes2011.twolink` and are part of ``PAPER.results``.
"""
from replicate.forbes2011.twolink import TWOLINK_RESULTS
from replicate.registry import COUNTERFACTUAL_OPTIONS, COUNTERFACTUAL_SUMMARY, OPTION_WORKERS, Entry, Figure, Paper

_SINGLE = ("table2", "third_order", "full_order", "h2_optimal")

PAPER = Paper(
    name="forbes2011",
    citation=(
        'J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using '
        'numerical optimization for the control of flexible robotic systems", Journal of the Franklin '
        'Institute 348 (2011) 2191-2215.'
    ),
    parameter_modules=("params", "twolink.params"),
    robustness=("forbes2011", "forbes2011_twolink"),
    results=(
        Entry("forbes2011", "model", figures=(Figure("convergence", ("model",),
                              "Natural frequencies and J2 of the printed Table 2 controllers vs number of elastic "
                              "coordinates"),),
              summary="""clamped_free_basis clamped_frequencies convergence natural_frequencies plant_order
                         pr_at_mu08 pr_at_mu1 premise_mu08 premise_mu1 table1 total_inertia"""),
        Entry("forbes2011", "calibration",
              options={**OPTION_WORKERS, "redesign": {
                  "enum": ["needed", "all"],
                  "description": "designs of the pairs (basis, family) outside the model's basis: 'needed' (default: "
                                 "the pairs the criterion could still choose or tabulate) or 'all'"}},
              summary="""J2_at_published J2_published admissible_pairs basis basis_scaling channel_H2_squared criterion_choice
                         criterion_choice_by_gain_threshold every_family_matches_fit families family
                         family_names families_by_basis finite_gains_by_family full_below_third_by_family
                         full_order_le_third_order_by_family h2_optimum_spr_by_family lambda
                         max_abs_relative_residual max_gain_by_family max_rel_err_by_family near_2_8_by_family
                         primary primary_hard_points primary_is_criterion_choice primary_meets_criterion redesigned_pairs relative_residual
                         ritz45_below_third_by_family ritz_strictly_decreasing_by_family
                         sensitivity_dlnJ2_dlnweight spr_active_by_family stationarity_residual trend_preserved
                         weights_fitted weights_used weights_used_match_fit"""),
        Entry("forbes2011", "table2", logs=("responses_published", "responses_optimized"), systems=True,
              needs=("calibration",),
              figures=(Figure("table2_order", _SINGLE,
                              "J2 vs controller order n: printed, evaluated at printed parameters, re-optimized"),
                       Figure("fig3_6_8", _SINGLE,
                              "Tip responses from [pi/4, 1], nominal and tip mass x1.5 (Figs. 3, 6, 8)"),
                       Figure("fig2_5_7", _SINGLE, "Controller frequency responses (Figs. 2, 5, 7)"),
                       Figure("robustness_map", _SINGLE + ("design_spread",),
                              "Closed-loop J2 over tip-mass and EI multipliers (white: unstable)")),
              summary="""J2_at_published J2_by_family J2_nonincreasing J2_optimized J2_published Kp_optimized
                         a_optimized all_converged converged dc_gain_db_optimized dc_gain_db_published family
                         flatness h_optimized n no_improvement optimized optimized_not_worse_than_published
                         optimized_start overshoot_decreasing_published overshoot_published published
                         robustness_map_n5 rolloff_frequency_optimized settling_decreasing_published
                         settling_published settling_ratio_published spr_certified spr_certified_published
                         tip_difference_published tip_rate_difference_published"""),
        Entry("forbes2011", "third_order", logs=("responses",), systems=True, needs=("calibration",),
              summary="""J2 J2_by_family J2_start Kp a b c closed_loop_poles controller_order converged
                         dc_gain_db family hurwitz k1 k2 k3 kyp_feasible kyp_solver kyp_status lim_w2_re_g
                         min_re_g nominal numerator omega_min_re_g optimizer_message robustness_map
                         rolloff_frequency settling_time_nominal slowest_pole spr_certified spr_frequency
                         spr_slack tip_mass_x1.5 tip_mass_x1.5_overshoot_increases
                         tip_mass_x1.5_settling_increases tip_mass_x1.5_stable"""),
        Entry("forbes2011", "full_order", logs=("responses",), systems=True, needs=("calibration",),
              summary="""J2 J2_by_family J2_eq7 J2_eq7_best J2_eq7_best_by_family J2_eq7_by_family Kp
                         closed_loop_poles controller_order converged dc_gain_db eq7_below_third_by_family
                         eq7_best_converged_by_family eq7_best_start_by_family eq7_converged eq7_x family hurwitz kyp_feasible kyp_solver kyp_status
                         le_every_ritz_every_family le_third_order_every_family lim_w2_re_g min_re_g nominal
                         omega_min_re_g robustness_map rolloff_frequency settling_time_nominal slowest_pole
                         spr_certified spr_frequency starts tip_mass_x1.5 tip_mass_x1.5_overshoot_increases
                         tip_mass_x1.5_settling_increases tip_mass_x1.5_stable winning_start
                         winning_start_by_family"""),
        Entry("forbes2011", "h2_optimal", logs=("responses",), systems=True, needs=("calibration",),
              summary="""J2 J2_by_family Kp closed_loop_poles controller_order converged dc_gain_db family
                         hurwitz is_spr is_spr_by_family kyp_feasible kyp_solver kyp_status lim_w2_re_g min_re_g
                         nominal omega_min_re_g robustness_map rolloff_frequency settling_time_nominal
                         slowest_pole spr_frequency tip_mass_x1.5 tip_mass_x1.5_overshoot_increases
                         tip_mass_x1.5_settling_increases tip_mass_x1.5_stable"""),
        Entry("forbes2011", "ritz_escape", needs=("calibration",),
              summary="""J2_best_with_escape J2_escape J2_optimized escape_lowers escape_starts family
                         strictly_decreasing_with_escape"""),
        Entry("forbes2011", "design_spread", systems=True, needs=("calibration",), options=OPTION_WORKERS,
              summary="""J2_below_band_any band claim_design designs determined full_order members report_note
                         stationarity_tol table2_n5 third_order"""),
        Entry("forbes2011", "near_optimal", data=("parameters.yaml", "near_optimal.yaml"),
              summary="""calibration coordinates edges member_objective member_sample member_weights members
                         n_members objective_optimum points_evaluated sampler spread"""),
        Entry("forbes2011", "ordering", data=(), needs=_SINGLE,
              summary="""best_not_observer_based_J2 full_order_is_h2_optimum not_observer_based_reaches_optimum
                         J2_eq7 J2_full_order J2_h2_optimal J2_ritz J2_third_order all_spr_designs_near_2_8
                         eq7_below_third_order full_order_below_third_order full_order_le_third_order h2_below_every_spr_design
                         ritz_decrease_per_order ritz_n4_n5_below_third_order ritz_strictly_decreasing
                         spread_of_spr_designs"""),
        Entry("forbes2011", "weights_sensitivity", needs=("calibration",),
              figures=(Figure("weights_robustness", ("weights_sensitivity",),
                              "Unconstrained H2 controller over tip-mass and EI multipliers under each fitted "
                              "weight set"),),
              summary="""cells h2_is_spr_position_noise h2_is_spr_tip_force h2_is_spr_under_chosen_weights
                         h2_not_spr_under_some_fitted_weights h2_robust_position_noise h2_robust_tip_force
                         h2_unstable_cells_position_noise h2_unstable_cells_tip_force
                         max_abs_J2_residual_position_noise max_abs_J2_residual_tip_force
                         ritz5_robust_position_noise ritz5_robust_tip_force sets spr_designs_always_stable
                         trend_preserved_position_noise trend_preserved_tip_force"""),
        *TWOLINK_RESULTS,
        Entry("forbes2011", "counterfactual", data=("parameters.yaml", "twolink.yaml", "published.yaml", "findings.yaml"),
              needs=("twolink_model", "twolink_decoupled", "twolink_ordering"), options=COUNTERFACTUAL_OPTIONS,
              summary=COUNTERFACTUAL_SUMMARY,
              figures=(Figure("counterfactual", ("counterfactual",),
                              "The nearest consistent paper: the change each finding's rows need, per printed input"),)),
    ),
)
