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
  - id: weight_basis_family
    where: data/forbes2011/parameters.yaml families.criterion
    decides: the primary pair (assumed-mode basis, weight family) of the unstated H2 weights (issue 29's rewrite of weight_family)
    committed_before:
      criterion: "afc3d7d"
      governs: [src/replicate/forbes2011/bases.py]
  - id: design_spread
    where: data/forbes2011/parameters.yaml design_spread
    decides: the near-optimal design set (members, start perturbation, J2 band, seed, claim design)
    committed_before:
      criterion: "1007822"
      governs: [src/replicate/forbes2011/results/design_spread.py]
  - id: near_optimal
    where: data/forbes2011/parameters.yaml near_optimal
    decides: the registered near-optimal set of the weight calibration (tolerance, points, seed, predictions_on), and so each prediction's calibration spread, the member-by-member orderings and the members a claim may name (issue 27, item 4)
    committed_before:
      criterion: "fc7dfc5"
      governs: [src/replicate/forbes2011/near_optimal.py]
  - id: near_optimal_sampler
    where: data/forbes2011/parameters.yaml near_optimal.sampler
    decides: the sampler of the near-optimal set (sobol_local, axis_scale 2), after the registered +-1 decade box held no member
    committed_before:
      criterion: "9681da2"
      governs: [data/forbes2011/near_optimal.yaml]
    process_deviation: >-
      Revised after a run. The first registered sample (fc7dfc5: sobol, +-1 decade, 16384
      points) was drawn on 2026-12-24 and stored as drawn (92651f7): no point within 10 % of
      J*. The sampler was then changed to sobol_local (9681da2, 2026-12-24), a box defined by
      the fit's own curvature; what had been read before the change (the first sample's
      objectives and three predictions: member 0, the best sample point and member 0 with
      c_v x 10) is listed in parameters.yaml near_optimal.sampler. Tolerance, points, seed and
      predictions_on are those fixed first.
  - id: time_response_readings
    where: data/forbes2011/published.yaml
    decides: the thresholds of issue 29's time-response rows (table2_n45_tip_identical, table2_n45_rate_identical, table2_n45_settling_close, twolink_decoupled_residual_x_vibration, twolink_ritz_full_same_time, twolink_full_beats_decoupled_time), readings of the paper's words ('almost identical', 'residual vibration', 'essentially the same', 'outperforms significantly'), and the primary reading of claims.yaml n45_almost_identical
    committed_before:
      criterion: "7cd1638"
      governs: [src/replicate/forbes2011/time_response.py]
