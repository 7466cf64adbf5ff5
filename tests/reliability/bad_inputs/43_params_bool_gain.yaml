# boolean where a gain belongs
target: data/damaren2000/parameters.yaml
edit:
  - old: "Kd: {value: 0.605,"
    new: "Kd: {value: true,"
expect: "controller: key 'Kd' must be a number, got bool True"
