# papers given but empty (null)
target: workflow/config.yaml
content: "papers:\nexclude: []\n"
expect: "key 'papers': None is not of type 'array'"
