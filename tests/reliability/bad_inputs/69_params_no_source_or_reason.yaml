# a parameter that says neither where the paper prints it nor why it was chosen (the loader
# accepts it; parameters.schema.json does not)
target: data/damaren2000/parameters.yaml
edit:
  - old: '  k1: {value: 2.8, unit: N m/rad, printed: "2.8", printed_unit: N m/rad, source: "Table 1"}'
    new: '  k1: {value: 2.8, unit: N m/rad, printed: "2.8", printed_unit: N m/rad}'
expect: "does not match parameters.schema.json at 'apparatus.k1': a parameter needs 'source'"
