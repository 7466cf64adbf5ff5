# Table 2 rows declared in kg m^2 (they are converted from g m^2)
target: data/damaren2000/parameters.yaml
edit:
  - old: "  unit: g m^2\n  printed_unit: g m^2\n"
    new: "  unit: kg m^2\n  printed_unit: g m^2\n"
expect: "key 'table2_configurations.unit' must be 'g m^2', got 'kg m^2'"
