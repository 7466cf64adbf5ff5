# unit written into the value field
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3,"
    new: "J1: {value: 0.508e-3 kg m^2,"
expect: "apparatus: key 'J1' must be a number, got str '0.508e-3 kg m^2'"
