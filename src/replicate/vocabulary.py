"""The words of a verdict, defined once: the kinds of a published row, the statuses of a
check and the verdicts of a claim (DESIGN "File formats"; :mod:`replicate.check`,
:mod:`replicate.claims` and the command line's choices read them here).

Constants only, no imports: every command's parser reads them, so a compute job loads this
file and nothing of the check or report code.
"""

__all__ = ["STATUSES", "KINDS", "PREDICTIVE", "VERDICTS"]

#: status of one published row in a check
STATUSES = ("reproduced", "deviation", "failed", "missing")
#: kind of one published row (``data/<paper>/published.yaml``)
KINDS = ("prediction", "experimental", "calibrated", "design input", "by construction")
#: the kinds a headline counts: a number predicted by the model, never fitted to or echoed
PREDICTIVE = ("prediction", "experimental")
#: verdict of one claim (``data/<paper>/claims.yaml``)
VERDICTS = ("reproduced", "not reproduced", "depends", "untestable")
