"""The nearest consistent paper (issue 31): each finding's rows against their candidate printed
inputs, the needed change on a log scale, typographic patterns marked (drawn by
:func:`replicate.runtime.counterfactual_figure.plot_counterfactual` from the result ``counterfactual``)."""
from __future__ import annotations

from replicate.runtime.counterfactual_figure import plot_counterfactual


def plot(results, png, pdf):
    plot_counterfactual(results, png, pdf, "forbes2011")
