# negative stiffness k2
target: data/damaren2000/parameters.yaml
edit:
  - old: "k2: {value: 2.7,"
    new: "k2: {value: -2.7,"
expect: "apparatus: key 'k2' must be positive, got -2.7"
