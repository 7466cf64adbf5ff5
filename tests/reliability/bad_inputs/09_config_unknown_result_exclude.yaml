# unknown result in exclude
target: workflow/config.yaml
content: "papers: [damaren2000]\nexclude: [damaren2000/tabel2]\n"
expect: "key 'damaren2000/tabel2': unknown result damaren2000/tabel2"
