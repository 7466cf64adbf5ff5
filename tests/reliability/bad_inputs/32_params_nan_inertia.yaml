# NaN inertia J2
target: data/damaren2000/parameters.yaml
edit:
  - old: "J2: {value: 0.008e-3,"
    new: "J2: {value: .nan,"
expect: "apparatus: key 'J2' must be finite, got nan"
