# WHAT to build: which papers and results, horizons, seeds. No physics here
# (published parameters and open choices live in data/<paper>/parameters.yaml).
papers: [damaren2000, forbes2011, forbes2012, robustness, synthesis]
# "paper/result" entries to leave out of the DAG
exclude: []
# per-result options, passed to compute(); each result documents its own
options:
  damaren2000/fig4: {periods: 5}
  damaren2000/fig6: {periods: 5}
  # K shards (jobs), seed: data/robustness/montecarlo.yaml. No n_samples: the default N is the
  # robustness criterion's (data/robustness/power.yaml, N = 248 from its power calculation);
  # an n_samples here would override it (a cluster run), and the rows' power with it
  robustness/montecarlo: {n_shards: 2, seed: 20001217}
