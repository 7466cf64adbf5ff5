# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.near_optimal (issue 27, item 4;
# criterion: parameters.yaml near_optimal). Member 0 is the fitted optimum (parameters.yaml h2).
calibration: H2 weights (sigma_d, q_p, q_v) fitted to the printed controller features
  (weight_fit, u = tau)
coordinates:
- sigma_d
- q_p
- q_v
sampler:
  tolerance: 0.1
  sampler: sobol
  domain_decades: 1.0
  points: 1024
  seed: 27
  predictions_on: 1024
points_evaluated: 1024
n_members: 3
objective_optimum: 222.82293102068266
member_objective:
- 222.82293102068266
- 233.68234166762372
- 237.31044990882128
member_weights:
- sigma_d: 9.99454602
  q_p: 426.995453
  q_v: 4.03756103
- sigma_d: 9.742018118093979
  q_p: 396.0148949117621
  q_v: 6.163106011405968
- sigma_d: 10.816309624336645
  q_p: 419.2236958894322
  q_v: 2.3479404544268503
member_sample:
- null
- 620
- 982
edges: []
members:
  hybrid_g1star_pm_deg:
  - 81.94218202286375
  - 83.32212144478787
  - 76.60129717523623
  hybrid_g1star_pm_freq:
  - 8.189383543079947
  - 8.189031472616348
  - 8.190406814978353
  hybrid_g1star_gm_db:
  - 2.5744385293017458
  - 2.26880166950136
  - 3.2766513497226804
  hybrid_g1_gm_db:
  - 8.92071959864866
  - 8.320986150739445
  - 10.373231219628448
  hybrid_g1_gm_freq:
  - 18.054198816327315
  - 18.127593241374424
  - 17.829941945518044
  hybrid_J_relative:
  - 0.9943041184631373
  - 0.993914487586768
  - 0.9944170694271627
spread:
  hybrid_g1star_pm_deg:
  - 76.60129717523623
  - 83.32212144478787
  hybrid_g1star_pm_freq:
  - 8.189031472616348
  - 8.190406814978353
  hybrid_g1star_gm_db:
  - 2.26880166950136
  - 3.2766513497226804
  hybrid_g1_gm_db:
  - 8.320986150739445
  - 10.373231219628448
  hybrid_g1_gm_freq:
  - 17.829941945518044
  - 18.127593241374424
  hybrid_J_relative:
  - 0.993914487586768
  - 0.9944170694271627
