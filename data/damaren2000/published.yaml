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
