# unknown paper name
target: workflow/config.yaml
content: "papers: [damaren2001]\n"
expect: "key 'papers.0': 'damaren2001' is not one of"
