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
from replicate.registry import Entry, Figure

#: the publication this package replicates, as the report cites it (declared, not parsed from the docstring)
CITATION = (
    'J. R. Forbes and C. J. Damaren, "Single-Link Flexible Manipulator Control Accommodating '
    'Passivity Violations: Theory and Experiments", IEEE Transactions on Control Systems '
    'Technology 20(3) (2012) 652-662, doi:10.1109/TCST.2011.2122307.'
)

RESULTS = [
    Entry("forbes2012", "model", systems=True,
          figures=(Figure("fig3", ("model", "hybrid_parameters"),
                          "Frequency response of the ideal g1* and the filtered g1 (paper Fig. 3)"),)),
    Entry("forbes2012", "hybrid_parameters"),
    Entry("forbes2012", "h2", systems=True),
    Entry("forbes2012", "margins", systems=True,
          figures=(Figure("fig4", ("margins",), "H2 and hybrid controllers (paper Fig. 4)"),
                   Figure("fig5_6", ("margins",),
                          "Open loops g1* g2*, g1* g2 (Fig. 5) and g1 g2 (Fig. 6): Bode and Nyquist"))),
    Entry("forbes2012", "tracking", logs=tuple(f"{p}_{c}" for p in ("ideal", "filtered", "testbed") for c in ("hybrid", "h2")),
          figures=(Figure("fig7_8", ("tracking",), "Tip position, rate and errors (paper Figs. 7-8)"),)),
]
