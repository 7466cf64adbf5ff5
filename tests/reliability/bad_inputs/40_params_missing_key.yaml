# J2 deleted
target: data/damaren2000/parameters.yaml
edit:
  - old: "  J2: {value: 0.008e-3,"
    new: "  # J2 deleted: {value: 0.008e-3,"
expect: "apparatus: missing required key 'J2'"
