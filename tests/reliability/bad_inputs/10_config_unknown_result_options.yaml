# unknown result in options
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/nonexistent: {periods: 2}\n"
expect: "key 'damaren2000/nonexistent': unknown result damaren2000/nonexistent"
