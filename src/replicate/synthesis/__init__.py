"""SPR-constrained H2 synthesis by sequential LMIs, certified at every iterate, from a
cold start (issue 15; a pseudo-paper of the registry, like ``robustness``).

Its result ``forbes2011_spr_h2`` solves the full-order SPR-constrained H2 problem of
Forbes and Damaren 2011, Sec. 5.3, under the primary weight family of
``data/forbes2011/parameters.yaml``, and compares it with the forbes2011 NLP designs, whose
summaries it reads (``Entry.inputs``: DAG edges to another paper's results). By hand:
``python -m replicate compute synthesis forbes2011_spr_h2``; the two-link MIMO case is the
option ``twolink: true`` (about a minute; null in the default summary).
"""
from replicate.registry import Entry, Figure, Paper

_F2011 = ("results/forbes2011/full_order/summary.json", "results/forbes2011/full_order/systems.json",
          "results/forbes2011/third_order/summary.json", "results/forbes2011/table2/summary.json",
          "data/forbes2011/parameters.yaml")

PAPER = Paper(
    name="synthesis",
    citation=(
        'SPR-constrained H2 synthesis by sequential LMIs, certified at every iterate, from a cold '
        'start (a pseudo-paper of the registry: no publication).'
    ),
    pseudo=True,
    data_files=("published.yaml", "claims.yaml", "findings.yaml", "solver_survey.json"),
    parameter_modules=(),
    #: the report's section of this package (replicate.registry.report_sections)
    report_sections=("replicate.synthesis.report_section:solver_survey",),
    results=(
        Entry("synthesis", "forbes2011_spr_h2", data=(), systems=True, inputs=_F2011,
              options={
                  "solver": {"enum": ["CLARABEL", "SCS"], "description": "cvxpy solver of the LMI steps"},
                  "mm_iterations": {"type": "integer", "minimum": 0, "maximum": 1000,
                                    "description": "majorize-minimize LMI steps"},
                  "qn_iterations": {"type": "integer", "minimum": 0, "maximum": 10000,
                                    "description": "quasi-Newton LMI steps"},
                  "solver_survey": {"type": "boolean",
                                    "description": "also run the cvxpy solver survey (about 30 s; outside the "
                                                   "default DAG)"},
                  "twolink": {"type": "boolean", "description": "also the two-link MIMO case (about a minute)"},
                  "twolink_qn_iterations": {"type": "integer", "minimum": 0, "maximum": 10000,
                                            "description": "quasi-Newton steps of the two-link case"},
              },
              figures=(Figure("spr_h2_history", ("forbes2011_spr_h2",),
                              "Sequential-LMI SPR-H2 synthesis: J2 per iteration, cold and warm, against the H2 "
                              "bound and the NLP and printed designs"),),
              summary="""J2_best_nlp J2_certified J2_certified_warm J2_cold_start J2_history J2_history_warm
                         J2_impulse J2_lower_bound J2_nlp_designs J2_paper_best J2_paper_designs J2_warm_start
                         Kp Kp_warm best_nlp_design certified cold_gap_to_best_nlp_rel cold_within_goal
                         crosscheck_passed gap_to_bound_rel iterations iterations_mm iterations_mm_warm
                         iterations_warm min_re_g nonincreasing twolink_J2_best_nlp twolink_J2_certified
                         warm_design warm_le_best_nlp"""),
    ),
)
