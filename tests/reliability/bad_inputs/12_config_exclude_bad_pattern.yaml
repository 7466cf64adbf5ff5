# exclude entry not paper/result
target: workflow/config.yaml
content: "papers: [damaren2000]\nexclude: [Damaren2000-model]\n"
expect: "key 'exclude.0': 'Damaren2000-model' does not match '^[a-z0-9]+/[a-z0-9_]+$'"
