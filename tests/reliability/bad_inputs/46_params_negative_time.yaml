# negative maneuver time T
target: data/damaren2000/parameters.yaml
edit:
  - old: "  T: {value: 1.0, unit: s,"
    new: "  T: {value: -1.0, unit: s,"
expect: "trajectory: key 'T' must be positive, got -1.0"
