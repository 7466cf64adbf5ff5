# J1 given twice
target: data/damaren2000/parameters.yaml
edit:
  - old: "  J2: {value: 0.008e-3,"
    new: "  J1: {value: 1.0e-3, unit: kg m^2}\n  J2: {value: 0.008e-3,"
expect: "duplicate key 'J1' (line"
