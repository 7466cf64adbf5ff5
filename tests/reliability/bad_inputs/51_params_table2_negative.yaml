# Table 2 row with a negative inertia
target: data/damaren2000/parameters.yaml
edit:
  - old: "    - [0.508, 0.008, 18.725]"
    new: "    - [0.508, -0.008, 18.725]"
expect: "key 'table2_configurations.rows[0]' must be three positive inertias [g m^2], got [0.508, -0.008, 18.725]"
