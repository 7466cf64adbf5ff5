"""Forbes & Damaren 2011, two-link part: the nonlinear planar two-link flexible manipulator
(Sec. 3.1, Table 3), the three MIMO SPR designs of Sec. 6 (decoupled, g(s) Z of Table 4,
full-order) and their nonlinear tracking of the slew theta_a -> theta_b.

J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using
numerical optimization for the control of flexible robotic systems", Journal of the
Franklin Institute 348 (2011) 2191-2215.

This module imports only the registry (the Snakefile reads it at DAG-build time).
"""
from replicate.registry import OPTION_WORKERS, Entry, Figure

__all__ = ["TWOLINK_RESULTS", "SETUP_OPTIONS"]

_TRACK = ("tracking", "tracking_payload150", "tracking_payload050")
_DESIGNS = ("twolink_decoupled", "table4", "twolink_full_order")
#: the options :class:`replicate.forbes2011.twolink.evaluation.Setup` reads
SETUP_OPTIONS = {
    "horizon": {"type": "number", "exclusiveMinimum": 0, "description": "simulation horizon [s]"},
    "weights_family": {"enum": ["position_noise", "torque_noise"],
                       "description": "two-link weight family (default position_noise; torque_noise is the "
                                      "earlier choice)"},
    "weight_scale": {"type": "number", "exclusiveMinimum": 0,
                     "description": "multiplier of the family's weights (J2 scales with it)"},
    **OPTION_WORKERS,
}

TWOLINK_RESULTS = (
    Entry("forbes2011", "twolink_model", logs=("energy",), data=("twolink.yaml",), options=SETUP_OPTIONS,
          summary="""EI I_from_printed_w I_from_w_5mm I_printed J_e_b J_theta_b energy_drift_horizon
                     energy_relative_drift input_E input_I input_J_tip1 input_J_tip2 input_L input_h
                     input_m_link input_m_tip1 input_m_tip2 input_theta_b_deg input_w m_from_printed_w
                     m_from_w_5mm m_link_printed mass_matrix_min_eig mass_matrix_theta_b mu08_nearly_passive
                     mu1_not_passive natural_frequencies_by_modes natural_frequencies_free passivity
                     passivity_mu08_hermitian_min passivity_mu08_kyp_pr passivity_mu08_residue_ratio_min
                     passivity_mu08_residue_ratio_min_payload_x10 passivity_mu1_hermitian_min
                     passivity_mu1_kyp_pr passivity_mu1_residue_ratio_min residue_identity_max_error
                     residue_lambda_rate_ratio residue_limit_passive residue_limit_pencil
                     residue_limit_theta_extrapolated residue_pencil_limit_consistent residue_pencil_limit_error
                     residue_rank_one_identity residue_rate_consistent residue_rate_ratio residue_sweep
                     residue_worst_theta residue_worst_theta_decreases table3_consistent_as_printed
                     table3_consistent_w_5mm tip_theta_a tip_theta_b w_from_printed_I""",
          counterfactual="replicate.forbes2011.counterfactual:twolink_model"),
    Entry("forbes2011", "twolink_decoupled", logs=_TRACK, data=("twolink.yaml",), systems=True,
          options=SETUP_OPTIONS,
          summary="""J2 J2_conventions J2_printed J2_squared Kp channel_parameters closed_loop_stable frequency
                     high_frequency_limit kyp_status min_hermitian_part numerators printed_over_conventions
                     spr_certified sqrt_printed tracking_*""",
          counterfactual="replicate.forbes2011.counterfactual:twolink_decoupled"),
    Entry("forbes2011", "table4", logs=_TRACK, data=("twolink.yaml",), systems=True, options=SETUP_OPTIONS,
          figures=(Figure("table4_order", ("table4", "twolink_decoupled", "twolink_full_order"),
                          "J2 of the two-link designs: Table 4 printed, at the printed (a, h_n), re-optimized; "
                          "decoupled and full-order designs (Sec. 6)"),
                   Figure("fig9_11_13", _DESIGNS,
                          "Max singular value and minimum Hermitian part of the three MIMO SPR controllers "
                          "(Figs. 9, 11, 13)"),
                   Figure("fig10_12_14", _DESIGNS + ("twolink_tracking",),
                          "Nonlinear slew theta_a -> theta_b under the three designs (Figs. 10, 12, 14), with "
                          "feedforward and feedback as printed and with feedback only"),
                   Figure("twolink_robustness", _DESIGNS,
                          "Tip tracking error with the link-2 payload x0.5, x1, x1.5 (nonlinear model)")),
          summary="""J2_at_published J2_at_published_decreasing J2_at_published_over_printed J2_optimized
                     J2_optimized_chain J2_optimized_chain_nonincreasing J2_optimized_le_at_published
                     J2_optimized_nonincreasing J2_printed Kp_at_published Kp_optimized Z_at_published
                     Z_optimized a_optimized a_printed closed_loop_stable closed_loop_stable_at_published
                     frequency h_optimized h_printed h_published_normalized kyp_status min_hermitian_part
                     optimized_start printed_g_is_spr spr_certified spr_certified_at_published tracking_*"""),
    Entry("forbes2011", "twolink_full_order", logs=_TRACK, data=("twolink.yaml",), systems=True,
          needs=("twolink_decoupled", "table4"), options=SETUP_OPTIONS,
          summary="""J2 J2_eq7 J2_le_eq7 J2_le_every_lower_order J2_lower_order J2_printed Kp closed_loop_stable
                     controller_poles_max_abs eq7_Kp eq7_controller_poles_max_abs eq7_diag_Q eq7_diag_Qc
                     eq7_diag_R eq7_frequency frequency high_frequency_limit kyp_status min_hermitian_part
                     spr_certified starts winning_start tracking_*"""),
    Entry("forbes2011", "twolink_ordering", data=(), needs=_DESIGNS,
          summary="""J2_conventions_by_design J2_decoupled J2_full_order J2_full_order_eq7 J2_ritz J2_ritz_chain
                     all_spr_certified convention_ratio_spread convention_ratio_spread_without_decoupled
                     decoupled_damping_corner decoupled_hermitian_peak_frequency decoupled_over_full_order
                     decoupled_worst eq7_below_ritz_n5 full_order_below_every_ritz
                     full_order_below_ritz_chain_n5 full_order_below_ritz_n5 full_order_rolloff_frequency
                     full_order_rolls_off_last mixed_convention_contradicts_ordering
                     printed_decoupled_over_full_order printed_ordering_holds ritz_chain_nonincreasing
                     ritz_chain_strictly_decreasing ritz_nonincreasing ritz_strictly_decreasing
                     rolloff_frequency"""),
    Entry("forbes2011", "twolink_tracking", logs=("feedback_only",), data=("twolink.yaml",), needs=_DESIGNS,
          inputs=tuple(f"results/forbes2011/{d}/systems.json" for d in _DESIGNS), options=OPTION_WORKERS,
          summary="""all_stable_all_payloads decoupled_over_full_order_residual_rate_x
                     decoupled_over_full_order_rms_error decoupled_feedback_only_* decoupled_tracking_*
                     feedback_only_all_settled feedback_only_band feedback_only_horizon full_order_feedback_only_*
                     full_order_tracking_* ritz_n5_feedback_only_* ritz_n5_over_full_order_rms_error
                     ritz_n5_tracking_*"""),
)
