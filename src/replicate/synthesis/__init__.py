"""SPR-constrained H2 synthesis by sequential LMIs, certified at every iterate, from a
cold start (issue 15; a pseudo-paper of the registry, like ``robustness``).

Its result ``forbes2011_spr_h2`` solves the full-order SPR-constrained H2 problem of
Forbes and Damaren 2011, Sec. 5.3, under the primary weight family of
``data/forbes2011/parameters.yaml``, and compares it with the forbes2011 NLP designs, whose
summaries it reads (``Entry.inputs``: DAG edges to another paper's results). By hand:
``python -m replicate compute synthesis forbes2011_spr_h2``; the two-link MIMO case is the
option ``twolink: true`` (about a minute; null in the default summary).
"""
from replicate.registry import Entry, Figure

#: the publication this package replicates, as the report cites it (declared, not parsed from the docstring)
CITATION = (
    'SPR-constrained H2 synthesis by sequential LMIs, certified at every iterate, from a cold '
    'start (a pseudo-paper of the registry: no publication).'
)

#: the report's section of this package (replicate.registry.report_sections)
REPORT_SECTIONS = ("replicate.synthesis.report_section:solver_survey",)

_F2011 = ("results/forbes2011/full_order/summary.json", "results/forbes2011/full_order/systems.json",
          "results/forbes2011/third_order/summary.json", "results/forbes2011/table2/summary.json",
          "data/forbes2011/parameters.yaml")

RESULTS = [
    Entry("synthesis", "forbes2011_spr_h2", data=(), systems=True, inputs=_F2011,
          figures=(Figure("spr_h2_history", ("forbes2011_spr_h2",),
                          "Sequential-LMI SPR-H2 synthesis: J2 per iteration, cold and warm, against the H2 bound "
                          "and the NLP and printed designs"),)),
]
