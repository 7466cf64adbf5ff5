# unknown top-level key
target: workflow/config.yaml
content: "papers: [damaren2000]\nbogus: 1\n"
expect: "key 'top level': Additional properties are not allowed ('bogus' was unexpected)"
