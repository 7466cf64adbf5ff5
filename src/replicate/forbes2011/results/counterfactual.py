"""Result ``counterfactual``: the nearest consistent paper (issue 31). For every deviating row of
a ``paper inconsistency`` or ``unstated choice`` finding, which single printed input, changed by
how much, brings it within its tolerance (then pairs), with the typographic pattern it matches
and what else moves. The engine is :mod:`replicate.runtime.counterfactual`; the candidates are
declared per row in ``published.yaml`` (``counterfactual:``), the cheap evaluations per result
in ``PAPER`` (``Entry(counterfactual=...)``, :mod:`replicate.forbes2011.counterfactual`)."""
from __future__ import annotations

from replicate.forbes2011 import counterfactual as evaluators  # noqa: F401  (the evaluations: DAG code inputs)
from replicate.runtime.counterfactual import compute_paper

__all__ = ["compute"]


def compute(options, data_dir, needs):
    """Every in-scope finding's candidates (``what_would_agree``), from the summaries of ``needs``."""
    return compute_paper("forbes2011", options, data_dir, needs)
