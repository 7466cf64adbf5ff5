# tab indentation
target: workflow/config.yaml
content: "options:\n\tdamaren2000/model: {periods: 2}\npapers: [damaren2000]\n"
expect: "YAML syntax error at line 2: found character '\\t' that cannot start any token"
