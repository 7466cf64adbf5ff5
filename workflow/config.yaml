# WHAT to build: which papers and results, horizons, seeds. No physics here
# (published parameters and open choices live in data/<paper>/parameters.yaml).
papers: [damaren2000, forbes2011, forbes2012, robustness, synthesis]
# "paper/result" entries to leave out of the DAG
exclude: []
# per-result options, passed to compute(); each result documents its own
options:
  damaren2000/fig4: {periods: 5}
  damaren2000/fig6: {periods: 5}
  # N plants per controller, K shards (jobs), seed: data/robustness/montecarlo.yaml
  robustness/montecarlo: {n_samples: 100, n_shards: 2, seed: 20001217}
