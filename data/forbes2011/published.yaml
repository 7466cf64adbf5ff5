# Forbes & Damaren 2011: every number the paper prints, single link and two link.
paper: forbes2011
entries:
- id: plant_order
  result: model
  key: plant_order
  quantity: plant order
  value: 6
  printed: six
  unit: ''
  source: Sec. 5.2 ('the plant has an order of six')
  kind: design input
  tolerance:
    abs: 0
    rel: 0
  reason: the discretization (2 elastic coordinates) is chosen to match
- id: pr_mu08
  result: model
  key: pr_at_mu08
  quantity: u -> rho_mu' PR at mu = 0.8
  value: true
  printed: passive
  unit: ''
  source: Sec. 3.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
- id: pr_mu1
  result: model
  key: pr_at_mu1
  quantity: u -> rho' PR at mu = 1
  value: false
  printed: not PR
  unit: ''
  source: Sec. 3.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
- id: table2_J2_published_params_n1
  result: table2
  key: J2_at_published
  index: 0
  quantity: J2 of the printed n=1 controller
  value: 2.9226
  printed: '2.9226'
  unit: ''
  source: Table 2, row 1
  kind: calibrated
  fit: forbes2011/calibration
  tolerance:
    abs: 0
    rel: 0.03
  reason: used to fit the unstated weights (result calibration); issue target 3 %
- id: table2_J2_published_params_n2
  result: table2
  key: J2_at_published
  index: 1
  quantity: J2 of the printed n=2 controller
  value: 2.8656
  printed: '2.8656'
  unit: ''
  source: Table 2, row 2
  kind: calibrated
  fit: forbes2011/calibration
  tolerance:
    abs: 0
    rel: 0.03
  reason: used to fit the unstated weights (result calibration); issue target 3 %
- id: table2_J2_published_params_n3
  result: table2
  key: J2_at_published
  index: 2
  quantity: J2 of the printed n=3 controller
  value: 2.8497
  printed: '2.8497'
  unit: ''
  source: Table 2, row 3
  kind: calibrated
  fit: forbes2011/calibration
  tolerance:
    abs: 0
    rel: 0.03
  reason: used to fit the unstated weights (result calibration); issue target 3 %
- id: table2_J2_published_params_n4
  result: table2
  key: J2_at_published
  index: 3
  quantity: J2 of the printed n=4 controller
  value: 2.8043
  printed: '2.8043'
  unit: ''
  source: Table 2, row 4
  kind: calibrated
  fit: forbes2011/calibration
  tolerance:
    abs: 0
    rel: 0.03
  reason: used to fit the unstated weights (result calibration); issue target 3 %
- id: table2_J2_published_params_n5
  result: table2
  key: J2_at_published
  index: 4
  quantity: J2 of the printed n=5 controller
  value: 2.7925
  printed: '2.7925'
  unit: ''
  source: Table 2, row 5
  kind: calibrated
  fit: forbes2011/calibration
  tolerance:
    abs: 0
    rel: 0.03
  reason: used to fit the unstated weights (result calibration); issue target 3 %
- id: table2_J2_optimized_n1
  result: table2
  key: J2_optimized
  index: 0
  quantity: re-optimized J2, n=1
  value: 2.9226
  printed: '2.9226'
  unit: ''
  source: Table 2, row 1
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  reason: 'not a calibration input: the weights were fitted to J2 at the printed parameters, not to the optima; 3 %'
- id: table2_spr_n1
  result: table2
  key: spr_certified
  index: 0
  quantity: n=1 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: frequency sweep on an independent grid and KYP LMI
- id: table2_J2_optimized_n2
  result: table2
  key: J2_optimized
  index: 1
  quantity: re-optimized J2, n=2
  value: 2.8656
  printed: '2.8656'
  unit: ''
  source: Table 2, row 2
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  reason: 'not a calibration input: the weights were fitted to J2 at the printed parameters, not to the optima; 3 %'
- id: table2_spr_n2
  result: table2
  key: spr_certified
  index: 1
  quantity: n=2 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: frequency sweep on an independent grid and KYP LMI
- id: table2_J2_optimized_n3
  result: table2
  key: J2_optimized
  index: 2
  quantity: re-optimized J2, n=3
  value: 2.8497
  printed: '2.8497'
  unit: ''
  source: Table 2, row 3
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  reason: 'not a calibration input: the weights were fitted to J2 at the printed parameters, not to the optima; 3 %'
- id: table2_spr_n3
  result: table2
  key: spr_certified
  index: 2
  quantity: n=3 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: frequency sweep on an independent grid and KYP LMI
- id: table2_J2_optimized_n4
  result: table2
  key: J2_optimized
  index: 3
  quantity: re-optimized J2, n=4
  value: 2.8043
  printed: '2.8043'
  unit: ''
  source: Table 2, row 4
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  reason: 'not a calibration input: the weights were fitted to J2 at the printed parameters, not to the optima; 3 %'
- id: table2_spr_n4
  result: table2
  key: spr_certified
  index: 3
  quantity: n=4 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: frequency sweep on an independent grid and KYP LMI
- id: table2_J2_optimized_n5
  result: table2
  key: J2_optimized
  index: 4
  quantity: re-optimized J2, n=5
  value: 2.7925
  printed: '2.7925'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  reason: 'not a calibration input: the weights were fitted to J2 at the printed parameters, not to the optima; 3 %'
- id: table2_spr_n5
  result: table2
  key: spr_certified
  index: 4
  quantity: n=5 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: frequency sweep on an independent grid and KYP LMI
- id: table2_Kp_n1
  result: table2
  key: Kp_optimized
  index: 0
  quantity: Kp, n=1
  value: 2.1565
  printed: '2.1565'
  unit: N/m
  source: Table 2, row 1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_a_n1
  result: table2
  key: a_optimized
  index: 0
  quantity: a, n=1
  value: 67.5816
  printed: '67.5816'
  unit: 1/s
  source: Table 2, row 1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h1_n1
  result: table2
  key: h_optimized
  index:
  - 0
  - 0
  quantity: h_1, n=1
  value: 147.0903
  printed: '147.0903'
  unit: ''
  source: Table 2, row 1
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_Kp_n2
  result: table2
  key: Kp_optimized
  index: 1
  quantity: Kp, n=2
  value: 3.0366
  printed: '3.0366'
  unit: N/m
  source: Table 2, row 2
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_a_n2
  result: table2
  key: a_optimized
  index: 1
  quantity: a, n=2
  value: 51.5546
  printed: '51.5546'
  unit: 1/s
  source: Table 2, row 2
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h1_n2
  result: table2
  key: h_optimized
  index:
  - 1
  - 0
  quantity: h_1, n=2
  value: 154.7238
  printed: '154.7238'
  unit: ''
  source: Table 2, row 2
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h2_n2
  result: table2
  key: h_optimized
  index:
  - 1
  - 1
  quantity: h_2, n=2
  value: -6.8859
  printed: '-6.8859'
  unit: ''
  source: Table 2, row 2
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_Kp_n3
  result: table2
  key: Kp_optimized
  index: 2
  quantity: Kp, n=3
  value: 3.1642
  printed: '3.1642'
  unit: N/m
  source: Table 2, row 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_a_n3
  result: table2
  key: a_optimized
  index: 2
  quantity: a, n=3
  value: 57.5076
  printed: '57.5076'
  unit: 1/s
  source: Table 2, row 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h1_n3
  result: table2
  key: h_optimized
  index:
  - 2
  - 0
  quantity: h_1, n=3
  value: 157.9529
  printed: '157.9529'
  unit: ''
  source: Table 2, row 3
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h2_n3
  result: table2
  key: h_optimized
  index:
  - 2
  - 1
  quantity: h_2, n=3
  value: 5.623
  printed: '5.6230'
  unit: ''
  source: Table 2, row 3
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h3_n3
  result: table2
  key: h_optimized
  index:
  - 2
  - 2
  quantity: h_3, n=3
  value: 36.975
  printed: '36.9750'
  unit: ''
  source: Table 2, row 3
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_Kp_n4
  result: table2
  key: Kp_optimized
  index: 3
  quantity: Kp, n=4
  value: 3.5218
  printed: '3.5218'
  unit: N/m
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_a_n4
  result: table2
  key: a_optimized
  index: 3
  quantity: a, n=4
  value: 33.1138
  printed: '33.1138'
  unit: 1/s
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h1_n4
  result: table2
  key: h_optimized
  index:
  - 3
  - 0
  quantity: h_1, n=4
  value: 124.4998
  printed: '124.4998'
  unit: ''
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h2_n4
  result: table2
  key: h_optimized
  index:
  - 3
  - 1
  quantity: h_2, n=4
  value: 69.1437
  printed: '69.1437'
  unit: ''
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h3_n4
  result: table2
  key: h_optimized
  index:
  - 3
  - 2
  quantity: h_3, n=4
  value: 64.4481
  printed: '64.4481'
  unit: ''
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h4_n4
  result: table2
  key: h_optimized
  index:
  - 3
  - 3
  quantity: h_4, n=4
  value: -5.0075
  printed: '-5.0075'
  unit: ''
  source: Table 2, row 4
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_Kp_n5
  result: table2
  key: Kp_optimized
  index: 4
  quantity: Kp, n=5
  value: 3.4857
  printed: '3.4857'
  unit: N/m
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_a_n5
  result: table2
  key: a_optimized
  index: 4
  quantity: a, n=5
  value: 42.2523
  printed: '42.2523'
  unit: 1/s
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: optimizer output; 5 % for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h1_n5
  result: table2
  key: h_optimized
  index:
  - 4
  - 0
  quantity: h_1, n=5
  value: 122.7959
  printed: '122.7959'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h2_n5
  result: table2
  key: h_optimized
  index:
  - 4
  - 1
  quantity: h_2, n=5
  value: 48.5093
  printed: '48.5093'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h3_n5
  result: table2
  key: h_optimized
  index:
  - 4
  - 2
  quantity: h_3, n=5
  value: 53.7782
  printed: '53.7782'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h4_n5
  result: table2
  key: h_optimized
  index:
  - 4
  - 3
  quantity: h_4, n=5
  value: 16.5547
  printed: '16.5547'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_h5_n5
  result: table2
  key: h_optimized
  index:
  - 4
  - 4
  quantity: h_5, n=5
  value: 47.2096
  printed: '47.2096'
  unit: ''
  source: Table 2, row 5
  kind: prediction
  tolerance:
    abs: 1.0
    rel: 0.05
  reason: optimizer output; 5 % (1 absolute for near-zero h) for a flat landscape
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized optimum under the calibrated weights lies elsewhere; the printed parameters
    are evaluated in J2_at_published'
- id: table2_dc_gain_n5
  result: table2
  key: dc_gain_db_optimized
  index: 4
  quantity: controller DC gain, n=5
  value: 10.0
  printed: approximately 10 dB
  unit: dB
  source: Sec. 5.2
  kind: prediction
  tolerance:
    abs: 3.0
    rel: 0
  reason: '''approximately 10 dB'': +-3 dB'
- id: table2_monotone
  result: table2
  key: J2_nonincreasing
  quantity: J2 does not increase with n
  value: true
  printed: decreasing 2.9226 ... 2.7925
  unit: ''
  source: Table 2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: ordering of the designs
- id: third_order_J2
  result: third_order
  key: J2
  quantity: J2, third-order SPR controller
  value: 2.8293
  printed: '2.8293'
  unit: ''
  source: Sec. 5.1.1
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0.03
  reason: not a calibration input; a re-optimized design may be better than printed (le) within 3 %
- id: third_order_spr
  result: third_order
  key: spr_certified
  quantity: third-order controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
- id: third_order_dc
  result: third_order
  key: dc_gain_db
  quantity: third-order DC gain
  value: 10.0
  printed: approximately 10 dB
  unit: dB
  source: Sec. 5.2
  kind: prediction
  tolerance:
    abs: 3.0
    rel: 0
  reason: '''approximately 10 dB'': +-3 dB'
- id: full_order_J2
  result: full_order
  key: J2
  quantity: J2, full-order SPR controller
  value: 2.8049
  printed: '2.8049'
  unit: ''
  source: Sec. 5.3.1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.03
  reason: not a calibration input; 3 %
- id: full_order_spr
  result: full_order
  key: spr_certified
  quantity: full-order controller SPR
  value: true
  printed: SPR by construction
  unit: ''
  source: Sec. 5.3
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
- id: full_order_dc
  result: full_order
  key: dc_gain_db
  quantity: full-order DC gain
  value: 10.0
  printed: approximately 10 dB
  unit: dB
  source: Sec. 5.3.1
  kind: prediction
  tolerance:
    abs: 3.0
    rel: 0
  reason: '''approximately 10 dB'': +-3 dB'
- id: h2_not_spr
  result: h2_optimal
  key: is_spr
  quantity: unconstrained H2 controller is SPR
  value: false
  printed: not SPR
  unit: ''
  source: Sec. 4
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
  deviation: 'Under the calibrated weights (tip-force family, the only family that keeps the printed J2 trend) the unconstrained H2 controller is SPR (Re g > 0 on 1e-4..1e7 rad/s, KYP certificate in modal
    coordinates) and stable over the whole tip-mass/EI map. Under the position-noise weight set of the calibration search (J2 within 1.1 %, trend lost) it is not SPR (Re g(j 40 rad/s) = -3.8) and unstable
    in 159 of 225 cells, as the paper says: the claim is a property of the unstated weights (result weights_sensitivity).'
- id: h2_lower_bound
  result: h2_optimal
  key: J2
  quantity: unconstrained H2 optimum at most the best printed SPR J2 (+3 % calibration level)
  value: 2.7925
  printed: 2.7925 (best SPR, Table 2)
  unit: ''
  source: Sec. 4 / Table 2
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0.03
  reason: the lower bound holds against our own SPR designs (values optimized_not_worse / the report); against the printed 2.7925 only up to the 3 % calibration level
- id: table2_not_worse
  result: table2
  key: optimized_not_worse_than_published
  quantity: re-optimized J2 <= J2 of the printed controller (same weights), every n
  value: true
  printed: '-'
  unit: ''
  source: Table 2 (issue requirement)
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights the re-optimization starts from the printed design
- id: ordering_h2_lowest
  result: ordering
  key: h2_below_every_spr_design
  quantity: unconstrained H2 J2 below every SPR design
  value: true
  printed: lower bound (Sec. 4)
  unit: ''
  source: Sec. 4
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
- id: ordering_ritz45_third
  result: ordering
  key: ritz_n4_n5_below_third_order
  quantity: Ritz n=4, 5 below the third-order design
  value: true
  printed: reduced more than the controller of Section 5.1
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
  deviation: 'Ritz n = 5 (2.7722) is below the third-order design (2.7745); n = 4 (2.7915) is not: under the calibrated weights no start lowers the n = 4 optimum below the n = 3 value, so h_4 adds nothing,
    while the third-order parameterization (any Hurwitz cubic) is richer than Ritz n = 3 and 4 with one pole.'
- id: ordering_full_third
  result: ordering
  key: full_order_below_third_order
  quantity: full-order J2 below third-order J2
  value: true
  printed: 2.8049 < 2.8293
  unit: ''
  source: Secs. 5.1.1, 5.3.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: boolean
  deviation: 'Our full-order optimum 2.8039 is within 0.04 % of the printed 2.8049, but our third-order optimum 2.7745 (started from the re-optimized Ritz n = 3 design, which eq. (5) contains) is better
    than the printed 2.8293: the paper''s third-order run stopped at a poorer local minimum.'
- id: ordering_near_2_8
  result: ordering
  key: all_spr_designs_near_2_8
  quantity: all SPR designs in the range J2 = 2.8
  value: true
  printed: in the range of J2 = 2.8
  unit: ''
  source: Sec. 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: '''in the range of 2.8'' read as |J2 - 2.8| < 0.15'
- id: table1_L
  result: model
  key: table1
  index: 0
  quantity: 'Table 1: L'
  value: 1.0
  printed: '1'
  unit: m
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_m
  result: model
  key: table1
  index: 1
  quantity: 'Table 1: m'
  value: 1.0
  printed: '1'
  unit: kg
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_E
  result: model
  key: table1
  index: 2
  quantity: 'Table 1: E'
  value: 70000000000.0
  printed: 70 x 10^9
  unit: Pa
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_I
  result: model
  key: table1
  index: 3
  quantity: 'Table 1: I'
  value: 5.0e-11
  printed: 5 x 10^-11
  unit: m^4
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_J_hub
  result: model
  key: table1
  index: 4
  quantity: 'Table 1: J_hub'
  value: 0.0003125
  printed: 3.125 x 10^-4
  unit: kg m^2
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_m_tip
  result: model
  key: table1
  index: 5
  quantity: 'Table 1: m_tip'
  value: 1.5
  printed: '1.5'
  unit: kg
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_h
  result: model
  key: table1
  index: 6
  quantity: 'Table 1: h'
  value: 0.075
  printed: '75'
  unit: m
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_w
  result: model
  key: table1
  index: 7
  quantity: 'Table 1: w'
  value: 0.002
  printed: '2'
  unit: m
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
- id: table1_m_hub
  result: model
  key: table1
  index: 8
  quantity: 'Table 1: m_hub'
  value: 1.0
  printed: '1'
  unit: kg
  source: Table 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-12
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
# ---- two-link part (Sec. 3.1, Table 3, Sec. 6, Table 4); ids prefixed twolink_/table4_ ----
- id: twolink_table3_L
  result: twolink_model
  key: input_L
  quantity: Table 3 L
  value: 0.5
  printed: '0.5'
  unit: m
  source: Table 3, L1 = L2
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_m_link
  result: twolink_model
  key: input_m_link
  quantity: Table 3 m_link
  value: 0.3375
  printed: '0.3375'
  unit: kg
  source: Table 3, m1 = m2
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_E
  result: twolink_model
  key: input_E
  quantity: Table 3 E
  value: 70000000000.0
  printed: 70 x 10^9
  unit: Pa
  source: Table 3, E1 = E2
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_h
  result: twolink_model
  key: input_h
  quantity: Table 3 h
  value: 0.05
  printed: '50'
  unit: m
  source: Table 3, link height (mm)
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_w
  result: twolink_model
  key: input_w
  quantity: Table 3 w
  value: 0.004
  printed: '4'
  unit: m
  source: Table 3, link base width (mm)
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_I
  result: twolink_model
  key: input_I
  quantity: Table 3 I
  value: 5.2083e-10
  printed: 5.2083 x 10^-10
  unit: m^4
  source: Table 3
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_m_tip1
  result: twolink_model
  key: input_m_tip1
  quantity: Table 3 m_tip1
  value: 0.5
  printed: '0.5'
  unit: kg
  source: Table 3, link 1 payload (motor 2)
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_J_tip1
  result: twolink_model
  key: input_J_tip1
  quantity: Table 3 J_tip1
  value: 0.0005
  printed: 5 x 10^-4
  unit: kg m^2
  source: Table 3
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_m_tip2
  result: twolink_model
  key: input_m_tip2
  quantity: Table 3 m_tip2
  value: 2.5
  printed: '2.5'
  unit: kg
  source: Table 3, link 2 payload
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_table3_J_tip2
  result: twolink_model
  key: input_J_tip2
  quantity: Table 3 J_tip2
  value: 0.0025
  printed: 2.5 x 10^-3
  unit: kg m^2
  source: Table 3
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check of data/forbes2011/twolink.yaml against the printed table
  compare: value
- id: twolink_theta_b
  result: twolink_model
  key: input_theta_b_deg
  quantity: final joint angles theta_b
  value:
  - -15.0
  - -30.0
  printed: '[-15, -30] deg'
  unit: deg
  source: Sec. 6
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check
  compare: value
- id: twolink_I_consistent
  result: twolink_model
  key: I_from_w_5mm
  quantity: I = h w^3/12 with w = 5 mm equals the printed I
  value: 5.2083e-10
  printed: 5.2083 x 10^-10
  unit: m^4
  source: Table 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.0001
  reason: printed to five significant digits
  compare: value
- id: twolink_I_from_printed_w
  result: twolink_model
  key: I_from_printed_w
  quantity: I = h w^3/12 with the printed w = 4 mm
  value: 5.2083e-10
  printed: 5.2083 x 10^-10
  unit: m^4
  source: Table 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.0001
  reason: the printed formula with the printed width must give the printed I
  deviation: 'Table 3 is inconsistent: h w^3/12 with w = 4 mm is 2.667e-10 m^4; w = 5 mm gives the printed I and, at rho =
    2700 kg/m^3, the printed link mass (errata forbes2011_twolink_table3_width). The model uses the printed I and m.'
  compare: value
- id: twolink_m_consistent
  result: twolink_model
  key: m_from_w_5mm
  quantity: link mass rho L h w with w = 5 mm, rho = 2700 kg/m^3
  value: 0.3375
  printed: '0.3375'
  unit: kg
  source: Table 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.0001
  reason: aluminium density (chosen, E = 70 GPa) reproduces the printed mass exactly with w = 5 mm
  compare: value
- id: twolink_tip_a
  result: twolink_model
  key: tip_theta_a
  quantity: tip position at theta_a
  value:
  - 1.0
  - 0.0
  printed: '[1, 0]^T m'
  unit: m
  source: Sec. 6
  kind: prediction
  tolerance:
    abs: 5.0e-05
    rel: 0
  reason: printed to four decimals (half a unit in the last digit)
  compare: value
- id: twolink_tip_b
  result: twolink_model
  key: tip_theta_b
  quantity: tip position at theta_b
  value:
  - 0.8365
  - -0.483
  printed: '[0.8365, -0.4830]^T m'
  unit: m
  source: Sec. 6
  kind: prediction
  tolerance:
    abs: 5.0e-05
    rel: 0
  reason: printed to four decimals (half a unit in the last digit)
  compare: value
- id: twolink_mu1_not_passive
  result: twolink_model
  key: mu1_not_passive
  quantity: u -> true tip rate (mu = 1) is not passive
  value: true
  printed: not passive
  source: Sec. 3.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: modal residues of the mu = 1 map are indefinite (ratio < -0.1)
  unit: ''
- id: twolink_mu08_passive_kyp
  result: twolink_model
  key: passivity_mu08_kyp_pr
  quantity: 'u -> mu-tip rate (mu = 0.8) passive: KYP (PR) certificate'
  value: true
  printed: passive when 0 <= mu < 1
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the paper states the mu-tip map is passive for mu < 1 (large payloads)
  deviation: 'For the finite-payload discretized arm the mu = 0.8 map is only nearly passive: every modal residue R_k = c_k
    b_k^T must be symmetric PSD for a lossless PR map, and the worst residue has min/max eigenvalue ratio -3.4e-3 (-2e-4 with
    a 10x payload: passivity holds in the large-payload limit of ref. [20]), so no KYP certificate exists (values passivity_mu08_residue_ratio_min,
    passivity_mu08_residue_ratio_min_payload_x10). The SPR designs still stabilize the nonlinear arm (twolink_tracking).'
  unit: ''
- id: twolink_mu08_nearly_passive
  result: twolink_model
  key: passivity_mu08_residue_ratio_min
  quantity: 'worst modal residue eigenvalue ratio, mu = 0.8 (0: exactly passive)'
  value: 0.0
  printed: passive (mu < 1)
  source: Sec. 3.1
  kind: prediction
  compare: ge
  tolerance:
    abs: 0.01
    rel: 0
  reason: within 1 % of passive (the large-payload approximation of ref. [20])
  unit: ''
- id: twolink_decoupled_J2
  result: twolink_decoupled
  key: J2
  quantity: J2, diagonal-decoupled MIMO SPR controller (6.1)
  value: 5538.3361
  printed: '5538.3361'
  source: Sec. 6.1.1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.03
  reason: prediction under the weights calibrated on Table 4 row 1 (3 % as for the single link)
  deviation: Our SLSQP optimum of the same parameterization is J2 = 83.2, 67x below the printed 5538.3361 (which is 68x the
    printed full-order J2; ours is 1.16x our full-order J2). The printed value looks like an early stop (the paper uses a
    1e-5 convergence tolerance here, 1e-8 elsewhere) or a poor local optimum, which the paper itself calls it (Sec. 6.2).
    Parameters are not printed, so J2 cannot be evaluated at the published design.
  unit: ''
  compare: value
- id: twolink_decoupled_spr
  result: twolink_decoupled
  key: spr_certified
  quantity: decoupled controller SPR (frequency sweep + KYP LMI)
  value: true
  printed: SPR by construction
  source: Sec. 6.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: Marquez-Damaren parameterization guarantees SPR; certified independently
  unit: ''
- id: twolink_decoupled_stable
  result: twolink_decoupled
  key: closed_loop_stable
  quantity: closed loop stable on the linear model
  value: true
  printed: '-'
  source: Sec. 6.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: issue requirement
  unit: ''
- id: table4_J2_n1_calibration
  result: table4
  key: J2_at_published
  index: 0
  quantity: J2 of the printed Table 4 row n = 1 (Z, Kp re-optimized)
  value: 166.287
  printed: '166.2870'
  source: Table 4, n = 1
  kind: calibrated
  fit: forbes2011/table4
  tolerance:
    abs: 0
    rel: 0.005
  reason: 'the one weight scale (sigma_tau = sigma_n = 11.157) is fitted to this number; 0.5 %: the best (Z, Kp) for the printed
    (a, h_1) is found by a multi-start search whose optimum moves by ~0.2 % with the starts'
  unit: ''
  compare: value
- id: table4_J2_at_published_n2
  result: table4
  key: J2_at_published
  index: 1
  quantity: J2 of the printed Table 4 row n = 2 (Z, Kp re-optimized)
  value: 143.5452
  printed: '143.5452'
  source: Table 4, n = 2
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 5 % (single link: 3 %, where Kp
    is printed) because the best (Z, Kp) of a printed row is a multi-modal search'
- id: table4_J2_at_published_n3
  result: table4
  key: J2_at_published
  index: 2
  quantity: J2 of the printed Table 4 row n = 3 (Z, Kp re-optimized)
  value: 136.0341
  printed: '136.0341'
  source: Table 4, n = 3
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 5 % (single link: 3 %, where Kp
    is printed) because the best (Z, Kp) of a printed row is a multi-modal search'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a multi-modal search: row 3 comes out 7 % above
    the printed J2 (rows 2, 4, 5 within 4 %), and for rows 4-5 the best Kp is far from rows 1-3 (eigenvalues ~30 and ~3e4
    N/m). The trend (steady decrease, the large drop at n = 4) is reproduced.'
- id: table4_J2_at_published_n4
  result: table4
  key: J2_at_published
  index: 3
  quantity: J2 of the printed Table 4 row n = 4 (Z, Kp re-optimized)
  value: 105.7945
  printed: '105.7945'
  source: Table 4, n = 4
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 5 % (single link: 3 %, where Kp
    is printed) because the best (Z, Kp) of a printed row is a multi-modal search'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a multi-modal search: row 3 comes out 7 % above
    the printed J2 (rows 2, 4, 5 within 4 %), and for rows 4-5 the best Kp is far from rows 1-3 (eigenvalues ~30 and ~3e4
    N/m). The trend (steady decrease, the large drop at n = 4) is reproduced.'
- id: table4_J2_at_published_n5
  result: table4
  key: J2_at_published
  index: 4
  quantity: J2 of the printed Table 4 row n = 5 (Z, Kp re-optimized)
  value: 99.0982
  printed: '99.0982'
  source: Table 4, n = 5
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 5 % (single link: 3 %, where Kp
    is printed) because the best (Z, Kp) of a printed row is a multi-modal search'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a multi-modal search: row 3 comes out 7 % above
    the printed J2 (rows 2, 4, 5 within 4 %), and for rows 4-5 the best Kp is far from rows 1-3 (eigenvalues ~30 and ~3e4
    N/m). The trend (steady decrease, the large drop at n = 4) is reproduced.'
- id: table4_at_published_decreasing
  result: table4
  key: J2_at_published_decreasing
  quantity: J2 of the printed rows decreases steadily with n
  value: true
  printed: steadily decreases from 166.2870 to 99.0982
  source: Sec. 6.2.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the trend of Table 4, evaluated under our weights
  unit: ''
- id: table4_J2_optimized_n1
  result: table4
  key: J2_optimized
  index: 0
  quantity: J2 re-optimized, n = 1, at most the printed value
  value: 166.287
  printed: '166.2870'
  source: Table 4, n = 1
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights our optimum must be at least as good as the printed one (the printed row is one of its starts)
  unit: ''
- id: table4_spr_n1
  result: table4
  key: spr_certified
  index: 0
  quantity: g(s) Z SPR, n = 1 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified on a 200/decade sweep 1e-4..1e8 rad/s and by the KYP LMI, never on the optimizer grid
  unit: ''
- id: table4_J2_optimized_n2
  result: table4
  key: J2_optimized
  index: 1
  quantity: J2 re-optimized, n = 2, at most the printed value
  value: 143.5452
  printed: '143.5452'
  source: Table 4, n = 2
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights our optimum must be at least as good as the printed one (the printed row is one of its starts)
  unit: ''
- id: table4_spr_n2
  result: table4
  key: spr_certified
  index: 1
  quantity: g(s) Z SPR, n = 2 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified on a 200/decade sweep 1e-4..1e8 rad/s and by the KYP LMI, never on the optimizer grid
  unit: ''
- id: table4_J2_optimized_n3
  result: table4
  key: J2_optimized
  index: 2
  quantity: J2 re-optimized, n = 3, at most the printed value
  value: 136.0341
  printed: '136.0341'
  source: Table 4, n = 3
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights our optimum must be at least as good as the printed one (the printed row is one of its starts)
  unit: ''
- id: table4_spr_n3
  result: table4
  key: spr_certified
  index: 2
  quantity: g(s) Z SPR, n = 3 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified on a 200/decade sweep 1e-4..1e8 rad/s and by the KYP LMI, never on the optimizer grid
  unit: ''
- id: table4_J2_optimized_n4
  result: table4
  key: J2_optimized
  index: 3
  quantity: J2 re-optimized, n = 4, at most the printed value
  value: 105.7945
  printed: '105.7945'
  source: Table 4, n = 4
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights our optimum must be at least as good as the printed one (the printed row is one of its starts)
  unit: ''
- id: table4_spr_n4
  result: table4
  key: spr_certified
  index: 3
  quantity: g(s) Z SPR, n = 4 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified on a 200/decade sweep 1e-4..1e8 rad/s and by the KYP LMI, never on the optimizer grid
  unit: ''
- id: table4_J2_optimized_n5
  result: table4
  key: J2_optimized
  index: 4
  quantity: J2 re-optimized, n = 5, at most the printed value
  value: 99.0982
  printed: '99.0982'
  source: Table 4, n = 5
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: under the same weights our optimum must be at least as good as the printed one (the printed row is one of its starts)
  unit: ''
- id: table4_spr_n5
  result: table4
  key: spr_certified
  index: 4
  quantity: g(s) Z SPR, n = 5 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified on a 200/decade sweep 1e-4..1e8 rad/s and by the KYP LMI, never on the optimizer grid
  unit: ''
- id: table4_a_n1
  result: table4
  key: a_printed
  index: 0
  quantity: Table 4 a, n = 1
  value: 104.451
  printed: '104.4510'
  unit: rad/s
  source: Table 4, n = 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  compare: value
- id: table4_h_n1
  result: table4
  key: h_printed
  index: 0
  quantity: Table 4 h_1..h_1, n = 1
  value:
  - 124.5664
  printed: '124.5664'
  source: Table 4, n = 1
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  unit: ''
  compare: value
- id: table4_a_n2
  result: table4
  key: a_printed
  index: 1
  quantity: Table 4 a, n = 2
  value: 105.7637
  printed: '105.7637'
  unit: rad/s
  source: Table 4, n = 2
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  compare: value
- id: table4_h_n2
  result: table4
  key: h_printed
  index: 1
  quantity: Table 4 h_1..h_2, n = 2
  value:
  - 124.433
  - 31.9724
  printed: 124.4330 31.9724
  source: Table 4, n = 2
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  unit: ''
  compare: value
- id: table4_a_n3
  result: table4
  key: a_printed
  index: 2
  quantity: Table 4 a, n = 3
  value: 105.4809
  printed: '105.4809'
  unit: rad/s
  source: Table 4, n = 3
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  compare: value
- id: table4_h_n3
  result: table4
  key: h_printed
  index: 2
  quantity: Table 4 h_1..h_3, n = 3
  value:
  - 137.557
  - 59.7808
  - 2.1758
  printed: 137.5570 59.7808 2.1758
  source: Table 4, n = 3
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  unit: ''
  compare: value
- id: table4_a_n4
  result: table4
  key: a_printed
  index: 3
  quantity: Table 4 a, n = 4
  value: 105.4107
  printed: '105.4107'
  unit: rad/s
  source: Table 4, n = 4
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  compare: value
- id: table4_h_n4
  result: table4
  key: h_printed
  index: 3
  quantity: Table 4 h_1..h_4, n = 4
  value:
  - 121.6304
  - 47.299
  - 70.6868
  - 62.5926
  printed: 121.6304 47.2990 70.6868 62.5926
  source: Table 4, n = 4
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  unit: ''
  compare: value
- id: table4_a_n5
  result: table4
  key: a_printed
  index: 4
  quantity: Table 4 a, n = 5
  value: 105.4056
  printed: '105.4056'
  unit: rad/s
  source: Table 4, n = 5
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  compare: value
- id: table4_h_n5
  result: table4
  key: h_printed
  index: 4
  quantity: Table 4 h_1..h_5, n = 5
  value:
  - 122.2541
  - 49.1886
  - 72.1574
  - 60.616
  - 31.1785
  printed: 122.2541 49.1886 72.1574 60.6160 31.1785
  source: Table 4, n = 5
  kind: design input
  tolerance:
    abs: 0
    rel: 1.0e-09
  reason: transcription check (used for J2_at_published)
  unit: ''
  compare: value
- id: table4_nonincreasing
  result: table4
  key: J2_optimized_nonincreasing
  quantity: re-optimized J2 non-increasing in n
  value: true
  printed: steadily decreases
  source: Sec. 6.2.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the warm start n -> n+1 contains the order-n optimum
  unit: ''
- id: twolink_full_order_J2
  result: twolink_full_order
  key: J2
  quantity: J2, full-order MIMO SPR controller (6.3)
  value: 80.9141
  printed: '80.9141'
  source: Sec. 6.3.1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.05
  reason: prediction under the weights calibrated on Table 4 row 1 only; 5 % as for the other predicted two-link J2 (the weights
    have one calibrated number)
  unit: ''
  compare: value
  deviation: Our full-order optimum from Q = R = Qc = I is J2 = 71.9, 11 % below the printed 80.9141 (the printed design is
    a local optimum of a 29-variable problem; with the weights calibrated on one Table 4 number the absolute level of a different
    parameterization is a prediction; 5 % was the target).
- id: twolink_full_order_le
  result: twolink_full_order
  key: J2
  quantity: full-order J2 at most the printed value
  value: 80.9141
  printed: '80.9141'
  source: Sec. 6.3.1
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  reason: 'the same parameterization and weights: our optimum should not be worse'
  unit: ''
- id: twolink_full_order_spr
  result: twolink_full_order
  key: spr_certified
  quantity: full-order controller SPR (frequency sweep + KYP LMI)
  value: true
  printed: SPR by construction (KYP)
  source: Secs. 5.3, 6.3
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: certified independently of the construction
  unit: ''
- id: twolink_full_order_stable
  result: twolink_full_order
  key: closed_loop_stable
  quantity: closed loop stable on the linear model
  value: true
  printed: '-'
  source: Sec. 6.3
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: issue requirement
  unit: ''
- id: twolink_full_below_ritz5
  result: twolink_ordering
  key: full_order_below_ritz_n5
  quantity: full order (6.3) below g(s) Z at n = 5 (6.2)
  value: true
  printed: 80.9141 < 99.0982
  source: Secs. 6.3.1, 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the printed ordering; J2 scales with the calibrated scale, so the ordering does not depend on it
  deviation: 'Under our weights the re-optimized g(s) Z designs of order 4-5 reach J2 = 60 and 58 (and the warm-start chain
    of Sec. 5.2 reaches 58 at n = 5), below our full-order optimum (71.9; printed 80.9): that g(s) Z basin has a strongly
    anisotropic Kp (eigenvalues ~60-150 and ~1e5 N/m) that the printed Table 4 (99.1 at n = 5) did not reach, and the full-order
    SLSQP run from Q = R = Qc = I does not reach a comparable point. The printed ordering rests on local optima of both parameterizations.'
  unit: ''
- id: twolink_decoupled_worst
  result: twolink_ordering
  key: decoupled_worst
  quantity: decoupled (6.1) has the largest J2
  value: true
  printed: 5538.3361 >> 166.2870
  source: Sec. 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the printed ordering
  deviation: 'Our decoupled optimum (J2 = 83.2) is below the g(s) Z designs n = 1..3 (119, 118, 95) and 16 % above our full-order
    design: the printed 5538 is not reproduced (see twolink_decoupled_J2).'
  unit: ''
- id: twolink_ritz_nonincreasing
  result: twolink_ordering
  key: ritz_nonincreasing
  quantity: 'g(s) Z: J2 non-increasing with n'
  value: true
  printed: steadily decreases
  source: Sec. 6.2.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: Table 4 trend
  unit: ''
- id: twolink_all_spr
  result: twolink_ordering
  key: all_spr_certified
  quantity: every two-link design SPR-certified
  value: true
  printed: SPR
  source: Sec. 6
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: issue requirement
  unit: ''
- id: twolink_tracking_stable
  result: twolink_tracking
  key: all_stable_all_payloads
  quantity: every design stable on the nonlinear arm with link-2 payload x0.5, x1, x1.5
  value: true
  printed: robust to mass perturbations (passivity)
  source: Secs. 1, 4, 5.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  reason: the robustness claim of the paper, on the nonlinear model
  unit: ''
