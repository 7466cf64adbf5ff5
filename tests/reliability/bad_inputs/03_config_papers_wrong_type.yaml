# papers is a string, not a list
target: workflow/config.yaml
content: "papers: damaren2000\n"
expect: "key 'papers': 'damaren2000' is not of type 'array'"
