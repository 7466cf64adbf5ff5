# Criteria fixed first (issue 27, item 7; format and rule: src/replicate/criteria.py,
# docs/formats.md "Criteria fixed first"). validate holds each record to git log.
criteria:
  - id: weight_family
    where: data/forbes2011/parameters.yaml families.criterion
    decides: the primary weight family of the unstated H2 weights (a choice)
    committed_before:
      criterion: "975be0d"
      governs: [src/replicate/forbes2011/calibration.py, src/replicate/forbes2011/families.py]
    process_deviation: >-
      Not fixed first. The weights had been fitted and their behaviour recorded before the
      criterion was committed: 0dea067 (2026-12-14 17:26) added the calibration and the fitted
      weights; 812f6e3 (2026-12-14 17:49) refitted them with a tip-force disturbance and
      recorded (weights_sensitivity) that the H2 optimum's SPR-ness depends on the weights.
      The criterion was committed in 975be0d (2026-12-14 22:48) together with the fits of all
      three families (families.py) and the choice it makes, so git cannot show that any part
      of it preceded the fits; the threshold of its point (5) was, by its own text, fixed
      after exploratory fits.
  - id: design_spread
    where: data/forbes2011/parameters.yaml design_spread
    decides: the near-optimal design set (members, start perturbation, J2 band, seed, claim design)
    committed_before:
      criterion: "1007822"
      governs: [src/replicate/forbes2011/results/design_spread.py]
