"""C. J. Damaren, "Passivity and Noncollocation in the Control of Flexible Multibody
Systems", ASME Journal of Dynamic Systems, Measurement, and Control 122 (2000) 11-17.

Three-disk torsional apparatus (one rigid degree of freedom, two vibration modes): the
mass matrix of eq. (40), mu* of eq. (21), the Table 2 stability boundary mu_cr, and the
PD / feedforward / adaptive tracking of Figs. 4-6 with the stability diagram of Fig. 7.
"""
from replicate.registry import Entry, Figure

RESULTS = [
    Entry("damaren2000", "model", module_name="modal", logs=("rigid_step",),
          figures=(Figure("modes", "modes", ("model",), "Mode shapes and modal residues vs mu (Sec. 5)"),)),
]
