# Criteria fixed first (issue 27, item 7; format and rule: src/replicate/criteria.py,
# docs/formats.md "Criteria fixed first"). validate holds each record to git log.
criteria:
  - id: mu_cr_tolerance
    where: data/damaren2000/published.yaml
    decides: the tolerance of the Table 2 mu_cr rows until issue 28 (twice the in-sample residual standard deviation of the zeta fit; superseded by mu_cr_tolerance_loo, kept as the record)
    committed_before:
      criterion: "01e3cdf"
      governs: [src/replicate/damaren2000/table2.py, src/replicate/damaren2000/results/table2.py]
    process_deviation: >-
      Not fixed first. The published rows say the rule was "decided before applying it", but
      the zeta fit to rows 1-5 and its mu_cr predictions were committed first, in 2c6351d
      (2026-12-14 17:11); the rule and its code were committed in 01e3cdf (2026-12-14 22:25).
  - id: near_optimal
    where: data/damaren2000/parameters.yaml near_optimal
    decides: the registered near-optimal set of the modal-damping fit (tolerance, the interval sampler, domain, points), and so the calibration spread of Table 2 rows 6-10 (issue 27, item 4)
    committed_before:
      criterion: "fc7dfc5"
      governs: [src/replicate/damaren2000/results/near_optimal.py]
  - id: agreement_quite_good
    where: data/damaren2000/parameters.yaml choices.agreement_quite_good
    decides: the reading of "the agreement is quite good" (|mu_cr - mu*| <= 0.1 in every Table 2 row), and so the verdict of claim agreement_quite_good
    committed_before:
      criterion: "c1bccbe"
      governs: [src/replicate/damaren2000/agreement.py]
  - id: mu_cr_tolerance_loo
    where: data/damaren2000/parameters.yaml choices.mu_cr_tolerance_rule
    decides: the tolerance of the Table 2 mu_cr rows (twice the rms leave-one-out error of the zeta fit on rows 1-5), replacing mu_cr_tolerance
    committed_before:
      criterion: "429ca70"
      governs: [src/replicate/damaren2000/cross_validation.py]
  - id: friction_range
    where: data/damaren2000/parameters.yaml choices.friction_range
    decides: the admissible friction b1 = b3 of every friction-dependent claim (0.2 to 5 times 2e-3 N m s/rad, a 5-point log grid; friction off inadmissible) and when such a claim is 'depends'
    committed_before:
      criterion: "0861b00"
      governs: [src/replicate/damaren2000/friction.py]
