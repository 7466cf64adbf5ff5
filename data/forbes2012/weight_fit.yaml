# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.weight_fit (one scaling per run; objective:
# FIT_TARGETS there, sum of squared scaled residuals). Copied into parameters.yaml: h2 (primary) and scaling.other_*.
tau:
  scaling: tau
  sigma_d: 9.994546019248972
  q_p: 426.9954530069201
  q_v: 4.037561025513573
  objective: 222.82293114580318
  evaluations: 940
  near_optimum_points: 84
  residuals:
    h2_g1star_gm_db: 5.4176019686071974
    h2_g1star_gm_freq: -2.022880024820103
    h2_g1star_pm_deg: 6.449734707406154
    h2_g1star_pm_freq: -3.982359359124791
    h2_controller_peak_mode1_freq: 3.808098771980111
    h2_controller_peak_mode2_freq: 1.333766494348161
    h2_controller_min_phase_deg: 7.009512538399643
    hybrid_controller_peak_mode1_freq: 3.833717448889347
    hybrid_controller_peak_mode2_freq: 1.3658668821481474
    hybrid_controller_min_phase_deg: 6.745780618182538
    hybrid_rolloff: 0.0
    hybrid_g1_pm_deg: -2.1070928437091396
    hybrid_g1_pm_freq: 0.004363105871626176
  features:
    h2_g1star_gm_db: 7.808800984303598
    h2_g1star_gm_freq: 24.00874705016209
    h2_g1star_pm_deg: 62.49946941481231
    h2_g1star_pm_freq: 120.97091393747577
    hybrid_g1_gm_db: 8.920719553077433
    hybrid_g1_gm_freq: 18.054198822064095
    hybrid_g1_pm_deg: 60.08581431258172
    hybrid_g1_pm_freq: 8.100706853991543
    hybrid_g1star_gm_db: 2.574438506394773
    hybrid_g1star_gm_freq: 18.926446807083394
    hybrid_g1star_pm_deg: 81.94218216942292
    hybrid_g1star_pm_freq: 8.18938354318955
    h2_controller_peak_mode1_freq: 23.710891625580626
    h2_controller_peak_mode2_freq: 70.55150897093272
    hybrid_controller_peak_mode1_freq: 23.74128316979319
    hybrid_controller_peak_mode2_freq: 70.66483643288325
    h2_controller_min_phase_deg: -64.90487461600357
    hybrid_controller_min_phase_deg: -31.271096909087312
    hybrid_rolloff: 0.31588535390866507
    hybrid_J_relative: 0.9943041184629918
  prediction_spread:
    hybrid_g1star_pm_deg:
    - 79.36615995301563
    - 87.47859029548631
    hybrid_g1star_pm_freq:
    - 8.188180390280376
    - 8.189805153699313
    hybrid_g1star_gm_db:
    - 1.8551469581671656
    - 2.8147869894897037
    hybrid_g1_gm_db:
    - 7.4686851051062755
    - 9.421047550905344
    hybrid_g1_gm_freq:
    - 17.98355012518165
    - 18.224788236415264
    hybrid_J_relative:
    - 0.9934445551947176
    - 0.9943328769834198
tau_over_J_theta:
  scaling: tau_over_J_theta
  sigma_d: 107.6355851799243
  q_p: 2233.8962192734007
  q_v: 6.075581259583735
  objective: 212.6784914870535
  evaluations: 784
  near_optimum_points: 85
  residuals:
    h2_g1star_gm_db: 5.54787778386731
    h2_g1star_gm_freq: -2.142059098207142
    h2_g1star_pm_deg: 6.445947756738253
    h2_g1star_pm_freq: -3.7346722529650678
    h2_controller_peak_mode1_freq: 3.801694102752795
    h2_controller_peak_mode2_freq: 1.333766494348161
    h2_controller_min_phase_deg: 6.174646284305966
    hybrid_controller_peak_mode1_freq: 3.840122118116656
    hybrid_controller_peak_mode2_freq: 1.3401865719081623
    hybrid_controller_min_phase_deg: 0.9551969976034258
    hybrid_rolloff: 0.0
    hybrid_g1_pm_deg: 5.0
    hybrid_g1_pm_freq: 5.0
  features:
    h2_g1star_gm_db: 7.873938891933655
    h2_g1star_gm_freq: 23.951588393848652
    h2_g1star_pm_deg: 62.49189551347651
    h2_g1star_pm_freq: 121.57165939005408
    hybrid_g1_gm_db: 30.810491308859934
    hybrid_g1_gm_freq: 14.45774155945972
    hybrid_g1_pm_deg: null
    hybrid_g1_pm_freq: null
    hybrid_g1star_gm_db: 26.762329749131712
    hybrid_g1star_gm_freq: 18.54460699773691
    hybrid_g1star_pm_deg: null
    hybrid_g1star_pm_freq: null
    h2_controller_peak_mode1_freq: 23.70329982032321
    h2_controller_peak_mode2_freq: 70.55150897093272
    hybrid_controller_peak_mode1_freq: 23.748887140537864
    hybrid_controller_peak_mode2_freq: 70.57415991423696
    h2_controller_min_phase_deg: -73.25353715694034
    hybrid_controller_min_phase_deg: -60.22401501198287
    hybrid_rolloff: 0.08155807147208731
    hybrid_J_relative: 0.9990717593006193
  prediction_spread:
    hybrid_g1star_gm_db:
    - 24.75081515431365
    - 27.97717726640046
    hybrid_g1_gm_db:
    - 29.400226469247336
    - 30.88739779270152
    hybrid_g1_gm_freq:
    - 12.375784056236311
    - 17.000591681348645
    hybrid_J_relative:
    - 0.9989619074416878
    - 0.9990786405440305
