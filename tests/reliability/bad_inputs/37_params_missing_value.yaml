# node without a value
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3, unit: kg m^2,"
    new: "J1: {unit: kg m^2,"
expect: "apparatus: key 'J1' has no 'value'"
