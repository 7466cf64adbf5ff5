# an exponent without a decimal point (PyYAML reads 508e-6 as text, not a number)
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3,"
    new: "J1: {value: 508e-6,"
expect: "apparatus: key 'J1' must be a number, got str '508e-6' (YAML reads an exponent without a decimal point"
