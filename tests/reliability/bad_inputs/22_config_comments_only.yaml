# only comments
target: workflow/config.yaml
content: "# nothing here\n"
expect: "top level must be a mapping, got NoneType"
