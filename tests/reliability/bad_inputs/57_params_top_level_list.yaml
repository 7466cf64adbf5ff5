# a list instead of a mapping
target: data/damaren2000/parameters.yaml
content: "- J1\n- J2\n"
expect: "top level must be a mapping"
