# unclosed brace
target: data/damaren2000/parameters.yaml
edit:
  - old: "J1: {value: 0.508e-3, unit: kg m^2, printed: \"0.508\", printed_unit: g m^2, source: \"Table 1 (0.508 g m^2)\"}"
    new: "J1: {value: 0.508e-3, unit: kg m^2, printed: \"0.508\", printed_unit: g m^2, source: \"Table 1 (0.508 g m^2)\""
expect: ["YAML syntax error at line", "expected ',' or '}', but got '<scalar>'"]
