# zero stiffness k1
target: data/damaren2000/parameters.yaml
edit:
  - old: "k1: {value: 2.8,"
    new: "k1: {value: 0.0,"
expect: "apparatus: key 'k1' must be positive, got 0.0"
