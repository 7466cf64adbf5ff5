# unclosed flow sequence
target: workflow/config.yaml
content: "papers: [damaren2000\nexclude: []\n"
expect: "YAML syntax error at line 2: expected ',' or ']', but got ':'"
