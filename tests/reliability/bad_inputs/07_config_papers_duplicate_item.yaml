# the same paper twice
target: workflow/config.yaml
content: "papers: [damaren2000, damaren2000]\n"
expect: "key 'papers': ['damaren2000', 'damaren2000'] has non-unique elements"
