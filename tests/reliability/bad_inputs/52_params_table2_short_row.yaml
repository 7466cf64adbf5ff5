# Table 2 row with two inertias
target: data/damaren2000/parameters.yaml
edit:
  - old: "    - [2.408, 0.008, 18.725]"
    new: "    - [2.408, 0.008]"
expect: "key 'table2_configurations.rows[1]' must be three positive inertias [g m^2], got [2.408, 0.008]"
