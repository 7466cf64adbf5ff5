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
  kind: calibrated
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'calibrated: Table 2 prints one J2 per row, and the weights were fitted to it (J2 of the printed controller, row
    table2_J2_published_params_n1). The re-optimized J2 can only lie below that fitted value (the printed row is one of the
    starts), so agreement within 3 % measures how flat J2 is around the printed design, not a prediction of the printed number'
  fit: forbes2011/calibration
  deviation: 'Under the primary weight family the re-optimized n = 1 design lies more than 3 % below the printed J2 (a flat
    valley: the printed row is not the optimum of the fitted J2; calibration stationarity). Under the tip-force family it
    is within 3 % (calibration families .. J2 .. table2).'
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
  kind: calibrated
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'calibrated: Table 2 prints one J2 per row, and the weights were fitted to it (J2 of the printed controller, row
    table2_J2_published_params_n2). The re-optimized J2 can only lie below that fitted value (the printed row is one of the
    starts), so agreement within 3 % measures how flat J2 is around the printed design, not a prediction of the printed number'
  fit: forbes2011/calibration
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
  kind: calibrated
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'calibrated: Table 2 prints one J2 per row, and the weights were fitted to it (J2 of the printed controller, row
    table2_J2_published_params_n3). The re-optimized J2 can only lie below that fitted value (the printed row is one of the
    starts), so agreement within 3 % measures how flat J2 is around the printed design, not a prediction of the printed number'
  fit: forbes2011/calibration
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
  kind: calibrated
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'calibrated: Table 2 prints one J2 per row, and the weights were fitted to it (J2 of the printed controller, row
    table2_J2_published_params_n4). The re-optimized J2 can only lie below that fitted value (the printed row is one of the
    starts), so agreement within 3 % measures how flat J2 is around the printed design, not a prediction of the printed number'
  fit: forbes2011/calibration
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
  kind: calibrated
  compare: value
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'calibrated: Table 2 prints one J2 per row, and the weights were fitted to it (J2 of the printed controller, row
    table2_J2_published_params_n5). The re-optimized J2 can only lie below that fitted value (the printed row is one of the
    starts), so agreement within 3 % measures how flat J2 is around the printed design, not a prediction of the printed number'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_a_n1
  result: table2
  key: a_optimized
  index: 0
  quantity: a, n=1
  value: 67.5816
  printed: '67.5816'
  unit: 1/s
  source: Table 2, row 1
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_Kp_n2
  result: table2
  key: Kp_optimized
  index: 1
  quantity: Kp, n=2
  value: 3.0366
  printed: '3.0366'
  unit: N/m
  source: Table 2, row 2
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_a_n2
  result: table2
  key: a_optimized
  index: 1
  quantity: a, n=2
  value: 51.5546
  printed: '51.5546'
  unit: 1/s
  source: Table 2, row 2
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: "Under the half-unit rule (issue 27, item 9): the re-optimized h_1 of row 2 lies in a flat J2 landscape and is not pinned to the printed four decimals; the 1 + 5 % used before had no criterion fixed first. Calibrated: shown, not counted."
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_Kp_n3
  result: table2
  key: Kp_optimized
  index: 2
  quantity: Kp, n=3
  value: 3.1642
  printed: '3.1642'
  unit: N/m
  source: Table 2, row 3
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_a_n3
  result: table2
  key: a_optimized
  index: 2
  quantity: a, n=3
  value: 57.5076
  printed: '57.5076'
  unit: 1/s
  source: Table 2, row 3
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_Kp_n4
  result: table2
  key: Kp_optimized
  index: 3
  quantity: Kp, n=4
  value: 3.5218
  printed: '3.5218'
  unit: N/m
  source: Table 2, row 4
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_a_n4
  result: table2
  key: a_optimized
  index: 3
  quantity: a, n=4
  value: 33.1138
  printed: '33.1138'
  unit: 1/s
  source: Table 2, row 4
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  fit: forbes2011/calibration
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  fit: forbes2011/calibration
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  fit: forbes2011/calibration
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_Kp_n5
  result: table2
  key: Kp_optimized
  index: 4
  quantity: Kp, n=5
  value: 3.4857
  printed: '3.4857'
  unit: N/m
  source: Table 2, row 5
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
- id: table2_a_n5
  result: table2
  key: a_optimized
  index: 4
  quantity: a, n=5
  value: 42.2523
  printed: '42.2523'
  unit: 1/s
  source: Table 2, row 5
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  kind: calibrated
  tolerance: {abs: 5.0e-05, rel: 0}
  tolerance_rule: half-unit
  reason: "calibrated: the printed design (h_n, a, Kp of each row) entered the weight fit through the stationarity conditions d ln J2 / d ln theta = 0 at the printed parameters (calibration, lambda = 0.1), and it is a start of the re-optimization; the re-optimized value is compared with the printed four decimals: half a unit of the last digit (the 5 % used before, 'for a flat landscape', had no criterion fixed first)"
  deviation: 'J2 is flat in the design variables (see calibration stationarity and the order-evolution figure): the re-optimized
    optimum under the primary weight family lies elsewhere; the printed parameters are evaluated in J2_at_published'
  fit: forbes2011/calibration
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
  deviation: "As table2_dc_gain_n5: outside 'approximately 10 dB' under the 5 % rule (issue 27, item 9); the +-3 dB used before had no named reason."
  finding: weights_unprinted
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
  deviation: Our third-order design (J2 1 % below the printed one) settles into the 2 % band in 3.7 s; the paper does not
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
  deviation: "As table2_dc_gain_n5: outside 'approximately 10 dB' under the 5 % rule (issue 27, item 9); the +-3 dB used before had no named reason."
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
  distinct: "the roll-off is read on the 100-per-decade frequency grid, so two designs share its point 10^2.42 rad/s: third_order_rolloff is another design (J2 2.80033 against 2.79947)"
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
  reason: boolean, under the primary weight family (torque + rate noise + position noise, chosen by the criterion of parameters.yaml
    'families'); under the tip-force family the H2 optimum is SPR (ws_h2_not_spr_tip_force, claim h2_not_spr)
- id: h2_lower_bound
  result: h2_optimal
  key: J2
  quantity: unconstrained H2 optimum at most the best printed SPR J2 (+3 % calibration level)
  value: 2.7925
  printed: 2.7925 (best SPR, Table 2)
  unit: ''
  source: Sec. 4 / Table 2
  kind: by construction
  compare: le
  tolerance:
    abs: 0
    rel: 0.03
  tolerance_rule: {reason: calibrated fit residual, criterion: data/forbes2011/parameters.yaml families.criterion, residual: {rel: 0.03}}
  reason: 'by construction: at each Kp the unconstrained H2 (LQG) controller minimizes J2 over every stabilizing controller
    and Kp is searched too, so J2_h2 is at most J2 of the printed n = 5 controller under the same weights (table2_J2_published_params_n5,
    fitted to 2.7925 within 3 %). One-sided: the paper prints no H2 J2, only that it is the unconstrained optimum'
- unit: ''
  kind: prediction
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
  reason: the Sec. 4 statement under the position-noise family (the primary; weights_sensitivity)
  same_as: h2_not_spr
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
  reason: the Sec. 4 statement under the tip-force family (the family chosen before issue 12)
  deviation: Under the tip-force family the unconstrained H2 optimum is SPR (KYP certificate), so the paper's motivation for
    the constrained design is lost under it (claim h2_not_spr).
  finding: weights_unprinted
- unit: ''
  kind: prediction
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
  reason: '"not robust" read as: unstable in at least one cell of the tip-mass x EI map'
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
  quantity: unconstrained H2 controller stable on the whole tip-mass/EI map, tip-force (chosen) weight set
  value: false
  printed: not robust to mass and stiffness perturbations
  source: Sec. 4
  reason: '"not robust" read as: unstable in at least one cell of the tip-mass x EI map'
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
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: strict '<'. 'full <= third' holds by construction (the full-order search starts from the embedded third-order design,
    row ordering_full_le_third); that the richer full-order set is strictly better is the claim, and is what this row tests
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: J2_full_order, spreads: [{result: design_spread, key: full_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_full_order}}
      b: {key: J2_third_order, spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
  group: single_link_full_vs_third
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
  kind: prediction
  tolerance:
    abs: 5.0e-05
    rel: 0
  tolerance_rule: half-unit
  digits: ['0.8365', '-0.4830']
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
  tolerance_rule: exact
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
  tolerance_rule: exact
  reason: the paper states the mu-tip map is passive for mu < 1 (large payloads)
  certificate: {key: passivity, index: ['0.8', kyp_status]}
  deviation: 'The KYP LMI on this map stops with a solver error (kyp_status), a certificate neither way: the row is unresolved,
    and the modal residues decide instead (twolink_mu08_passive_residues: every modal residue R_k = c_k b_k^T must be
    symmetric PSD for a lossless PR map, and the worst one is indefinite, so no KYP certificate can exist).'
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
  reason: a PSD residue in every mode is necessary for a lossless PR map; the test that decides when the KYP solve of
    twolink_mu08_passive_kyp stops without a certificate (a negative ratio shows the map is not passive)
  deviation: 'For the finite-payload discretized arm the mu = 0.8 map is only nearly passive: the worst modal residue has
    min/max eigenvalue ratio -3.4e-3 (-3e-4 with a 10x payload: passivity holds in the large-payload limit of ref. [20];
    value passivity_mu08_residue_ratio_min_payload_x10). The SPR designs still stabilize the nonlinear arm (twolink_tracking).'
  unit: ''
  finding: passivity_large_payload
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
  quantity: the primary family is the one the written criterion picks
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
  reason: 'by construction of the choice: calibration.criterion_choice applies parameters.yaml ''families.criterion'' to the
    families'' summaries; the row checks that the declared primary is that choice'
- id: calibration_primary_meets_criterion
  result: calibration
  key: primary_meets_criterion
  quantity: the primary family meets all five points of the criterion
  value: true
  printed: 'true'
  unit: ''
  source: Secs. 4, 5 (issue 12 criterion)
  kind: prediction
  compare: bool
  tolerance:
    abs: 0
    rel: 0
  tolerance_rule: exact
  reason: the qualitative statements (H2 optimum not SPR, SPR constraint active, finite gains) are computed, not fitted; only
    the 3 % J2 match is the fit's
- id: family_full_below_third_rate_noise
  result: calibration
  key: full_below_third_by_family
  index: 0
  quantity: full order J2 < third order J2 (torque + rate noise)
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
  reason: strict '<' ('<=' holds by construction of the full-order search)
  deviation: 'Not determined under this family (calibration full_below_third_by_family is null): without a Kp penalty every design runs
    to the optimizers'' bound Kp = 1e4 N/m (finite_gains_by_family false), where the searches end on different local optima
    (the Ritz n = 1 search from the printed row ends at J2 2.2935, 2.309 or 2.395 on three round-off paths of
    tests/reliability/test_roundoff.py), while this ordering is a difference of ~1e-5 relative: inside the resolution.'
  finding: weights_unprinted
- id: family_ritz_strictly_decreasing_rate_noise
  result: calibration
  key: ritz_strictly_decreasing_by_family
  index: 0
  quantity: Ritz J2 strictly decreasing in n = 1..5 (torque + rate noise)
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
  finding: ritz_stall
- id: family_ritz45_below_third_rate_noise
  result: calibration
  key: ritz45_below_third_by_family
  index: 0
  quantity: Ritz n = 4 and 5 below the third-order design (torque + rate noise)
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
  deviation: 'Not determined under this family (calibration ritz45_below_third_by_family is null): without a Kp penalty every design runs
    to the optimizers'' bound Kp = 1e4 N/m (finite_gains_by_family false), where the searches end on different local optima
    (the Ritz n = 1 search from the printed row ends at J2 2.2935, 2.309 or 2.395 on three round-off paths of
    tests/reliability/test_roundoff.py), while this ordering is a difference of ~1e-5 relative: inside the resolution.'
  finding: weights_unprinted
- id: family_near_2_8_rate_noise
  result: calibration
  key: near_2_8_by_family
  index: 0
  quantity: every SPR design |J2 - 2.8| < 0.15 (torque + rate noise)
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
  deviation: 'Without a Kp penalty every design of this family runs to Kp of order 1e3-1e4 N/m and J2 falls well below 2.8
    (calibration families .. J2): the printed level holds only at the printed controllers.'
  finding: weights_unprinted
- id: family_full_below_third_position_noise
  result: calibration
  key: full_below_third_by_family
  index: 1
  quantity: full order J2 < third order J2 (torque + rate noise + position noise)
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
  reason: strict '<' ('<=' holds by construction of the full-order search)
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + position noise", J2, full_order], spreads: [{result: design_spread, key: full_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_full_order}}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order], spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
  same_as: ordering_full_third
- id: family_ritz_strictly_decreasing_position_noise
  result: calibration
  key: ritz_strictly_decreasing_by_family
  index: 1
  quantity: Ritz J2 strictly decreasing in n = 1..5 (torque + rate noise + position noise)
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
  finding: ritz_stall
  same_as: ordering_ritz_strictly_decreasing
- id: family_ritz45_below_third_position_noise
  result: calibration
  key: ritz45_below_third_by_family
  index: 1
  quantity: Ritz n = 4 and 5 below the third-order design (torque + rate noise + position noise)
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
    - a: {key: families, index: ["torque + rate noise + position noise", J2, table2, 3], members: {result: near_optimal, key: members, index: J2_ritz_4}}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order], spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
    - a: {key: families, index: ["torque + rate noise + position noise", J2, table2, 4], spreads: [{result: design_spread, key: table2_n5, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_ritz_5}}
      b: {key: families, index: ["torque + rate noise + position noise", J2, third_order], spreads: [{result: design_spread, key: third_order, index: J2_spread}], members: {result: near_optimal, key: members, index: J2_third_order}}
  finding: ritz_stall
  same_as: ordering_ritz45_third
- id: family_near_2_8_position_noise
  result: calibration
  key: near_2_8_by_family
  index: 1
  quantity: every SPR design |J2 - 2.8| < 0.15 (torque + rate noise + position noise)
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
- id: family_full_below_third_tip_force
  result: calibration
  key: full_below_third_by_family
  index: 2
  quantity: full order J2 < third order J2 (torque + rate noise + tip force)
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
  reason: strict '<' ('<=' holds by construction of the full-order search)
  resolution:
    band:
      rel: 1.0e-4
      reason: core.decide.J2_BAND, the stated resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys, 5x the
        largest J2 spread measured between BLAS kernels); tests/test_check.py holds it equal to J2_BAND
    less:
    - a: {key: families, index: ["torque + rate noise + tip force", J2, full_order]}
      b: {key: families, index: ["torque + rate noise + tip force", J2, third_order]}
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
