# negative computational delay
target: data/damaren2000/parameters.yaml
edit:
  - old: "  delay_samples:\n    value: 0\n"
    new: "  delay_samples:\n    value: -1\n"
expect: "choices: key 'delay_samples' out of range, got -1"
