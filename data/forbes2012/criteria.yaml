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
  - id: near_optimal
    where: data/forbes2012/parameters.yaml near_optimal
    decides: the registered near-optimal set of the H2 weight fit (tolerance, sampler, points, seed), and so each prediction's calibration spread and the members a claim may name (issue 27, item 4)
    committed_before:
      criterion: "fc7dfc5"
      governs: [src/replicate/forbes2012/near_optimal.py]
  - id: near_optimal_domain
    where: data/forbes2012/parameters.yaml near_optimal.domain_decades
    decides: the domain of the near-optimal sample (+-0.25 decade), after the registered +-1 decade held 2 of 1024 points
    committed_before:
      criterion: "0ab7bc0"
      governs: [data/forbes2012/near_optimal.yaml]
    process_deviation: >-
      Revised after a run. The first registered sample (fc7dfc5, +-1 decade) was drawn on
      2026-12-24 and stored as drawn (0ddb1b4, 3 members: the optimum and 2 of 1024 points).
      The domain was then narrowed to +-0.25 decade (0ab7bc0, 2026-12-24) on that count alone,
      before any prediction of either sample was read, and the set redrawn (26 members). The
      tolerance, sampler, points and seed are those fixed first.
  - id: link_solutions
    where: data/forbes2012/parameters.yaml link_solutions
    decides: every solution of the link calibration in a stated box (the multi-start's box, starts and thresholds, the hub inertias searched) and which one is the primary (issue 30, item 3)
    committed_before:
      criterion: "75d93e6"
      governs: [src/replicate/forbes2012/link_solutions.py]
