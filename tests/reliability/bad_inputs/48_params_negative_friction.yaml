# negative viscous friction
target: data/damaren2000/parameters.yaml
edit:
  - old: "  friction_b1:\n    value: 2.0e-3\n"
    new: "  friction_b1:\n    value: -2.0e-3\n"
expect: "choices: key 'friction_b1' must be non-negative, got -0.002"
