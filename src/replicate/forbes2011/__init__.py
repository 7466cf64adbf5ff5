"""J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using
numerical optimization for the control of flexible robotic systems", Journal of the
Franklin Institute 348 (2011) 2191-2215.

Single link (Secs. 2-5): model and PR premise, calibration of the unstated weights,
Table 2 order evolution (Ritz controllers), third-order (Sec. 5.1), full-order (Sec. 5.3)
and unconstrained H2 designs, with responses and robustness maps. Two-link results
(Sec. 6) live in :mod:`replicate.forbes2011.twolink` and are part of ``RESULTS``.
"""
from replicate.forbes2011.twolink import TWOLINK_RESULTS
from replicate.registry import Entry, Figure

#: the publication this package replicates, as the report cites it (declared, not parsed from the docstring)
CITATION = (
    'J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using '
    'numerical optimization for the control of flexible robotic systems", Journal of the Franklin '
    'Institute 348 (2011) 2191-2215.'
)

#: modules whose ``validate(data_dir)`` checks this paper's parameter files at DAG-build time
PARAMETER_MODULES = ("params", "twolink.params")

RESULTS = [
    Entry("forbes2011", "model", figures=(Figure("convergence", ("model",),
                          "Natural frequencies and J2 of the printed Table 2 controllers vs number of elastic "
                          "coordinates"),)),
    Entry("forbes2011", "calibration"),
    Entry("forbes2011", "table2", logs=("responses_published", "responses_optimized"), systems=True,
          needs=("calibration",),
          figures=(Figure("table2_order", ("table2", "third_order", "full_order", "h2_optimal"),
                          "J2 vs controller order n: printed, evaluated at printed parameters, re-optimized"),
                   Figure("fig3_6_8", ("table2", "third_order", "full_order", "h2_optimal"),
                          "Tip responses from [pi/4, 1], nominal and tip mass x1.5 (Figs. 3, 6, 8)"),
                   Figure("fig2_5_7", ("table2", "third_order", "full_order", "h2_optimal"),
                          "Controller frequency responses (Figs. 2, 5, 7)"),
                   Figure("robustness_map", ("table2", "third_order", "full_order", "h2_optimal", "design_spread"),
                          "Closed-loop J2 over tip-mass and EI multipliers (white: unstable)"))),
    Entry("forbes2011", "third_order", logs=("responses",), systems=True, needs=("calibration",)),
    Entry("forbes2011", "full_order", logs=("responses",), systems=True, needs=("calibration",)),
    Entry("forbes2011", "h2_optimal", logs=("responses",), systems=True, needs=("calibration",)),
    Entry("forbes2011", "ritz_escape", needs=("calibration",)),
    Entry("forbes2011", "design_spread", systems=True, needs=("calibration",)),
    Entry("forbes2011", "ordering", data=(), needs=("table2", "third_order", "full_order", "h2_optimal")),
    Entry("forbes2011", "weights_sensitivity", needs=("calibration",),
          figures=(Figure("weights_robustness", ("weights_sensitivity",),
                          "Unconstrained H2 controller over tip-mass and EI multipliers under each fitted weight set"),)),
    # the two-link results (Sec. 6), declared in replicate.forbes2011.twolink
    *TWOLINK_RESULTS,
]
