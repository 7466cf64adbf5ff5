"""The words of a verdict, defined once: the kinds of a published row, the statuses of a
check and the verdicts of a claim (DESIGN "File formats", docs/formats.md; :mod:`replicate.check`,
:mod:`replicate.claims` and the command line's choices read them here).

Constants only, no imports: every command's parser reads them, so a compute job loads this
file and nothing of the check or report code.
"""

__all__ = ["STATUSES", "KINDS", "PREDICTIVE", "SHOWN", "VERDICTS", "UNRESOLVED_REASONS", "FINDING_KINDS"]

#: status of one published row in a check; ``unresolved``: the run cannot decide (a comparison
#: inside the resolution of what it compares, or a solver that stopped without a certificate)
STATUSES = ("reproduced", "deviation", "failed", "missing", "unresolved")
#: kind of one published row (``data/<paper>/published.yaml``)
KINDS = ("prediction", "experimental", "calibrated", "design input", "by construction", "consistency",
         "illustration")
#: the kinds a headline counts and a claim's verdict reads: a number predicted by the model,
#: never fitted to, echoed, guaranteed, checked against other printed numbers or illustrated
PREDICTIVE = ("prediction", "experimental")
#: the kinds that are shown with their status but never counted and never decide a verdict
SHOWN = tuple(k for k in KINDS if k not in PREDICTIVE)
#: verdict of one claim (``data/<paper>/claims.yaml``)
VERDICTS = ("reproduced", "not reproduced", "depends", "untestable")
#: why a row is ``unresolved``: its ``why`` starts with one of these and ": "; a claim decided
#: only by unresolved rows is ``untestable`` for the same reason
UNRESOLVED_REASONS = ("below resolution", "inconclusive")
#: kind of one finding (``data/<paper>/findings.yaml``): where its root cause lies
FINDING_KINDS = ("paper inconsistency", "unstated choice", "model limitation", "method limitation")
