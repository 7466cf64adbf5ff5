"""Robustness Monte Carlo across the papers' controllers (a pseudo-paper of the registry).

The papers' point is robustness: passive, SPR and hybrid designs stay stable when the
plant is wrong, but each paper tests one or two perturbations. ``montecarlo`` samples N
plants per controller from the distributions of ``data/robustness/montecarlo.yaml`` and
reports the probability of closed-loop stability and the distribution of the paper's
cost; it runs sharded (``workflow/rules/robustness.smk``), locally or on a cluster
(``workflow/profiles/slurm``).
"""
from replicate.registry import Entry, Figure

#: the publication this package replicates, as the report cites it (declared, not parsed from the docstring)
CITATION = (
    "Robustness Monte Carlo across the papers' controllers (a pseudo-paper of the registry: no "
    'publication).'
)

RESULTS = [
    Entry("robustness", "montecarlo", logs=("samples",), data=("montecarlo.yaml",),
          figures=(Figure("montecarlo", ("montecarlo",),
                          "Stability probability and cost distribution per controller over sampled plants"),)),
]
