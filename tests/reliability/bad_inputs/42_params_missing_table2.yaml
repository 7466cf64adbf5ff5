# table2_configurations section deleted
target: data/damaren2000/parameters.yaml
drop_section: table2_configurations
expect: "missing required key 'table2_configurations'"
