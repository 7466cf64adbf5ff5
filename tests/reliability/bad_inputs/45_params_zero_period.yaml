# zero sampling period
target: data/damaren2000/parameters.yaml
edit:
  - old: "Ts: {value: 0.003536,"
    new: "Ts: {value: 0,"
expect: "controller: key 'Ts' must be positive, got 0.0"
