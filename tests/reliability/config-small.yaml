# The DAG of the reliability tests (interruption, determinism, bad inputs, lock): one paper,
# a result without simulation (model: compute + check + figure) and one with a sampled-loop
# simulation writing three MCAP logs (fig4, shortened to two periods), plus the report when
# replicate.report exists. Every other registered result of the paper is excluded at test
# time (reliability_support.small_config), so results added later do not lengthen it.
papers: [damaren2000]
options:
  damaren2000/fig4: {periods: 2}
