# negative inertia J1
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3,"
    new: "J1: {value: -0.508e-3,"
expect: "apparatus: key 'J1' must be positive, got -0.000508"
