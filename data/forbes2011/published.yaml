# Forbes & Damaren 2011: every number the paper prints, single link and two link.
# Tolerance rule (issue 27, item 9; docs/formats.md "Tolerances"). Every row names its rule in
# `tolerance_rule`, and its `tolerance` is the one that rule gives (src/replicate/tolerance.py,
# checked when this file is loaded and by tests/test_tolerances.py on every row):
#   half-unit      a printed number tolerates half a unit of its last printed digit (`digits`,
#                  or `printed` when it is a bare number); with compare le/ge, a printed bound
#   approximately  the paper says "approximately": 5 % (rel 0.05)
#   truncated      a value the paper truncated: one-sided (ge; le if negative), tolerance 0
#   exact          a yes/no statement, a count, an index, an infinite (null) value: 0
#   echo           a design input echoed from the project's own files: rel 1e-9 (round-off)
# Any other tolerance is {reason: ...} naming one of the reasons of docs/formats.md, with its
# fields: read from a figure (figure, resolution), calibrated fit residual (criterion,
# residual), order of magnitude (why; rel 0.5), reading of words (words, threshold).
# Free text in `reason` alone is not a reason.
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
  tolerance_rule: exact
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
  tolerance_rule: exact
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
  tolerance_rule: exact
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: used to fit the unstated weights of every family (result calibration, values families); the primary family's J2
    at the printed controllers, issue target 3 %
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: used to fit the unstated weights of every family (result calibration, values families); the primary family's J2
    at the printed controllers, issue target 3 %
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: used to fit the unstated weights of every family (result calibration, values families); the primary family's J2
    at the printed controllers, issue target 3 %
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: used to fit the unstated weights of every family (result calibration, values families); the primary family's J2
    at the printed controllers, issue target 3 %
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: used to fit the unstated weights of every family (result calibration, values families); the primary family's J2
    at the printed controllers, issue target 3 %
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the calibration: only J2 at the printed controllers was fitted (rows table2_J2_published_params_n*); the re-optimized design is the optimum of that J2 (result table2, searched from the printed row and the padded order-(n-1) design), an output of the weights, never fitted. Tolerance: the calibration''s fit residual (3 %, the level the calibration refuses a primary above), since the predicted optimum cannot be compared more finely than the J2 it optimizes'
  spread: {result: near_optimal, key: members, index: J2_ritz_1}
- id: table2_spr_n1
  result: table2
  key: spr_certified
  index: 0
  quantity: n=1 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 5.2 constraint (1 + w^2) Re g(j w) >= margin on the optimizer grid, with the exchange
    step adding every violation a dense sweep finds, makes the design SPR; the certificate (independent frequency grid and
    KYP LMI) checks the implementation, not a prediction'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the calibration: only J2 at the printed controllers was fitted (rows table2_J2_published_params_n*); the re-optimized design is the optimum of that J2 (result table2, searched from the printed row and the padded order-(n-1) design), an output of the weights, never fitted. Tolerance: the calibration''s fit residual (3 %, the level the calibration refuses a primary above), since the predicted optimum cannot be compared more finely than the J2 it optimizes'
  spread: {result: near_optimal, key: members, index: J2_ritz_2}
- id: table2_spr_n2
  result: table2
  key: spr_certified
  index: 1
  quantity: n=2 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 5.2 constraint (1 + w^2) Re g(j w) >= margin on the optimizer grid, with the exchange
    step adding every violation a dense sweep finds, makes the design SPR; the certificate (independent frequency grid and
    KYP LMI) checks the implementation, not a prediction'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the calibration: only J2 at the printed controllers was fitted (rows table2_J2_published_params_n*); the re-optimized design is the optimum of that J2 (result table2, searched from the printed row and the padded order-(n-1) design), an output of the weights, never fitted. Tolerance: the calibration''s fit residual (3 %, the level the calibration refuses a primary above), since the predicted optimum cannot be compared more finely than the J2 it optimizes'
  spread: {result: near_optimal, key: members, index: J2_ritz_3}
- id: table2_spr_n3
  result: table2
  key: spr_certified
  index: 2
  quantity: n=3 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 5.2 constraint (1 + w^2) Re g(j w) >= margin on the optimizer grid, with the exchange
    step adding every violation a dense sweep finds, makes the design SPR; the certificate (independent frequency grid and
    KYP LMI) checks the implementation, not a prediction'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the calibration: only J2 at the printed controllers was fitted (rows table2_J2_published_params_n*); the re-optimized design is the optimum of that J2 (result table2, searched from the printed row and the padded order-(n-1) design), an output of the weights, never fitted. Tolerance: the calibration''s fit residual (3 %, the level the calibration refuses a primary above), since the predicted optimum cannot be compared more finely than the J2 it optimizes'
  spread: {result: near_optimal, key: members, index: J2_ritz_4}
- id: table2_spr_n4
  result: table2
  key: spr_certified
  index: 3
  quantity: n=4 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 5.2 constraint (1 + w^2) Re g(j w) >= margin on the optimizer grid, with the exchange
    step adding every violation a dense sweep finds, makes the design SPR; the certificate (independent frequency grid and
    KYP LMI) checks the implementation, not a prediction'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the calibration: only J2 at the printed controllers was fitted (rows table2_J2_published_params_n*); the re-optimized design is the optimum of that J2 (result table2, searched from the printed row and the padded order-(n-1) design), an output of the weights, never fitted. Tolerance: the calibration''s fit residual (3 %, the level the calibration refuses a primary above), since the predicted optimum cannot be compared more finely than the J2 it optimizes'
  spread: {result: near_optimal, key: members, index: J2_ritz_5}
- id: table2_spr_n5
  result: table2
  key: spr_certified
  index: 4
  quantity: n=5 optimized controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 5.2 constraint (1 + w^2) Re g(j w) >= margin on the optimizer grid, with the exchange
    step adding every violation a dense sweep finds, makes the design SPR; the certificate (independent frequency grid and
    KYP LMI) checks the implementation, not a prediction'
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's Kp [N/m] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: Kp_ritz_1}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's a [1/s] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: a_ritz_1}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_1 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h1_ritz_1}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's Kp [N/m] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: Kp_ritz_2}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's a [1/s] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: a_ritz_2}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_1 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h1_ritz_2}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_2 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h2_ritz_2}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's Kp [N/m] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: Kp_ritz_3}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's a [1/s] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: a_ritz_3}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_1 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h1_ritz_3}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_2 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h2_ritz_3}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_3 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h3_ritz_3}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's Kp [N/m] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: Kp_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's a [1/s] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: a_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_1 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h1_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_2 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h2_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_3 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h3_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_4 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h4_ritz_4}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's Kp [N/m] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: Kp_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's a [1/s] is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: a_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_1 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h1_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_2 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h2_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_3 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h3_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_4 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h4_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "prediction under the calibration: the re-optimized design's h_5 is an output of the design under the fitted weights (only J2 at the printed controllers was fitted; the printed design also entered the fit through its stationarity conditions, lambda = 0.1, which the calibration's residual at the printed rows shows it does not meet). Compared with the printed four decimals: half a unit of the last digit"
  spread: {result: near_optimal, key: members, index: h5_ritz_5}
  deviation: 'The printed Table 2 rows are not optima of the fitted J2 (calibration stationarity_residual), and J2 is flat in the design variables (the order-evolution figure), so the re-optimized design lies elsewhere under the primary pair and under every member of the near-optimal set (the spread); the printed parameters are evaluated in J2_at_published.'
  finding: weights_unprinted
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
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 10 dB': 5 % (this file's header; the +-3 dB used before named no reason)"
  deviation: "Under the 'approximately' rule (5 %, issue 27 item 9) the DC gain of the re-optimized n = 5 design is outside 'approximately 10 dB' (the +-3 dB used before had no named reason); the controller's DC gain is set by Kp and the unstated weights (parameters.yaml families)."
  finding: weights_unprinted
- id: table2_rolloff_n5
  result: table2
  key: rolloff_frequency_optimized
  index: 4
  quantity: roll-off frequency of the re-optimized Ritz n = 5 controller
  value: 100.0
  printed: rolls off after 100 rad/s
  unit: rad/s
  source: Sec. 5.3.1 (Fig. 5)
  kind: prediction
  compare: ge
  tolerance: {abs: 0.5, rel: 0}
  tolerance_rule: half-unit
  digits: "100"
  reason: "'each controller rolls off after 100 rad/s' (Sec. 5.2: 'begins to roll off above 100 rad/s'): a printed bound, one-sided (ge), half a unit of its last digit; the frequency above which |g(jw)| is non-increasing (analysis.rolloff_frequency, 1e-2..1e6 rad/s, 100 points per decade). The +-200 rad/s used before named no reason"
- id: table2_fig6_settling
  result: table2
  key: settling_decreasing_published
  quantity: settling time of the printed Table 2 controllers decreases with n
  value: true
  printed: Fig. 6
  unit: ''
  source: Sec. 5.2.1 (Fig. 6)
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'Fig. 6 (read from the figure as described in issue 12): the settling time of the printed controllers'' responses
    from [pi/4, 1] falls with n; strictly, n = 1..5'
- id: table2_fig6_overshoot
  result: table2
  key: overshoot_decreasing_published
  quantity: overshoot of the printed Table 2 controllers decreases with n
  value: true
  printed: Fig. 6
  unit: ''
  source: Sec. 5.2.1 (Fig. 6)
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'Fig. 6 (read from the figure as described in issue 12): the overshoot of the printed controllers'' responses from
    [pi/4, 1] falls with n; strictly, n = 1..5'
- id: table2_monotone
  result: table2
  key: J2_nonincreasing
  quantity: J2 does not increase with n
  value: true
  printed: decreasing 2.9226 ... 2.7925
  unit: ''
  source: Table 2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: at every order n the order-(n-1) design padded with h_n = 0 (the same controller, its J2 carried
    over, never evaluated again) is a reference candidate of table2.optimized_evolution (core.decide.select), so J2_optimized
    is non-increasing exactly, on any machine; the strict decrease the paper prints is tested in ordering_ritz_strictly_decreasing'
- id: table2_escape_strictly_decreasing
  result: ritz_escape
  key: strictly_decreasing_with_escape
  quantity: J2 strictly decreasing in n when the escape starts (h_{n+1}, a perturbed jointly) are added
  value: true
  printed: 2.9226 > 2.8656 > 2.8497 > 2.8043 > 2.7925
  unit: ''
  source: Table 2, Sec. 5.2.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'the printed sequence decreases at every order; can any start reach that? table2.ESCAPE: h_{n+1} = +-0.3 h_n with
    a x 0.8 or 1.25 from the order-n optimum (ritz_escape J2_escape, escape_lowers); a step below core.decide.J2_BAND = 1e-4 relative (the searches'' resolution) is no decrease'
  deviation: 'No escape start lowers any order''s J2 by more than J2_BAND = 1e-4 relative (ritz_escape escape_lowers): the stall is
    not a start artefact of the paper''s padded warm start alone, so the printed strict decrease is not reachable under the
    primary family.'
  finding: ritz_stall
  group: table2_J2_order
- id: third_order_J2
  result: third_order
  key: J2
  quantity: J2, third-order SPR controller
  value: 2.8293
  printed: '2.8293'
  unit: ''
  source: Sec. 5.1.1
  kind: prediction
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the primary weights fitted to Table 2 (2.8293 not used): two-sided 3 % as the other single-link
    J2. The start is the re-optimized Ritz n = 3 design, which eq. (5) contains, so our optimum may be lower than the printed
    one'
  group: single_link_full_vs_third
- id: third_order_spr
  result: third_order
  key: spr_certified
  quantity: third-order controller SPR
  value: true
  printed: SPR
  unit: ''
  source: Sec. 5.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Marquez-Damaren inequalities of Sec. 5.1 (enforced by the optimizer) are necessary and sufficient
    for SPR; the certificate (frequency sweep and KYP LMI) checks the implementation'
- id: third_order_dc
  result: third_order
  key: dc_gain_db
  quantity: third-order DC gain
  value: 10.0
  printed: approximately 10 dB
  unit: dB
  source: Sec. 5.2
  kind: prediction
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 10 dB': 5 % (this file's header; the +-3 dB used before named no reason)"
- id: third_order_rolloff
  result: third_order
  key: rolloff_frequency
  quantity: roll-off frequency of the third-order controller
  value: 100.0
  printed: rolls off after 100 rad/s
  unit: rad/s
  source: Sec. 5.3.1 (Figs. 2, 5, 7)
  kind: prediction
  compare: ge
  tolerance: {abs: 0.5, rel: 0}
  tolerance_rule: half-unit
  digits: "100"
  reason: "'each controller rolls off after 100 rad/s' (Sec. 5.2: 'begins to roll off above 100 rad/s'): a printed bound, one-sided (ge), half a unit of its last digit; the frequency above which |g(jw)| is non-increasing (analysis.rolloff_frequency, 1e-2..1e6 rad/s, 100 points per decade). The +-200 rad/s used before named no reason"
  deviation: 'Under the primary pair the third-order design''s |g(jw)| is non-increasing from 54 rad/s, below the printed ''after 100 rad/s'' (third_order rolloff_frequency); the roll-off depends on the unprinted weights.'
  finding: weights_unprinted
- id: third_order_at_rest_7s
  result: third_order
  key: settling_time_nominal
  quantity: time to rest of the third-order loop from [pi/4, 1]
  value: 7.0
  printed: comes to rest after approximately 7 s
  unit: s
  source: Sec. 5.1.1 (Fig. 3)
  kind: prediction
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 7 s': 5 % (this file's header); settling of the tip position into the 2 % band (analysis.response_metrics). The +-1.5 s used before named no reason"
  deviation: Our third-order design (J2 2 % below the printed one) settles into the 2 % band in 5.1 s; the paper does not
    define 'at rest', and its design is not printed (Sec. 5.1), so the printed response cannot be evaluated.
  finding: third_order_not_printed
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: third_order_tip_mass_stable
  result: third_order
  key: tip_mass_x1.5_stable
  quantity: third-order design stable with the tip mass x1.5
  value: true
  printed: the system is regulated to zero
  source: Sec. 5.1.1 (Fig. 3)
  reason: boolean (closed-loop eigenvalues of the perturbed plant)
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: third_order_tip_mass_overshoot
  result: third_order
  key: tip_mass_x1.5_overshoot_increases
  quantity: tip mass x1.5 increases the overshoot of the tip response
  value: true
  printed: a slight increase in the amount of overshoot
  source: Sec. 5.1.1 (Fig. 3)
  reason: 'the direction only: "slight" is not quantified'
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: third_order_tip_mass_settling
  result: third_order
  key: tip_mass_x1.5_settling_increases
  quantity: tip mass x1.5 increases the 2 % settling time
  value: true
  printed: a slight increase in the ... settling time
  source: Sec. 5.1.1 (Fig. 3)
  reason: 'the direction only: "slight" is not quantified'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: prediction under the primary family (2.8049 not used in the fit); 3 %. The design is the best of the search over
    all full-order SPR controllers from the embedded lower-order designs and the eq. (7) optimum (full_order winning_start;
    the eq. (7) optimum alone is J2_eq7)
  group: single_link_full_vs_third
- id: full_order_eq7_J2
  result: full_order
  key: J2_eq7_best
  quantity: J2, full-order SPR controller of the paper's eq. (7) parameterization (diag Q, r, diag Qc, Kp)
  value: 2.8049
  printed: '2.8049'
  unit: ''
  source: Sec. 5.3.1
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction under the primary pair (2.8049 not used in the fit); 3 % as full_order_J2. The design the paper optimizes, eq. (7) alone (Kc by LQR from diag Q and r, Bc from the KYP equations (1a)-(1b) with diag Qc), as its own row beside the search over every full-order SPR controller (full_order_J2); the better eq. (7) optimum of the stored starts (full_order J2_eq7_best_by_family, eq7_best_start_by_family)'
  group: single_link_eq7_vs_third
- id: full_order_spr
  result: full_order
  key: spr_certified
  quantity: full-order controller SPR
  value: true
  printed: SPR by construction
  unit: ''
  source: Sec. 5.3
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: in KYP coordinates Ac + Ac^T = -2 L L^T and Cc = Bc^T (embedding.py), the KYP equations (1a)-(1b)
    with Pc = I; the certificate (frequency sweep and KYP LMI) checks the implementation'
- id: full_order_dc
  result: full_order
  key: dc_gain_db
  quantity: full-order DC gain
  value: 10.0
  printed: approximately 10 dB
  unit: dB
  source: Sec. 5.3.1
  kind: prediction
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 10 dB': 5 % (this file's header; the +-3 dB used before named no reason)"
  deviation: 'Under the primary pair the best full-order SPR design is the unconstrained H2 optimum itself (SPR there), whose DC gain is 4.9 dB, outside ''approximately 10 dB'' under the 5 % rule (issue 27, item 9); the DC gain depends on the unprinted weights.'
  finding: weights_unprinted
- id: full_order_rolloff
  result: full_order
  key: rolloff_frequency
  quantity: roll-off frequency of the full-order controller
  value: 100.0
  printed: rolls off after 100 rad/s
  unit: rad/s
  source: Sec. 5.3.1 (Fig. 7)
  kind: prediction
  compare: ge
  tolerance: {abs: 0.5, rel: 0}
  tolerance_rule: half-unit
  digits: "100"
  reason: "'each controller rolls off after 100 rad/s' (Sec. 5.2: 'begins to roll off above 100 rad/s'): a printed bound, one-sided (ge), half a unit of its last digit; the frequency above which |g(jw)| is non-increasing (analysis.rolloff_frequency, 1e-2..1e6 rad/s, 100 points per decade). The +-200 rad/s used before named no reason"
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
  spread: {result: near_optimal, key: members, index: h2_is_spr}
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'boolean, under the primary pair (clamped-with-tip-mass basis, torque + rate noise + tip force; calibration criterion_choice); the admissible pairs are tabulated in claim h2_not_spr'
  deviation: 'Under the primary pair the unconstrained H2 optimum is SPR (KYP certificate), and so it is for every member of the near-optimal set and under the clamped-free basis: the paper''s motivation for the constrained design is lost under the weights that fit Table 2 (claim h2_not_spr).'
  finding: weights_unprinted
- id: h2_lower_bound
  result: h2_optimal
  key: J2
  quantity: 'unconstrained H2 optimum (the bound no controller beats) at most the printed n = 5 J2'
  value: 2.7925
  printed: '2.7925'
  unit: ''
  source: Sec. 4 / Table 2
  kind: consistency
  compare: le
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: 'consistency of the printed numbers with the calibrated J2: the H2 (LQG) optimum with Kp searched minimizes J2 over every stabilizing controller, so no printed SPR design can lie below it; compared with the printed n = 5 value as a printed bound (half a unit of its last digit), no calibration slack (issue 29, item 5)'
- unit: ''
  kind: illustration
  compare: bool
  tolerance: &id001
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: ws_h2_not_spr_position_noise
  result: weights_sensitivity
  key: h2_is_spr_position_noise
  quantity: unconstrained H2 controller SPR, position-noise weight set
  value: false
  printed: not SPR
  source: Sec. 4
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); the Sec. 4 statement under the position-noise family (weights_sensitivity)'
- unit: ''
  kind: prediction
  compare: bool
  tolerance: *id001
  tolerance_rule: exact
  id: ws_h2_not_spr_tip_force
  result: weights_sensitivity
  key: h2_is_spr_tip_force
  quantity: unconstrained H2 optimum SPR (tip-force family)
  value: false
  printed: not SPR
  source: Sec. 4
  reason: 'the Sec. 4 statement under the tip-force family (the primary, weights_sensitivity): the same as h2_not_spr'
  deviation: Under the tip-force family the unconstrained H2 optimum is SPR (KYP certificate), so the paper's motivation for
    the constrained design is lost under it (claim h2_not_spr).
  finding: weights_unprinted
  same_as: h2_not_spr
- unit: ''
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: ws_h2_not_robust_position_noise
  result: weights_sensitivity
  key: h2_robust_position_noise
  quantity: unconstrained H2 controller stable on the whole tip-mass/EI map, position-noise weight set
  value: false
  printed: not robust to mass and stiffness perturbations
  source: Sec. 4
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); not robust" read as: unstable in at least one cell of the tip-mass x EI map'
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: ws_h2_not_robust_tip_force
  result: weights_sensitivity
  key: h2_robust_tip_force
  quantity: 'unconstrained H2 controller stable on the whole tip-mass/EI map, tip-force (primary) weight set'
  value: false
  printed: not robust to mass and stiffness perturbations
  source: Sec. 4
  reason: '"not robust" read as: unstable in at least one cell of the tip-mass x EI map; the tip-force family is the primary'
  deviation: Under the tip-force family the unconstrained H2 controller is SPR and stable in every cell of the tip-mass/EI
    map (weights_sensitivity h2_unstable_cells_tip_force = 0); see ws_h2_not_spr_tip_force.
  finding: weights_unprinted
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: ws_spr_designs_robust
  result: weights_sensitivity
  key: spr_designs_always_stable
  quantity: Ritz n = 5 SPR design stable on the whole tip-mass/EI map under every fitted weight set
  value: true
  printed: robust to mass and stiffness perturbations (SPR)
  source: Secs. 1, 4
  reason: the robustness the paper attributes to SPR controllers, on the same map as the H2 controller
- id: table2_not_worse
  result: table2
  key: optimized_not_worse_than_published
  quantity: re-optimized J2 <= J2 of the printed controller (same weights), every n
  value: true
  printed: '-'
  unit: ''
  source: Table 2 (issue requirement)
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row n is a start of the re-optimization (table2.optimized_evolution) and, when it
    meets the SPR constraint, a reference candidate itself (its J2 carried over), so the result is never above it, exactly;
    the paper prints nothing here'
- id: ordering_h2_lowest
  result: ordering
  key: h2_below_every_spr_design
  quantity: unconstrained H2 J2 below every SPR design
  value: true
  printed: lower bound (Sec. 4)
  unit: ''
  source: Sec. 4
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the unconstrained H2 (LQG) controller minimizes J2 over every controller at its Kp (Kp searched),
    the SPR designs are a constrained subset'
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
  tolerance_rule: exact
  reason: boolean
  deviation: 'Under the primary family the Ritz n = 4 optimum equals the n = 3 one (the padded start h_4 = 0 is stationary:
    table2 docstring) and stays above the third-order design (ordering J2_ritz, J2_third_order); n = 5 is below it.'
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_ritz, index: 3, members: {result: near_optimal, key: members, index: J2_ritz_4}}
      b: {key: J2_third_order, spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
    - a: {key: J2_ritz, index: 4, spreads: [{result: design_spread, key: table2_n5, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_ritz_5}}
      b: {key: J2_third_order, spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
  finding: ritz_stall
- id: ordering_full_third
  result: ordering
  key: full_order_below_third_order
  quantity: full-order J2 below third-order J2
  value: true
  printed: 2.8049 < 2.8293
  unit: ''
  source: Secs. 5.1.1, 5.3.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the search over every full-order SPR controller (KYP coordinates) starts from the embedded third-order design, a reference whose J2 is carried over, so full <= third holds exactly (ordering_full_le_third), and a strictly richer family''s optimum lies strictly below the smaller one''s unless that optimum is stationary in the richer family: the strict ''<'' is what the containment gives, not a test of the paper''s claim. The paper''s own full-order parameterization, eq. (7), is tested against the third order independently'
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_full_order, spreads: [{result: design_spread, key: full_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_full_order}}
      b: {key: J2_third_order, spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
  group: single_link_full_vs_third
- id: ordering_eq7_third
  result: ordering
  key: eq7_below_third_order
  quantity: full-order J2 of the paper's eq. (7) parameterization below third-order J2
  value: true
  printed: 2.8049 < 2.8293
  unit: ''
  source: Secs. 5.1.1, 5.3.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: strict '<', for the parameterization the paper optimizes (eq. (7); ordering J2_eq7 = full_order J2_eq7_best).
    eq. (7) does not contain the third-order design, so unlike ordering_full_third nothing holds by construction. The
    eq. (7) side has no near-optimal members (the hand-drawn set, data/forbes2011/near_optimal.yaml, stores no eq. (7)
    design) and no design spread, so the row is decided on the band and the third order's design spread
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_eq7}
      b: {key: J2_third_order, spreads: [{result: design_spread, key: third_order, index: J2_spread}]}
  deviation: 'The paper''s own parameterization loses: under the primary pair the eq. (7) optimum (J2 2.805; 2.804 under the SkylakeX BLAS kernel, where the eq. (7) search ends elsewhere in its flat valley) lies above the third-order design (2.7745), by about 110 times the band. The printed ordering holds only for the search over every full-order SPR controller (ordering_full_third, by construction), which starts from the embedded third-order design.'
  finding: eq7_above_third_order
  group: single_link_eq7_vs_third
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
  tolerance_rule: exact
  reason: '''in the range of 2.8'' read as |J2 - 2.8| < 0.15'
- id: ordering_not_observer_based
  result: ordering
  key: not_observer_based_reaches_optimum
  quantity: 'a design that is not observer-based (Ritz n = 1..5 or third order) reaches the lowest SPR J2 within the searches'' resolution'
  value: true
  printed: 'the evidence put forth in this paper suggests that an optimal SPR controller does not have to be observer-based'
  unit: ''
  source: Sec. 7
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: '''optimal'' read as the lowest J2 over the SPR designs (the full-order search, which contains the observer-based controllers), within core.decide.J2_BAND (the searches'' resolution); the looser ''very close, in the range of 2.8'' is claim spr_designs_near_2_8'
  deviation: 'Under the primary pair the best SPR design is the unconstrained H2 (LQG, observer-based) controller itself, SPR there (ordering full_order_is_h2_optimum), and the best design that is not observer-based (Ritz n = 5) stays 0.3 % above it, beyond the band (ordering best_not_observer_based_J2).'
  finding: weights_unprinted
- id: weak_spr_unlikely
  result: calibration
  key: families
  index: ["torque + rate noise + tip force", spr_active]
  quantity: 'the SPR margin binds at an optimized Ritz or third-order design (where only the constraint holds Re g away from zero, as weak SPR could arise)'
  value: false
  printed: 'it is highly unlikely that the optimal values of the design variables would render the transfer function weak SPR'
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'our constraint (1 + w^2) Re g(jw) >= margin excludes weak SPR by construction (parameters.yaml optimizer.spr_margin), so the testable part is whether the optimum sits on it: a design whose SPR slack is above families.ACTIVE would be the optimum of the paper''s unweighted grid condition too, and it is strictly SPR with margin. Under the primary pair'
- id: basis_cf_weak_spr_unlikely
  result: calibration
  key: families_by_basis
  index: [clamped_free, "torque + rate noise + tip force", spr_active]
  quantity: 'the SPR margin binds at an optimized Ritz or third-order design (clamped-free basis, tip-force family)'
  value: false
  printed: 'highly unlikely ... weak SPR'
  unit: ''
  source: Sec. 5.2
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'as weak_spr_unlikely, under the other admissible pair of the criterion (clamped-free basis, tip-force family)'
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: ordering_ritz_strictly_decreasing
  result: ordering
  key: ritz_strictly_decreasing
  quantity: re-optimized Ritz J2 strictly decreases with n (each step by more than J2_BAND = 1e-4 relative)
  value: true
  printed: 2.9226 > 2.8656 > 2.8497 > 2.8043 > 2.7925
  source: Table 2, Sec. 5.2.1
  reason: the printed sequence decreases at every order; a step that lowers J2 by less than ordering.STRICT is no decrease
    (a padded start h_{n+1} = 0 is the order-n optimum itself)
  deviation: 'Under the primary family the re-optimized J2 stalls at n = 2 and n = 4: no search lowers J2 beyond the band, so the order-(n-1) design is kept, J2(2) = J2(1) and J2(4) = J2(3) exactly (table2 no_improvement, ordering ritz_decrease_per_order).
    The stall is structural: at an order-n optimum the start that pads h_{n+1} = 0 is stationary (dJ/da = n h_n/(2a) dJ/dh_{n+1},
    table2 docstring and tests/forbes2011/test_ritz_stall.py).'
  finding: ritz_stall
  group: table2_J2_order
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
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
  tolerance: {abs: 0, rel: 1.0e-09}
  tolerance_rule: echo
  reason: input echoed from parameters.yaml (I also checked against h w^3/12 at load time)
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  kind: calibrated
  tolerance: {abs: 5.0e-15, rel: 0}
  tolerance_rule: half-unit
  digits: "5.2083e-10"
  reason: "calibrated: w = 5 mm is the width that solves h w^3 / 12 = I for the printed I (twolink_model w_from_printed_I); the same width is then tested against the printed link mass (twolink_m_consistent). Printed 5.2083 x 10^-10: half a unit of the last printed digit"
  compare: value
  fit: forbes2011/twolink_model
- id: twolink_I_from_printed_w
  result: twolink_model
  key: I_from_printed_w
  quantity: I = h w^3/12 with the printed w = 4 mm
  value: 5.2083e-10
  printed: 5.2083 x 10^-10
  unit: m^4
  source: Table 3
  kind: consistency
  tolerance: {abs: 5.0e-15, rel: 0}
  tolerance_rule: half-unit
  digits: "5.2083e-10"
  reason: "the printed formula with the printed width must give the printed I, 5.2083 x 10^-10: half a unit of the last printed digit"
  deviation: 'Table 3 is inconsistent: h w^3/12 with w = 4 mm is 2.667e-10 m^4; w = 5 mm gives the printed I and, at rho =
    2700 kg/m^3, the printed link mass (errata forbes2011_twolink_table3_width). The model uses the printed I and m.'
  compare: value
  finding: table3_width
  counterfactual: {parameters: [twolink.table3.w, twolink.table3.h]}
- id: twolink_m_from_printed_w
  result: twolink_model
  key: m_from_printed_w
  quantity: link mass rho L h w with the printed w = 4 mm, rho = 2700 kg/m^3
  value: 0.3375
  printed: '0.3375'
  unit: kg
  source: Table 3
  kind: consistency
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "the printed link mass from the printed cross-section and length, at the density chosen for E = 70 GPa (aluminium, twolink.yaml choices.density); printed 0.3375: half a unit of the last printed digit"
  deviation: 'rho L h w with w = 4 mm is 0.27 kg, not the printed 0.3375 kg; w = 5 mm gives it (twolink_m_consistent), and the
    printed I (twolink_I_consistent). The model uses the printed m.'
  compare: value
  finding: table3_width
  counterfactual: {parameters: [twolink.table3.w, twolink.table3.h, twolink.table3.L, twolink.choices.density]}
- id: twolink_m_consistent
  result: twolink_model
  key: m_from_w_5mm
  quantity: link mass rho L h w with w = 5 mm, rho = 2700 kg/m^3
  value: 0.3375
  printed: '0.3375'
  unit: kg
  source: Table 3
  kind: consistency
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "aluminium density (chosen, E = 70 GPa) reproduces the printed mass with w = 5 mm; printed 0.3375: half a unit of the last printed digit"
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
  tolerance: {abs: 0.5, rel: 0}
  tolerance_rule: half-unit
  digits: ['1', '0']
  reason: "printed [1, 0]: half a unit of the last printed digit (the four decimals of the reason used before are tip_b's, not tip_a's)"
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
  kind: consistency
  tolerance:
    abs: 5.0e-05
    rel: 0
  tolerance_rule: half-unit
  digits: ['0.8365', '-0.4830']
  reason: 'consistency of the printed numbers: the tip position at theta_b from the printed link lengths (Table 3) and joint angles, printed to four decimals (half a unit in the last digit)'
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
  tolerance_rule: exact
  reason: modal residues of the mu = 1 map are indefinite (ratio < -0.1)
  unit: ''
- id: twolink_mu08_passive_kyp
  result: twolink_model
  key: passivity_mu08_kyp_pr
  quantity: 'u -> mu-tip rate (mu = 0.8) passive: the non-strict KYP LMI (PR) solved on the Kp-wrapped plant'
  value: true
  printed: passive when 0 <= mu < 1
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: the paper states the mu-tip map is passive for mu < 1 (large payloads)
  certificate: {key: passivity, index: ['0.8', kyp_status]}
  deviation: 'The KYP LMI on this map stops with a solver error (kyp_status: Clarabel NumericalError), which proves nothing
    either way: the row is unresolved (inconclusive) and is evidence for no claim. The modal residues decide instead
    (twolink_mu08_passive_residues: every elastic residue R_k = c_k b_k^T must be symmetric PSD for a lossless PR map,
    twolink.residues (R5), and the worst one is indefinite, so no feasible KYP solution exists).'
  unit: ''
- id: twolink_mu08_passive_residues
  result: twolink_model
  key: passivity_mu08_residue_ratio_min
  quantity: 'u -> mu-tip rate (mu = 0.8) passive: every modal residue R_k + R_k^T positive semidefinite (min / max eigenvalue
    ratio >= 0)'
  value: 0.0
  printed: passive when 0 <= mu < 1
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: ge
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: a symmetric PSD residue in every mode is necessary and sufficient for this lossless map to be PR (twolink.residues
    (R5)); the test that decides while the KYP solve of twolink_mu08_passive_kyp stops with a solver error and decides
    nothing (a negative ratio shows the map is not passive)
  deviation: 'For the finite-payload discretized arm the mu = 0.8 map is only nearly passive: the worst modal residue has
    min/max eigenvalue ratio -3.4e-3 (= -tan^2(theta/2), theta = 0.116 rad between c_k and b_k; -3e-4 with the payload
    x10, passivity_mu08_residue_ratio_min_payload_x10; the payload sweep is twolink_model residue_sweep). The SPR designs
    still stabilize the nonlinear arm (twolink_tracking).'
  unit: ''
  finding: passivity_large_payload
  counterfactual:
    parameters: [twolink.table3.m_tip2, twolink.table3.J_tip2, twolink.table3.m_tip1, twolink.table3.J_tip1, twolink.manoeuvre.mu]
    pairs: []
    why: "the ratio is continuous (-tan^2(theta/2) of the worst mode): which printed payload or mu makes every residue PSD. No pairs: two inputs pushed together to the edges of the range bring the ratio to ~1e-12, the scale of the eigenvector round-off, where a sign is no answer"
- id: twolink_residue_rank_one
  result: twolink_model
  key: residue_rank_one_identity
  quantity: 'every elastic modal residue of u -> rho_mu'' is R_k = c_k b_k^T (rank one) and the eigenvalues of its symmetric
    part are (b_k . c_k -+ |b_k| |c_k|)/2, over the payload sweep (x1 to x1000, mass and inertia or mass alone) and 1 to 3
    modes per link'
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 3.1, eq. (2) (our derivation, twolink.residues (R4), (R6), against our model)
  kind: consistency
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'our derivation checked against our model: c_k b_k^T from the modal problem against 2 x the residues at j omega_k
    of the state-space model''s eigendecomposition (and the pole frequencies), relative error <= twolink_model.IDENTITY_TOL
    = 1e-6 (round-off amplified by close poles, 3e-8 measured; a wrong structure differs at O(1))'
- id: twolink_residue_rates_mass_and_inertia
  result: twolink_model
  key: residue_rate_consistent
  index: mass_and_inertia
  quantity: 'payload mass and inertia x100 -> x1000: every mode''s misalignment approaches its limit as 1/s and lambda_min(S_k)
    as 1/s (the payload-rotation mode) or 1/s^2 (every other mode), 1 to 3 modes per link'
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 3.1 (our derivation, twolink.residues (R8)-(R10), against our model)
  kind: consistency
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'our derivation checked against our model: the measured ratios x100/x1000 (residue_rate_ratio,
    residue_lambda_rate_ratio) within twolink_model.RATE_FACTOR = 2 of the predicted 10 or 100; the limit of the
    payload-rotation mode is (R9)''s theta*'
- id: twolink_residue_rates_mass_only
  result: twolink_model
  key: residue_rate_consistent
  index: mass_only
  quantity: 'payload mass alone x100 -> x1000: every mode''s misalignment falls as 1/s and lambda_min(S_k) as 1/s^2, 1 to 3
    modes per link'
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 3.1 (our derivation, twolink.residues (R8), against our model)
  kind: consistency
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'our derivation checked against our model: as twolink_residue_rates_mass_and_inertia, every mode predicted 10
    (misalignment) and 100 (lambda_min)'
- id: twolink_residue_limit_pencil
  result: twolink_model
  key: residue_pencil_limit_consistent
  quantity: 'the large-payload limit of the payload-rotation mode in closed form ((R9): theta* = 0.0102, 0.0284, 0.0351 rad
    for 1, 2, 3 modes per link) equals the model''s limit extrapolated from x100 and x1000, and (R9) has no such mode when the
    mass alone grows'
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 3.1 (our derivation, twolink.residues (R9), against our model)
  kind: consistency
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'our derivation checked against our model: relative difference <= 1e-3 (the O(1/s^2) remainder of the
    extrapolation theta_lim = (s2 w(s2) - s1 w(s1))/(s2 - s1); 4e-5 measured)'
- id: twolink_mu08_misalignment_decreases
  result: twolink_model
  key: residue_worst_theta_decreases
  index: mass_and_inertia
  quantity: 'u -> mu-tip rate (mu = 0.8): the worst misalignment max_k |theta_k| between c_k and b_k decreases at every step of
    the link-2 payload (mass and inertia) x1, x10, x100, x1000, for 1, 2 and 3 modes per link'
  value: true
  printed: for manipulators carrying large payloads ... is passive when 0 <= mu < 1
  unit: ''
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'ref. [20]''s statement implies the violation of (R5) shrinks as the payload grows; a step counts when it lowers the
    angle by more than twolink_model.ANGLE_BAND = 1e-6 relative (core.decide.improves; eigenvector round-off ~1e-12, the
    smallest step 4 %)'
- id: twolink_mu08_passive_limit
  result: twolink_model
  key: residue_limit_passive
  index: mass_and_inertia
  quantity: 'u -> mu-tip rate (mu = 0.8) passive in the large-payload limit, payload mass and inertia scaled together: every
    misalignment tends to 0 (extrapolated limit |theta| <= 1e-2 x the x1 worst, 1 to 3 modes per link)'
  value: true
  printed: for manipulators carrying large payloads ... is passive when 0 <= mu < 1
  unit: ''
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'passive iff every theta_k = 0 (twolink.residues (R5), (R6)); the limit is the model''s, extrapolated from x100 and
    x1000 by the O(1/s) law (R10) (residue_limit_theta_extrapolated) and checked against the closed form (R9)
    (twolink_residue_limit_pencil); twolink_model.LIMIT_BAND = 1e-2 lies 25x from either outcome (mass alone: <= 5e-6 rad,
    3e-4 of the x1 worst; mass and inertia: 0.010-0.035 rad, 0.25-0.6 of it)'
  deviation: 'Not passive even in the limit: one elastic mode is the payload rotating on the arm''s elasticity (the two joints
    position the payload''s two translations, not its rotation), and its misalignment tends to theta* = 0.0102, 0.0284,
    0.0351 rad (1, 2, 3 modes per link; (R9)), not to 0, while its lambda_min(S_k) tends to 0 from below only as 1/s, as the
    rigid residue does (lambda_min / rigid residue stays at -0.009, residue_sweep lambda_min_over_rigid).'
  finding: payload_rotation_mode
- id: twolink_mu08_misalignment_decreases_mass_only
  result: twolink_model
  key: residue_worst_theta_decreases
  index: mass_only
  quantity: 'u -> mu-tip rate (mu = 0.8): the worst misalignment decreases at every step of the link-2 payload mass alone x1,
    x10, x100, x1000 (rotary inertia as Table 3), for 1, 2 and 3 modes per link'
  value: true
  printed: for manipulators carrying large payloads ... is passive when 0 <= mu < 1
  unit: ''
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: as twolink_mu08_misalignment_decreases, with the payload mass alone scaled
- id: twolink_mu08_passive_limit_mass_only
  result: twolink_model
  key: residue_limit_passive
  index: mass_only
  quantity: 'u -> mu-tip rate (mu = 0.8) passive in the large-payload limit, payload mass alone scaled: every misalignment tends
    to 0 (extrapolated limit |theta| <= 1e-2 x the x1 worst, 1 to 3 modes per link)'
  value: true
  printed: for manipulators carrying large payloads ... is passive when 0 <= mu < 1
  unit: ''
  source: Sec. 3.1 (from ref. [20])
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'as twolink_mu08_passive_limit, with the payload mass alone scaled ((R8): every mode tends to a mode of the arm with
    its tip pinned, theta_k = O(1/s))'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: prediction under the weights calibrated on Table 4 row 1 (3 % as for the single link)
  deviation: 'Not reproduced, cause unknown. Our SLSQP optimum of the same parameterization is J2 = 81.9, 68x below the printed
    5538.3361; reaching 5538 would need a far poorer design. Conventions (twolink_decoupled J2_conventions, twolink_ordering
    convention_ratio_spread): Table 4 and the full-order J2 follow J2 itself (printed/computed within a factor 1.55 over those
    six designs, against 3.17 for J2 squared); the printed 5538.3361 = 74.42^2, and our J2 squared is 1.21x the printed value,
    but reading it as J2 squared puts the decoupled design (74.4) below the printed full-order 80.9, against Sec. 7''s ordering.
    The ''early stop'' explanation given before has no support and is withdrawn.'
  unit: ''
  compare: value
  finding: decoupled_J2_unexplained
  group: decoupled_J2
  counterfactual:
    parameters: [twolink.table3.m_tip2, twolink.table3.J_tip2, twolink.table3.I]
    expensive: true
    outputs: scaling
    why: "a decoupled SLSQP design per evaluation (0.4 s); the printed output's scaling patterns (a power of ten, 2 pi, a factor, J2 squared) need only the design at the printed inputs and are tried by default"
- id: twolink_decoupled_J2_squared
  result: twolink_decoupled
  key: J2_squared
  quantity: J2 squared of the decoupled design (the J2-squared reading of the printed number)
  value: 5538.3361
  printed: '5538.3361'
  unit: ''
  source: Sec. 6.1.1, Sec. 7
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'issue 12 hypothesis: the paper may print J2 squared here (5538.3361 = 74.42^2); 3 % as for every predicted J2'
  deviation: Our J2 squared is 21 % above the printed number (J2 81.9 against sqrt(5538.3361) = 74.4), and the J2-squared
    reading contradicts the printed ordering (twolink_decoupled_J2).
  finding: decoupled_J2_unexplained
  group: decoupled_J2
  counterfactual:
    parameters: [twolink.table3.m_tip2, twolink.table3.J_tip2, twolink.table3.I]
    expensive: true
    outputs: scaling
    why: "a decoupled SLSQP design per evaluation (0.4 s); the printed output's scaling patterns (a power of ten, 2 pi, a factor, J2 squared) need only the design at the printed inputs and are tried by default"
- id: twolink_decoupled_damping_4
  result: twolink_ordering
  key: decoupled_damping_corner
  quantity: frequency where the decoupled controller adds damping
  value: 4.0
  printed: adds damping at approximately 4 rad/s
  unit: rad/s
  source: Sec. 6.1.1 (Fig. 9)
  kind: prediction
  tolerance: {abs: 0, rel: 0.05}
  tolerance_rule: approximately
  reason: "'approximately 4 rad/s': 5 % (this file's header; the factor 1.5 used before named no reason): the corner of the minimum Hermitian part of G(jw) (where it falls to half its low-frequency value). The reading was fixed after both readings were computed: the Hermitian part is largest at the bottom of the grid (decoupled_hermitian_peak_frequency = 1e-2 rad/s), so its peak cannot be what the text means"
  deviation: The Hermitian part of our decoupled design falls to half at 1.8 rad/s, outside a factor 1.5 of 4 rad/s; our decoupled
    design is not the printed one (twolink_decoupled_J2).
  finding: decoupled_J2_unexplained
  counterfactual:
    parameters: [twolink.table3.m_tip2, twolink.table3.J_tip2, twolink.table3.I]
    evaluator: twolink_decoupled
    expensive: true
    why: "a decoupled SLSQP design per evaluation (0.4 s), its damping corner read as twolink_ordering reads it; the printed 'approximately 4' has no digits to try output patterns on"
- id: twolink_decoupled_spr
  result: twolink_decoupled
  key: spr_certified
  quantity: decoupled controller SPR (frequency sweep + KYP LMI)
  value: true
  printed: SPR by construction
  source: Sec. 6.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Marquez-Damaren parameterization of each diagonal entry (Sec. 6.1) is SPR for every admissible
    parameter; the certificate (sweep and KYP LMI) checks the implementation'
  unit: ''
- id: twolink_decoupled_stable
  result: twolink_decoupled
  key: closed_loop_stable
  quantity: closed loop stable on the linear model
  value: true
  printed: '-'
  source: Sec. 6.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the optimizer''s J2 (a Lyapunov solution) is finite only for a Hurwitz closed loop (the objective
    returns a penalty otherwise), so a converged design is stable; the paper prints nothing here'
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
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/twolink.yaml weights.sigma_tau, residual: {rel: 0.005}}
  reason: 'the one weight scale (twolink.yaml weights.sigma_tau = sigma_n) is set so that this J2 matches (J2 is exactly proportional
    to the scale); result table4 computes it. 0.5 %: the best (Z, Kp) for the printed (a, h_1) is found by a multi-start search
    whose optimum moves by ~0.2 % with the starts'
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
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 3 % as for the single link (issue
    12: the 5 % used before had no reason other than the result)'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a search; under the position-noise weights (Kp
    finite, eigenvalues below 4 N/m) rows 2-5 come out more than 3 % above the printed J2 (row 3: 18 % above; row 1 is the
    calibration), and the printed rows'' trend is not kept (table4_at_published_decreasing).'
  finding: twolink_weights
  group: table4_J2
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
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 3 % as for the single link (issue
    12: the 5 % used before had no reason other than the result)'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a search; under the position-noise weights (Kp
    finite, eigenvalues below 4 N/m) rows 2-5 come out more than 3 % above the printed J2 (row 3: 18 % above; row 1 is the
    calibration), and the printed rows'' trend is not kept (table4_at_published_decreasing).'
  finding: twolink_weights
  group: table4_J2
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
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 3 % as for the single link (issue
    12: the 5 % used before had no reason other than the result)'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a search; under the position-noise weights (Kp
    finite, eigenvalues below 4 N/m) rows 2-5 come out more than 3 % above the printed J2 (row 3: 18 % above; row 1 is the
    calibration), and the printed rows'' trend is not kept (table4_at_published_decreasing).'
  finding: twolink_weights
  group: table4_J2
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
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'prediction: printed a, h_n; the unprinted Z and Kp re-optimized (multi-start). 3 % as for the single link (issue
    12: the 5 % used before had no reason other than the result)'
  deviation: 'With Z and Kp unprinted, the best (Z, Kp) for a printed row is a search; under the position-noise weights (Kp
    finite, eigenvalues below 4 N/m) rows 2-5 come out more than 3 % above the printed J2 (row 3: 18 % above; row 1 is the
    calibration), and the printed rows'' trend is not kept (table4_at_published_decreasing).'
  finding: twolink_weights
  group: table4_J2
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
  tolerance_rule: exact
  reason: the trend of Table 4, evaluated under our weights
  unit: ''
  deviation: 'J2 at the printed rows rises from row 2 to row 3 (table4 J2_at_published): the steady decrease of Table 4 is
    not kept at the printed (a, h_n) under the position-noise weights.'
  finding: twolink_weights
  group: table4_J2
- id: table4_J2_optimized_n1
  result: table4
  key: J2_optimized_le_at_published
  index: 0
  quantity: J2 re-optimized <= J2 at the printed row (n = 1)
  value: true
  printed: '166.287'
  source: Table 4, n = 1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row (a, h_n, with its best Z and Kp, J2_at_published) is a start of table4.reoptimize
    and, when it meets the SPR margin, a reference candidate itself (its J2 carried over), so J2_optimized <= J2_at_published
    exactly; compared with the printed number this row counted it a second time (issue 12), so it now checks only the construction'
  unit: ''
- id: table4_spr_n1
  result: table4
  key: spr_certified
  index: 0
  quantity: g(s) Z SPR, n = 1 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 6.2 constraint Re g(j w) >= margin on the grid (exchange method: every violation of a
    dense sweep is added and the problem re-solved) and Z = L L^T > 0 make g(s) Z SPR; certified on a 200/decade sweep 1e-4..1e8
    rad/s and by the KYP LMI, which checks the implementation'
  unit: ''
- id: table4_J2_optimized_n2
  result: table4
  key: J2_optimized_le_at_published
  index: 1
  quantity: J2 re-optimized <= J2 at the printed row (n = 2)
  value: true
  printed: '143.5452'
  source: Table 4, n = 2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row (a, h_n, with its best Z and Kp, J2_at_published) is a start of table4.reoptimize
    and, when it meets the SPR margin, a reference candidate itself (its J2 carried over), so J2_optimized <= J2_at_published
    exactly; compared with the printed number this row counted it a second time (issue 12), so it now checks only the construction'
  unit: ''
- id: table4_spr_n2
  result: table4
  key: spr_certified
  index: 1
  quantity: g(s) Z SPR, n = 2 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 6.2 constraint Re g(j w) >= margin on the grid (exchange method: every violation of a
    dense sweep is added and the problem re-solved) and Z = L L^T > 0 make g(s) Z SPR; certified on a 200/decade sweep 1e-4..1e8
    rad/s and by the KYP LMI, which checks the implementation'
  unit: ''
- id: table4_J2_optimized_n3
  result: table4
  key: J2_optimized_le_at_published
  index: 2
  quantity: J2 re-optimized <= J2 at the printed row (n = 3)
  value: true
  printed: '136.0341'
  source: Table 4, n = 3
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row (a, h_n, with its best Z and Kp, J2_at_published) is a start of table4.reoptimize
    and, when it meets the SPR margin, a reference candidate itself (its J2 carried over), so J2_optimized <= J2_at_published
    exactly; compared with the printed number this row counted it a second time (issue 12), so it now checks only the construction'
  unit: ''
- id: table4_spr_n3
  result: table4
  key: spr_certified
  index: 2
  quantity: g(s) Z SPR, n = 3 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 6.2 constraint Re g(j w) >= margin on the grid (exchange method: every violation of a
    dense sweep is added and the problem re-solved) and Z = L L^T > 0 make g(s) Z SPR; certified on a 200/decade sweep 1e-4..1e8
    rad/s and by the KYP LMI, which checks the implementation'
  unit: ''
- id: table4_J2_optimized_n4
  result: table4
  key: J2_optimized_le_at_published
  index: 3
  quantity: J2 re-optimized <= J2 at the printed row (n = 4)
  value: true
  printed: '105.7945'
  source: Table 4, n = 4
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row (a, h_n, with its best Z and Kp, J2_at_published) is a start of table4.reoptimize
    and, when it meets the SPR margin, a reference candidate itself (its J2 carried over), so J2_optimized <= J2_at_published
    exactly; compared with the printed number this row counted it a second time (issue 12), so it now checks only the construction'
  unit: ''
- id: table4_spr_n4
  result: table4
  key: spr_certified
  index: 3
  quantity: g(s) Z SPR, n = 4 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 6.2 constraint Re g(j w) >= margin on the grid (exchange method: every violation of a
    dense sweep is added and the problem re-solved) and Z = L L^T > 0 make g(s) Z SPR; certified on a 200/decade sweep 1e-4..1e8
    rad/s and by the KYP LMI, which checks the implementation'
  unit: ''
- id: table4_J2_optimized_n5
  result: table4
  key: J2_optimized_le_at_published
  index: 4
  quantity: J2 re-optimized <= J2 at the printed row (n = 5)
  value: true
  printed: '99.0982'
  source: Table 4, n = 5
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the printed row (a, h_n, with its best Z and Kp, J2_at_published) is a start of table4.reoptimize
    and, when it meets the SPR margin, a reference candidate itself (its J2 carried over), so J2_optimized <= J2_at_published
    exactly; compared with the printed number this row counted it a second time (issue 12), so it now checks only the construction'
  unit: ''
- id: table4_spr_n5
  result: table4
  key: spr_certified
  index: 4
  quantity: g(s) Z SPR, n = 5 (frequency sweep + KYP LMI)
  value: true
  printed: SPR (constraint)
  source: Sec. 6.2
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the Sec. 6.2 constraint Re g(j w) >= margin on the grid (exchange method: every violation of a
    dense sweep is added and the problem re-solved) and Z = L L^T > 0 make g(s) Z SPR; certified on a 200/decade sweep 1e-4..1e8
    rad/s and by the KYP LMI, which checks the implementation'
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  tolerance_rule: echo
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
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: at every order n the best order-(n-1) design padded with h_n = 0 (the same controller, its J2
    carried over, never evaluated again) is a reference candidate of table4.reoptimize (core.decide.select), so J2_optimized
    is non-increasing exactly, on any machine; the strict decrease is tested in twolink_ritz_strictly_decreasing'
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
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: prediction under the weights calibrated on Table 4 row 1 only; 3 % as for the single link
  unit: ''
  compare: value
  deviation: 'Our full-order optimum is J2 = 69.3, 14 % below the printed 80.9141: the best of three searches over every
    full-order SPR controller (KYP coordinates, twolink_full_order starts) from the eq. (7) optimum (J2_eq7 in 75.8-76.6
    from Q = R = Qc = I, 5-6 % below the printed: the eq. (7) search stops at different points of a flat valley as round-off
    moves its path), the decoupled design and Table 4 n = 5; the eq. (7) start wins. The printed design is a local optimum
    of the 29-variable eq. (7) problem, and with the weights calibrated on one Table 4 number the absolute level of another
    parameterization is a prediction.'
  finding: twolink_weights
- id: twolink_full_order_rolloff_1e4
  result: twolink_ordering
  key: full_order_rolloff_frequency
  quantity: roll-off frequency of the two-link full-order controller
  value: 10000.0
  printed: begins to roll off above 10^4 rad/s
  unit: rad/s
  source: Sec. 6.3.1 (Fig. 13)
  kind: prediction
  compare: ge
  tolerance: {abs: 5000.0, rel: 0}
  tolerance_rule: half-unit
  digits: "1e4"
  reason: "one-sided: the paper says only that the roll-off begins above 1e4 rad/s (a printed bound, half a unit of its printed digit '10^4'); sigma_max of G(jw) non-increasing above the reproduced frequency"
  deviation: 'Our full-order controller rolls off from 1.8e3 rad/s (the g(s) Z n = 5 design from 1.3e3 rad/s): later than
    the others, as printed, but not above 1e4 rad/s.'
  finding: twolink_weights
- id: twolink_full_order_rolls_off_last
  result: twolink_ordering
  key: full_order_rolls_off_last
  quantity: the full-order controller rolls off at a higher frequency than the other two
  value: true
  printed: unlike both the diagonal-decoupled and variable-order SPR controllers
  unit: ''
  source: Sec. 6.3.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: boolean (roll-off frequencies of twolink_ordering rolloff_frequency)
- id: twolink_full_order_spr
  result: twolink_full_order
  key: spr_certified
  quantity: full-order controller SPR (frequency sweep + KYP LMI)
  value: true
  printed: SPR by construction (KYP)
  source: Secs. 5.3, 6.3
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the design is in KYP coordinates with the KYP matrix the identity (Ac + Ac^T = -2 L L^T, Bc
    = Cc^T; twolink/kyp.py), as the eq. (7) stage is by eqs. (1a)-(1b) with Qc > 0 (Sec. 6.3); the certificate (sweep and
    KYP LMI) checks the implementation'
  unit: ''
- id: twolink_full_order_stable
  result: twolink_full_order
  key: closed_loop_stable
  quantity: closed loop stable on the linear model
  value: true
  printed: '-'
  source: Sec. 6.3
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the optimizer''s J2 (a Lyapunov solution) is finite only for a Hurwitz closed loop (the objective
    returns a penalty otherwise), so a converged design is stable; the paper prints nothing here'
  unit: ''
- id: twolink_full_below_ritz5
  result: twolink_ordering
  key: full_order_below_ritz_n5
  quantity: full order (6.3) below g(s) Z at n = 5 (6.2)
  value: true
  printed: 80.9141 < 99.0982
  source: Secs. 6.3.1, 7
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction (issue 12): the full-order search starts from the embedded best Table 4 order, so J2 <= the n =
    5 J2 whatever the weights (strictly below here: the search improves on the start); the paper''s parameterization alone
    is the prediction twolink_eq7_below_ritz5'
  unit: ''
- id: twolink_eq7_below_ritz5
  result: twolink_ordering
  key: eq7_below_ritz_n5
  quantity: full order, eq. (7) parameterization as printed, below g(s) Z at n = 5 (6.2)
  value: true
  printed: 80.9141 < 99.0982
  source: Secs. 6.3.1, 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: the printed ordering for the paper's own full-order parameterization (twolink_full_order J2_eq7, the SQP optimum
    from Q = R = Qc = I); J2 scales with the calibrated scale, so the ordering does not depend on it (under the torque + noise
    weights used before issue 12, without a Kp penalty, it did not hold)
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
  tolerance_rule: exact
  reason: the printed ordering
  deviation: 'Our decoupled optimum (J2 = 81.9) is below every g(s) Z design (140, 140, 112, 112, 96) and 18 % above our full-order
    design: the printed 5538 is not reproduced (see twolink_decoupled_J2).'
  unit: ''
  finding: decoupled_J2_unexplained
  group: decoupled_J2
- id: twolink_two_orders_of_magnitude
  result: twolink_ordering
  key: decoupled_over_full_order
  quantity: J2 decoupled / J2 full order
  value: 100.0
  printed: two orders of magnitude greater
  unit: ''
  source: Sec. 7
  kind: prediction
  tolerance:
    abs: 0
    rel: 0.5
  tolerance_rule: {reason: order of magnitude, why: the paper says 'two orders of magnitude'}
  reason: '''two orders of magnitude'' read as a ratio within a factor 2 of 100 (rel 0.5: 50..150); the printed numbers give
    68 (errata two_orders_of_magnitude)'
  deviation: Our decoupled design is 1.18x our full-order J2, not about 100x (twolink_decoupled_J2).
  finding: decoupled_J2_unexplained
  group: decoupled_J2
- id: twolink_ritz_nonincreasing
  result: twolink_ordering
  key: ritz_nonincreasing
  quantity: 'g(s) Z: J2 non-increasing with n'
  value: true
  printed: steadily decreases
  source: Sec. 6.2.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the same key as table4_nonincreasing (table4.reoptimize keeps the best of starts that include
    the padded order-(n-1) design)'
  unit: ''
  same_as: table4_nonincreasing
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: twolink_ritz_strictly_decreasing
  result: twolink_ordering
  key: ritz_strictly_decreasing
  quantity: 'g(s) Z: re-optimized J2 (best over starts) strictly decreases with n'
  value: true
  printed: steadily decreases from 166.2870 to 99.0982
  source: Sec. 6.2.1
  reason: each step lowers J2 by more than J2_BAND = 1e-4 relative (twolink_ordering.STRICT = core.decide.J2_BAND, the searches' resolution)
  deviation: 'The best over starts stalls too: J2 139.6 at n = 1 and 2 and 111.6 at n = 3 and 4 (table4 J2_optimized): the
    padded start is stationary, and the printed row n as a start does not escape it under these weights.'
  finding: ritz_stall
  group: table4_J2
- unit: ''
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  id: twolink_ritz_chain_strictly_decreasing
  result: twolink_ordering
  key: ritz_chain_strictly_decreasing
  quantity: 'g(s) Z: J2 of the warm-start chain (the paper''s procedure) strictly decreases with n'
  value: true
  printed: steadily decreases from 166.2870 to 99.0982
  source: Secs. 5.2.1, 6.2.1
  reason: each step lowers J2 by more than J2_BAND = 1e-4 relative (twolink_ordering.STRICT = core.decide.J2_BAND, the searches' resolution)
  deviation: 'The warm-start chain n -> n+1 (h_{n+1} = 1e-14) stalls at n = 2 and n = 4 (J2 111.6 at n = 3 and n = 4): the
    padded start is stationary, as in the single link.'
  finding: ritz_stall
  group: table4_J2
- id: twolink_all_spr
  result: twolink_ordering
  key: all_spr_certified
  quantity: every two-link design SPR-certified
  value: true
  printed: SPR
  source: Sec. 6
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the conjunction of twolink_decoupled_spr, table4_spr_n1..5 and twolink_full_order_spr, each guaranteed
    by its parameterization or constraint'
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
  tolerance_rule: exact
  reason: the robustness claim of the paper, on the nonlinear model
  unit: ''
- id: ordering_full_le_third
  result: ordering
  key: full_order_le_third_order
  quantity: full order J2 <= third order J2 (primary)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: the embedded third-order design is a start of the full-order search (families.full_order_search),
    and L-BFGS-B returns a point no worse than its start'
- id: full_order_le_third_every_family
  result: full_order
  key: le_third_order_every_family
  quantity: full order J2 <= third order J2 under every family
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction: as ordering_full_le_third, for every family of calibration'
- id: calibration_primary_is_criterion
  result: calibration
  key: primary_is_criterion_choice
  quantity: 'the primary pair (choices.basis, families.primary) is the one the written criterion picks'
  value: true
  printed: 'true'
  unit: ''
  source: parameters.yaml families.criterion
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'by construction of the choice: forbes2011.bases.choose applies parameters.yaml ''families.criterion'' to every pair''s summary (calibration families_by_basis); the row checks that the declared basis and primary family are that choice'
- id: calibration_primary_meets_criterion
  result: calibration
  key: primary_meets_criterion
  quantity: 'the primary pair meets every hard point of the criterion (paper''s channels only; printed J2 decreasing in n at the printed parameters; printed J2 above the H2 bound; tip position and rate weighted, no weight at a bound of the fit; finite gains)'
  value: true
  printed: 'true'
  unit: ''
  source: 'Secs. 4, 5 (parameters.yaml families.criterion, issue 29)'
  kind: consistency
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'a consistency check of the paper''s printed Table 2 against its own Sec. 4 setup under the families and bases we fit: selection, not a prediction (the criterion picks the primary). The primary is the pair giving up the fewest hard points'
  deviation: 'No pair (basis, family) meets every hard point (calibration families_by_basis): the paper-channel families give up three or four (the printed J2 are not decreasing at the printed parameters, c_v or r sits at the fit''s bound, and under the position-noise family the H2 bound lies above the printed n = 5 J2); the tip-force family gives up only the paper''s channels, in both bases, and is the primary (calibration criterion_choice).'
  finding: weights_unprinted
- id: family_full_below_third_rate_noise
  result: calibration
  key: full_below_third_by_family
  index: 0
  quantity: full order J2 < third order J2 (torque + rate noise)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1, 7
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); strict ''<'' (''<='' holds by construction of the full-order search)'
  deviation: 'Not determined under this family (calibration full_below_third_by_family is null): without a Kp penalty every design runs
    to the optimizers'' bound Kp = 1e4 N/m (finite_gains_by_family false), where the searches end on different local optima
    (the Ritz n = 1 search from the printed row ends at J2 2.2935, 2.309 or 2.395 on three round-off paths of
    tests/reliability/test_roundoff.py), while this ordering is a difference of ~1e-5 relative: inside the resolution.'
- id: family_ritz_strictly_decreasing_rate_noise
  result: calibration
  key: ritz_strictly_decreasing_by_family
  index: 0
  quantity: Ritz J2 strictly decreasing in n = 1..5 (torque + rate noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1, Table 2
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); a step that lowers J2 by less than ordering.STRICT (relative) is no decrease'
  deviation: 'The padded start h_{n+1} = 0 is stationary (Ritz stall, table2 docstring): the order evolution stalls at some
    n under this family (calibration families .. J2 .. table2).'
- id: family_ritz45_below_third_rate_noise
  result: calibration
  key: ritz45_below_third_by_family
  index: 0
  quantity: Ritz n = 4 and 5 below the third-order design (torque + rate noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); boolean'
  deviation: 'Not determined under this family (calibration ritz45_below_third_by_family is null): without a Kp penalty every design runs
    to the optimizers'' bound Kp = 1e4 N/m (finite_gains_by_family false), where the searches end on different local optima
    (the Ritz n = 1 search from the printed row ends at J2 2.2935, 2.309 or 2.395 on three round-off paths of
    tests/reliability/test_roundoff.py), while this ordering is a difference of ~1e-5 relative: inside the resolution.'
- id: family_near_2_8_rate_noise
  result: calibration
  key: near_2_8_by_family
  index: 0
  quantity: every SPR design |J2 - 2.8| < 0.15 (torque + rate noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 7
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); in the range of 2.8'''' read as |J2 - 2.8| < 0.15'
  deviation: 'Without a Kp penalty every design of this family runs to Kp of order 1e3-1e4 N/m and J2 falls well below 2.8
    (calibration families .. J2): the printed level holds only at the printed controllers.'
- id: family_full_below_third_position_noise
  result: calibration
  key: full_below_third_by_family
  index: 1
  quantity: full order J2 < third order J2 (torque + rate noise + position noise)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1, 7
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); strict ''<'' (''<='' holds by construction of the full-order search)'
  resolution: 
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + position noise", J2, full_order]}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order]}
- id: family_ritz_strictly_decreasing_position_noise
  result: calibration
  key: ritz_strictly_decreasing_by_family
  index: 1
  quantity: Ritz J2 strictly decreasing in n = 1..5 (torque + rate noise + position noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1, Table 2
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); a step that lowers J2 by less than ordering.STRICT (relative) is no decrease'
  deviation: 'The padded start h_{n+1} = 0 is stationary (Ritz stall, table2 docstring): the order evolution stalls at some
    n under this family (calibration families .. J2 .. table2).'
- id: family_ritz45_below_third_position_noise
  result: calibration
  key: ritz45_below_third_by_family
  index: 1
  quantity: Ritz n = 4 and 5 below the third-order design (torque + rate noise + position noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); boolean'
  deviation: The Ritz n = 4 optimum equals the n = 3 one under this family (Ritz stall) and stays above the third-order design.
  resolution: 
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + position noise", J2, table2, 3]}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order]}
    - a: {key: families, index: ["torque + rate noise + position noise", J2, table2, 4]}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order]}
- id: family_near_2_8_position_noise
  result: calibration
  key: near_2_8_by_family
  index: 1
  quantity: every SPR design |J2 - 2.8| < 0.15 (torque + rate noise + position noise)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 7
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); in the range of 2.8'''' read as |J2 - 2.8| < 0.15'
- id: family_full_below_third_tip_force
  result: calibration
  key: full_below_third_by_family
  index: 2
  quantity: full order J2 < third order J2 (torque + rate noise + tip force)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1, 7
  kind: by construction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: strict '<' ('<=' holds by construction of the full-order search)
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + tip force", J2, full_order]}
      b: {key: families, index: ["torque + rate noise + tip force", J2, third_order]}
  same_as: ordering_full_third
- id: family_eq7_below_third_position_noise
  result: full_order
  key: eq7_below_third_by_family
  index: "torque + rate noise + position noise"
  quantity: eq. (7) full-order J2 < third order J2 (torque + rate noise + position noise)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1, 7
  kind: illustration
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'shown, not counted: under an inadmissible pair (calibration families_by_basis: this family gives up three or more of the criterion''s hard points in both bases); strict ''<'' for the paper''s parameterization (full_order J2_eq7_best_by_family against calibration''s third-order J2 of the family); nothing holds by construction (eq. (7) does not contain the third-order design)'
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_eq7_best_by_family, index: "torque + rate noise + position noise"}
      b: {result: calibration, key: families, index: ["torque + rate noise + position noise", J2, third_order], spreads: [{result: design_spread, key: third_order, index: J2_spread}]}
  deviation: 'The eq. (7) optimum (2.8048) lies above the third-order design (2.8003) under the position-noise family too.'
- id: family_eq7_below_third_tip_force
  result: full_order
  key: eq7_below_third_by_family
  index: "torque + rate noise + tip force"
  quantity: eq. (7) full-order J2 < third order J2 (torque + rate noise + tip force)
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 5.1.1, 5.3.1, 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: strict '<' for the paper's parameterization (full_order J2_eq7_best_by_family against calibration's third-order
    J2 of the family); nothing holds by construction (eq. (7) does not contain the third-order design). The band alone (no design spread under this family, as family_full_below_third_tip_force)
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_eq7_best_by_family, index: "torque + rate noise + tip force"}
      b: {result: calibration, key: families, index: ["torque + rate noise + tip force", J2, third_order]}
  deviation: 'Under the tip-force family, which fits Table 2 closest, the eq. (7) optimum (2.805; 2.804 under the SkylakeX
    BLAS kernel, where the eq. (7) search from full_order_start ends elsewhere in its flat valley) lies above the
    third-order design (2.7745), by about 110 times the band.'
  finding: eq7_above_third_order
  same_as: ordering_eq7_third
- id: family_ritz_strictly_decreasing_tip_force
  result: calibration
  key: ritz_strictly_decreasing_by_family
  index: 2
  quantity: Ritz J2 strictly decreasing in n = 1..5 (torque + rate noise + tip force)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1, Table 2
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: a step that lowers J2 by less than ordering.STRICT (relative) is no decrease
  deviation: 'The padded start h_{n+1} = 0 is stationary (Ritz stall, table2 docstring): the order evolution stalls at some
    n under this family (calibration families .. J2 .. table2).'
  same_as: ordering_ritz_strictly_decreasing
  finding: ritz_stall
- id: family_ritz45_below_third_tip_force
  result: calibration
  key: ritz45_below_third_by_family
  index: 2
  quantity: Ritz n = 4 and 5 below the third-order design (torque + rate noise + tip force)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 5.2.1
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: boolean
  deviation: The Ritz n = 4 optimum equals the n = 3 one under this family (Ritz stall) and stays above the third-order design.
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + tip force", J2, table2, 3]}
      b: {key: families, index: ["torque + rate noise + tip force", J2, third_order]}
    - a: {key: families, index: ["torque + rate noise + tip force", J2, table2, 4]}
      b: {key: families, index: ["torque + rate noise + tip force", J2, third_order]}
  same_as: ordering_ritz45_third
  finding: ritz_stall
- id: family_near_2_8_tip_force
  result: calibration
  key: near_2_8_by_family
  index: 2
  quantity: every SPR design |J2 - 2.8| < 0.15 (torque + rate noise + tip force)
  value: true
  printed: 'true'
  unit: ''
  source: Sec. 7
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: '''in the range of 2.8'' read as |J2 - 2.8| < 0.15'
  same_as: ordering_near_2_8
- id: basis_cf_h2_not_spr
  result: calibration
  key: families_by_basis
  index: [clamped_free, "torque + rate noise + tip force", h2_optimum_spr]
  quantity: 'unconstrained H2 controller is SPR (clamped-free basis, tip-force family)'
  value: false
  printed: 'not SPR'
  unit: ''
  source: 'Sec. 4'
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'under the other admissible pair of the criterion (clamped-free basis, tip-force family, its weights fitted in that basis; calibration admissible_pairs): boolean (the same statement as h2_not_spr)'
  deviation: 'Under the clamped-free pair too the unconstrained H2 optimum is SPR (calibration families_by_basis).'
  finding: weights_unprinted
- id: basis_cf_ritz45_below_third
  result: calibration
  key: families_by_basis
  index: [clamped_free, "torque + rate noise + tip force", ritz45_below_third]
  quantity: 'Ritz n = 4 and 5 below the third-order design (clamped-free basis, tip-force family)'
  value: true
  printed: 'reduced more than the controller of Section 5.1'
  unit: ''
  source: 'Sec. 5.2.1'
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'under the other admissible pair of the criterion (clamped-free basis, tip-force family, its weights fitted in that basis; calibration admissible_pairs): boolean (the same statement as ordering_ritz45_third)'
  deviation: 'The Ritz n = 4 optimum equals the n = 3 one (Ritz stall) and stays above the third-order design in the clamped-free basis too.'
  finding: ritz_stall
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families_by_basis, index: [clamped_free, "torque + rate noise + tip force", J2, table2, 3]}
      b: {key: families_by_basis, index: [clamped_free, "torque + rate noise + tip force", J2, third_order]}
    - a: {key: families_by_basis, index: [clamped_free, "torque + rate noise + tip force", J2, table2, 4]}
      b: {key: families_by_basis, index: [clamped_free, "torque + rate noise + tip force", J2, third_order]}
- id: basis_cf_ritz_strictly_decreasing
  result: calibration
  key: families_by_basis
  index: [clamped_free, "torque + rate noise + tip force", ritz_strictly_decreasing]
  quantity: 'Ritz J2 strictly decreasing in n = 1..5 (clamped-free basis, tip-force family)'
  value: true
  printed: 'J2 = 2.9226, 2.8656, 2.8497, 2.8043, 2.7925'
  unit: ''
  source: 'Sec. 5.2.1, Table 2'
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'under the other admissible pair of the criterion (clamped-free basis, tip-force family, its weights fitted in that basis; calibration admissible_pairs): a step that lowers J2 by less than ordering.STRICT (relative) is no decrease'
  deviation: 'The order evolution stalls at n = 2 and n = 4 in the clamped-free basis as in the model basis (the padded start is stationary).'
  finding: ritz_stall
- id: basis_cf_near_2_8
  result: calibration
  key: families_by_basis
  index: [clamped_free, "torque + rate noise + tip force", near_2_8]
  quantity: 'every SPR design |J2 - 2.8| < 0.15 (clamped-free basis, tip-force family)'
  value: true
  printed: 'in the range of J2 = 2.8'
  unit: ''
  source: 'Sec. 7'
  kind: prediction
  compare: bool
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: exact
  reason: 'under the other admissible pair of the criterion (clamped-free basis, tip-force family, its weights fitted in that basis; calibration admissible_pairs): ''in the range of 2.8'' read as |J2 - 2.8| < 0.15'
- id: spread_table2_n5_map_stable
  result: design_spread
  key: table2_n5
  index: [robustness_map, unstable_cells_any]
  quantity: cells of the tip-mass/EI map unstable for some member of the near-optimal set of the re-optimized Ritz n = 5 design (Sec. 5.2)
  value: 0
  printed: robust to mass and stiffness perturbations (SPR)
  unit: cells
  source: Secs. 1, 4 (SPR controllers and the passivity theorem)
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'the robustness claim tested on the worst member of the set (parameters.yaml design_spread.claim_design: worst), on the map of ws_spr_designs_robust: no cell unstable for any member'
- id: spread_third_order_map_stable
  result: design_spread
  key: third_order
  index: [robustness_map, unstable_cells_any]
  quantity: cells of the tip-mass/EI map unstable for some member of the near-optimal set of the third-order design (Sec. 5.1)
  value: 0
  printed: robust to mass and stiffness perturbations (SPR)
  unit: cells
  source: Secs. 1, 4 (SPR controllers and the passivity theorem)
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'the robustness claim tested on the worst member of the set (parameters.yaml design_spread.claim_design: worst), on the map of ws_spr_designs_robust: no cell unstable for any member'
- id: spread_full_order_map_stable
  result: design_spread
  key: full_order
  index: [robustness_map, unstable_cells_any]
  quantity: cells of the tip-mass/EI map unstable for some member of the near-optimal set of the full-order design (Sec. 5.3)
  value: 0
  printed: robust to mass and stiffness perturbations (SPR)
  unit: cells
  source: Secs. 1, 4 (SPR controllers and the passivity theorem)
  kind: prediction
  compare: le
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: 'the robustness claim tested on the worst member of the set (parameters.yaml design_spread.claim_design: worst), on the map of ws_spr_designs_robust: no cell unstable for any member'
# Issue 29, item 7: time-response claims. Each threshold below is a reading of the paper's words,
# committed in this form before the code that computes its quantity existed (criteria.yaml
# time_response_readings: the commit that added these rows, then src/replicate/forbes2011/time_response.py).
- id: table2_n45_tip_identical
  result: table2
  key: tip_difference_published
  index: 3
  quantity: "max over the run of |rho_4(t) - rho_5(t)| / |rho(0)|: nominal tip positions of the printed n = 4 and n = 5 controllers from [rho(0), rho'(0)] = [pi/4, 1]"
  value: 0.0
  printed: "The system response as controlled by the n=4 and n=5 order controllers is almost identical"
  unit: ''
  source: Sec. 5.2.1 (Fig. 6)
  kind: prediction
  tolerance: {abs: 0.05, rel: 0}
  tolerance_rule: {reason: reading of words, words: almost identical, threshold: {abs: 0.05}}
  reason: "'almost identical' read as: the two printed controllers' nominal tip-position responses (responses_published, the curves of Fig. 6) differ by at most 5 % of the initial tip position rho(0) = pi/4 at every sample of the run (0..12 s). 5 %: at Fig. 6's scale, where the curves span rho(0), two curves closer than 5 % of the plotted range read as one line. The threshold was fixed before the difference was computed; the printed designs' settling times (table2 settling_published) had been quoted in issue 29 and are the other reading (table2_n45_settling_close)"
- id: table2_n45_rate_identical
  result: table2
  key: tip_rate_difference_published
  index: 3
  quantity: "max over the run of |rho'_4(t) - rho'_5(t)| / |rho'(0)|: nominal tip rates of the printed n = 4 and n = 5 controllers from [pi/4, 1]"
  value: 0.0
  printed: "The system response as controlled by the n=4 and n=5 order controllers is almost identical"
  unit: ''
  source: Sec. 5.2.1 (Fig. 6)
  kind: prediction
  tolerance: {abs: 0.05, rel: 0}
  tolerance_rule: {reason: reading of words, words: almost identical, threshold: {abs: 0.05}}
  reason: "the same reading as table2_n45_tip_identical for the tip rate, the other curve of Fig. 6: at most 5 % of the initial tip rate rho'(0) = 1 m/s at every sample of the run. Fixed before the difference was computed"
- id: table2_n45_settling_close
  result: table2
  key: settling_ratio_published
  index: 3
  quantity: "2 % settling time of the printed n = 5 controller over that of n = 4 (nominal, from [pi/4, 1])"
  value: 1.0
  printed: "The system response as controlled by the n=4 and n=5 order controllers is almost identical"
  unit: ''
  source: Sec. 5.2.1 (Fig. 6)
  kind: prediction
  tolerance: {abs: 0.1, rel: 0}
  tolerance_rule: {reason: reading of words, words: almost identical, threshold: {abs: 0.1}}
  reason: "the second reading of 'almost identical' (issue 29's): the settling times (2 % band, evaluation.response_metrics) agree within 10 %, either way. Not blind: issue 29 quoted the printed designs' settling times before this row was written"
  deviation: "the printed n = 5 design settles at 0.675 times the n = 4 design's settling time (2.73 s against 4.05 s, table2 settling_published), outside 10 %; its responses differ by at most 0.7 % of rho(0) (table2_n45_tip_identical), so the band statistic, not the curves, separates them"
  finding: settling_band_sensitive
- id: twolink_decoupled_residual_x_vibration
  result: twolink_tracking
  key: decoupled_over_full_order_residual_rate_x
  quantity: "RMS of the tip x rate after the slew (t from t_b to the horizon, where the desired rate is zero), decoupled design over full-order design; nominal payload, feedforward + feedback (Figs. 10, 14)"
  value: 2.0
  printed: "there is a residual vibration in the x direction of the manipulator (as shown in the velocity plot of Fig. 10), which is undesirable (Sec. 6.1.1); full order: with no residual vibration (Sec. 6.3.1)"
  unit: ''
  source: Secs. 6.1.1, 6.3.1 (Figs. 10, 14)
  kind: prediction
  compare: ge
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: {reason: reading of words, words: residual vibration (decoupled) against no residual vibration (full order), threshold: {abs: 0}}
  reason: "the decoupled design's residual x vibration against the full order's none, read as: the RMS tip x rate once the slew has ended is at least twice the full order's (the threshold is the value 2, one-sided). Fixed before the residual rates were computed; the tracking errors of the three designs (twolink_tracking) had been printed once while reading the code"
- id: twolink_ritz_full_same_time
  result: twolink_tracking
  key: ritz_n5_over_full_order_rms_error
  quantity: "RMS tip tracking error |rho - rho_d| over the run, Ritz n = 5 design over full-order design; nominal payload, feedforward + feedback (Figs. 12, 14)"
  value: 1.0
  printed: "However, the performance of the variable-order and full-order SPR controller is essentially the same"
  unit: ''
  source: Sec. 6.3.1 (Figs. 12, 14)
  kind: prediction
  tolerance: {abs: 0.1, rel: 0}
  tolerance_rule: {reason: reading of words, words: essentially the same, threshold: {abs: 0.1}}
  reason: "'essentially the same' performance read as RMS tip tracking errors within 10 % of each other, either way. The threshold was fixed before this ratio was computed; the full order's RMS error (twolink_tracking full_order_tracking_rms_error) had been printed once while reading the code"
- id: twolink_full_beats_decoupled_time
  result: twolink_tracking
  key: decoupled_over_full_order_rms_error
  quantity: "RMS tip tracking error |rho - rho_d| over the run, decoupled design over full-order design; nominal payload, feedforward + feedback (Figs. 10, 14)"
  value: 1.25
  printed: "The full-order SPR controller outperforms the diagonal-decoupled SPR controller significantly"
  unit: ''
  source: Sec. 6.3.1 (Figs. 10, 14)
  kind: prediction
  compare: ge
  tolerance: {abs: 0, rel: 0}
  tolerance_rule: {reason: reading of words, words: outperforms significantly, threshold: {abs: 0}}
  reason: "'outperforms ... significantly' read as the decoupled design's RMS tip tracking error at least 25 % above the full order's (the threshold is the value 1.25, one-sided). Not blind: both RMS errors (twolink_tracking decoupled_tracking_rms_error, full_order_tracking_rms_error) had been printed once while reading the code, before this row was written"
  deviation: "our decoupled design tracks the slew with a smaller RMS tip error than our full order (0.75 times it): our decoupled optimum (J2 81.9) is not the printed one (5538.3361) and is nearly as good as the full order in J2 too, so the printed design's poor time response cannot be tested on it"
  finding: decoupled_J2_unexplained
