# trajectory section deleted
target: data/damaren2000/parameters.yaml
drop_section: trajectory
expect: "missing required key 'trajectory'"
