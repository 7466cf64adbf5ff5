"""Forbes & Damaren 2011, two-link part: the nonlinear planar two-link flexible manipulator
(Sec. 3.1, Table 3), the three MIMO SPR designs of Sec. 6 (decoupled, g(s) Z of Table 4,
full-order) and their nonlinear tracking of the slew theta_a -> theta_b.

J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using
numerical optimization for the control of flexible robotic systems", Journal of the
Franklin Institute 348 (2011) 2191-2215.

This module imports only the registry (the Snakefile reads it at DAG-build time).
"""
from replicate.registry import Entry, Figure

__all__ = ["TWOLINK_RESULTS"]

_TRACK = ("tracking", "tracking_payload150", "tracking_payload050")
_DESIGNS = ("twolink_decoupled", "table4", "twolink_full_order")

TWOLINK_RESULTS = [
    Entry("forbes2011", "twolink_model", logs=("energy",), data=("twolink.yaml",)),
    Entry("forbes2011", "twolink_decoupled", logs=_TRACK, data=("twolink.yaml",),
          systems=True),
    Entry("forbes2011", "table4", logs=_TRACK, data=("twolink.yaml",),
          systems=True,
          figures=(Figure("table4_order", ("table4", "twolink_decoupled", "twolink_full_order"),
                          "J2 of the two-link designs: Table 4 printed, at the printed (a, h_n), re-optimized; "
                          "decoupled and full-order designs (Sec. 6)"),
                   Figure("fig9_11_13", _DESIGNS,
                          "Max singular value and minimum Hermitian part of the three MIMO SPR controllers "
                          "(Figs. 9, 11, 13)"),
                   Figure("fig10_12_14", _DESIGNS,
                          "Nonlinear slew theta_a -> theta_b under the three designs (Figs. 10, 12, 14)"),
                   Figure("twolink_robustness", _DESIGNS,
                          "Tip tracking error with the link-2 payload x0.5, x1, x1.5 (nonlinear model)"))),
    Entry("forbes2011", "twolink_full_order", logs=_TRACK, data=("twolink.yaml",),
          systems=True,
          needs=("twolink_decoupled", "table4")),
    Entry("forbes2011", "twolink_ordering", data=(), needs=_DESIGNS),
    Entry("forbes2011", "twolink_tracking", data=(), needs=_DESIGNS),
]
