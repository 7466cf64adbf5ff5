"""Robustness Monte Carlo across the papers' controllers (a pseudo-paper of the registry).

The papers' point is robustness: passive, SPR and hybrid designs stay stable when the
plant is wrong, but each paper tests one or two perturbations. ``montecarlo`` samples N
plants per controller from the distributions of ``data/robustness/montecarlo.yaml`` and
reports the probability of closed-loop stability and the distribution of the paper's
cost; it runs sharded (``workflow/rules/robustness.smk``), locally or on a cluster
(``workflow/profiles/slurm``).
"""
from replicate.registry import Entry, Figure

RESULTS = [
    Entry("robustness", "montecarlo", logs=("samples",), data=("montecarlo.yaml",),
          code=("robustness/params.py", "robustness/__main__.py", "robustness/workflow.py",
                "robustness/adapters/__init__.py",
                "robustness/adapters/damaren2000.py", "robustness/adapters/forbes2011.py",
                "robustness/adapters/forbes2012.py", "forbes2011/params.py", "forbes2011/model.py",
                "damaren2000/params.py", "damaren2000/model.py", "forbes2012/params.py", "forbes2012/model.py",
                "forbes2012/design.py", "forbes2012/hybrid.py", "core/h2.py", "core/hybrid.py"),
          figures=(Figure("montecarlo", "montecarlo", ("montecarlo",),
                          "Stability probability and cost distribution per controller over sampled plants"),)),
]
