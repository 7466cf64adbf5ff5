"""C. J. Damaren, "Passivity and Noncollocation in the Control of Flexible Multibody
Systems", ASME Journal of Dynamic Systems, Measurement, and Control 122 (2000) 11-17.

Three-disk torsional apparatus (one rigid degree of freedom, two vibration modes): the
mass matrix of eq. (40), mu* of eq. (21), the Table 2 stability boundary mu_cr, and the
PD / feedforward / adaptive tracking of Figs. 4-6 with the stability diagram of Fig. 7.
"""
from replicate.registry import Entry, Figure

#: the publication this package replicates, as the report cites it (declared, not parsed from the docstring)
CITATION = (
    'C. J. Damaren, "Passivity and Noncollocation in the Control of Flexible Multibody Systems", '
    'ASME Journal of Dynamic Systems, Measurement, and Control 122 (2000) 11-17.'
)

_TRACKING = ("parameters.yaml",)
_NEEDS = ("table2",)  # the tracking runs use the modal damping calibrated on Table 2

RESULTS = [
    Entry("damaren2000", "model", logs=("rigid_step",),
          figures=(Figure("modes", ("model",), "Mode shapes (eq. 40, Table 1) and the PD step at mu = mu*"),)),
    Entry("damaren2000", "table2", data=("parameters.yaml", "published.yaml"),
          figures=(Figure("fig7", ("table2",), "Fig. 7: stability diagram, mu_cr against mu*"),
                   Figure("table2_sensitivity", ("table2",),
                          "Table 2: sensitivity of mu_cr to the unstated modal damping"))),
    Entry("damaren2000", "fig4", logs=("pd", "ff", "adaptive"), systems=True,
          data=_TRACKING, needs=_NEEDS,
          figures=(Figure("fig4", ("fig4",), "Fig. 4: tracking errors, mu* = 0.973, mu = 0.96"),)),
    Entry("damaren2000", "fig5", logs=("adaptive", "adaptive2", "printed_sign"),
          data=_TRACKING, needs=_NEEDS,
          figures=(Figure("fig5", ("fig5",), "Fig. 5: parameter estimates, mu* = 0.973, mu = 0.96"),)),
    Entry("damaren2000", "fig6", logs=("adaptive",),
          data=_TRACKING, needs=_NEEDS,
          figures=(Figure("fig6", ("fig6",), "Fig. 6: tracking errors and estimate, mu* = 0.567, mu = 0.55"),)),
]
