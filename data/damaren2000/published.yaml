paper: damaren2000
entries:
  - id: mu_star_nominal
    result: model
    key: mu_star
    quantity: "mu* for Table 1 parameters"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Sec. 5 (mu* = M_nc/(M_nc + M_co) = 0.973)"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_1
    result: table2
    key: mu_star
    index: 0
    quantity: "mu* (J1, J2, J3 = 0.508, 0.008, 18.725 g m^2)"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Table 2, row 1"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_2
    result: table2
    key: mu_star
    index: 1
    quantity: "mu* (J1, J2, J3 = 2.408, 0.008, 18.725 g m^2)"
    value: 0.886
    printed: "0.886"
    unit: ""
    source: "Table 2, row 2"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_3
    result: table2
    key: mu_star
    index: 2
    quantity: "mu* (J1, J2, J3 = 6.233, 0.008, 18.725 g m^2)"
    value: 0.75
    printed: "0.750"
    unit: ""
    source: "Table 2, row 3"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_4
    result: table2
    key: mu_star
    index: 3
    quantity: "mu* (J1, J2, J3 = 9.083, 0.008, 18.725 g m^2)"
    value: 0.673
    printed: "0.673"
    unit: ""
    source: "Table 2, row 4"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_5
    result: table2
    key: mu_star
    index: 4
    quantity: "mu* (J1, J2, J3 = 14.283, 0.008, 18.725 g m^2)"
    value: 0.567
    printed: "0.567"
    unit: ""
    source: "Table 2, row 5"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_6
    result: table2
    key: mu_star
    index: 5
    quantity: "mu* (J1, J2, J3 = 19.233, 1.908, 18.725 g m^2)"
    value: 0.47
    printed: "0.470"
    unit: ""
    source: "Table 2, row 6"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_7
    result: table2
    key: mu_star
    index: 6
    quantity: "mu* (J1, J2, J3 = 2.408, 0.008, 1.9 g m^2)"
    value: 0.44
    printed: "0.440"
    unit: ""
    source: "Table 2, row 7"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_8
    result: table2
    key: mu_star
    index: 7
    quantity: "mu* (J1, J2, J3 = 19.233, 0.008, 9.438 g m^2)"
    value: 0.329
    printed: "0.329"
    unit: ""
    source: "Table 2, row 8"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_9
    result: table2
    key: mu_star
    index: 8
    quantity: "mu* (J1, J2, J3 = 7.083, 0.008, 1.9 g m^2)"
    value: 0.211
    printed: "0.211"
    unit: ""
    source: "Table 2, row 9"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_star_10
    result: table2
    key: mu_star
    index: 9
    quantity: "mu* (J1, J2, J3 = 17.483, 0.008, 1.9 g m^2)"
    value: 0.098
    printed: "0.098"
    unit: ""
    source: "Table 2, row 10"
    kind: reproduced
    tolerance: {abs: 0.0005, rel: 0}
    reason: "printed to three decimals: half a unit in the last digit"
  - id: table2_mu_cr_1
    result: table2
    key: mu_cr
    index: 0
    quantity: "mu_cr (J1, J2, J3 = 0.508, 0.008, 18.725 g m^2)"
    value: 0.973
    printed: "0.973"
    unit: ""
    source: "Table 2, row 1"
    kind: calibrated
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity)"
  - id: table2_mu_cr_2
    result: table2
    key: mu_cr
    index: 1
    quantity: "mu_cr (J1, J2, J3 = 2.408, 0.008, 18.725 g m^2)"
    value: 0.889
    printed: "0.889"
    unit: ""
    source: "Table 2, row 2"
    kind: calibrated
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity)"
  - id: table2_mu_cr_3
    result: table2
    key: mu_cr
    index: 2
    quantity: "mu_cr (J1, J2, J3 = 6.233, 0.008, 18.725 g m^2)"
    value: 0.772
    printed: "0.772"
    unit: ""
    source: "Table 2, row 3"
    kind: calibrated
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity)"
  - id: table2_mu_cr_4
    result: table2
    key: mu_cr
    index: 3
    quantity: "mu_cr (J1, J2, J3 = 9.083, 0.008, 18.725 g m^2)"
    value: 0.688
    printed: "0.688"
    unit: ""
    source: "Table 2, row 4"
    kind: calibrated
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity)"
  - id: table2_mu_cr_5
    result: table2
    key: mu_cr
    index: 4
    quantity: "mu_cr (J1, J2, J3 = 14.283, 0.008, 18.725 g m^2)"
    value: 0.584
    printed: "0.584"
    unit: ""
    source: "Table 2, row 5"
    kind: calibrated
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary used (with rows 1-5) to fit the one unstated scalar, the modal damping ratio; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity)"
  - id: table2_mu_cr_6
    result: table2
    key: mu_cr
    index: 5
    quantity: "mu_cr (J1, J2, J3 = 19.233, 1.908, 18.725 g m^2)"
    value: 0.563
    printed: "0.563"
    unit: ""
    source: "Table 2, row 6"
    kind: experimental
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity), larger than the 0.001 print resolution and the unknown mu step of the experiment"
  - id: table2_mu_cr_7
    result: table2
    key: mu_cr
    index: 6
    quantity: "mu_cr (J1, J2, J3 = 2.408, 0.008, 1.9 g m^2)"
    value: 0.462
    printed: "0.462"
    unit: ""
    source: "Table 2, row 7"
    kind: experimental
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity), larger than the 0.001 print resolution and the unknown mu step of the experiment"
  - id: table2_mu_cr_8
    result: table2
    key: mu_cr
    index: 7
    quantity: "mu_cr (J1, J2, J3 = 19.233, 0.008, 9.438 g m^2)"
    value: 0.37
    printed: "0.370"
    unit: ""
    source: "Table 2, row 8"
    kind: experimental
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity), larger than the 0.001 print resolution and the unknown mu step of the experiment"
  - id: table2_mu_cr_9
    result: table2
    key: mu_cr
    index: 8
    quantity: "mu_cr (J1, J2, J3 = 7.083, 0.008, 1.9 g m^2)"
    value: 0.277
    printed: "0.277"
    unit: ""
    source: "Table 2, row 9"
    kind: experimental
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity), larger than the 0.001 print resolution and the unknown mu step of the experiment"
  - id: table2_mu_cr_10
    result: table2
    key: mu_cr
    index: 9
    quantity: "mu_cr (J1, J2, J3 = 17.483, 0.008, 1.9 g m^2)"
    value: 0.135
    printed: "0.135"
    unit: ""
    source: "Table 2, row 10"
    kind: experimental
    tolerance: {abs: 0.02, rel: 0}
    reason: "experimental boundary predicted by the sampled-data model with zeta fitted to rows 1-5 only; tolerance 0.02: the spread of mu_cr over the plausible damping range 0.5-2 % (see mu_cr_zeta_sensitivity), larger than the 0.001 print resolution and the unknown mu step of the experiment"
