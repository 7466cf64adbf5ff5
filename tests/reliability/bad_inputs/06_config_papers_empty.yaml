# papers is an empty list
target: workflow/config.yaml
content: "papers: []\n"
expect: "key 'papers': [] should be non-empty"
