# modal damping ratio outside [0, 1]
target: data/damaren2000/parameters.yaml
edit:
  - old: "  modal_damping:\n    value: calibrated\n"
    new: "  modal_damping:\n    value: 1.5\n"
expect: "choices: key 'modal_damping' must lie in [0.0, 1.0], got 1.5"
