# zero inertia J3
target: data/damaren2000/parameters.yaml
edit:
  - old: "J3: {value: 18.725e-3,"
    new: "J3: {value: 0,"
expect: "apparatus: key 'J3' must be positive, got 0.0"
