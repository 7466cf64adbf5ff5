# zero link length L
target: data/forbes2011/parameters.yaml
edit:
  - old: "  L: {value: 1.0,"
    new: "  L: {value: 0.0,"
expect: "link: key 'L' must be positive, got 0.0"
