# a_hat_linearization not one of its choices
target: data/damaren2000/parameters.yaml
edit:
  - old: "  a_hat_linearization:\n    value: converged\n"
    new: "  a_hat_linearization:\n    value: adaptive\n"
expect: "key 'choices.a_hat_linearization' must be 'converged' or 'zero', got 'adaptive'"
