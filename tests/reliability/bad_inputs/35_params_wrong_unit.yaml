# value in g m^2 under a kg m^2 key
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3, unit: kg m^2,"
    new: "J1: {value: 0.508, unit: g m^2,"
expect: "apparatus: key 'J1' has unit 'g m^2', expected 'kg m^2'"
