# 'unt' instead of 'unit' (would skip the unit check)
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3, unit: kg m^2,"
    new: "J1: {value: 0.508, unt: g m^2,"
expect: "apparatus: key 'J1' has unknown field 'unt' (did you mean 'unit'?)"
