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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
  compare: le
  tolerance:
    abs: 0
    rel: 0.03
  reason: the lower bound holds against our own SPR designs (values optimized_not_worse / the report); against the printed 2.7925 only up to the 3 % calibration level
- id: twolink_decoupled_J2
  result: twolink_decoupled
  key: J2
  quantity: J2, diagonal-decoupled MIMO SPR controller
  value: 5538.3361
  printed: '5538.3361'
  unit: ''
  source: Sec. 6.1.1
  kind: reproduced
  tolerance:
    abs: 0
    rel: 0.03
  reason: 3 % as for the single link (weights unstated)
- id: table4_J2
  result: table4
  key: J2_optimized
  quantity: J2, variable-order MIMO, n=1..5
  value:
  - 166.287
  - 143.5452
  - 136.0341
  - 105.7945
  - 99.0982
  printed: 166.2870 143.5452 136.0341 105.7945 99.0982
  unit: ''
  source: Table 4
  kind: reproduced
  tolerance:
    abs: 0
    rel: 0.03
  reason: 3 % as for the single link (weights unstated)
- id: twolink_full_order_J2
  result: twolink_full_order
  key: J2
  quantity: J2, full-order MIMO SPR controller
  value: 80.9141
  printed: '80.9141'
  unit: ''
  source: Sec. 6.3.1
  kind: reproduced
  tolerance:
    abs: 0
    rel: 0.03
  reason: 3 % as for the single link (weights unstated)
- id: table2_not_worse
  result: table2
  key: optimized_not_worse_than_published
  quantity: re-optimized J2 <= J2 of the printed controller (same weights), every n
  value: true
  printed: '-'
  unit: ''
  source: Table 2 (issue requirement)
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
  kind: reproduced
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
