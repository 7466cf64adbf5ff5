# mu outside [0, 1] (negative)
target: data/forbes2011/parameters.yaml
edit:
  - old: "  mu: {value: 0.8,"
    new: "  mu: {value: -0.1,"
expect: "control: key 'mu' must lie in [0.0, 1.0], got -0.1"
