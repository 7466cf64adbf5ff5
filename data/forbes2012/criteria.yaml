# Criteria fixed first (issue 27, item 7; format and rule: src/replicate/criteria.py,
# docs/formats.md "Criteria fixed first"). validate holds each record to git log.
criteria:
  - id: input_scaling
    where: data/forbes2012/parameters.yaml scaling
    decides: the primary input scaling (u = tau or u = tau / J_theta, errata E5)
    committed_before:
      criterion: "c58c3a6"
      governs: [src/replicate/forbes2012/weight_fit.py, data/forbes2012/weight_fit.yaml]
    process_deviation: >-
      Not shown fixed first. The criterion ("written before the weight fit was run") was
      committed in c58c3a6 (2026-12-14 22:46) together with the fitting code it governs
      (weight_fit.py), so git cannot order them; the fit's stored results (weight_fit.yaml)
      were first committed after it, in e4913b3 (2026-12-14 22:56).
  - id: weight_fit_spread
    where: src/replicate/forbes2012/weight_fit.py SPREAD_TOLERANCE
    decides: the near-optimal set of the weight fit (objective within SPREAD_TOLERANCE of the optimum) and so each prediction's spread
    committed_before:
      criterion: "c58c3a6"
      governs: [data/forbes2012/weight_fit.yaml]
