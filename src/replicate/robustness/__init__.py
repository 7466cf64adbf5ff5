"""Robustness Monte Carlo across the papers' controllers (a pseudo-paper of the registry).

The papers' point is robustness: passive, SPR and hybrid designs stay stable when the
plant is wrong, but each paper tests one or two perturbations. ``montecarlo`` samples N
plants per controller from the distributions of ``data/robustness/montecarlo.yaml`` and
reports the probability of closed-loop stability and the distribution of the paper's
cost; it runs sharded (``workflow/rules/robustness.smk``), locally or on a cluster
(``workflow/profiles/slurm``).

The papers' robustness claims are decided on it by a criterion fixed first,
``data/robustness/power.yaml`` (:mod:`replicate.robustness.power`; criteria.yaml record
``robustness_power``): each of the m = 10 rows of its family is a one-sided exact binomial
test at family-wise alpha 0.05 (Bonferroni: 0.005 per test). A robust row is shown iff the
one-sided Clopper-Pearson lower bound ``<c>_p_stable_lower`` is >= 0.95; a not-robust row
iff the upper bound ``<c>_p_stable_upper`` is <= 0.99. The default N (248) is that file's,
from its power calculation (power 0.8 at P = 0.99 for the robust test, at P = 0.95 for the
not-robust one), recomputed and checked by ``validate``, never taken from a result.
"""
from replicate.registry import Entry, Figure, Paper

PAPER = Paper(
    name="robustness",
    citation=(
        "Robustness Monte Carlo across the papers' controllers (a pseudo-paper of the registry: no "
        'publication).'
    ),
    pseudo=True,
    data_files=("published.yaml", "claims.yaml", "findings.yaml", "montecarlo.yaml", "power.yaml"),
    parameter_modules=("params", "power"),
    results=(
        Entry("robustness", "montecarlo", logs=("samples",), data=("montecarlo.yaml", "power.yaml"),
              options={
                  "n_samples": {"type": "integer", "minimum": 1, "maximum": 1000000,
                                "description": "plants sampled per controller (default: the criterion's N, "
                                               "data/robustness/power.yaml)"},
                  "n_shards": {"type": "integer", "minimum": 1, "maximum": 10000,
                               "description": "jobs the sweep is split into (results do not depend on it)"},
                  "seed": {"type": "integer", "minimum": 0, "description": "numpy default_rng seed"},
                  "controllers": {"type": "array", "minItems": 1, "uniqueItems": True, "items": {"type": "string"},
                                  "description": "subset of montecarlo.yaml's controllers to sweep"},
              },
              figures=(Figure("montecarlo", ("montecarlo",),
                              "Stability probability and cost distribution per controller over sampled plants"),),
              # one family of keys per controller of data/robustness/montecarlo.yaml: <controller>_<statistic>
              summary="""controllers *_alpha_max *_alpha_median *_alpha_min *_cost_max *_cost_median *_cost_p95
                         *_design_spread *_n *_n_stable *_nominal_alpha *_nominal_cost *_nominal_stable
                         *_p_stable *_p_stable_hi *_p_stable_lo *_p_stable_lower *_p_stable_upper"""),
    ),
)
