# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2011.near_optimal (do not edit: the
# result forbes2011/near_optimal refuses this file when parameters.yaml near_optimal or the primary
# family's weights change). The near-optimal set of the weight calibration (issue 27, item 4):
# member 0 is the optimum, carried over; members in Sobol order; members beyond predictions_on have
# no predictions (null).
calibration: 'forbes2011/calibration: the five log weights of the primary family ''torque + rate noise + position noise''
  (sigma_1 = 1; parameters.yaml families.sets); objective 0.5 x the sum of squared calibration.residuals (relative J2 error
  at the five printed Table 2 controllers and 0.1 x the stationarity conditions), the cost least_squares minimizes; domain:
  log10 weights within +- domain_decades of member 0, clipped to calibration.BOUNDS (natural log) in log10'
coordinates: [sigma_2, sigma_3, c_p, c_v, r]
sampler: {tolerance: 0.1, sampler: sobol, domain_decades: 1.0, points: 16384, seed: 27, predictions_on: 16}
points_evaluated: 16384
n_members: 1
objective_optimum: 0.00028750523543966545
member_objective: [0.00028750523543966545]
member_weights:
- {sigma_2: 0.72795, sigma_3: 0.7237, c_p: 3.5754, c_v: 0.00091188, r: 0.011448}
member_sample: [null]
edges: [c_v]
members:
  J2_ritz_1: [2.825623119946985]
  J2_ritz_2: [2.825623119946985]
  J2_ritz_3: [2.801001570358167]
  J2_ritz_4: [2.801001570358167]
  J2_ritz_5: [2.800206598684512]
  J2_third_order: [2.800333802352082]
  J2_full_order: [2.799471257625584]
  J2_h2: [2.794695421316494]
  h2_is_spr: [false]
  J2_at_published_1: [2.922853214714363]
  J2_at_published_2: [2.8349650906067705]
  J2_at_published_3: [2.8228148809031954]
  J2_at_published_4: [2.8293468733900613]
  J2_at_published_5: [2.8225509584428297]
spread:
  J2_ritz_1: [2.825623119946985, 2.825623119946985]
  J2_ritz_2: [2.825623119946985, 2.825623119946985]
  J2_ritz_3: [2.801001570358167, 2.801001570358167]
  J2_ritz_4: [2.801001570358167, 2.801001570358167]
  J2_ritz_5: [2.800206598684512, 2.800206598684512]
  J2_third_order: [2.800333802352082, 2.800333802352082]
  J2_full_order: [2.799471257625584, 2.799471257625584]
  J2_h2: [2.794695421316494, 2.794695421316494]
  h2_is_spr: null
  J2_at_published_1: [2.922853214714363, 2.922853214714363]
  J2_at_published_2: [2.8349650906067705, 2.8349650906067705]
  J2_at_published_3: [2.8228148809031954, 2.8228148809031954]
  J2_at_published_4: [2.8293468733900613, 2.8293468733900613]
  J2_at_published_5: [2.8225509584428297, 2.8225509584428297]
sample_diagnostics:
  objective_ratio_min: 1.337725171216946
  objective_ratio_min_sample: 8981
  objective_ratio_min_weights: {sigma_2: 0.836889629376782, sigma_3: 0.8875002729689209, c_p: 3.0725695318892337, c_v: 0.0009118819655545166,
    r: 0.0025913372425815633}
  objective_ratio_quantiles: {'0.001': 15.821686116617922, '0.01': 58.973719916257714, '0.1': 510.9390699484056, '0.5': 8518.868575752243}
  non_finite: 0
  clipped_to_lower_bound: {sigma_2: 0, sigma_3: 0, c_p: 0, c_v: 8192, r: 0}
  clipped_to_upper_bound: {sigma_2: 0, sigma_3: 0, c_p: 2051, c_v: 0, r: 0}
numerics: OpenBLAS 0.3.30/0.3.31.188.0 Haswell (1 thread) / SIMD X86_V3+X86_V4+AVX512_ICL
