# non-integer encoder count
target: data/damaren2000/parameters.yaml
edit:
  - old: "encoder_counts: {value: 16000,"
    new: "encoder_counts: {value: 16000.5,"
expect: "controller: key 'encoder_counts' must be an integer, got 16000.5"
