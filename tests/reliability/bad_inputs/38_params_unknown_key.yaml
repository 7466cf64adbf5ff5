# unknown parameter in apparatus
target: data/damaren2000/parameters.yaml
edit:
  - old: "  k2: {value: 2.7,"
    new: "  J4: {value: 1.0e-3, unit: kg m^2}\n  k2: {value: 2.7,"
expect: "unknown key 'apparatus.J4'"
