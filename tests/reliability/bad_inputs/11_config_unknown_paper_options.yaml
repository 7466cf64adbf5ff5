# unknown paper in options
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren1999/model: {seed: 1}\n"
expect: "key 'damaren1999/model': unknown paper 'damaren1999'"
