# a list instead of a mapping
target: workflow/config.yaml
content: "- damaren2000\n- forbes2011\n"
expect: "top level must be a mapping, got list"
