# misspelt 'exclude'
target: workflow/config.yaml
content: "papers: [damaren2000]\nexlude: []\n"
expect: "key 'top level': Additional properties are not allowed ('exlude' was unexpected)"
